#include <catch2/catch.hpp>

#include <cmath>

#include "lights/falloff_table.h"
#include "lights/point_light.h"
#include "lights/solver_choice.h"

using namespace tyndall;
using namespace tyndall::lights;

TEST_CASE("solver choice: the table where its bound meets the budget, and it stays within it") {
    MediumDesc medium;
    medium.absorption = {0.02f, 0.03f, 0.05f};
    medium.phaseTermCount = 1;
    medium.phaseTerms[0] = {PhaseFunction::Isotropic, {0.05f, 0.08f, 0.12f}, 0.0f};
    const double bounds[1] = {pointLightLutErrorBound(PhaseFunction::Isotropic, 0.0)};
    LightDesc light;
    light.type = LightType::Omni;
    light.intensity = {10.0f, 20.0f, 30.0f};
    light.local.position = {0.5f, 0.2f, 4.0f};

    // 1 %: the table's relative bound (2 · 7.8e-4 / 0.25 ≈ 0.63 %) meets it.
    const LocalSolverChoice cheap = chooseLocalSolver(light, medium, bounds, 1e-2);
    CHECK(cheap.solver == LightSolver::PointTable);
    CHECK(cheap.relativeBound <= 1e-2);
    // And the frame's ray stays within budget × the light's unattenuated full-ray in-scattering,
    // I σs e^{-σt b} / h · G(π/2, 0), per channel.
    const PointLightLut lut = buildPointLightLut(PhaseFunction::Isotropic, 0.0);
    const Float3 eye = {0.0f, 0.0f, 0.0f}, dir = {0.0f, 0.0f, 1.0f};
    const PointRay ray = pointRay(eye, dir, light.local.position);
    const Rgb exact = pointLightInScatter(medium, light.intensity, ray, 10.0);
    const Rgb table = pointLightInScatter(medium, light.intensity, ray, 10.0, &lut);
    const Rgb sigmaT = extinction(medium);
    const double e[3] = {exact.r, exact.g, exact.b}, t[3] = {table.r, table.g, table.b};
    const double st[3] = {sigmaT.r, sigmaT.g, sigmaT.b};
    const double in[3] = {10.0, 20.0, 30.0}, ss[3] = {0.05f, 0.08f, 0.12f};
    const double full = fullRayPhaseIntegral(PhaseFunction::Isotropic, 0.0);
    CHECK(std::abs(full - 0.25) < 1e-12); // π · 1/(4π)
    for (int c = 0; c < 3; ++c) {
        const double scale = in[c] * ss[c] * std::exp(-st[c] * ray.footDistance) /
                             ray.closestDistance * full;
        CHECK(std::abs(t[c] - e[c]) <= cheap.relativeBound * scale);
    }

    // 0.1 %: beyond the table; the numerical solver.
    CHECK(chooseLocalSolver(light, medium, bounds, 1e-3).solver == LightSolver::Numerical);
    // Attenuation and a Variable falloff are the numerical solver's whatever the budget.
    light.local.attenuation = AttenuationMode::InvPolynomial;
    CHECK(chooseLocalSolver(light, medium, bounds, 1.0).solver == LightSolver::Numerical);
    light.local.attenuation = AttenuationMode::None;
    light.type = LightType::Spot;
    light.spot.falloff = SpotFalloffMode::Variable;
    CHECK(chooseLocalSolver(light, medium, bounds, 1.0).solver == LightSolver::Numerical);
    light.spot.falloff = SpotFalloffMode::None;
    CHECK(chooseLocalSolver(light, medium, bounds, 1e-2).solver == LightSolver::PointTable);
}

TEST_CASE("behind the eye, e^{-σt b} multiplies the table's error: the choice counts it") {
    MediumDesc medium;
    medium.phaseTermCount = 1;
    medium.phaseTerms[0].function = PhaseFunction::Isotropic;
    medium.phaseTerms[0].density = {0.05f, 0.05f, 0.05f};
    medium.absorption = {0.05f, 0.05f, 0.05f}; // σt = 0.1 per metre
    const Float3 axis = {0.0f, 0.0f, -1.0f};
    // Ahead of the eye, inside the view cone: no ray has b < 0.
    CHECK(viewAmplification(medium, {0.0f, 0.0f, -10.0f}, axis, 0.5) == 1.0);
    // Straight behind: b = -10 on the axis ray, e^{σt 10}.
    CHECK(viewAmplification(medium, {0.0f, 0.0f, 10.0f}, axis, 0.5) ==
          Approx(std::exp(1.0)).epsilon(1e-7)); // σt is a sum of floats
    // Beside the eye, 90° off the axis, a view 0.5 rad wide: b >= -10 sin 0.5.
    CHECK(viewAmplification(medium, {10.0f, 0.0f, 0.0f}, axis, 0.5) ==
          Approx(std::exp(0.1 * 10.0 * std::sin(0.5))).epsilon(1e-6));

    LightDesc light;
    light.type = LightType::Omni;
    double bounds[kMaxPhaseTerms] = {pointLightLutErrorBound(PhaseFunction::Isotropic, 0.0)};
    const LocalSolverChoice ahead = chooseLocalSolver(light, medium, bounds, 1e-2, 1.0);
    REQUIRE(ahead.solver == LightSolver::PointTable);
    const LocalSolverChoice behind = chooseLocalSolver(light, medium, bounds, 1e-2, std::exp(1.0));
    CHECK(behind.solver == LightSolver::Numerical);
    CHECK(behind.relativeBound == Approx(ahead.relativeBound * std::exp(1.0)));
    CHECK(std::string(behind.reason).find("behind the eye") != std::string::npos);
}

TEST_CASE("solver choice: a table within the budget is passed over where its look-ups cost more "
          "than the numerical rule's nodes") {
    MediumDesc medium;
    medium.absorption = {0.02f, 0.03f, 0.05f}; // three distinct σt: each channel looks up
    medium.phaseTermCount = 1;
    medium.phaseTerms[0] = {PhaseFunction::Isotropic, {0.05f, 0.08f, 0.12f}, 0.0f};
    LightDesc spot;
    spot.type = LightType::Spot;
    spot.local.position = {0.5f, 3.0f, 4.0f};
    spot.spot.cosOuter = 0.6f;
    spot.spot.falloff = SpotFalloffMode::Fixed;
    const double bounds[1] = {
        fixedFalloffLutErrorBound(pointLutCells(PhaseFunction::Isotropic, 0.0), 0.6)};
    // The falloff table: 14 look-ups per channel, 42; 12 panels of nodes at 1.2 look-ups, 15.6.
    const LocalSolverChoice rgb = chooseLocalSolver(spot, medium, bounds, 1.0, 1.0, 12, 1.2);
    CHECK(rgb.relativeBound <= 1.0);
    CHECK(rgb.tableCost == 42.0);
    CHECK(rgb.numericalCost == Approx(15.6));
    CHECK(rgb.solver == LightSolver::Numerical);
    // A grey medium looks up once: 14 <= 15.6, the table.
    medium.absorption = {0.02f, 0.02f, 0.02f};
    medium.phaseTerms[0].density = {0.05f, 0.05f, 0.05f};
    const LocalSolverChoice grey = chooseLocalSolver(spot, medium, bounds, 1.0, 1.0, 12, 1.2);
    CHECK(grey.tableCost == 14.0);
    CHECK(grey.solver == LightSolver::FalloffTable);
    // Four panels (Low) are 6 look-ups' worth: the rule again, and the point table's 2 win.
    CHECK(chooseLocalSolver(spot, medium, bounds, 1.0, 1.0, 4, 1.2).solver ==
          LightSolver::Numerical);
    spot.spot.falloff = SpotFalloffMode::None;
    const double pointBounds[1] = {pointLightLutErrorBound(PhaseFunction::Isotropic, 0.0)};
    CHECK(chooseLocalSolver(spot, medium, pointBounds, 1.0, 1.0, 4, 1.2).solver ==
          LightSolver::PointTable);
}
