#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include <glm/glm.hpp>

#include "test_helpers.h"
#include "tyndall/scene/baker.h"

using namespace tyndall;
using namespace tyndall::scene;

namespace {

constexpr double kPi = 3.14159265358979323846;

using scene_test::ndc;
using scene_test::toGlm;

// A camera at height h looking horizontally along +z over the ground plane y = 0; odd width so
// the centre column looks straight ahead.
Scene groundScene(DepthConvention depth) {
    Scene scene;
    scene.camera.eye = {0, 2, 0};
    scene.camera.target = {0, 2, 1};
    scene.camera.fovYDegrees = 60.0f;
    scene.camera.zNear = 0.1f;
    scene.camera.zFar = 100.0f;
    scene.camera.width = 5;
    scene.camera.height = 9;
    scene.camera.depth = depth;
    scene.planes.push_back({{0, 1, 0}, 0, {0.5f, 0.5f, 0.5f}});
    return scene;
}

bool sameBytes(const image::Image& a, const image::Image& b) {
    return a.width == b.width && a.height == b.height && a.channels == b.channels &&
           std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(float)) == 0;
}

} // namespace

TEST_CASE("camera depth of a pixel looking at a plane is the analytic clip depth") {
    for (DepthConvention convention :
         {DepthConvention::Standard, DepthConvention::Reversed, DepthConvention::ReversedInfinite,
          DepthConvention::StandardInfinite}) {
        const Scene scene = groundScene(convention);
        const bool reversed = convention == DepthConvention::Reversed ||
                              convention == DepthConvention::ReversedInfinite;
        const bool infinite = convention == DepthConvention::ReversedInfinite ||
                              convention == DepthConvention::StandardInfinite;
        const BakedScene baked = bake(scene, 1);
        const Camera& c = scene.camera;
        const double n = c.zNear, f = c.zFar, h = c.eye.y;
        const double tanHalf = std::tan(double(c.fovYDegrees) * kPi / 360.0);
        for (uint32_t y = 0; y < c.height; ++y) {
            // Row y looks down by ndc·tan(fov/2) per unit of view depth (NDC y grows downward),
            // so it meets y = 0 at view depth h / (ndc·tan(fov/2)).
            const double slope = ndc(y, c.height) * tanHalf;
            const double viewDepth = slope > 0.0 ? h / slope : -1.0;
            // An infinite projection clips nothing beyond the near plane (zFar: the sky distance).
            const bool hits = viewDepth > n && (infinite || viewDepth < f);
            const double standard = infinite ? 1.0 - n / viewDepth // DepthConvention's formulas
                                             : f / (f - n) * (1.0 - n / viewDepth);
            const double reversedDepth = infinite ? n / viewDepth : 1.0 - standard;
            const double expected =
                hits ? (reversed ? reversedDepth : standard) : (reversed ? 0.0 : 1.0);
            for (uint32_t x = 0; x < c.width; ++x) {
                INFO("pixel " << x << ", " << y << ", convention " << int(convention));
                // The result is one float rounding of a value in [0, 1]: error <= 2^-25, plus
                // double-precision arithmetic far below that.
                CHECK(std::fabs(baked.depth.at(x, y) - expected) <= std::ldexp(1.0, -24));
            }
        }
    }
}

TEST_CASE("the viewer descriptor projects the baked hit points onto their pixels") {
    const Scene scene = groundScene(DepthConvention::Standard);
    const BakedScene baked = bake(scene, 1);
    const glm::dmat4 inverse = glm::inverse(toGlm(baked.viewer.viewProjection));
    const Camera& c = scene.camera;
    CHECK(baked.viewer.viewport.width == c.width);
    CHECK(baked.viewer.viewport.height == c.height);
    CHECK(baked.viewer.zNear == c.zNear);
    CHECK(baked.viewer.zFar == c.zFar);
    for (uint32_t y = c.height / 2 + 1; y < c.height; ++y) {
        for (uint32_t x = 0; x < c.width; ++x) {
            const glm::dvec4 world =
                inverse * glm::dvec4(ndc(x, c.width), ndc(y, c.height), baked.depth.at(x, y), 1.0);
            // Un-projecting the stored depth lands on the ground. The rows used meet it within
            // z = 16 m, where dz/d(depth) = z²·(f - n)/(f·n) <= 2.6e3 m; the depth's float rounding
            // (<= 2^-25) and the matrix entries' (2^-24 relative, the same order in depth) move
            // z by < 2.6e3·9e-8 = 2.4e-4 m, and the height by that times the slope (< 0.52).
            CHECK(std::fabs(world.y / world.w) < 1.3e-4);
        }
    }
}

TEST_CASE("scene colour is albedo · (E·cos/π + ambient), sky where nothing is hit") {
    Scene scene = groundScene(DepthConvention::Standard);
    SceneLight sun;
    sun.light.directional.direction = {0, -1, 0};
    sun.light.intensity = {3, 2, 1};
    sun.shadow.enabled = false;
    scene.lights.push_back(sun);
    scene.ambient = {0.1f, 0.2f, 0.3f};
    scene.sky = {7, 8, 9};
    const BakedScene baked = bake(scene, 1);
    const image::Image& colour = baked.colour;
    const uint32_t bottom = scene.camera.height - 1;
    CHECK(colour.at(2, bottom, 0) == Approx(0.5 * (3.0 / kPi + 0.1)).epsilon(1e-6));
    CHECK(colour.at(2, bottom, 1) == Approx(0.5 * (2.0 / kPi + 0.2)).epsilon(1e-6));
    CHECK(colour.at(2, bottom, 2) == Approx(0.5 * (1.0 / kPi + 0.3)).epsilon(1e-6));
    CHECK(colour.at(2, 0, 0) == 7.0f); // above the horizon
    CHECK(colour.at(2, 0, 2) == 9.0f);

    // A roof over the camera's view of the ground: only ambient remains.
    scene.boxes.push_back({{-50, 3, -50}, {50, 4, 50}, {}});
    const BakedScene shadowed = bake(scene, 1);
    CHECK(shadowed.colour.at(2, bottom, 0) == Approx(0.5 * 0.1).epsilon(1e-6));
}

TEST_CASE("shadow map texels over a box top hold the analytic depth") {
    Scene scene;
    scene.planes.push_back({{0, 1, 0}, 0, {}});
    scene.boxes.push_back({{-2, 0, -2}, {2, 3, 2}, {}});
    SceneLight sun;
    sun.light.directional.direction = {0, -1, 0};
    sun.shadow.resolution = 64;
    sun.shadow.centre = {0, 0, 0};
    sun.shadow.halfExtent = 10.0f;
    sun.shadow.depthRange = 40.0f;
    for (ShadowDepth depth : {ShadowDepth::Standard, ShadowDepth::Reversed}) {
        sun.shadow.depth = depth;
        scene.lights = {sun};
        const BakedScene baked = bake(scene, 1);
        REQUIRE(baked.lights.size() == 1);
        const BakedLight& light = baked.lights[0];
        REQUIRE(light.shadowDesc.elementCount == 1);
        CHECK(light.shadowDesc.layout == ShadowMapLayout::Single);
        CHECK(light.shadowDesc.depth == depth);
        REQUIRE(light.shadowMap.width == 64);
        // The near face is at y = depthRange/2 = 20. Texel (32, 32) is 0.16 m off the light's
        // axis in u and v, over the box whatever the element's orientation: depth (20 - 3)/40.
        // Texel (0, 0) is 9.8 m off in both, over the ground: 20/40. One float rounding.
        const bool reversed = depth == ShadowDepth::Reversed;
        const double boxTop = 17.0 / 40.0, ground = 20.0 / 40.0;
        const double tolerance = std::ldexp(1.0, -24);
        CHECK(std::fabs(light.shadowMap.at(32, 32) - (reversed ? 1.0 - boxTop : boxTop)) <=
              tolerance);
        CHECK(std::fabs(light.shadowMap.at(0, 0) - (reversed ? 1.0 - ground : ground)) <=
              tolerance);
    }
    // Nothing inside the box's depth range: the far value.
    scene.planes.clear();
    sun.shadow.depth = ShadowDepth::Standard;
    scene.lights = {sun};
    CHECK(bake(scene, 1).lights[0].shadowMap.at(0, 0) == 1.0f);
}

TEST_CASE("an oblique shadow map un-projects onto the occluders through its descriptor") {
    Scene scene;
    scene.planes.push_back({{0, 1, 0}, 0, {}});
    scene.boxes.push_back({{-3, 0, -3}, {3, 5, 3}, {}});
    SceneLight sun;
    sun.light.directional.direction = {0.3f, -0.5f, 0.8f};
    sun.shadow.resolution = 32;
    sun.shadow.halfExtent = 12.0f;
    sun.shadow.depthRange = 60.0f;
    scene.lights = {sun};
    const BakedScene baked = bake(scene, 1);
    const BakedLight& light = baked.lights[0];
    const glm::dmat4 inverse = glm::inverse(toGlm(light.shadowDesc.elements[0].viewProjection));
    int onBox = 0;
    for (uint32_t j = 0; j < 32; ++j) {
        for (uint32_t i = 0; i < 32; ++i) {
            const float depth = light.shadowMap.at(i, j);
            if (depth == 1.0f) continue;
            const glm::dvec4 h = inverse * glm::dvec4(ndc(i, 32), ndc(j, 32), depth, 1.0);
            const glm::dvec3 p = glm::dvec3(h) / h.w;
            // Float depth (2^-24 · 60 m) and float matrix entries (2^-24 relative over tens of
            // metres) put the point within ~1e-5 m of the surface; 1e-4 m leaves a margin.
            const double tolerance = 1e-4;
            const bool inBoxFootprint = std::fabs(p.x) <= 3 + tolerance &&
                                        std::fabs(p.z) <= 3 + tolerance && p.y <= 5 + tolerance &&
                                        p.y >= -tolerance;
            const bool onGround = std::fabs(p.y) <= tolerance;
            const bool onBoxSurface =
                inBoxFootprint &&
                (std::fabs(p.y - 5) <= tolerance || std::fabs(std::fabs(p.x) - 3) <= tolerance ||
                 std::fabs(std::fabs(p.z) - 3) <= tolerance);
            INFO("texel " << i << ", " << j << " -> " << p.x << " " << p.y << " " << p.z);
            CHECK((onGround || onBoxSurface));
            onBox += onBoxSurface && !onGround;
        }
    }
    CHECK(onBox > 0);
}

TEST_CASE("lights without a shadow get no shadow element; a spot light gets one") {
    Scene scene = groundScene(DepthConvention::Standard);
    SceneLight off;
    off.shadow.enabled = false;
    SceneLight spot;
    spot.light.type = LightType::Spot;
    spot.light.local.position = {0, 5, 5};
    scene.lights = {off, spot};
    const BakedScene baked = bake(scene, 1);
    REQUIRE(baked.lights.size() == 2);
    CHECK(baked.lights[0].shadowDesc.elementCount == 0);
    CHECK(baked.lights[1].shadowDesc.elementCount == 1);
    CHECK(baked.lights[1].shadowDesc.layout == ShadowMapLayout::Single);
    CHECK(baked.lights[0].shadowMap.data.empty());
}

TEST_CASE("baking is bit-identical whatever the thread count") {
    Scene scene;
    std::string error;
    REQUIRE(loadScene(std::string(TYNDALL_SCENES_DIR) + "/default.scene", &scene, &error));
    const BakedScene one = bake(scene, 1);
    for (unsigned threads : {2u, 3u}) {
        const BakedScene many = bake(scene, threads);
        CHECK(sameBytes(one.depth, many.depth));
        CHECK(sameBytes(one.colour, many.colour));
        REQUIRE(many.lights.size() == one.lights.size());
        for (size_t l = 0; l < one.lights.size(); ++l)
            CHECK(sameBytes(one.lights[l].shadowMap, many.lights[l].shadowMap));
    }
    // The default scene's frame shows both geometry and sky, and its sun casts shadows.
    int sky = 0, ground = 0;
    for (float d : one.depth.data)
        (d == 1.0f ? sky : ground)++;
    CHECK(sky > 0);
    CHECK(ground > 0);
    REQUIRE(one.lights[0].shadowDesc.elementCount == 1);
}

TEST_CASE("a shadow-only box is in the shadow map but not in the camera's view") {
    // The camera looks down +z at a box in front of it; the sun shines straight down on it.
    Scene scene = groundScene(DepthConvention::Standard);
    Box box{{-1, 0, 4}, {1, 4, 6}, {0.5f, 0.5f, 0.5f}};
    box.shadowOnly = true;
    scene.boxes.push_back(box);
    SceneLight sun;
    sun.light.directional.direction = {0, -1, 0};
    sun.shadow.resolution = 32;
    sun.shadow.centre = {0, 0, 5};
    sun.shadow.halfExtent = 4.0f;
    sun.shadow.depthRange = 20.0f;
    scene.lights = {sun};
    const BakedScene withGhost = bake(scene, 1);
    scene.boxes[0].shadowOnly = false;
    const BakedScene withBox = bake(scene, 1);
    // Centre pixel: the visible box is nearer than the ground behind it.
    CHECK(withGhost.depth.at(2, 4) > withBox.depth.at(2, 4));
    scene.boxes.clear();
    CHECK(sameBytes(withGhost.depth, bake(scene, 1).depth));
    // The shadow map holds the box top either way: (10 - 4) / 20 at the centre texel.
    const double tolerance = std::ldexp(1.0, -24);
    CHECK(std::fabs(withGhost.lights[0].shadowMap.at(16, 16) - 6.0 / 20.0) <= tolerance);
    CHECK(sameBytes(withGhost.lights[0].shadowMap, withBox.lights[0].shadowMap));
    // And it shades the ground in the scene colour like the visible box would.
    Scene ghostScene = scene;
    ghostScene.boxes.push_back(box);
    CHECK_FALSE(analyticallyLit(ghostScene, ghostScene.lights[0], {0.0f, 0.01f, 5.0f}));
}

TEST_CASE("a jittered bake's depth agrees with the jittered viewer's projection") {
    Scene scene = groundScene(DepthConvention::Standard);
    scene.camera.jitterX = 0.3f;
    scene.camera.jitterY = -0.4f;
    const BakedScene jittered = bake(scene, 1);
    const Camera& c = scene.camera;
    const glm::dmat4 viewProjection = toGlm(jittered.viewer.viewProjection);
    const glm::dmat4 inverse = glm::inverse(viewProjection);
    for (uint32_t y = c.height / 2 + 1; y < c.height; ++y) {
        for (uint32_t x = 0; x < c.width; ++x) {
            const glm::dvec4 world = inverse * glm::dvec4(ndc(x, c.width), ndc(y, c.height),
                                                          jittered.depth.at(x, y), 1.0);
            // As for the unjittered viewer: the stored depth un-projects onto the ground, within
            // the float rounding of depth and matrix entries (see the test above).
            INFO("pixel " << x << ", " << y);
            CHECK(std::fabs(world.y / world.w) < 1.3e-4);
        }
    }
    // Image content moves by +jitter pixels: a world point's pixel coordinate shifts by exactly
    // the jitter relative to the unjittered viewer.
    Scene plain = scene;
    plain.camera.jitterX = plain.camera.jitterY = 0.0f;
    const glm::dmat4 plainViewProjection = toGlm(viewerDesc(plain.camera).viewProjection);
    const glm::dvec4 point(0.7, 0.4, 9.0, 1.0);
    const glm::dvec4 a = plainViewProjection * point, b = viewProjection * point;
    const double dx = (b.x / b.w - a.x / a.w) * c.width / 2.0;
    const double dy = (b.y / b.w - a.y / a.w) * c.height / 2.0;
    CHECK(std::fabs(dx - 0.3) < 1e-5);
    CHECK(std::fabs(dy + 0.4) < 1e-5);
    // And the bake really moved: the rows meeting the ground see different depths.
    const BakedScene unjittered = bake(plain, 1);
    CHECK_FALSE(sameBytes(jittered.depth, unjittered.depth));
}
