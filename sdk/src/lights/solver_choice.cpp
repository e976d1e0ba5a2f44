#include "lights/solver_choice.h"

#include <algorithm>

#include "lights/point_light.h"

namespace tyndall::lights {

double fullRayPhaseIntegral(PhaseFunction function, double g) {
    return pointLutExact(function, g, 1.57079632679489661923, 0.0);
}

LocalSolverChoice chooseLocalSolver(const LightDesc& light, const MediumDesc& medium,
                                    const double* tableBounds, double relativeBudget) {
    LocalSolverChoice choice;
    if (light.local.attenuation != AttenuationMode::None) {
        choice.reason = "attenuation other than None changes the r-dependence of the table";
        return choice;
    }
    if (light.type == LightType::Spot && light.spot.falloff == SpotFalloffMode::Variable) {
        choice.reason = "a Variable falloff depends on the ray's orientation to the spot axis";
        return choice;
    }
    if (light.type == LightType::Spot && light.spot.falloff == SpotFalloffMode::Fixed) {
        choice.reason = "the Fixed falloff's modified table is not built";
        return choice;
    }
    double bound = 0.0;
    for (uint32_t i = 0; i < std::min(medium.phaseTermCount, kMaxPhaseTerms); ++i) {
        const PhaseTerm& term = medium.phaseTerms[i];
        bound = std::max(bound, 2.0 * tableBounds[i] /
                                    fullRayPhaseIntegral(term.function, term.eccentricity));
    }
    choice.relativeBound = bound;
    if (bound <= relativeBudget) {
        choice.solver = LocalSolver::PointTable;
        choice.reason = "the table's bound meets the budget";
    } else {
        choice.reason = "the table's bound exceeds the budget";
    }
    return choice;
}

} // namespace tyndall::lights
