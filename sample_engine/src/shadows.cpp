#include "shadows.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace engine {
namespace {

glm::vec3 toGlm(const tyndall::Float3& v) {
    return {v.x, v.y, v.z};
}

// World -> clip of rows (x, y, z, w) = (a·p + ka, b·p + kb, c·p + kc, d·p + kd).
tyndall::Float4x4 fromRows(const glm::vec4& x, const glm::vec4& y, const glm::vec4& z,
                           const glm::vec4& w) {
    tyndall::Float4x4 m;
    const glm::vec4 rows[4] = {x, y, z, w};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            m.m[c * 4 + r] = rows[r][c];
    return m;
}

// Rows of a perspective element looking down `forward` from `eye`, right/down screen axes
// `right`, `down` scaled by 1/tan(half-angle), standard depth over [n, f].
tyndall::Float4x4 perspective(const glm::vec3& eye, const glm::vec3& right, const glm::vec3& down,
                              const glm::vec3& forward, float n, float f) {
    const float a = f / (f - n), b = -f * n / (f - n);
    auto row = [&](const glm::vec3& axis, float scale, float offset) {
        return glm::vec4(axis * scale, -glm::dot(axis, eye) * scale + offset);
    };
    const glm::vec4 w = row(forward, 1.0f, 0.0f);
    return fromRows(row(right, 1.0f, 0.0f), row(down, 1.0f, 0.0f),
                    glm::vec4(glm::vec3(w) * a, w.w * a + b), w);
}

// A `layout` map of `count` square elements of `resolution`² texels, element k covering the whole
// of layer k; the caller sets each element's matrix (and a cascade's split range).
tyndall::ShadowMapDesc layeredDesc(tyndall::ShadowMapLayout layout, uint32_t resolution,
                                   uint32_t count) {
    tyndall::ShadowMapDesc desc;
    desc.layout = layout;
    desc.width = desc.height = resolution;
    desc.elementCount = count;
    for (uint32_t k = 0; k < count; ++k) {
        desc.elements[k].width = desc.elements[k].height = resolution;
        desc.elements[k].arrayLayer = k;
    }
    return desc;
}

} // namespace

tyndall::ShadowMapDesc sunCascades(const tyndall::scene::Camera& camera,
                                   const tyndall::Float3& direction, uint32_t resolution,
                                   uint32_t cascades, float lambda, float depthRange,
                                   tyndall::ShadowMapLayout layout) {
    tyndall::ShadowMapDesc desc =
        layeredDesc(tyndall::ShadowMapLayout::CascadedArray, resolution, cascades);
    if (layout == tyndall::ShadowMapLayout::CascadedAtlas) {
        // The same elements side by side in one 2D texture: element k at column k·resolution.
        desc.layout = layout;
        desc.width = resolution * cascades;
        for (uint32_t k = 0; k < cascades; ++k) {
            desc.elements[k].arrayLayer = 0;
            desc.elements[k].offsetX = k * resolution;
        }
    }
    const glm::vec3 eye = toGlm(camera.eye);
    const glm::vec3 forward = glm::normalize(toGlm(camera.target) - eye);
    const float tanY = std::tan(camera.fovYDegrees * 3.14159265f / 360.0f);
    const float tanX = tanY * float(camera.width) / float(camera.height);
    const glm::vec3 l = glm::normalize(toGlm(direction));
    const glm::vec3 reference = std::fabs(l.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    const glm::vec3 lx = glm::normalize(glm::cross(reference, l)), ly = glm::cross(l, lx);
    const float n = camera.zNear, f = camera.zFar;
    auto split = [&](uint32_t k) {
        const float t = float(k) / float(cascades);
        return lambda * n * std::pow(f / n, t) + (1.0f - lambda) * (n + (f - n) * t);
    };
    for (uint32_t k = 0; k < cascades; ++k) {
        const float d0 = split(k), d1 = split(k + 1);
        // The slice's bounding sphere: centred on the axis where it is smallest.
        const float e0 = d0 * d0 * (tanX * tanX + tanY * tanY);
        const float e1 = d1 * d1 * (tanX * tanX + tanY * tanY);
        float z = 0.5f * (d0 + d1) + (e1 - e0) / (2.0f * (d1 - d0));
        z = std::min(std::max(z, d0), d1);
        const float radius =
            std::ceil(std::sqrt(std::max((d1 - z) * (d1 - z) + e1, (z - d0) * (z - d0) + e0)));
        glm::vec3 centre = eye + forward * z;
        // Snap across the light to whole texels.
        const float texel = 2.0f * radius / float(resolution);
        const float cx = std::floor(glm::dot(centre, lx) / texel) * texel;
        const float cy = std::floor(glm::dot(centre, ly) / texel) * texel;
        const float cz = glm::dot(centre, l);
        const float reach = std::max(0.5f * depthRange, radius);
        tyndall::ShadowMapElement& e = desc.elements[k];
        e.viewProjection = fromRows(
            glm::vec4(lx / radius, -cx / radius), glm::vec4(ly / radius, -cy / radius),
            glm::vec4(l / (2.0f * reach), (reach - cz) / (2.0f * reach)), glm::vec4(0, 0, 0, 1));
        e.splitNear = k == 0 ? 0.0f : d0;
        e.splitFar = k + 1 == cascades ? 3.0e38f : d1;
    }
    return desc;
}

tyndall::ShadowMapDesc cubeFaces(const tyndall::LocalLight& light, uint32_t resolution) {
    tyndall::ShadowMapDesc desc = layeredDesc(tyndall::ShadowMapLayout::Cube, resolution, 6);
    // (major axis, sc axis, tc axis) per face, docs/conventions.md.
    const glm::vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
    const glm::vec3 faces[6][3] = {{X, -Z, -Y}, {-X, Z, -Y}, {Y, X, Z},
                                   {-Y, X, -Z}, {Z, X, -Y},  {-Z, -X, -Y}};
    for (uint32_t k = 0; k < 6; ++k) {
        tyndall::ShadowMapElement& e = desc.elements[k];
        e.viewProjection = perspective(toGlm(light.position), faces[k][1], faces[k][2], faces[k][0],
                                       light.zNear, light.zFar);
    }
    return desc;
}

tyndall::ShadowMapDesc paraboloidHemispheres(const tyndall::LocalLight& light,
                                             uint32_t resolution) {
    tyndall::ShadowMapDesc desc;
    desc.layout = tyndall::ShadowMapLayout::DualParaboloid;
    desc.width = 2 * resolution;
    desc.height = resolution;
    desc.elementCount = 2;
    const glm::vec3 c = toGlm(light.position);
    for (uint32_t k = 0; k < 2; ++k) {
        const float s = k == 0 ? 1.0f : -1.0f; // element 1: x -> -x, z -> -z
        tyndall::ShadowMapElement& e = desc.elements[k];
        e.offsetX = k * resolution;
        e.width = e.height = resolution;
        e.viewProjection = fromRows(glm::vec4(s, 0, 0, -s * c.x), glm::vec4(0, 1, 0, -c.y),
                                    glm::vec4(0, 0, s, -s * c.z), glm::vec4(0, 0, 0, 1));
    }
    return desc;
}

tyndall::ShadowMapDesc spotFrustum(const tyndall::LightDesc& light, uint32_t resolution) {
    tyndall::ShadowMapDesc desc = layeredDesc(tyndall::ShadowMapLayout::Single, resolution, 1);
    const glm::vec3 forward = glm::normalize(toGlm(light.spot.direction));
    const glm::vec3 reference = std::fabs(forward.y) > std::cos(8.0f * 3.14159265f / 180.0f)
                                    ? glm::vec3(0, 0, 1)
                                    : glm::vec3(0, 1, 0);
    const glm::vec3 right = glm::normalize(glm::cross(forward, reference));
    const glm::vec3 down = glm::cross(forward, right);
    const float halfAngle =
        std::atan(std::tan(std::acos(light.spot.cosOuter)) * (1.0f + 4.0f / float(resolution)));
    const float scale = 1.0f / std::tan(halfAngle);
    desc.elements[0].viewProjection =
        perspective(toGlm(light.local.position), right * scale, down * scale, forward,
                    light.local.zNear, light.local.zFar);
    return desc;
}

tyndall::vk::Texture ShadowMap::texture() const {
    tyndall::vk::Texture t;
    t.image = image.image;
    t.view = image.view;
    t.format = image.format;
    t.layout = VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
    t.width = image.width;
    t.height = image.height;
    t.layers = image.layers;
    return t;
}

bool createShadowMap(Gpu& gpu, const tyndall::scene::SceneLight& light, ShadowMap* map,
                     std::string* error) {
    const tyndall::scene::ShadowSetup& s = light.shadow;
    uint32_t layers = 1, width = s.resolution;
    if (s.layout == tyndall::ShadowMapLayout::CascadedArray) layers = s.cascades;
    if (s.layout == tyndall::ShadowMapLayout::Cube) layers = 6;
    if (s.layout == tyndall::ShadowMapLayout::CascadedAtlas) width = s.resolution * s.cascades;
    if (s.layout == tyndall::ShadowMapLayout::DualParaboloid) width = s.resolution * 2;
    if (!createImage(gpu, width, s.resolution, layers, VK_FORMAT_D32_SFLOAT,
                     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                         VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                     &map->image, error))
        return false;
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = map->image.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
    view.format = map->image.format;
    view.subresourceRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, layers};
    const VkResult r = vkCreateImageView(gpu.device, &view, nullptr, &map->arrayView);
    if (r != VK_SUCCESS) {
        if (error) *error = "vkCreateImageView failed for a shadow map's array view";
        return false;
    }
    return true;
}

void destroyShadowMap(Gpu& gpu, ShadowMap* map) {
    if (map->arrayView) vkDestroyImageView(gpu.device, map->arrayView, nullptr);
    map->arrayView = VK_NULL_HANDLE;
    destroyImage(gpu, &map->image);
}

void recordShadowMap(Gpu& gpu, VkCommandBuffer cmd, const ShadowMap& map, VkPipeline pipeline,
                     VkPipeline paraboloidPipeline, VkPipelineLayout layout,
                     const SceneMeshes& meshes, VkSampler sampler) {
    const bool paraboloid = map.desc.layout == tyndall::ShadowMapLayout::DualParaboloid;
    constexpr VkPipelineStageFlags2 kReaders =
        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT;
    constexpr VkPipelineStageFlags2 kTests =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    imageBarrier(cmd, map.image, kReaders, 0, kTests,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                 VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      paraboloid ? paraboloidPipeline : pipeline);
    pushLeaves(gpu, cmd, layout, meshes, sampler);
    bindSceneMeshes(cmd, meshes);
    for (uint32_t e = 0; e < map.desc.elementCount; ++e) {
        const tyndall::ShadowMapElement& el = map.desc.elements[e];
        const VkRenderingAttachmentInfo depth = clearedDepth(map.image.layerViews[el.arrayLayer]);
        const VkRect2D area{{int32_t(el.offsetX), int32_t(el.offsetY)}, {el.width, el.height}};
        const VkViewport viewport{
            float(el.offsetX), float(el.offsetY), float(el.width), float(el.height), 0.0f, 1.0f};
        beginRendering(cmd, area, viewport, nullptr, &depth);
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT, 0, 64, el.viewProjection.m);
        if (paraboloid) {
            const float planes[4] = {map.zNear, map.zFar, 0.0f, 0.0f};
            vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT, 64, 16, planes);
            vkCmdDrawIndexed(cmd, meshes.paraboloid.count, 1, meshes.paraboloid.first, 0, 0);
            vkCmdEndRendering(cmd);
            continue;
        }
        vkCmdDrawIndexed(cmd, meshes.shared.count, 1, meshes.shared.first, 0, 0);
        if (meshes.shadowOnly.count)
            vkCmdDrawIndexed(cmd, meshes.shadowOnly.count, 1, meshes.shadowOnly.first, 0, 0);
        vkCmdEndRendering(cmd);
    }
    imageBarrier(cmd, map.image, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                 VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                 VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
}

} // namespace engine
