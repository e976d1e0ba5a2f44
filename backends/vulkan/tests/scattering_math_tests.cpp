// The shaders' scattering math against closed forms in double precision.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "test_support.h"

using namespace tyndall;

TEST_CASE("F stays exact as the extinction goes to zero", "[math]") {
    constexpr uint32_t w = 24, h = 16;
    test::Gpu gpu;
    {
        test::Renderer renderer(gpu, w, h);
        test::Frame f;
        f.viewer = test::makeViewer({0, 0, 0}, {0, 0, -1}, 60.0, w, h, 1.0, 100.0);
        f.depth = test::planeDepth(f.viewer, {0, 0, 1}, -20.0);
        f.light.intensity = {1.0f, 2.0f, 3.0f};
        f.light.directional.direction = {0.0f, -0.5f, -1.0f};
        f.medium.phaseTermCount = 1;
        f.medium.phaseTerms[0].function = PhaseFunction::MieHazy;
        // σt d from 2e-8 to about 20: both branches of the stable (1 - e^{-x}) / σt and the switch
        // between them (x = 0.125 falls inside the 20-23 m of the 6.25e-3 case).
        for (double sigma : {1e-9, 1e-6, 1e-4, 1e-3, 6.25e-3, 1e-2, 0.1, 1.0}) {
            f.medium.phaseTerms[0].density = {float(sigma), float(sigma * 0.5),
                                              float(sigma * 0.25)};
            f.medium.absorption = {float(sigma * 0.1), 0.0f, 0.0f};
            const image::Image L = renderer.render(f, image::Image(w, h, 3, 0.0f));
            double worst = 0.0;
            for (uint32_t y = 0; y < h; ++y)
                for (uint32_t x = 0; x < w; ++x) {
                    const test::Ray ray = test::pixelRay(f.viewer, f.depth, x, y);
                    const glm::dvec3 expected =
                        test::directionalF(f.medium, f.light, ray.direction, ray.distance);
                    for (int c = 0; c < 3; ++c)
                        worst = std::max(worst, std::abs(L.at(x, y, uint32_t(c)) - expected[c]) /
                                                    expected[c]);
                }
            INFO("sigma_s = " << sigma << ": largest relative error " << worst);
            CHECK(worst < 2e-5);
        }
    }
    gpu.finish();
}

TEST_CASE("every phase function matches the core's", "[math]") {
    constexpr uint32_t w = 24, h = 16;
    test::Gpu gpu;
    {
        test::Renderer renderer(gpu, w, h);
        test::Frame f;
        // Looking toward the light and away from it covers cos θ from about -1 to 1 across frames.
        f.depth = image::Image(w, h, 1, 0.9f);
        f.light.intensity = {1.0f, 1.0f, 1.0f};
        f.light.directional.direction = {0.0f, 0.0f, -1.0f};
        f.medium.phaseTermCount = 1;
        for (PhaseFunction p :
             {PhaseFunction::Isotropic, PhaseFunction::Rayleigh, PhaseFunction::HenyeyGreenstein,
              PhaseFunction::MieHazy, PhaseFunction::MieMurky})
            for (double z : {-1.0, 1.0}) {
                f.viewer = test::makeViewer({0, 0, 0}, {0, 0, z}, 90.0, w, h, 1.0, 100.0);
                f.medium.phaseTerms[0].function = p;
                f.medium.phaseTerms[0].density = {0.01f, 0.02f, 0.03f};
                f.medium.phaseTerms[0].eccentricity = 0.7f;
                const image::Image L = renderer.render(f, image::Image(w, h, 3, 0.0f));
                double worst = 0.0;
                for (uint32_t y = 0; y < h; ++y)
                    for (uint32_t x = 0; x < w; ++x) {
                        const test::Ray ray = test::pixelRay(f.viewer, f.depth, x, y);
                        const glm::dvec3 expected =
                            test::directionalF(f.medium, f.light, ray.direction, ray.distance);
                        for (int c = 0; c < 3; ++c)
                            worst =
                                std::max(worst, std::abs(L.at(x, y, uint32_t(c)) - expected[c]) /
                                                    expected[c]);
                    }
                INFO("phase function " << int(p) << ", looking along z = " << z << ": " << worst);
                CHECK(worst < 1e-4);
            }
    }
    gpu.finish();
}
