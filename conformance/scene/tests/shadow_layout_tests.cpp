// The baker's spot, cube, paraboloid and cascaded shadow maps: each texel against the analytic
// depth of its ray in a room of six walls at different distances (so a wrong face, orientation or
// layer shows), and each descriptor against the frames the texels were cast with.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "test_helpers.h"
#include "tyndall/scene/baker.h"

using namespace tyndall;
using namespace tyndall::scene;

namespace {

using scene_test::ndc;
using scene_test::toGlm;

// Walls around the light at (0, 0, 0): x = 2, x = −3, y = 4, y = −5, z = 6, z = −7.
const double kWall[6] = {2, 3, 4, 5, 6, 7}; // +x, −x, +y, −y, +z, −z

Scene room() {
    Scene scene;
    scene.planes.push_back({{1, 0, 0}, 2.0f, {}});
    scene.planes.push_back({{1, 0, 0}, -3.0f, {}});
    scene.planes.push_back({{0, 1, 0}, 4.0f, {}});
    scene.planes.push_back({{0, 1, 0}, -5.0f, {}});
    scene.planes.push_back({{0, 0, 1}, 6.0f, {}});
    scene.planes.push_back({{0, 0, 1}, -7.0f, {}});
    return scene;
}

// Distance along `d` (any length) from the origin to the first wall.
double wallDistance(const glm::dvec3& d) {
    double t = 1e300;
    for (int axis = 0; axis < 3; ++axis) {
        if (d[axis] > 0) t = std::min(t, kWall[2 * axis] / d[axis]);
        if (d[axis] < 0) t = std::min(t, kWall[2 * axis + 1] / -d[axis]);
    }
    return t;
}

SceneLight omni(ShadowMapLayout layout, ShadowDepth depth, uint32_t resolution) {
    SceneLight light;
    light.light.type = LightType::Omni;
    light.light.local.position = {0, 0, 0};
    light.light.local.zNear = 0.5f;
    light.light.local.zFar = 20.0f;
    light.shadow.layout = layout;
    light.shadow.depth = depth;
    light.shadow.resolution = resolution;
    return light;
}

// Stored depths are floats in [0, 1]: one rounding, 2^-24, and the double-precision ray cast's
// own error far below it.
const double kDepthTolerance = std::ldexp(1.0, -24);

} // namespace

TEST_CASE("cube faces follow Vulkan's cube-map orientation and hold each texel's depth") {
    // Vulkan (and GL) cube maps: major axis, then (sc, tc): s = (sc/|ma| + 1)/2 across a row,
    // t = (tc/|ma| + 1)/2 down the rows.
    struct Face {
        glm::dvec3 major, sc, tc;
    };
    const Face faces[6] = {{{1, 0, 0}, {0, 0, -1}, {0, -1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
                           {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},   {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},
                           {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}}};
    const uint32_t n = 16;
    for (ShadowDepth depth : {ShadowDepth::Standard, ShadowDepth::Reversed}) {
        Scene scene = room();
        scene.lights = {omni(ShadowMapLayout::Cube, depth, n)};
        const BakedScene baked = bake(scene, 1);
        const BakedLight& light = baked.lights[0];
        const ShadowMapDesc& desc = light.shadowDesc;
        REQUIRE(desc.layout == ShadowMapLayout::Cube);
        REQUIRE(desc.elementCount == 6);
        CHECK(desc.width == n);
        CHECK(desc.height == n);
        REQUIRE(light.shadowMap.width == n);
        REQUIRE(light.shadowMap.height == 6 * n); // layers stacked top to bottom
        const double zn = 0.5, zf = 20.0;
        for (uint32_t k = 0; k < 6; ++k) {
            const ShadowMapElement& e = desc.elements[k];
            CHECK(e.arrayLayer == k);
            CHECK(e.width == n);
            const glm::dmat4 vp = toGlm(e.viewProjection);
            for (uint32_t j = 0; j < n; ++j)
                for (uint32_t i = 0; i < n; ++i) {
                    const double x = ndc(i, n), y = ndc(j, n);
                    const glm::dvec3 d = faces[k].major + faces[k].sc * x + faces[k].tc * y;
                    const double viewDepth = wallDistance(d); // |ma| = 1
                    double expected = zf * (viewDepth - zn) / (viewDepth * (zf - zn));
                    if (depth == ShadowDepth::Reversed) expected = 1.0 - expected;
                    INFO("face " << k << " texel " << i << ", " << j);
                    CHECK(std::fabs(light.shadowMap.at(i, k * n + j) - expected) <=
                          kDepthTolerance + 1e-7 * expected);
                    // The descriptor maps the point back onto the texel centre (float matrix:
                    // ~1e-7 relative).
                    const glm::dvec4 clip = vp * glm::dvec4(d * viewDepth, 1.0);
                    CHECK(clip.w > 0);
                    CHECK(std::fabs(clip.x / clip.w - x) <= 1e-6);
                    CHECK(std::fabs(clip.y / clip.w - y) <= 1e-6);
                    CHECK(std::fabs(clip.z / clip.w - expected) <= 1e-5);
                }
        }
    }
}

TEST_CASE("paraboloid hemispheres +z then −z hold (distance − near)/(far − near)") {
    const uint32_t n = 16;
    for (ShadowDepth depth : {ShadowDepth::Standard, ShadowDepth::Reversed}) {
        Scene scene = room();
        scene.lights = {omni(ShadowMapLayout::DualParaboloid, depth, n)};
        const BakedScene baked = bake(scene, 1);
        const BakedLight& light = baked.lights[0];
        const ShadowMapDesc& desc = light.shadowDesc;
        REQUIRE(desc.layout == ShadowMapLayout::DualParaboloid);
        REQUIRE(desc.elementCount == 2);
        CHECK(desc.width == 2 * n); // side by side in one texture
        CHECK(desc.height == n);
        REQUIRE(light.shadowMap.width == 2 * n);
        REQUIRE(light.shadowMap.height == n);
        const double zn = 0.5, zf = 20.0;
        for (uint32_t k = 0; k < 2; ++k) {
            const ShadowMapElement& e = desc.elements[k];
            CHECK(e.arrayLayer == 0);
            CHECK(e.offsetX == k * n);
            CHECK(e.width == n);
            const glm::dmat4 view = toGlm(e.viewProjection);
            const double flip = k == 0 ? 1.0 : -1.0; // element 1: rotated by π about +y
            for (uint32_t j = 0; j < n; ++j)
                for (uint32_t i = 0; i < n; ++i) {
                    const double x = ndc(i, n), y = ndc(j, n), q = x * x + y * y;
                    const glm::dvec3 local(2 * x / (1 + q), 2 * y / (1 + q), (1 - q) / (1 + q));
                    const glm::dvec3 d(flip * local.x, local.y, flip * local.z);
                    const double distance = wallDistance(d);
                    double expected = std::clamp((distance - zn) / (zf - zn), 0.0, 1.0);
                    if (depth == ShadowDepth::Reversed) expected = 1.0 - expected;
                    INFO("hemisphere " << k << " texel " << i << ", " << j);
                    CHECK(std::fabs(light.shadowMap.at(k * n + i, j) - expected) <=
                          kDepthTolerance + 1e-7);
                    // The descriptor's view space: the point at (x, y) of the paraboloid, z >= 0
                    // inside the unit disc.
                    const glm::dvec3 v = glm::dvec3(view * glm::dvec4(d * distance, 1.0));
                    const double norm = glm::length(v);
                    CHECK(std::fabs(norm - distance) <= 1e-5 * distance);
                    if (q < 1.0) {
                        CHECK(v.z >= 0.0);
                        CHECK(std::fabs(v.x / (norm + v.z) - x) <= 1e-6);
                        CHECK(std::fabs(v.y / (norm + v.z) - y) <= 1e-6);
                    }
                }
        }
    }
}

TEST_CASE("a spot light's single perspective element covers its cone and holds the floor") {
    Scene scene;
    scene.planes.push_back({{0, 1, 0}, 0.0f, {}});
    SceneLight spot;
    spot.light.type = LightType::Spot;
    spot.light.local.position = {1, 5, -2};
    spot.light.local.zNear = 0.1f;
    spot.light.local.zFar = 30.0f;
    spot.light.spot.direction = {0.2f, -1, 0.1f};
    spot.light.spot.cosOuter = 0.8f;
    spot.shadow.resolution = 32;
    scene.lights = {spot};
    const BakedScene baked = bake(scene, 1);
    const ShadowMapDesc& desc = baked.lights[0].shadowDesc;
    REQUIRE(desc.layout == ShadowMapLayout::Single);
    REQUIRE(desc.elementCount == 1);
    const glm::dmat4 vp = toGlm(desc.elements[0].viewProjection);
    const glm::dmat4 inverse = glm::inverse(vp);
    const glm::dvec3 position(1, 5, -2);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(0.2, -1, 0.1));
    // Every direction on the cone's rim lands inside the element, at least a texel (2/32 in NDC)
    // from its sides: the two texels of margin, less the rim's own extent.
    const glm::dvec3 a = glm::normalize(glm::cross(axis, glm::dvec3(1, 0, 0)));
    const glm::dvec3 b = glm::cross(axis, a);
    const double sinOuter = std::sqrt(1.0 - 0.8 * 0.8);
    for (int k = 0; k < 64; ++k) {
        const double phi = 2.0 * 3.14159265358979323846 * k / 64;
        const glm::dvec3 d = axis * 0.8 + (a * std::cos(phi) + b * std::sin(phi)) * sinOuter;
        const glm::dvec4 clip = vp * glm::dvec4(position + d * 3.0, 1.0);
        CHECK(clip.w > 0);
        CHECK(std::max(std::fabs(clip.x), std::fabs(clip.y)) / clip.w <= 1.0 - 1.0 / 32);
    }
    // Every texel un-projects onto the floor (float depth near the far plane: ~2^-24·D²/near
    // metres, below 1e-3 here at D < 8 m).
    for (uint32_t j = 0; j < 32; ++j)
        for (uint32_t i = 0; i < 32; ++i) {
            const float depth = baked.lights[0].shadowMap.at(i, j);
            if (depth == 1.0f) continue;
            const glm::dvec4 h = inverse * glm::dvec4(ndc(i, 32), ndc(j, 32), depth, 1.0);
            INFO("texel " << i << ", " << j);
            CHECK(std::fabs(h.y / h.w) <= 1e-3);
        }
}

TEST_CASE("cascades: practical splits, boxes that hold their frustum slices, atlas and array") {
    Scene scene;
    scene.camera.eye = {0, 2, -10};
    scene.camera.target = {3, 1, 0};
    scene.camera.zNear = 0.5f;
    scene.camera.zFar = 120.0f;
    scene.planes.push_back({{0, 1, 0}, 0.0f, {}});
    SceneLight sun;
    sun.light.directional.direction = {0.4f, -1, 0.3f};
    sun.shadow.resolution = 32;
    sun.shadow.cascades = 3;
    sun.shadow.splitLambda = 0.7f;
    sun.shadow.depthRange = 50.0f;
    for (ShadowMapLayout layout : {ShadowMapLayout::CascadedAtlas, ShadowMapLayout::CascadedArray}) {
        sun.shadow.layout = layout;
        scene.lights = {sun};
        const BakedScene baked = bake(scene, 1);
        const ShadowMapDesc& desc = baked.lights[0].shadowDesc;
        const image::Image& map = baked.lights[0].shadowMap;
        REQUIRE(desc.layout == layout);
        REQUIRE(desc.elementCount == 3);
        const bool atlas = layout == ShadowMapLayout::CascadedAtlas;
        CHECK(desc.width == (atlas ? 96u : 32u));
        CHECK(desc.height == 32u);
        CHECK(map.width == desc.width);
        CHECK(map.height == (atlas ? 32u : 96u));
        CHECK(desc.elements[0].splitNear == 0.0f);
        CHECK(desc.elements[2].splitFar == 3.0e38f);
        for (uint32_t k = 0; k < 3; ++k) {
            const ShadowMapElement& e = desc.elements[k];
            CHECK(e.offsetX == (atlas ? 32 * k : 0u));
            CHECK(e.arrayLayer == (atlas ? 0u : k));
            if (k + 1 < 3) {
                CHECK(e.splitFar == desc.elements[k + 1].splitNear);
                const double f = (k + 1) / 3.0;
                const double split =
                    0.7 * 0.5 * std::pow(240.0, f) + 0.3 * (0.5 + 119.5 * f);
                CHECK(e.splitFar == Approx(split).epsilon(1e-6));
            }
            // The slice's corners (view depths from the split ranges, the first from zNear and
            // the last to zFar) lie inside the element's box.
            const glm::dmat4 vp = toGlm(e.viewProjection);
            const double s0 = k == 0 ? 0.5 : e.splitNear, s1 = k == 2 ? 120.0 : e.splitFar;
            const glm::dvec3 eye(0, 2, -10);
            const glm::dvec3 forward = glm::normalize(glm::dvec3(3, -1, 10));
            const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 1, 0)));
            const glm::dvec3 up = glm::cross(right, forward);
            const double th = std::tan(30.0 * 3.14159265358979323846 / 180.0);
            const double aspect = 320.0 / 180.0;
            for (double s : {s0, s1})
                for (double sx : {-1.0, 1.0})
                    for (double sy : {-1.0, 1.0}) {
                        const glm::dvec3 p =
                            eye + s * (forward + right * (sx * th * aspect) + up * (sy * th));
                        const glm::dvec4 clip = vp * glm::dvec4(p, 1.0);
                        INFO("cascade " << k << " view depth " << s);
                        // Float matrices: 1e-6 of NDC against the box's one-texel margin.
                        CHECK(std::fabs(clip.x / clip.w) <= 1.0 + 1e-6);
                        CHECK(std::fabs(clip.y / clip.w) <= 1.0 + 1e-6);
                        CHECK(clip.z / clip.w >= -1e-6);
                        CHECK(clip.z / clip.w <= 1.0 + 1e-6);
                    }
            // Each element's texels un-project through its own matrix onto the floor (float
            // depth: 2^-24 of the box's depth, a few metres' 1e-7).
            const glm::dmat4 inverse = glm::inverse(vp);
            int floor = 0;
            for (uint32_t j = 0; j < 32; ++j)
                for (uint32_t i = 0; i < 32; ++i) {
                    const float depth = atlas ? map.at(32 * k + i, j) : map.at(i, 32 * k + j);
                    if (depth == 1.0f) continue;
                    const glm::dvec4 h =
                        inverse * glm::dvec4(ndc(i, 32), ndc(j, 32), depth, 1.0);
                    CHECK(std::fabs(h.y / h.w) <= 1e-3);
                    ++floor;
                }
            CHECK(floor > 0);
        }
    }
}
