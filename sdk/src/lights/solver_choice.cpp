#include "lights/solver_choice.h"

#include <algorithm>
#include <cmath>

#include "tyndall/medium_model.h"

#include "lights/point_light.h"

namespace tyndall::lights {

double fullRayPhaseIntegral(PhaseFunction function, double g) {
    return pointLutExact(function, g, 1.57079632679489661923, 0.0);
}

double viewAmplification(const MediumDesc& medium, const Float3& toLight, const Float3& viewAxis,
                         double maxAngle) {
    const double d = std::sqrt(double(toLight.x) * toLight.x + double(toLight.y) * toLight.y +
                               double(toLight.z) * toLight.z);
    if (!(d > 0.0)) return 1.0;
    const double c = (double(toLight.x) * viewAxis.x + double(toLight.y) * viewAxis.y +
                      double(toLight.z) * viewAxis.z) / d;
    const double theta = std::acos(std::clamp(c, -1.0, 1.0));
    const double bMin = d * std::cos(std::min(3.14159265358979323846, theta + maxAngle));
    const Rgb sigmaT = extinction(medium);
    const double sigma = std::max({sigmaT.r, sigmaT.g, sigmaT.b});
    return std::exp(std::min(700.0, sigma * std::max(0.0, -bMin)));
}

LocalSolverChoice chooseLocalSolver(const LightDesc& light, const MediumDesc& medium,
                                    const double* tableBounds, double relativeBudget,
                                    double amplification, uint32_t panels,
                                    double numericalNodeCost) {
    LocalSolverChoice choice;
    if (light.local.attenuation != AttenuationMode::None) {
        choice.reason = "attenuation other than None changes the r-dependence of the table";
        return choice;
    }
    if (light.type == LightType::Spot && light.spot.falloff == SpotFalloffMode::Variable) {
        choice.reason = "a Variable falloff depends on the ray's orientation to the spot axis";
        return choice;
    }
    const bool falloff =
        light.type == LightType::Spot && light.spot.falloff == SpotFalloffMode::Fixed;
    double bound = 0.0;
    for (uint32_t i = 0; i < std::min(medium.phaseTermCount, kMaxPhaseTerms); ++i) {
        const PhaseTerm& term = medium.phaseTerms[i];
        bound = std::max(bound, 2.0 * tableBounds[i] /
                                    fullRayPhaseIntegral(term.function, term.eccentricity));
    }
    choice.relativeBound = bound * amplification;
    // As the shaders test it, on the view constants' fp32 extinction (summed as
    // makeViewConstants sums it).
    Float3 sigmaT = medium.absorption;
    for (uint32_t i = 0; i < std::min(medium.phaseTermCount, kMaxPhaseTerms); ++i) {
        const Float3& d = medium.phaseTerms[i].density;
        sigmaT.x += d.x, sigmaT.y += d.y, sigmaT.z += d.z;
    }
    const bool grey = sigmaT.x == sigmaT.y && sigmaT.y == sigmaT.z;
    choice.tableCost = (falloff ? 14.0 : 2.0) * (grey ? 1.0 : 3.0);
    choice.numericalCost = double(panels + 1) * numericalNodeCost;
    if (choice.relativeBound <= relativeBudget && choice.tableCost > choice.numericalCost) {
        choice.reason = "the table's bound meets the budget, but its look-ups cost more than the "
                        "numerical rule's nodes on this backend";
    } else if (choice.relativeBound <= relativeBudget) {
        choice.solver = falloff ? LightSolver::FalloffTable : LightSolver::PointTable;
        choice.reason = "the table's bound meets the budget";
    } else if (bound <= relativeBudget) {
        choice.reason = "the light lies behind the eye: e^{-σt b} multiplies the table's error "
                        "beyond the budget";
    } else {
        choice.reason = falloff ? "the falloff table's bound exceeds the budget (its coefficients "
                                  "grow like (1 - cosOuter)^-3: a narrow cone)"
                                : "the table's bound exceeds the budget";
    }
    return choice;
}

} // namespace tyndall::lights
