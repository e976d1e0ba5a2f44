// The polygonal method through the Vulkan backend against the ground-truth integrator, on baked
// inputs: a ground plane, boxes and a low sun at 320 x 180 with a 512² shadow map. Both see the
// same depth and shadow map; the truth uses canonical visibility exactly, the method its
// full-resolution heightfield mesh.
#include <cstdio>
#include <string>

#include <catch2/catch.hpp>

#include "baked_frame.h"
#include "test_support.h"
#include "tyndall/image/metrics.h"
#include "tyndall/scene/baker.h"
#include "tyndall/scene/scene.h"
#include "tyndall/truth/integrator.h"

using namespace tyndall;

namespace {

scene::Box box(Float3 min, Float3 max) {
    scene::Box b;
    b.min = min;
    b.max = max;
    return b;
}

// A row of buildings across a low sun (about 12 degrees up), shadows reaching toward -z.
scene::Scene town(Float3 eye, Float3 target, Float3 sunDirection) {
    scene::Scene s;
    s.name = "accuracy town";
    s.camera.eye = eye;
    s.camera.target = target;
    s.camera.fovYDegrees = 60.0f;
    s.camera.zNear = 0.1f;
    s.camera.zFar = 500.0f;
    s.camera.width = 320;
    s.camera.height = 180;
    s.medium.absorption = {0.002f, 0.002f, 0.0025f};
    s.medium.phaseTermCount = 2;
    s.medium.phaseTerms[0].function = PhaseFunction::Rayleigh;
    s.medium.phaseTerms[0].density = {5.96e-5f, 1.324e-4f, 3.31e-4f};
    s.medium.phaseTerms[1].function = PhaseFunction::HenyeyGreenstein;
    s.medium.phaseTerms[1].density = {0.012f, 0.011f, 0.01f};
    s.medium.phaseTerms[1].eccentricity = 0.6f;
    scene::SceneLight sun;
    sun.light.type = LightType::Directional;
    sun.light.directional.direction = sunDirection;
    sun.light.intensity = {22.0f, 15.0f, 8.0f};
    sun.shadow.resolution = 512;
    sun.shadow.centre = {0.0f, 8.0f, 20.0f};
    sun.shadow.halfExtent = 45.0f;
    sun.shadow.depthRange = 200.0f;
    s.lights.push_back(sun);
    s.planes.push_back(scene::Plane{});
    s.boxes = {box({-30, 0, 22}, {-16, 11, 34}), box({-13, 0, 20}, {-5, 16, 30}),
               box({-3, 0, 24}, {3, 9, 36}),     box({5, 0, 21}, {12, 14, 31}),
               box({15, 0, 25}, {28, 10, 38}),   box({-9, 0, 8}, {-5, 4, 12}),
               box({7, 0, 6}, {10, 3, 9})};
    return s;
}

constexpr Float3 kSunAhead = {0.2532f, -0.2079f, -0.9448f}; // toward the camera looking +z

void compareWithTruth(const scene::Scene& s, bool eyeLit) {
    const scene::BakedScene baked = scene::bake(s);
    const scene::BakedLight& bakedLight = baked.lights[0];

    truth::LightInput light;
    light.light = s.lights[0].light;
    light.visibility = truth::Visibility::ShadowMap;
    light.shadowMap = &bakedLight.shadowMap;
    light.shadowDesc = bakedLight.shadowDesc;
    const Float3 eye = baked.viewer.eyePosition;
    REQUIRE(truth::canonicallyLit(light, eye) == eyeLit);

    truth::Inputs inputs;
    inputs.viewer = baked.viewer;
    inputs.depth = &baked.depth;
    inputs.medium = s.medium;
    inputs.lights = &light;
    inputs.lightCount = 1;
    truth::Options options;
    options.relativeTolerance = 1e-5;
    truth::Result reference;
    std::string error;
    INFO(error);
    REQUIRE(truth::integrate(inputs, options, &reference, &error));

    test::Frame frame = test::bakedFrame(s, baked);
    test::Gpu gpu;
    test::Separated result;
    {
        test::Renderer renderer(gpu, s.camera.width, s.camera.height);
        result = test::renderSeparated(renderer, frame);
    }
    gpu.finish();

    // Radiance floor: a thousandth of the mean in-scattering.
    double mean = 0.0;
    for (float v : reference.inScatter.data)
        mean += v;
    mean /= double(reference.inScatter.data.size());
    image::Metrics m, mt;
    REQUIRE(image::computeMetrics(result.inScatter, reference.inScatter, 1e-3 * mean, &m, &error));
    REQUIRE(
        image::computeMetrics(result.transmittance, reference.transmittance, 1e-3, &mt, &error));
    std::printf("%s: in-scatter SMAPE %.3g%%, p99 relative error %.3g%%; transmittance SMAPE "
                "%.3g%% (truth %.1f s)\n",
                s.name.c_str(), 100 * m.smape, 100 * m.relErrorP99, 100 * mt.smape,
                reference.seconds);
    CHECK(m.nonFiniteCount == 0);
    CHECK(m.smape <= 0.01);
    CHECK(m.relErrorP99 <= 0.05);
    // T is measured as (scene · T + L) - L on a white scene, which costs fp32 digits where T is
    // small (sky pixels, 500 m of haze); 0.1 % is far below what the composite shows.
    CHECK(mt.smape <= 1e-3);
}

} // namespace

TEST_CASE("the method matches the ground truth: camera in the buildings' shadow", "[accuracy]") {
    scene::Scene s = town({0, 1.7f, -12}, {0, 6, 30}, kSunAhead);
    s.name = "camera outside the lit volume";
    compareWithTruth(s, false);
}

TEST_CASE("the method matches the ground truth: camera in the sunlight", "[accuracy]") {
    scene::Scene s = town({40, 2, 0}, {15, 6, 30}, kSunAhead);
    s.name = "camera inside the lit volume";
    compareWithTruth(s, true);
}

TEST_CASE("the method matches the ground truth: sun behind the camera", "[accuracy]") {
    scene::Scene s = town({4, 6, 60}, {0, 3, 0}, kSunAhead);
    s.name = "sun behind the camera";
    compareWithTruth(s, true);
}

// Not a test: GPU times of the stages (getFrameTimings) for the town at two resolutions. Run with
// the tag [benchmark].
TEST_CASE("stage timings of the town", "[.][benchmark]") {
    for (uint32_t height : {180u, 1080u}) {
        scene::Scene s = town({0, 1.7f, -12}, {0, 6, 30}, kSunAhead);
        s.camera.width = height * 16 / 9;
        s.camera.height = height;
        const scene::BakedScene baked = scene::bake(s);
        test::Frame frame = test::bakedFrame(s, baked);
        test::Gpu gpu;
        {
            test::Renderer renderer(gpu, s.camera.width, s.camera.height);
            FrameTimings best;
            for (int i = 0; i < 5; ++i) {
                renderer.render(frame, baked.colour);
                const FrameTimings t = renderer.timings();
                REQUIRE(t.valid);
                if (!best.valid || t.totalMs < best.totalMs) best = t;
            }
            std::printf("%u x %u, 512^2 shadow map (513^2 cells): begin %.3f ms, render volume "
                        "%.3f ms, filter & composite %.3f ms, total %.3f ms (best of 5)\n",
                        s.camera.width, s.camera.height, best.beginMs, best.renderVolumeMs,
                        best.filterCompositeMs, best.totalMs);
        }
        gpu.finish();
    }
}
