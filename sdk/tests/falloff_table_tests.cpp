#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "lights/falloff_table.h"
#include "lights/local_light.h"
#include "lights/solver_choice.h"
#include "test_vectors.h"

using namespace tyndall;
using namespace tyndall::lights;

namespace {

double smoothstepFalloff(double cosOuter, double cosAlpha) {
    const double x = (cosAlpha - cosOuter) / (1.0 - cosOuter);
    return x * x * (3.0 - 2.0 * x);
}

using tyndall::testing::unit;

} // namespace

TEST_CASE("Fixed falloff: the seven moments reproduce the smoothstep of the cone cosine exactly") {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const double k : {0.3, 0.7071, 0.9, 0.97}) {
        const double majorant = fixedFalloffCoefficientMajorant(k);
        for (int n = 0; n < 200; ++n) {
            double p = u(random), q = u(random);
            const double r = std::sqrt(p * p + q * q);
            if (r > 1.0) { p /= r; q /= r; }
            double c[kLutMoments];
            fixedFalloffCoefficients(k, p, q, c);
            double sumAbs = 0.0;
            for (double v : c) sumAbs += std::abs(v);
            CHECK(sumAbs <= majorant * (1.0 + 1e-12));
            const double beta = 0.5 * (u(random) + 1.0) * 1.5707963267948966;
            double s = 0.0;
            for (uint32_t m = 0; m < kLutMoments; ++m) s += c[m] * lutMoment(m, beta);
            // cos α = P C + Q S with C = sin 2β, S = −cos 2β.
            const double cosAlpha = p * std::sin(2.0 * beta) - q * std::cos(2.0 * beta);
            CHECK(std::abs(s - smoothstepFalloff(k, cosAlpha)) <= 1e-13 * majorant);
        }
    }
}

TEST_CASE("Fixed falloff: the modified table stays within its derived bound on random rays") {
    MediumDesc medium;
    medium.absorption = {0.02f, 0.03f, 0.05f};
    medium.phaseTermCount = 1;
    medium.phaseTerms[0] = {PhaseFunction::HenyeyGreenstein, {0.06f, 0.09f, 0.12f}, 0.5f};
    const PhaseTerm& term = medium.phaseTerms[0];
    std::vector<PointLightLut> luts;
    for (uint32_t m = 0; m < kLutMoments; ++m)
        luts.push_back(buildPointLightLut(term.function, term.eccentricity, kPointLutDirections,
                                          kPointLutDistances, m));
    const PointLutCells cells = pointLutCells(term.function, term.eccentricity);
    const double wholeRay = fullRayPhaseIntegral(term.function, term.eccentricity);
    const double pointBound = pointLightLutErrorBound(term.function, term.eccentricity);

    std::mt19937 random(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Float3 eye = {0.0f, 1.7f, 0.0f};
    for (const double k : {0.5, 0.7071, 0.85}) {
        const double bound = fixedFalloffLutErrorBound(cells, k);
        // The bound is at least the point table's (S >= 1) and its relative form grows with the
        // coefficients: the figures docs/accuracy.md quotes.
        CHECK(bound >= pointBound * 0.5);
        double worst = 0.0;
        int lit = 0;
        for (int n = 0; n < 300; ++n) {
            LightDesc light;
            light.type = LightType::Spot;
            light.intensity = {30.0f, 40.0f, 50.0f};
            light.local.position = {float(3.0 * u(random)), float(2.5 + u(random)),
                                    float(8.0 + 4.0 * u(random))};
            light.local.zFar = 20.0f;
            light.spot.cosOuter = float(k);
            light.spot.falloff = SpotFalloffMode::Fixed;
            // Aimed near a point ahead of the eye, and the ray near it: most rays cross the cone,
            // at every angle to its axis.
            const double target[3] = {2.0 * u(random), 1.0 + u(random), 9.0 + 3.0 * u(random)};
            light.spot.direction = unit(target[0] - light.local.position.x,
                                        target[1] - light.local.position.y,
                                        target[2] - light.local.position.z);
            const Float3 dir = unit(target[0] + 2.0 * u(random) - eye.x,
                                    target[1] + 2.0 * u(random) - eye.y, target[2] - eye.z);
            const double distance = 6.0 + 14.0 * (0.5 * (u(random) + 1.0));
            const RayInterval range = litInterval(light, eye, dir, distance);
            if (range.empty()) continue;
            ++lit;
            const Rgb exact = localLightInScatter(medium, light, eye, dir, distance, 4096);
            const Rgb table =
                fixedFalloffInScatter(medium, light, eye, dir, range.begin, range.end, luts.data());
            const PointRay ray = pointRay(eye, dir, light.local.position);
            const Rgb sigmaT = extinction(medium);
            const double st[3] = {sigmaT.r, sigmaT.g, sigmaT.b};
            const double in[3] = {light.intensity.x, light.intensity.y, light.intensity.z};
            const double ss[3] = {term.density.x, term.density.y, term.density.z};
            const double e[3] = {exact.r, exact.g, exact.b}, l[3] = {table.r, table.g, table.b};
            for (int c = 0; c < 3; ++c) {
                const double scale = in[c] * std::exp(-st[c] * ray.footDistance) /
                                     ray.closestDistance * ss[c];
                // Two look-ups of the bound, and Simpson's own error at 4096 panels (1e-9 of L).
                const double tolerance = scale * 2.0 * bound + 1e-9 * std::abs(e[c]);
                const double error = std::abs(l[c] - e[c]);
                worst = std::max(worst, error / (scale * 2.0 * bound));
                CHECK(error <= tolerance);
            }
        }
        CHECK(lit > 100);
        std::printf("Fixed falloff table, cosOuter %.4f: bound %.3g of G (%.3g of a whole ray, "
                    "coefficient majorant %.0f), worst error %.3g of it over %d lit rays\n",
                    k, bound, 2.0 * bound / wholeRay, fixedFalloffCoefficientMajorant(k), worst,
                    lit);
    }
}
