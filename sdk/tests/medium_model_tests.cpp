#include <catch2/catch.hpp>

#include <cmath>

#include "tyndall/medium_model.h"

using namespace tyndall;

namespace {

constexpr double kPi = 3.14159265358979323846;

// ∫ over the sphere of f(cos θ) = 2π ∫_{-1}^{1} f(μ) dμ, by composite Simpson in θ (dμ = sin θ dθ):
// uniform in angle resolves the forward peaks of HG and Mie-murky. With 20 000 intervals the
// Simpson error for these smooth integrands is far below the 1e-4 tolerance asserted.
template <class F> double sphereIntegral(F f) {
    const int n = 20000;
    const double h = kPi / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double theta = i * h;
        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += w * f(std::cos(theta)) * std::sin(theta);
    }
    return 2.0 * kPi * sum * h / 3.0;
}

} // namespace

TEST_CASE("every phase function integrates to 1 over the sphere") {
    struct Case {
        PhaseFunction function;
        double g;
    } cases[] = {{PhaseFunction::Isotropic, 0.0},        {PhaseFunction::Rayleigh, 0.0},
                 {PhaseFunction::MieHazy, 0.0},          {PhaseFunction::MieMurky, 0.0},
                 {PhaseFunction::HenyeyGreenstein, 0.0}, {PhaseFunction::HenyeyGreenstein, 0.5},
                 {PhaseFunction::HenyeyGreenstein, -0.7}, {PhaseFunction::HenyeyGreenstein, 0.9}};
    for (const Case& c : cases) {
        INFO("function " << int(c.function) << " g " << c.g);
        const double integral =
            sphereIntegral([&](double mu) { return evaluatePhase(c.function, mu, c.g); });
        CHECK(std::abs(integral - 1.0) <= 1e-4);
    }
}

TEST_CASE("Henyey-Greenstein's mean cosine equals g") {
    for (double g : {-0.9, -0.3, 0.0, 0.2, 0.6, 0.85}) {
        INFO("g " << g);
        const double meanCosine = sphereIntegral(
            [&](double mu) { return mu * evaluatePhase(PhaseFunction::HenyeyGreenstein, mu, g); });
        CHECK(std::abs(meanCosine - g) <= 1e-4);
    }
}

TEST_CASE("phase functions peak where the convention says") {
    // cos θ = 1 looks into the light: forward-scattering functions are largest there.
    for (PhaseFunction f : {PhaseFunction::MieHazy, PhaseFunction::MieMurky}) {
        CHECK(evaluatePhase(f, 1.0, 0.0) > evaluatePhase(f, 0.0, 0.0));
        CHECK(evaluatePhase(f, 0.0, 0.0) > evaluatePhase(f, -1.0, 0.0) - 1e-15);
    }
    CHECK(evaluatePhase(PhaseFunction::HenyeyGreenstein, 1.0, 0.6) >
          evaluatePhase(PhaseFunction::HenyeyGreenstein, -1.0, 0.6));
    CHECK(evaluatePhase(PhaseFunction::HenyeyGreenstein, 1.0, -0.6) <
          evaluatePhase(PhaseFunction::HenyeyGreenstein, -1.0, -0.6));
    // Talk's normalization: Rayleigh is 3/(16π)·2 looking into the light.
    CHECK(evaluatePhase(PhaseFunction::Rayleigh, 1.0, 0.0) == Approx(3.0 / (8.0 * kPi)));
}

TEST_CASE("extinction sums absorption and every term's scattering per channel") {
    MediumDesc m;
    m.absorption = {0.1f, 0.2f, 0.3f};
    m.phaseTermCount = 2;
    m.phaseTerms[0] = {PhaseFunction::Rayleigh, {0.01f, 0.02f, 0.03f}, 0.0f};
    m.phaseTerms[1] = {PhaseFunction::HenyeyGreenstein, {0.5f, 0.5f, 0.5f}, 0.7f};
    const Rgb t = extinction(m);
    CHECK(t.r == Approx(0.1 + 0.01 + 0.5).epsilon(1e-6));
    CHECK(t.g == Approx(0.2 + 0.02 + 0.5).epsilon(1e-6));
    CHECK(t.b == Approx(0.3 + 0.03 + 0.5).epsilon(1e-6));
    const Rgb sp = scatteringPhase(m, 0.3);
    const double expectedR = 0.01f * evaluatePhase(PhaseFunction::Rayleigh, 0.3, 0) +
                             0.5 * evaluatePhase(PhaseFunction::HenyeyGreenstein, 0.3, 0.7f);
    CHECK(sp.r == Approx(expectedR).epsilon(1e-12));
}

TEST_CASE("(1 - e^{-σd})/σ stays exact as σ → 0") {
    const double d = 250.0;
    CHECK(transmittanceIntegral(0.0, d) == d);
    // Series: d (1 - x/2 + x²/6): for x = 1e-10 the relative correction is 5e-11.
    const double sigma = 1e-10 / d;
    CHECK(transmittanceIntegral(sigma, d) == Approx(d * (1.0 - 0.5e-10)).epsilon(1e-15));
    CHECK(transmittanceIntegral(2.0, d) == Approx(0.5).epsilon(1e-15));
    CHECK(transmittanceIntegral(0.01, 100.0) == Approx((1.0 - std::exp(-1.0)) / 0.01).epsilon(1e-14));
}

TEST_CASE("the phase look-up table reproduces the medium within its stated bound") {
    MediumDesc m;
    m.phaseTermCount = 2;
    m.phaseTerms[0] = {PhaseFunction::MieMurky, {0.02f, 0.02f, 0.02f}, 0.0f};
    m.phaseTerms[1] = {PhaseFunction::HenyeyGreenstein, {0.01f, 0.01f, 0.01f}, 0.8f};
    const PhaseLut lut = buildPhaseLut(m, 512);
    REQUIRE(lut.size == 512);
    // Linear interpolation error ~ h²/8 · |f''| / f; uniform in θ the sharpest term here (g=0.8)
    // keeps it well below 1 % at 512 samples.
    CHECK(lut.maxRelativeInterpolationError < 0.01);
    // At the samples themselves the table is exact to float rounding.
    for (uint32_t k = 0; k < lut.size; k += 37) {
        const double cosTheta = std::cos(kPi * k / (lut.size - 1));
        const Rgb exact = scatteringPhase(m, cosTheta);
        const Rgb sampled = samplePhaseLut(lut, cosTheta);
        CHECK(sampled.r == Approx(exact.r).epsilon(1e-6));
    }
    // Between samples the error is bounded by the stated maximum (plus float rounding of the
    // stored samples): linear interpolation's error (x−a)(b−x)·f''/2 peaks at the midpoint where
    // f'' barely changes over one step, which is where buildPhaseLut measured it.
    for (int i = 0; i < 1000; ++i) {
        const double cosTheta = -1.0 + 2.0 * (i + 0.37) / 1000.0;
        const Rgb exact = scatteringPhase(m, cosTheta);
        const Rgb sampled = samplePhaseLut(lut, cosTheta);
        CHECK(std::abs(sampled.g - exact.g) <= (lut.maxRelativeInterpolationError + 1e-6) * exact.g);
    }
}
