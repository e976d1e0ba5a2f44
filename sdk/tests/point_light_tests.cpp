#include <catch2/catch.hpp>

#include "adaptive_simpson.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "lights/point_light.h"

using namespace tyndall;
using namespace tyndall::lights;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Adaptive Simpson in the ray parameter t, independent of the β substitution under test: its
// local criterion |S2 − S| <= 15 ε makes the error of a smooth integrand about ε per piece; with
// ε = 1e-12 of the whole the sum is within ~1e-11 relative, far below the 1e-8 asserted.
using tyndall::testing::integrateT;

// The model of conformance/truth's integrator.h for an unshadowed omni light, AttenuationMode::
// None, integrated directly in t (split at the foot point, where the integrand peaks).
Rgb directInScatter(const MediumDesc& medium, const Float3& intensity, const Float3& eye,
                    const Float3& dir, const Float3& light, double t) {
    const Rgb sigmaT = extinction(medium);
    const PointRay ray = pointRay(eye, dir, light);
    double out[3];
    for (int c = 0; c < 3; ++c) {
        const double st = c == 0 ? sigmaT.r : c == 1 ? sigmaT.g : sigmaT.b;
        const double in = c == 0 ? intensity.x : c == 1 ? intensity.y : intensity.z;
        const auto f = [&](double s) {
            const double px = eye.x + s * dir.x - double(light.x);
            const double py = eye.y + s * dir.y - double(light.y);
            const double pz = eye.z + s * dir.z - double(light.z);
            const double r2 = px * px + py * py + pz * pz, r = std::sqrt(r2);
            const double cosTheta = -(px * dir.x + py * dir.y + pz * dir.z) / r;
            const Rgb sp = scatteringPhase(medium, cosTheta);
            const double spc = c == 0 ? sp.r : c == 1 ? sp.g : sp.b;
            return spc * in / r2 * std::exp(-st * (s + r));
        };
        const double split = std::clamp(ray.footDistance, 0.0, t);
        const double scale = std::abs(f(split)) * (t + 1.0);
        out[c] = integrateT(f, 0.0, split, 1e-13 * scale) + integrateT(f, split, t, 1e-13 * scale);
    }
    return {out[0], out[1], out[2]};
}

MediumDesc fog(PhaseFunction function, float g) {
    MediumDesc m;
    m.absorption = {0.02f, 0.03f, 0.05f};
    m.phaseTermCount = 2;
    m.phaseTerms[0] = {function, {0.05f, 0.08f, 0.12f}, g};
    m.phaseTerms[1] = {PhaseFunction::Rayleigh, {0.01f, 0.02f, 0.04f}, 0.0f};
    return m;
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

} // namespace

TEST_CASE("point light: the half-angle form equals the model integrated in t") {
    const Float3 eye = {0.0f, 1.0f, 0.0f};
    const Float3 dir = {0.0f, 0.0f, 1.0f};
    const Float3 intensity = {10.0f, 20.0f, 30.0f};
    struct Case {
        Float3 light;
        double t;
    };
    // Ahead of the ray's end, beside its middle, behind the eye, close to the ray near the eye.
    const Case cases[] = {{{0.5f, 1.2f, 30.0f}, 12.0}, {{1.0f, 2.0f, 5.0f}, 12.0},
                          {{-0.5f, 0.0f, -3.0f}, 8.0}, {{0.02f, 1.0f, 0.3f}, 4.0}};
    const PhaseFunction functions[] = {PhaseFunction::Isotropic, PhaseFunction::HenyeyGreenstein,
                                       PhaseFunction::MieMurky};
    for (const PhaseFunction function : functions) {
        const MediumDesc medium = fog(function, 0.6f);
        for (const Case& c : cases) {
            const Rgb exact = pointLightInScatter(medium, intensity, pointRay(eye, dir, c.light), c.t);
            const Rgb direct = directInScatter(medium, intensity, eye, dir, c.light, c.t);
            CHECK(relative(exact.r, direct.r) < 1e-8);
            CHECK(relative(exact.g, direct.g) < 1e-8);
            CHECK(relative(exact.b, direct.b) < 1e-8);
        }
    }
}

TEST_CASE("point light: without extinction G is the closed form of an isotropic source") {
    // τ = 0, p = 1/(4π): G(β, 0) = 2β / (4π), so L = σs I / (4π h) · (atan(b1/h) − atan(b0/h))
    // (ARCHITECTURE.md §4, closed form 2) with φ = 2β − π/2.
    for (double beta = 0.0; beta <= 0.5 * kPi; beta += 0.05)
        CHECK(relative(pointLutExact(PhaseFunction::Isotropic, 0.0, beta, 0.0),
                       2.0 * beta / (4.0 * kPi)) < 1e-12);
    // And the full ray at τ > 0 for the isotropic source, ∫_0^{π/2} (1/2π) e^{-τ tan β} dβ, is
    // decreasing in τ and tends to (1/2π)/τ (the 1/τ tail the table's y axis ends on).
    const double far = pointLutExact(PhaseFunction::Isotropic, 0.0, 0.5 * kPi, 1e4);
    CHECK(relative(far, 1.0 / (2.0 * kPi * 1e4)) < 1e-3);
}

TEST_CASE("point light: the table's interpolation error stays within its derived bound") {
    struct Phase {
        PhaseFunction function;
        double g;
        double documented; // docs/accuracy.md, "Point lights"
    };
    const Phase phases[] = {{PhaseFunction::Isotropic, 0.0, 1e-3},
                            {PhaseFunction::Rayleigh, 0.0, 1.5e-3},
                            {PhaseFunction::HenyeyGreenstein, 0.5, 5e-3},
                            {PhaseFunction::MieHazy, 0.0, 4e-3}};
    for (const Phase& phase : phases) {
        const PointLightLut lut = buildPointLightLut(phase.function, phase.g);
        uint32_t worst[2] = {0, 0};
        const double bound = pointLightLutErrorBound(phase.function, phase.g, kPointLutDirections,
                                                     kPointLutDistances, worst);
        // Measured: in every cell the points at fractions 1/4, 1/2, 3/4 of each axis, against G
        // by adaptive quadrature.
        double measured = 0.0, fullRay = 0.0;
        const uint32_t n = lut.directions;
        const double hx = 1.0 / (n - 1), hy = 1.0 / (lut.distances - 1);
        std::vector<double> betas(3 * (n - 1)), exact(betas.size());
        for (uint32_t i = 0; i + 1 < n; ++i)
            for (int f = 0; f < 3; ++f) betas[3 * i + f] = (i + 0.25 * (f + 1)) * hx * 0.5 * kPi;
        for (uint32_t j = 0; j + 1 < lut.distances; ++j)
            for (int fy = 0; fy < 3; ++fy) {
                const double y = (j + 0.25 * (fy + 1)) * hy, q = y / (1.0 - y), tau = q * q;
                pointLutRow(phase.function, phase.g, tau, betas.data(), uint32_t(betas.size()),
                            exact.data());
                for (size_t k = 0; k < betas.size(); ++k) {
                    measured = std::max(
                        measured, std::abs(samplePointLightLut(lut, betas[k], tau) - exact[k]));
                    fullRay = std::max(fullRay, exact[k]);
                }
            }
        std::printf("point LUT %d g=%.2f: measured %.3g, derived bound %.3g at cell (%u, %u) "
                    "(G up to %.3g)\n",
                    int(phase.function), phase.g, measured, bound, worst[0], worst[1], fullRay);
        CHECK(measured <= bound);
        CHECK(bound <= phase.documented);
    }
}

TEST_CASE("point light: in-scattering through the table within the radiance bound, also next to "
          "the light") {
    const MediumDesc medium = fog(PhaseFunction::HenyeyGreenstein, 0.5f);
    const PointLightLut luts[2] = {buildPointLightLut(PhaseFunction::HenyeyGreenstein, 0.5),
                                   buildPointLightLut(PhaseFunction::Rayleigh, 0.0)};
    const double bounds[2] = {pointLightLutErrorBound(PhaseFunction::HenyeyGreenstein, 0.5),
                              pointLightLutErrorBound(PhaseFunction::Rayleigh, 0.0)};
    const Float3 eye = {0.0f, 0.0f, 0.0f}, dir = {0.0f, 0.0f, 1.0f};
    const Float3 intensity = {10.0f, 20.0f, 30.0f};
    const Rgb sigmaT = extinction(medium);
    // A lamp in front of a wall at 10 m, off the ray by 1 m down to 1 µm near the eye.
    const Float3 lights[] = {{1.0f, 0.0f, 5.0f}, {0.1f, 0.2f, 2.0f}, {0.0f, 1e-3f, 0.5f},
                             {1e-6f, 0.0f, 0.2f}, {0.0f, 0.3f, -1.0f}};
    for (const Float3& light : lights) {
        const PointRay ray = pointRay(eye, dir, light);
        const Rgb exact = pointLightInScatter(medium, intensity, ray, 10.0);
        const Rgb table = pointLightInScatter(medium, intensity, ray, 10.0, luts);
        const double e[3] = {exact.r, exact.g, exact.b}, l[3] = {table.r, table.g, table.b};
        const double st[3] = {sigmaT.r, sigmaT.g, sigmaT.b};
        const double in[3] = {intensity.x, intensity.y, intensity.z};
        for (int c = 0; c < 3; ++c) {
            double allowed = 0.0;
            for (int k = 0; k < 2; ++k) {
                const Float3 d = medium.phaseTerms[k].density;
                const double s = c == 0 ? d.x : c == 1 ? d.y : d.z;
                allowed += in[c] * s * std::exp(-st[c] * ray.footDistance) /
                           ray.closestDistance * 2.0 * bounds[k];
            }
            CHECK(std::isfinite(l[c]));
            CHECK(std::abs(l[c] - e[c]) <= allowed);
        }
    }
}
