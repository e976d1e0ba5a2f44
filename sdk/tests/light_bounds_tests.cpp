// The screen bounds of a local light (lights/light_bounds.h): every point of its range the view
// sees lies in the rectangle, lights out of view are culled, a range around the eye is the whole
// viewport.
#include <catch2/catch.hpp>

#include <random>

#include <glm/glm.hpp>

#include "frame_plan.h"
#include "lights/light_bounds.h"
#include "test_viewer.h"

using namespace tyndall;
using namespace tyndall::testing;

namespace {

struct Camera {
    ViewerDesc viewer;
    GpuViewConstants view;
};

Camera camera(uint32_t width, uint32_t height) {
    Camera c;
    c.viewer = perspectiveViewer({0.0, 1.5, 0.0}, width, height);
    c.view = detail::makeViewConstants(c.viewer, MediumDesc{});
    return c;
}

glm::dmat4 matrix(const float* m) {
    glm::dmat4 out;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out[c][r] = m[4 * c + r];
    return out;
}

// The camera-relative position and axis the core passes.
lights::ScreenBounds boundsOf(const Camera& c, const LightDesc& light) {
    const Float3& p = light.local.position;
    const Float3& e = c.viewer.eyePosition;
    const glm::dvec3 axis = glm::normalize(glm::dvec3(light.spot.direction.x,
                                                      light.spot.direction.y,
                                                      light.spot.direction.z));
    return lights::localLightBounds(light, c.view.viewProjection,
                                    {p.x - e.x, p.y - e.y, p.z - e.z},
                                    {float(axis.x), float(axis.y), float(axis.z)},
                                    c.viewer.viewport);
}

} // namespace

TEST_CASE("a local light's screen bounds hold every point of its range (and cone) the view sees") {
    const Camera c = camera(320, 180);
    const glm::dmat4 m = matrix(c.view.viewProjection);
    const glm::dvec3 eye(c.viewer.eyePosition.x, c.viewer.eyePosition.y, c.viewer.eyePosition.z);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int bounded = 0, culled = 0, whole = 0;
    for (int trial = 0; trial < 400; ++trial) {
        LightDesc light;
        light.type = trial % 2 ? LightType::Spot : LightType::Omni;
        light.local.position = {float(12 * u(rng)), float(1.5 + 4 * u(rng)), float(-12 + 14 * u(rng))};
        light.local.zFar = float(0.5 + 3.0 * (u(rng) + 1.0));
        light.spot.direction = {float(u(rng)), float(u(rng)), float(u(rng))};
        light.spot.cosOuter = float(0.3 + 0.3 * (u(rng) + 1.0));
        const lights::ScreenBounds b = boundsOf(c, light);
        if (!b.visible) ++culled;
        else if (b.rect.width == 0) ++whole;
        else ++bounded;
        const glm::dvec3 centre(light.local.position.x, light.local.position.y,
                                light.local.position.z);
        const glm::dvec3 axis = glm::normalize(glm::dvec3(
            light.spot.direction.x, light.spot.direction.y, light.spot.direction.z));
        for (int s = 0; s < 2000; ++s) {
            const glm::dvec3 d(u(rng), u(rng), u(rng));
            if (glm::dot(d, d) > 1.0 || glm::dot(d, d) == 0.0) continue;
            const glm::dvec3 p = centre + double(light.local.zFar) * d;
            if (light.type == LightType::Spot &&
                glm::dot(glm::normalize(d), axis) < double(light.spot.cosOuter))
                continue;
            const glm::dvec4 clip = m * glm::dvec4(p - eye, 1.0);
            if (!(clip.w > 0.0) || std::abs(clip.x) > clip.w || std::abs(clip.y) > clip.w) continue;
            INFO("trial " << trial << " sample " << s);
            REQUIRE(b.visible);
            if (b.rect.width == 0) continue;
            const double x = 0.5 * 320 * (1.0 + clip.x / clip.w);
            const double y = 0.5 * 180 * (1.0 + clip.y / clip.w);
            CHECK(x >= double(b.rect.x));
            CHECK(x <= double(b.rect.x + b.rect.width));
            CHECK(y >= double(b.rect.y));
            CHECK(y <= double(b.rect.y + b.rect.height));
        }
    }
    // The sweep exercises all three answers.
    CHECK(bounded > 20);
    CHECK(culled > 20);
    CHECK(whole > 2);
}

TEST_CASE("a light behind the camera or beside the view is culled; one around the eye covers all") {
    const Camera c = camera(320, 180);
    LightDesc light;
    light.type = LightType::Omni;
    light.local.zFar = 2.0f;
    light.local.position = {0.0f, 1.5f, 5.0f}; // behind (the camera looks along -z)
    CHECK_FALSE(boundsOf(c, light).visible);
    light.local.position = {40.0f, 1.5f, -10.0f}; // far to the right
    CHECK_FALSE(boundsOf(c, light).visible);
    light.local.position = {0.5f, 1.5f, -1.0f}; // the eye inside the range
    const lights::ScreenBounds around = boundsOf(c, light);
    CHECK(around.visible);
    CHECK(around.rect.width == 0);
    light.local.position = {0.0f, 1.5f, -20.0f}; // ahead: a rectangle around the centre
    const lights::ScreenBounds ahead = boundsOf(c, light);
    REQUIRE(ahead.visible);
    REQUIRE(ahead.rect.width > 0);
    CHECK(ahead.rect.x < 160);
    CHECK(ahead.rect.x + ahead.rect.width > 160);
    CHECK(ahead.rect.width < 320);
    // A spot pointing away from the view: its cone's hull is behind the eye plane part of the way
    // but its sphere is ahead; the rectangle is the sphere's at most.
    light.type = LightType::Spot;
    light.spot.direction = {0.0f, 0.0f, 1.0f};
    light.spot.cosOuter = 0.9f;
    const lights::ScreenBounds spot = boundsOf(c, light);
    REQUIRE(spot.visible);
    CHECK(spot.rect.width <= ahead.rect.width);
}
