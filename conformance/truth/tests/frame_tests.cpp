// Whole frames: per-pixel agreement with closed form 1 through the camera, sky distances, input
// validation, determinism across thread counts, and (hidden, [.perf]) the timing of a typical
// frame.
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>

#include <glm/glm.hpp>

#include "test_support.h"
#include "tyndall/scene/baker.h"
#include "tyndall/scene/scene.h"

using namespace truth_test;

namespace {

scene::Scene frameScene(uint32_t width, uint32_t height, uint32_t shadowResolution) {
    scene::Scene s;
    s.name = "frame";
    s.camera.eye = {0.0f, 2.0f, -12.0f};
    s.camera.target = {0.0f, 1.5f, 0.0f};
    s.camera.width = width;
    s.camera.height = height;
    s.camera.zFar = 200.0f;
    s.medium = isotropicMedium({0.02f, 0.025f, 0.03f}, {0.004f, 0.004f, 0.004f});
    s.medium.phaseTermCount = 2;
    s.medium.phaseTerms[1].function = PhaseFunction::HenyeyGreenstein;
    s.medium.phaseTerms[1].density = {0.01f, 0.01f, 0.01f};
    s.medium.phaseTerms[1].eccentricity = 0.6f;
    s.planes.push_back(scene::Plane{});
    for (int i = 0; i < 5; ++i) {
        scene::Box b;
        b.min = {-6.0f + 2.5f * float(i), 0.0f, -1.0f + 0.7f * float(i)};
        b.max = {-5.2f + 2.5f * float(i), 1.0f + 0.8f * float(i), 0.2f + 0.7f * float(i)};
        s.boxes.push_back(b);
    }
    scene::Sphere ball;
    ball.centre = {1.0f, 4.0f, 1.0f};
    ball.radius = 1.2f;
    s.spheres.push_back(ball);
    scene::SceneLight sun;
    sun.light.type = LightType::Directional;
    sun.light.directional.direction = {0.5f, -0.6f, 0.45f};
    sun.light.intensity = {5.0f, 4.5f, 4.0f};
    sun.shadow.resolution = shadowResolution;
    sun.shadow.centre = {0.0f, 1.5f, 0.0f};
    sun.shadow.halfExtent = 15.0f;
    sun.shadow.depthRange = 60.0f;
    s.lights.push_back(sun);
    return s;
}

truth::LightInput shadowedSun(const scene::Scene& s, const scene::BakedScene& baked) {
    truth::LightInput in;
    in.light = s.lights[0].light;
    in.visibility = truth::Visibility::ShadowMap;
    in.shadowMap = &baked.lights[0].shadowMap;
    in.shadowDesc = baked.lights[0].shadowDesc;
    in.depthBias = 1e-4f;
    return in;
}

// The truth's inputs for a baked scene's camera, depth and medium, with `count` lights.
truth::Inputs inputsOf(const scene::BakedScene& baked, const scene::Scene& s,
                       const truth::LightInput* lights, uint32_t count) {
    truth::Inputs inputs;
    inputs.viewer = baked.viewer;
    inputs.depth = &baked.depth;
    inputs.medium = s.medium;
    inputs.lights = lights;
    inputs.lightCount = count;
    return inputs;
}

} // namespace

TEST_CASE("an unshadowed frame matches closed form 1 per pixel", "[frame]") {
    const scene::Scene s = frameScene(48, 27, 64);
    const scene::BakedScene baked = scene::bake(s, 2);
    const truth::LightInput sun =
        directionalLight(s.lights[0].light.directional.direction, s.lights[0].light.intensity);
    const truth::Inputs inputs = inputsOf(baked, s, &sun, 1);
    truth::Options options;
    options.threads = 2;
    truth::Result result;
    std::string error;
    REQUIRE(truth::integrate(inputs, options, &result, &error));
    REQUIRE(result.inScatter.width == 48);
    REQUIRE(result.inScatter.channels == 3);
    const glm::dvec3 eye(s.camera.eye.x, s.camera.eye.y, s.camera.eye.z);
    const Vec3 l = normalized({0.5, -0.6, 0.45});
    glm::dmat4 vp;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            vp[c][r] = baked.viewer.viewProjection.m[c * 4 + r];
    const glm::dmat4 inv = glm::inverse(vp);
    int sky = 0;
    for (uint32_t y = 0; y < 27; ++y)
        for (uint32_t x = 0; x < 48; ++x) {
            const double d = truth::sceneDistance(baked.viewer, baked.depth, x, y);
            // Direction through the pixel centre, independently of the integrator.
            const glm::dvec4 p = inv * glm::dvec4((x + 0.5) / 48 * 2 - 1, (y + 0.5) / 27 * 2 - 1,
                                                  double(baked.depth.at(x, y)), 1.0);
            const glm::dvec3 v = glm::normalize(glm::dvec3(p) / p.w - eye);
            CHECK(glm::length(glm::dvec3(p) / p.w - eye) == Approx(d).epsilon(1e-12));
            if (baked.depth.at(x, y) == 1.0f) {
                ++sky;
                // The far plane: view depth zFar, so d = zFar / cos(angle to the view axis). The
                // float matrix places it to ~1e-4 (depth there moves by zNear/zFar² per metre).
                const glm::dvec3 axis = glm::normalize(glm::dvec3(0.0, -0.5, 12.0));
                CHECK(d * glm::dot(v, axis) == Approx(s.camera.zFar).epsilon(1e-3));
            }
            const double cosTheta = -(l.x * v.x + l.y * v.y + l.z * v.z);
            for (int c = 0; c < 3; ++c) {
                const double expected = channel(s.lights[0].light.intensity, c) *
                                        scatteringPhase(s.medium, cosTheta, c) *
                                        expIntegral(extinction(s.medium, c), 0.0, d);
                const double got = result.inScatter.at(x, y, uint32_t(c));
                // Float output: half an ulp of rounding on top of the bound.
                CHECK(std::abs(got - expected) <=
                      double(result.errorBound.at(x, y, uint32_t(c))) + 6e-8 * expected);
                CHECK(result.transmittance.at(x, y, uint32_t(c)) ==
                      Approx(std::exp(-extinction(s.medium, c) * d)).epsilon(1e-6));
            }
        }
    CHECK(sky > 0);
    CHECK(result.maxRelativeErrorBound <= options.relativeTolerance);
    CHECK(result.seconds > 0.0);
}

TEST_CASE("every depth convention gives the same rays: the medium ends at view depth zFar",
          "[frame]") {
    // The ground plane reaches the horizon: the finite projections clip it at zFar = 200 m (sky
    // there), the infinite ones draw it to the horizon and the integrator ends those rays at the
    // plane of view depth zFar. So every convention's rays must be Reversed's, to the precision
    // its float depth holds a distance D: Reversed and ReversedInfinite store ~zNear / D, a
    // relative rounding of u = 2^-24 in D; Standard and StandardInfinite store 1 - ~zNear / D, an
    // absolute u near 1, i.e. u D / zNear relative in D. Bounds: 8 times those plus 8 u for the
    // float matrices (docs/conformance.md's slack of 8 ulps), with D <= the distance.
    const double u = 1.0 / 16777216.0;
    scene::Scene s = frameScene(48, 27, 64);
    s.camera.target = {0.0f, 1.9f, 0.0f}; // the horizon in the frame
    const DepthConvention conventions[] = {DepthConvention::Reversed, DepthConvention::Standard,
                                           DepthConvention::ReversedInfinite,
                                           DepthConvention::StandardInfinite};
    std::vector<double> reference;
    std::vector<bool> referenceSky; // Reversed's far plane: nothing nearer than zFar
    for (DepthConvention convention : conventions) {
        INFO("convention " << int(convention));
        s.camera.depth = convention;
        const scene::BakedScene baked = scene::bake(s, 2);
        const bool standard = convention == DepthConvention::Standard ||
                              convention == DepthConvention::StandardInfinite;
        const float farDepth = standard ? 1.0f : 0.0f;
        int groundBeyondSky = 0;
        for (uint32_t y = 0; y < 27; ++y)
            for (uint32_t x = 0; x < 48; ++x) {
                const double d = truth::sceneDistance(baked.viewer, baked.depth, x, y);
                REQUIRE(std::isfinite(d));
                REQUIRE(d > 0.0);
                if (convention == DepthConvention::Reversed) {
                    reference.push_back(d);
                    referenceSky.push_back(baked.depth.at(x, y) == farDepth);
                    continue;
                }
                const double expected = reference[size_t(y) * 48 + x];
                const double relative =
                    8.0 * u * ((standard ? expected / double(s.camera.zNear) : 1.0) + 1.0);
                CHECK(std::abs(d - expected) <= relative * expected);
                groundBeyondSky +=
                    baked.depth.at(x, y) != farDepth && referenceSky[size_t(y) * 48 + x];
            }
        const bool infinite = convention == DepthConvention::ReversedInfinite ||
                              convention == DepthConvention::StandardInfinite;
        if (infinite) CHECK(groundBeyondSky > 0); // the clamp to the sky plane was exercised
    }
}

TEST_CASE("frames are bit-identical whatever the thread count", "[frame]") {
    scene::Scene s = frameScene(64, 36, 128);
    scene::SceneLight spot;
    spot.light.type = LightType::Spot;
    spot.light.intensity = {30.0f, 20.0f, 10.0f};
    spot.light.local.position = {-2.0f, 5.0f, -2.0f};
    spot.light.local.zFar = 20.0f;
    spot.light.spot.direction = {0.2f, -1.0f, 0.3f};
    spot.light.spot.cosOuter = 0.85f;
    spot.light.spot.falloff = SpotFalloffMode::Variable;
    spot.light.spot.falloffPower = 2.0f;
    spot.shadow.enabled = false;
    s.lights.push_back(spot);
    const scene::BakedScene baked = scene::bake(s, 2);
    truth::LightInput lights[3];
    lights[0] = shadowedSun(s, baked);
    lights[1].light = s.lights[1].light;
    lights[2].light = s.lights[1].light; // the spot again, analytically shadowed
    lights[2].light.local.position = {2.0f, 6.0f, -1.0f};
    lights[2].visibility = truth::Visibility::Analytic;
    lights[2].scene = &s;
    lights[2].sceneLight = &s.lights[1];
    const truth::Inputs inputs = inputsOf(baked, s, lights, 3);
    truth::Options one, two;
    one.threads = 1;
    two.threads = 2;
    one.analyticSamples = two.analyticSamples = 128;
    truth::Result a, b;
    std::string error;
    REQUIRE(truth::integrate(inputs, one, &a, &error));
    REQUIRE(truth::integrate(inputs, two, &b, &error));
    auto same = [](const image::Image& x, const image::Image& y) {
        return x.width == y.width && x.height == y.height && x.channels == y.channels &&
               std::memcmp(x.data.data(), y.data.data(), x.data.size() * sizeof(float)) == 0;
    };
    CHECK(same(a.inScatter, b.inScatter));
    CHECK(same(a.transmittance, b.transmittance));
    CHECK(same(a.errorBound, b.errorBound));
    CHECK(a.maxRelativeErrorBound == b.maxRelativeErrorBound);
    // The frame is not trivially dark: the lights do reach it.
    double sum = 0.0;
    for (float v : a.inScatter.data)
        sum += v;
    CHECK(sum > 0.0);
}

TEST_CASE("unusable inputs are rejected with a message before any output", "[frame]") {
    const scene::Scene s = frameScene(16, 9, 32);
    const scene::BakedScene baked = scene::bake(s, 1);
    const truth::LightInput sun = shadowedSun(s, baked);
    const truth::Inputs inputs = inputsOf(baked, s, &sun, 1);
    truth::Result result;
    std::string error;
    REQUIRE(truth::integrate(inputs, truth::Options{}, &result, &error));

    truth::Inputs noDepth = inputs;
    noDepth.depth = nullptr;
    truth::Result untouched;
    CHECK_FALSE(truth::integrate(noDepth, truth::Options{}, &untouched, &error));
    CHECK(error.find("depth") != std::string::npos);
    CHECK(untouched.inScatter.data.empty());

    const image::Image small(8, 9, 1, 0.5f);
    truth::Inputs wrongSize = inputs;
    wrongSize.depth = &small;
    CHECK_FALSE(truth::integrate(wrongSize, truth::Options{}, &untouched, &error));
    CHECK(error.find("viewport") != std::string::npos);

    truth::Options bad;
    bad.relativeTolerance = 0.0;
    bad.absoluteTolerance = 0.0;
    CHECK_FALSE(truth::integrate(inputs, bad, &untouched, &error));
    CHECK(error.find("Tolerance") != std::string::npos);

    truth::LightInput spot;
    spot.light.type = LightType::Spot;
    spot.light.spot.cosOuter = 1.5f;
    truth::Inputs badLight = inputs;
    badLight.lights = &spot;
    CHECK_FALSE(truth::integrate(badLight, truth::Options{}, &untouched, &error));
    CHECK(error.find("cosOuter") != std::string::npos);

    truth::LightInput analytic = sun;
    analytic.visibility = truth::Visibility::Analytic;
    badLight.lights = &analytic;
    CHECK_FALSE(truth::integrate(badLight, truth::Options{}, &untouched, &error));
    CHECK(error.find("scene") != std::string::npos);
    CHECK(untouched.inScatter.data.empty());
}

TEST_CASE("a frame with a view ray through a local light is refused, naming the pixel",
          "[frame]") {
    // 5 x 3 pixels: the centre pixel (2, 1)'s ray is the camera's axis, and the lamp sits on it.
    scene::Scene s;
    std::string error;
    REQUIRE(scene::parseScene("camera eye 0 1 -4 target 0 1 0 size 5 3 far 20\n"
                              "phase isotropic density 0.1 0.1 0.1\n"
                              "light omni position 0 1 0 intensity 5 5 5 far 10\n"
                              "shadow enabled false\n",
                              "axis.scene", &s, &error));
    const scene::BakedScene baked = scene::bake(s, 1);
    truth::LightInput lamp;
    lamp.light = s.lights[0].light;
    truth::Inputs inputs = inputsOf(baked, s, &lamp, 1);
    truth::Result result;
    CHECK_FALSE(truth::integrate(inputs, truth::Options{}, &result, &error));
    CHECK(error.find("pixel (2, 1)'s view ray passes through lights[0]") != std::string::npos);
    CHECK(result.inScatter.data.empty());
    // Half a pixel off the axis (6 x 4 pixels: the axis runs between four centres) it is finite.
    s.camera.width = 6;
    s.camera.height = 4;
    const scene::BakedScene between = scene::bake(s, 1);
    inputs.viewer = between.viewer;
    inputs.depth = &between.depth;
    REQUIRE(truth::integrate(inputs, truth::Options{}, &result, &error));
    for (const float v : result.inScatter.data)
        CHECK(std::isfinite(v));
}

TEST_CASE("timing: a 320x180 frame with a 512x512 shadow map", "[.perf]") {
    // Shadow boxes of 30 m and of 240 m (which the view rays cross from end to end, ~500 cells).
    for (const float halfExtent : {15.0f, 120.0f}) {
        scene::Scene s = frameScene(320, 180, 512);
        s.lights[0].shadow.halfExtent = halfExtent;
        s.lights[0].shadow.depthRange = 4.0f * halfExtent;
        const scene::BakedScene baked = scene::bake(s, 0);
        const truth::LightInput sun = shadowedSun(s, baked);
        const truth::Inputs inputs = inputsOf(baked, s, &sun, 1);
        truth::Result result;
        std::string error;
        REQUIRE(truth::integrate(inputs, truth::Options{}, &result, &error));
        std::cout << "320x180, 512² shadow map over " << 2 * halfExtent
                  << " m, default options: " << result.seconds << " s, max relative error bound "
                  << result.maxRelativeErrorBound << "\n";
    }
}
