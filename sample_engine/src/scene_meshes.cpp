#include "scene_meshes.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace engine {
namespace {

using tyndall::Float3;

struct Builder {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;

    uint32_t vertex(const Float3& p, const Float3& n, const Float3& albedo, float u, float v,
                    float material) {
        vertices.push_back(
            {{p.x, p.y, p.z}, {n.x, n.y, n.z}, {albedo.x, albedo.y, albedo.z}, {u, v}, material});
        return uint32_t(vertices.size() - 1);
    }
    // A parallelogram origin + a·eu + b·ev, normal n.
    void quad(const Float3& o, const Float3& eu, const Float3& ev, const Float3& n,
              const Float3& albedo, float material) {
        const uint32_t i0 = vertex(o, n, albedo, 0, 0, material);
        const uint32_t i1 = vertex({o.x + eu.x, o.y + eu.y, o.z + eu.z}, n, albedo, 1, 0, material);
        const uint32_t i2 = vertex({o.x + eu.x + ev.x, o.y + eu.y + ev.y, o.z + eu.z + ev.z}, n,
                                   albedo, 1, 1, material);
        const uint32_t i3 = vertex({o.x + ev.x, o.y + ev.y, o.z + ev.z}, n, albedo, 0, 1, material);
        indices.insert(indices.end(), {i0, i1, i2, i0, i2, i3});
    }
    // The same parallelogram as a grid of cells no longer than `cell` along either edge (at most
    // 256 a side), uv interpolated: the paraboloid pass's tessellation.
    void grid(const Float3& o, const Float3& eu, const Float3& ev, const Float3& n,
              const Float3& albedo, float material, float cell) {
        auto cells = [&](const Float3& e) {
            const float l = std::sqrt(e.x * e.x + e.y * e.y + e.z * e.z);
            return uint32_t(std::min(256.0f, std::max(1.0f, std::ceil(l / cell))));
        };
        const uint32_t nu = cells(eu), nv = cells(ev);
        const uint32_t first = uint32_t(vertices.size());
        for (uint32_t j = 0; j <= nv; ++j)
            for (uint32_t i = 0; i <= nu; ++i) {
                const float a = float(i) / float(nu), b = float(j) / float(nv);
                vertex({o.x + a * eu.x + b * ev.x, o.y + a * eu.y + b * ev.y,
                        o.z + a * eu.z + b * ev.z},
                       n, albedo, a, b, material);
            }
        for (uint32_t j = 0; j < nv; ++j)
            for (uint32_t i = 0; i < nu; ++i) {
                const uint32_t i0 = first + j * (nu + 1) + i, i1 = i0 + 1, i3 = i0 + nu + 1,
                               i2 = i3 + 1;
                indices.insert(indices.end(), {i0, i1, i2, i0, i2, i3});
            }
    }
    // A box's six faces; `cell` > 0: as grids of that cell size.
    void box(const Float3& lo, const Float3& hi, const Float3& albedo, float cell = 0.0f) {
        const float dx = hi.x - lo.x, dy = hi.y - lo.y, dz = hi.z - lo.z;
        auto face = [&](const Float3& o, const Float3& eu, const Float3& ev, const Float3& n) {
            if (cell > 0.0f)
                grid(o, eu, ev, n, albedo, kOpaque, cell);
            else
                quad(o, eu, ev, n, albedo, kOpaque);
        };
        face(lo, {0, dy, 0}, {0, 0, dz}, {-1, 0, 0});
        face({hi.x, lo.y, lo.z}, {0, 0, dz}, {0, dy, 0}, {1, 0, 0});
        face(lo, {0, 0, dz}, {dx, 0, 0}, {0, -1, 0});
        face({lo.x, hi.y, lo.z}, {dx, 0, 0}, {0, 0, dz}, {0, 1, 0});
        face(lo, {dx, 0, 0}, {0, dy, 0}, {0, 0, -1});
        face({lo.x, lo.y, hi.z}, {0, dy, 0}, {dx, 0, 0}, {0, 0, 1});
    }
    void sphere(const Float3& c, float radius, const Float3& albedo, float material) {
        constexpr uint32_t kRings = 16, kSegments = 32;
        const uint32_t first = uint32_t(vertices.size());
        for (uint32_t i = 0; i <= kRings; ++i) {
            const float theta = 3.14159265f * float(i) / float(kRings);
            for (uint32_t j = 0; j <= kSegments; ++j) {
                const float phi = 6.2831853f * float(j) / float(kSegments);
                const Float3 n = {std::sin(theta) * std::cos(phi), std::cos(theta),
                                  std::sin(theta) * std::sin(phi)};
                vertex({c.x + radius * n.x, c.y + radius * n.y, c.z + radius * n.z}, n, albedo, 0,
                       0, material);
            }
        }
        for (uint32_t i = 0; i < kRings; ++i)
            for (uint32_t j = 0; j < kSegments; ++j) {
                const uint32_t a = first + i * (kSegments + 1) + j, b = a + kSegments + 1;
                indices.insert(indices.end(), {a, b, a + 1, a + 1, b, b + 1});
            }
    }
};

Float3 cross(const Float3& a, const Float3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Float3 normalize(const Float3& a) {
    const float l = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
    return {a.x / l, a.y / l, a.z / l};
}

bool upload(Gpu& gpu, const void* data, VkDeviceSize size, VkBufferUsageFlags usage, Buffer* out,
            std::string* error) {
    Buffer staging;
    if (!createBuffer(gpu, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, &staging, error))
        return false;
    std::memcpy(staging.mapped, data, size_t(size));
    bool ok = createBuffer(gpu, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false, out, error);
    if (ok)
        ok = submitNow(gpu, [&](VkCommandBuffer cmd) {
            VkBufferCopy copy{0, 0, size};
            vkCmdCopyBuffer(cmd, staging.buffer, out->buffer, 1, &copy);
        });
    destroyBuffer(gpu, &staging);
    if (!ok && error && error->empty()) *error = "uploading a mesh buffer failed";
    return ok;
}

} // namespace

bool buildSceneMeshes(Gpu& gpu, const tyndall::scene::Scene& scene, const std::vector<Prop>& props,
                      SceneMeshes* meshes, std::string* error) {
    Builder b;
    // Shared: seen by the camera and casting shadows.
    for (const auto& plane : scene.planes) {
        // A finite square of the infinite plane, 1 km across around the origin's foot point.
        const Float3 n = normalize(plane.normal);
        const Float3 reference = std::fabs(n.y) < 0.9f ? Float3{0, 1, 0} : Float3{1, 0, 0};
        const Float3 u = normalize(cross(reference, n)), v = cross(n, u);
        constexpr float kHalf = 500.0f;
        const Float3 o = {n.x * plane.offset - (u.x + v.x) * kHalf,
                          n.y * plane.offset - (u.y + v.y) * kHalf,
                          n.z * plane.offset - (u.z + v.z) * kHalf};
        b.quad(o, {u.x * 2 * kHalf, u.y * 2 * kHalf, u.z * 2 * kHalf},
               {v.x * 2 * kHalf, v.y * 2 * kHalf, v.z * 2 * kHalf}, n, plane.albedo, kOpaque);
    }
    for (const auto& box : scene.boxes)
        if (!box.shadowOnly) b.box(box.min, box.max, box.albedo);
    for (const auto& s : scene.spheres)
        b.sphere(s.centre, s.radius, s.albedo, kOpaque);
    for (size_t q = 0; q < scene.quads.size(); ++q) {
        const auto& quad = scene.quads[q];
        b.quad(quad.origin, quad.edgeU, quad.edgeV, normalize(cross(quad.edgeU, quad.edgeV)),
               quad.albedo, float(q));
    }
    for (const Prop& p : props)
        b.box({p.base[0] - 0.08f, p.base[1], p.base[2] - 0.08f},
              {p.base[0] + 0.08f, p.base[1] + p.height - 0.35f, p.base[2] + 0.08f},
              {0.15f, 0.15f, 0.15f});
    meshes->shared = {0, uint32_t(b.indices.size())};
    for (const auto& box : scene.boxes)
        if (box.shadowOnly) b.box(box.min, box.max, box.albedo);
    meshes->shadowOnly = {meshes->shared.count, uint32_t(b.indices.size()) - meshes->shared.count};
    const uint32_t beforeCamera = uint32_t(b.indices.size());
    for (const Prop& p : props)
        b.sphere({p.base[0], p.base[1] + p.height, p.base[2]}, 0.18f,
                 {p.glow[0], p.glow[1], p.glow[2]}, kEmissive);
    meshes->cameraOnly = {beforeCamera, uint32_t(b.indices.size()) - beforeCamera};

    // The paraboloid pass's copy of every caster (shared and shadowOnly), finely tessellated: the
    // paraboloid mapping is applied per vertex, and the rasterizer joins the mapped vertices by
    // straight lines, so a straight edge, whose true image is an arc, is drawn as the chain of
    // chords between its vertices. A chord of a cell of length s seen at distance d spans about
    // s/d radians and departs from its arc by about (s/d)^2/8 radians: with kCell = 0.5 m, about
    // 0.008 rad (half a texel of a 256² hemisphere at its centre, one at its rim) at 2 m, a ninth
    // of that at 6 m; the lamps stand 3.6 m above the ground. The plane is a kGroundHalf square
    // around the origin's foot point (every lamp's range lies inside it), beyond which no lamp
    // reaches.
    constexpr float kCell = 0.5f, kGroundHalf = 40.0f;
    const uint32_t beforeParaboloid = uint32_t(b.indices.size());
    for (const auto& plane : scene.planes) {
        const Float3 n = normalize(plane.normal);
        const Float3 reference = std::fabs(n.y) < 0.9f ? Float3{0, 1, 0} : Float3{1, 0, 0};
        const Float3 u = normalize(cross(reference, n)), v = cross(n, u);
        const Float3 o = {n.x * plane.offset - (u.x + v.x) * kGroundHalf,
                          n.y * plane.offset - (u.y + v.y) * kGroundHalf,
                          n.z * plane.offset - (u.z + v.z) * kGroundHalf};
        b.grid(o, {u.x * 2 * kGroundHalf, u.y * 2 * kGroundHalf, u.z * 2 * kGroundHalf},
               {v.x * 2 * kGroundHalf, v.y * 2 * kGroundHalf, v.z * 2 * kGroundHalf}, n,
               plane.albedo, kOpaque, kCell);
    }
    for (const auto& box : scene.boxes)
        b.box(box.min, box.max, box.albedo, kCell);
    for (const auto& s : scene.spheres)
        b.sphere(s.centre, s.radius, s.albedo, kOpaque);
    for (size_t q = 0; q < scene.quads.size(); ++q) {
        const auto& quad = scene.quads[q];
        b.grid(quad.origin, quad.edgeU, quad.edgeV, normalize(cross(quad.edgeU, quad.edgeV)),
               quad.albedo, float(q), kCell);
    }
    for (const Prop& p : props)
        b.box({p.base[0] - 0.08f, p.base[1], p.base[2] - 0.08f},
              {p.base[0] + 0.08f, p.base[1] + p.height - 0.35f, p.base[2] + 0.08f},
              {0.15f, 0.15f, 0.15f}, kCell);
    meshes->paraboloid = {beforeParaboloid, uint32_t(b.indices.size()) - beforeParaboloid};

    if (!upload(gpu, b.vertices.data(), b.vertices.size() * sizeof(Vertex),
                VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, &meshes->vertices, error) ||
        !upload(gpu, b.indices.data(), b.indices.size() * sizeof(uint32_t),
                VK_BUFFER_USAGE_INDEX_BUFFER_BIT, &meshes->indices, error))
        return false;

    // The leaf pattern of each alpha quad at texel centres, 0 or 255 (sampled nearest).
    const uint32_t layers = std::max<uint32_t>(1, uint32_t(scene.quads.size()));
    const uint32_t n = kLeafTextureSize;
    std::vector<uint8_t> texels(size_t(n) * n * layers, 255);
    for (uint32_t q = 0; q < scene.quads.size(); ++q)
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x)
                texels[(size_t(q) * n + y) * n + x] =
                    tyndall::scene::alphaQuadOpaque(scene.quads[q], (float(x) + 0.5f) / float(n),
                                                    (float(y) + 0.5f) / float(n))
                        ? 255
                        : 0;
    if (!createImage(gpu, n, n, layers, VK_FORMAT_R8_UNORM,
                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, &meshes->leaves,
                     error))
        return false;
    // Foliage must read as an array in the shaders even with one layer.
    vkDestroyImageView(gpu.device, meshes->leaves.view, nullptr);
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = meshes->leaves.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
    view.format = VK_FORMAT_R8_UNORM;
    view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, layers};
    vkCreateImageView(gpu.device, &view, nullptr, &meshes->leaves.view);
    Buffer staging;
    if (!createBuffer(gpu, texels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, &staging, error))
        return false;
    std::memcpy(staging.mapped, texels.data(), texels.size());
    const bool ok = submitNow(gpu, [&](VkCommandBuffer cmd) {
        imageBarrier(cmd, meshes->leaves, VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        VkBufferImageCopy copy{};
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, layers};
        copy.imageExtent = {n, n, 1};
        vkCmdCopyBufferToImage(cmd, staging.buffer, meshes->leaves.image,
                               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
        imageBarrier(cmd, meshes->leaves, VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    });
    destroyBuffer(gpu, &staging);
    if (!ok && error) *error = "uploading the leaf texture failed";
    return ok;
}

void destroySceneMeshes(Gpu& gpu, SceneMeshes* meshes) {
    destroyBuffer(gpu, &meshes->vertices);
    destroyBuffer(gpu, &meshes->indices);
    destroyImage(gpu, &meshes->leaves);
}

void bindSceneMeshes(VkCommandBuffer cmd, const SceneMeshes& meshes) {
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &meshes.vertices.buffer, &offset);
    vkCmdBindIndexBuffer(cmd, meshes.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
}

void pushLeaves(Gpu& gpu, VkCommandBuffer cmd, VkPipelineLayout layout, const SceneMeshes& meshes,
                VkSampler sampler) {
    VkDescriptorImageInfo leaves{sampler, meshes.leaves.view,
                                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    const VkWriteDescriptorSet write = imageWrite(0, &leaves);
    gpu.cmdPushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &write);
}

} // namespace engine
