// Canonical visibility from a baked shadow map agrees with analytic visibility away from
// silhouettes and surfaces: random points (fixed seed) in the shadow map's volume, skipping those
// within ~2 texels of a visibility change (found by testing analytic visibility at offsets along
// the map's axes and the light).
#include <random>

#include <glm/glm.hpp>

#include "test_support.h"
#include "visibility_agreement.h"
#include "tyndall/scene/baker.h"
#include "tyndall/scene/scene.h"

using namespace truth_test;

namespace {

scene::Scene occluderScene(ShadowDepth depth) {
    scene::Scene s;
    s.name = "occluders";
    s.planes.push_back(scene::Plane{});
    scene::Box a;
    a.min = {-2.0f, 0.0f, -1.0f};
    a.max = {-0.5f, 3.0f, 1.5f};
    scene::Box b;
    b.min = {1.0f, 1.0f, -2.5f};
    b.max = {3.5f, 1.6f, -0.5f};
    s.boxes = {a, b};
    scene::Sphere ball;
    ball.centre = {1.5f, 2.5f, 2.0f};
    ball.radius = 1.0f;
    s.spheres.push_back(ball);
    scene::SceneLight light;
    light.light.type = LightType::Directional;
    light.light.directional.direction = {-0.4f, -1.0f, 0.3f};
    light.shadow.resolution = 256;
    light.shadow.centre = {0.0f, 1.5f, 0.0f};
    light.shadow.halfExtent = 6.0f;
    light.shadow.depthRange = 16.0f;
    light.shadow.depth = depth;
    s.lights.push_back(light);
    return s;
}

} // namespace

TEST_CASE("canonical visibility of a baked map agrees with analytic visibility off the edges",
          "[visibility]") {
    for (const ShadowDepth depthMode : {ShadowDepth::Standard, ShadowDepth::Reversed}) {
        const scene::Scene s = occluderScene(depthMode);
        const scene::BakedScene baked = scene::bake(s, 2);
        const scene::BakedLight& bl = baked.lights[0];
        REQUIRE(bl.shadowDesc.elementCount == 1);
        truth::LightInput light;
        light.light = s.lights[0].light;
        light.visibility = truth::Visibility::ShadowMap;
        light.shadowMap = &bl.shadowMap;
        light.shadowDesc = bl.shadowDesc;
        light.depthBias = 1e-4f;
        const ShadowMapElement& el = bl.shadowDesc.elements[0];
        glm::dmat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                m[c][r] = el.viewProjection.m[c * 4 + r];
        const glm::dmat4 inv = glm::inverse(m);
        auto world = [&](double cx, double cy, double cz) {
            const glm::dvec4 p = inv * glm::dvec4(cx, cy, cz, 1.0);
            return glm::dvec3(p) / p.w;
        };
        // Two texels along the map's u and v axes and two texels' worth of metres along the light.
        const double texelMetres = 2.0 * s.lights[0].shadow.halfExtent / el.width;
        const glm::dvec3 du = (world(1, 0, 0.5) - world(-1, 0, 0.5)) / double(el.width) * 2.0;
        const glm::dvec3 dv = (world(0, 1, 0.5) - world(0, -1, 0.5)) / double(el.height) * 2.0;
        const glm::dvec3 dl = glm::normalize(glm::dvec3(-0.4, -1.0, 0.3)) * 2.0 * texelMetres;
        const glm::dvec3 offsets[] = {du,  -du,     dv,      -dv,      dl,
                                      -dl, du + dv, du - dv, -du + dv, -du - dv};

        auto analytic = [&](const glm::dvec3& p) {
            return scene::analyticallyLit(s, s.lights[0], {float(p.x), float(p.y), float(p.z)});
        };
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> clip(-1.0, 1.0), depth(0.0, 1.0);
        truth_test::Agreement agreement;
        for (int k = 0; k < 20000; ++k) {
            const glm::dvec3 p = world(clip(rng), clip(rng), depth(rng));
            agreement.sample(light, p, offsets, analytic);
        }
        INFO("lit " << agreement.lit << " dark " << agreement.dark << " skipped "
                    << agreement.skipped);
        CHECK(agreement.lit > 2000);
        CHECK(agreement.dark > 2000);
        CHECK(agreement.skipped < 10000);
    }
}
