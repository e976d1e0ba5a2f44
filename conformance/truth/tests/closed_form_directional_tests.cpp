// Closed form 1 (ARCHITECTURE.md §4): directional light, unshadowed, homogeneous medium,
//   L = E·Σ σs,i p_i(θ)·(1 − e^{−σt d})/σt.
#include <string>
#include <vector>

#include "test_support.h"

using namespace truth_test;

namespace {

struct MediumCase {
    std::string name;
    MediumDesc medium;
    double length;
};

std::vector<MediumCase> media() {
    std::vector<MediumCase> cases;
    cases.push_back(
        {"thin isotropic", isotropicMedium({0.01f, 0.02f, 0.03f}, {0.005f, 0, 0.001f}), 100.0});
    cases.push_back(
        {"vanishing extinction", isotropicMedium({1e-12f, 2e-12f, 1e-12f}, {0, 0, 0}), 1000.0});
    cases.push_back({"dense", isotropicMedium({2.0f, 1.0f, 0.5f}, {1.0f, 0.0f, 3.0f}), 500.0});
    cases.push_back(
        {"one channel not scattering", isotropicMedium({0.1f, 0.0f, 0.2f}, {0, 0.3f, 0}), 20.0});
    MediumDesc mix;
    mix.absorption = {0.002f, 0.001f, 0.0f};
    mix.phaseTermCount = 4;
    mix.phaseTerms[0].function = PhaseFunction::Rayleigh;
    mix.phaseTerms[0].density = kRayleighSeaLevel;
    mix.phaseTerms[1].function = PhaseFunction::HenyeyGreenstein;
    mix.phaseTerms[1].density = {0.01f, 0.012f, 0.014f};
    mix.phaseTerms[1].eccentricity = 0.76f;
    mix.phaseTerms[2].function = PhaseFunction::MieHazy;
    mix.phaseTerms[2].density = {0.003f, 0.003f, 0.003f};
    mix.phaseTerms[3].function = PhaseFunction::MieMurky;
    mix.phaseTerms[3].density = {0.001f, 0.002f, 0.0005f};
    cases.push_back({"four phase terms", mix, 250.0});
    MediumDesc backward = mix;
    backward.phaseTermCount = 2;
    backward.phaseTerms[1].eccentricity = -0.4f;
    cases.push_back({"backward Henyey-Greenstein", backward, 60.0});
    return cases;
}

} // namespace

TEST_CASE("directional unshadowed in-scattering matches the closed form", "[closed-form]") {
    const Float3 lightDirection = {0.3f, -0.8f, 0.52f};
    const Float3 irradiance = {3.0f, 2.0f, 1.5f};
    const truth::LightInput light = directionalLight(lightDirection, irradiance);
    const Vec3 l = normalized({lightDirection.x, lightDirection.y, lightDirection.z});
    const Vec3 views[] = {
        {0, 0, 1}, {-l.x, -l.y, -l.z}, {l.x, l.y, l.z}, {1, 0.2, -0.3}, {-0.3, 0.9, 0.1}};
    const truth::Options options = tightOptions();
    for (const MediumCase& mc : media()) {
        for (const Vec3& v : views) {
            const Ray ray = makeRay({1, 2, 3}, v, mc.length);
            RayResult got;
            std::string error;
            REQUIRE(truth::detail::integrateRay(mc.medium, &light, 1, options, ray, &got, &error));
            const double cosTheta = -dot(l, ray.direction);
            for (int c = 0; c < 3; ++c) {
                const double sigmaT = extinction(mc.medium, c);
                const double expected = channel(irradiance, c) *
                                        scatteringPhase(mc.medium, cosTheta, c) *
                                        expIntegral(sigmaT, 0.0, mc.length);
                INFO(mc.name << ", cos θ " << cosTheta << ", channel " << c << ": got "
                             << got.inScatter[c] << ", expected " << expected << ", bound "
                             << got.errorBound[c]);
                CHECK(withinBound(got.inScatter[c], expected, got.errorBound[c]));
                // The bound is the one asked for (the refinement converged).
                CHECK(got.errorBound[c] <= options.relativeTolerance * std::abs(got.inScatter[c]) +
                                               options.absoluteTolerance);
                CHECK(got.transmittance[c] ==
                      Approx(std::exp(-sigmaT * mc.length)).epsilon(1e-14).margin(1e-300));
            }
        }
    }
}

TEST_CASE("in-scattering adds over lights and vanishes without scattering", "[closed-form]") {
    const MediumDesc medium = isotropicMedium({0.05f, 0.05f, 0.05f}, {0.01f, 0.01f, 0.01f});
    const truth::LightInput lights[2] = {directionalLight({0, -1, 0}, {1, 1, 1}),
                                         directionalLight({1, 0, 0}, {2, 0, 0.5f})};
    const Ray ray = makeRay({0, 0, 0}, {0, 0, 1}, 40.0);
    const truth::Options options = tightOptions();
    RayResult both, first, second;
    REQUIRE(truth::detail::integrateRay(medium, lights, 2, options, ray, &both, nullptr));
    REQUIRE(truth::detail::integrateRay(medium, lights, 1, options, ray, &first, nullptr));
    REQUIRE(truth::detail::integrateRay(medium, lights + 1, 1, options, ray, &second, nullptr));
    for (int c = 0; c < 3; ++c)
        CHECK(withinBound(both.inScatter[c], first.inScatter[c] + second.inScatter[c],
                          both.errorBound[c] + first.errorBound[c] + second.errorBound[c], 4));

    MediumDesc absorbing;
    absorbing.absorption = {0.1f, 0.1f, 0.1f};
    RayResult none;
    REQUIRE(truth::detail::integrateRay(absorbing, lights, 2, options, ray, &none, nullptr));
    for (int c = 0; c < 3; ++c) {
        CHECK(none.inScatter[c] == 0.0);
        CHECK(none.errorBound[c] == 0.0);
    }
}
