// Which solver renders a local light: the cheapest whose error meets the budget ("model no more
// than the scene needs", ARCHITECTURE.md §1). Pure function of the light, the medium and the
// tables' derived bounds, testable on the CPU; the frame reports the choice at Severity::Debug.
#pragma once

#include <cstdint>

#include "tyndall/light.h"
#include "tyndall/medium.h"

namespace tyndall::lights {

// The solver is the public LightSolver (light.h): PointTable, two lookups per phase term and
// channel in the table of point_light.h, or Numerical, quadrature in the half angle over the lit
// interval (local_light.h).
struct LocalSolverChoice {
    LightSolver solver = LightSolver::Numerical;
    // The table's error relative to the light's unattenuated full-ray in-scattering, max over
    // phase terms of 2·bound_i / G_i(π/2, 0) (G_i(π/2, 0) = ∫_0^π p_i(cos θ) dθ), times the
    // amplification; 0 where no table applies.
    double relativeBound = 0.0;
    const char* reason = ""; // static text, for the Debug message
    double tableCost = 0.0, numericalCost = 0.0; // the cost model's figures (table look-ups)
};

// The point table applies to omni lights and spots without falloff, the falloff table
// (falloff_table.h) to spots with Fixed falloff, both with AttenuationMode::None (any other
// attenuation changes the r-dependence the tables integrate, and a Variable falloff is no
// polynomial of the direction); a table is chosen when its relative bound is within
// `relativeBudget` (> 0). `tableBounds[i]` is the table's bound for the medium's phase term i:
// pointLightLutErrorBound, or for a Fixed spot fixedFalloffLutErrorBound at its cosOuter
// (computed when the phase terms or the cone change, not per frame). `amplification` (>= 1) is the largest e^{-σt b} over the view's rays,
// the factor the table's error is multiplied by (L = I e^{-σt b} / h · ΔG): 1 for a light whose
// foot point lies ahead of the eye on every ray, e^{σt |b|} behind it, where the table's absolute
// error swamps an in-scattering that extinction makes tiny; viewAmplification computes it.
//
// Cost (per fragment and evaluation of the integral, in table look-ups): the point table makes
// 2 look-ups per distinct channel τ = σt h (1 for a grey medium, whose three σt are equal, else
// 3), the falloff table 14; the numerical rule (panels + 1) nodes of `numericalNodeCost`
// (BackendInterface::numericalNodeCost). A table whose bound meets the budget is still passed
// over where it costs more than the rule.
LocalSolverChoice chooseLocalSolver(const LightDesc& light, const MediumDesc& medium,
                                    const double* tableBounds, double relativeBudget,
                                    double amplification = 1.0, uint32_t panels = 12,
                                    double numericalNodeCost = 4.0);

// The largest e^{-σt,max b} over view rays from the eye within `maxAngle` (radians) of the unit
// `viewAxis`, b = dot(toLight, v): with θ the angle between toLight and the axis, b >= |toLight|
// cos(min(π, θ + maxAngle)).
double viewAmplification(const MediumDesc& medium, const Float3& toLight, const Float3& viewAxis,
                         double maxAngle);

// ∫_0^π p(cos θ) dθ: G(π/2, 0) of the phase function, the full ray's value without extinction.
double fullRayPhaseIntegral(PhaseFunction function, double g);

} // namespace tyndall::lights
