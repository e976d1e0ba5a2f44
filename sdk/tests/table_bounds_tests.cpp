#include <catch2/catch.hpp>

#include <cmath>
#include <thread>
#include <vector>

#include "lights/falloff_table.h"
#include "lights/point_light.h"
#include "lights/quadrature.h"
#include "lights/table_bounds.h"

using namespace tyndall;
using namespace tyndall::lights;

namespace {

constexpr double kHalfPi = 1.57079632679489661923;

PhaseTerm term(PhaseFunction function, float g) {
    PhaseTerm t;
    t.function = function;
    t.eccentricity = g;
    t.density = {0.01f, 0.01f, 0.01f};
    return t;
}

} // namespace

TEST_CASE("table bounds: the cells' per-node factors give what evaluating the integrand per node "
          "gives") {
    // pointLutCells evaluates p(cos 2β) and tan β once per quadrature node and reuses them on
    // every row; the maxima must be those of the definition in point_light.h, evaluated directly
    // (pointLutIntegrand at every node of the same rule, gauss5).
    const PhaseFunction function = PhaseFunction::HenyeyGreenstein;
    const double g = 0.7;
    const PointLutCells cells = pointLutCells(function, g);
    const uint32_t n = cells.directions, m = cells.distances;
    const double hx = 1.0 / (n - 1), hy = 1.0 / (m - 1);
    constexpr int kSamples = 4, kSub = 16;
    const auto tauOf = [](double y) { return (y / (1.0 - y)) * (y / (1.0 - y)); };
    const auto tauSlope = [](double y) { return 2.0 * y / ((1.0 - y) * (1.0 - y) * (1.0 - y)); };
    const auto tauCurvature = [](double y) {
        const double q = (1.0 - y) * (1.0 - y);
        return (2.0 + 4.0 * y) / (q * q);
    };
    for (uint32_t j : {0u, 20u, m - 2}) {
        std::vector<double> maxGyy(n - 1, 0.0), maxAbsGyy(n - 1, 0.0), maxDerivative(n - 1, 0.0);
        for (int sy = 0; sy < kSamples; ++sy) {
            const double y = (j + (sy + 0.5) / kSamples) * hy;
            const double tau = tauOf(y), d1 = tauSlope(y), d2 = tauCurvature(y);
            const auto fyy = [&](double beta) {
                const double w = std::tan(beta);
                return pointLutIntegrand(function, g, beta, tau) * (w * w * d1 * d1 - w * d2);
            };
            const auto absFyy = [&](double beta) { return std::abs(fyy(beta)); };
            double sum = 0.0, absSum = 0.0;
            for (uint32_t i = 0; i + 1 < n; ++i) {
                maxGyy[i] = std::max(maxGyy[i], std::abs(sum));
                maxAbsGyy[i] = std::max(maxAbsGyy[i], absSum);
                for (int s = 0; s < kSub; ++s) {
                    const double a = (i + double(s) / kSub) * hx * kHalfPi;
                    const double b = (i + double(s + 1) / kSub) * hx * kHalfPi;
                    sum += gauss5(fyy, a, b);
                    absSum += gauss5(absFyy, a, b);
                    maxGyy[i] = std::max(maxGyy[i], std::abs(sum));
                    maxAbsGyy[i] = std::max(maxAbsGyy[i], absSum);
                }
            }
        }
        for (uint32_t i = 0; i + 1 < n; ++i)
            for (int sx = 0; sx < kSamples; ++sx)
                for (int sy = 0; sy < kSamples; ++sy) {
                    const double beta = (i + (sx + 0.5) / kSamples) * hx * kHalfPi;
                    const double tau = tauOf((j + (sy + 0.5) / kSamples) * hy);
                    const double d = 1e-4 * hx * kHalfPi;
                    const double fb = (pointLutIntegrand(function, g, beta + d, tau) -
                                       pointLutIntegrand(function, g, beta - d, tau)) /
                                      (2.0 * d);
                    maxDerivative[i] = std::max(maxDerivative[i], std::abs(fb));
                }
        // The same operations in the same order: equal to rounding (2 ulps: a compiler may
        // contract a multiply-add differently in the two loops).
        for (uint32_t i = 0; i + 1 < n; ++i) {
            const size_t k = size_t(j) * (n - 1) + i;
            CHECK(cells.maxGyy[k] == Approx(maxGyy[i]).epsilon(4.5e-16).margin(1e-300));
            CHECK(cells.maxAbsGyy[k] == Approx(maxAbsGyy[i]).epsilon(4.5e-16).margin(1e-300));
            CHECK(cells.maxDerivative[k] ==
                  Approx(maxDerivative[i]).epsilon(1e-9).margin(1e-300));
        }
    }
}

TEST_CASE("table bounds: computed once per process for a term and cone, shared by every context") {
    // An eccentricity no other test uses, so the process cache has not seen it.
    const PhaseTerm hg = term(PhaseFunction::HenyeyGreenstein, 0.4321f);
    const double expected = pointLightLutErrorBound(hg.function, hg.eccentricity);
    const double expectedCone =
        fixedFalloffLutErrorBound(pointLutCells(hg.function, hg.eccentricity), 0.75f);

    TableBoundCache first;
    const uint64_t before = tableBoundComputations();
    CHECK(tableBound(first, hg, 0.0f) == expected);
    CHECK(tableBoundComputations() == before + 1);
    CHECK(tableBound(first, hg, 0.0f) == expected); // the context's own cache
    CHECK(tableBound(first, hg, 0.75f) == expectedCone); // a cone is a bound of its own
    CHECK(tableBoundComputations() == before + 2);

    // A new context (an empty cache of its own) gets both from the process's.
    TableBoundCache second;
    CHECK(tableBound(second, hg, 0.0f) == expected);
    CHECK(tableBound(second, hg, 0.75f) == expectedCone);
    CHECK(tableBoundComputations() == before + 2);

    // g of a function that ignores it does not make a new bound.
    TableBoundCache third;
    const double rayleigh = tableBound(third, term(PhaseFunction::Rayleigh, 0.1f), 0.0f);
    const uint64_t afterRayleigh = tableBoundComputations();
    CHECK(tableBound(third, term(PhaseFunction::Rayleigh, -0.9f), 0.0f) == rayleigh);
    CHECK(tableBoundComputations() == afterRayleigh);
    CHECK(rayleigh == pointLightLutErrorBound(PhaseFunction::Rayleigh, 0.0));

    // A context's ring keeps the last 8: a 9th term evicts the oldest from it, which the process
    // cache then serves without computing.
    TableBoundCache ring;
    for (int k = 0; k < 9; ++k)
        tableBound(ring, term(PhaseFunction::HenyeyGreenstein, 0.5f + 0.01f * float(k)), 0.0f);
    const uint64_t afterRing = tableBoundComputations();
    CHECK(tableBound(ring, term(PhaseFunction::HenyeyGreenstein, 0.5f), 0.0f) ==
          pointLightLutErrorBound(PhaseFunction::HenyeyGreenstein, 0.5f));
    CHECK(tableBoundComputations() == afterRing);
}

TEST_CASE("table bounds: contexts on several threads get the same bounds") {
    const PhaseTerm hg = term(PhaseFunction::HenyeyGreenstein, -0.3579f);
    const double expected = pointLightLutErrorBound(hg.function, hg.eccentricity);
    std::vector<double> got(4, 0.0);
    std::vector<std::thread> threads;
    for (size_t t = 0; t < got.size(); ++t)
        threads.emplace_back([&, t] {
            TableBoundCache cache;
            got[t] = tableBound(cache, hg, 0.0f);
        });
    for (std::thread& t : threads) t.join();
    for (double b : got) CHECK(b == expected);
}
