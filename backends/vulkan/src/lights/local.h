// Local lights' solvers (spot, omni; ARCHITECTURE.md §1, docs/backend-contract.md "Local lights").
// A local light's in-scattering over part of a view ray depends on the ray's foot point b and
// closest distance h to the light and on where its lit candidate interval [a, e] lies (inside the
// range sphere, the spot's cone and frustum, before the scene): all of the pixel's ray alone. So,
// as for the directional light, one full-screen pass per light writes them per accumulation
// pixel, restricted to the light's screen rectangle: the light-factor target (x = b, y = h,
// zw = [a, e]) and the light-integral target (rgb: the in-scattering over all of [a, e]). Every
// pass of the light reads them with one fetch each: ScatteringToSceneDepth adds the integral, a
// face of the volume beyond e takes it, one before a adds 0, and only a face inside integrates
// over [a, t], by the point table (two bilinear look-ups per channel) or by composite Simpson in
// the half angle (the core's choice, GpuLightConstants::localParams.w). On a fragment-bound
// volume most faces lie beyond the scene, so most take the stored value.
#pragma once

#include "backend_state.h"

namespace tyndall::vk::detail {

// The light-integral target of one context (the light-factor target is the directional light's).
Status createLocalSolver(View& v);
void destroyLocalSolver(View& v);

// The accumulation pixels a local light's passes cover: the view's, cut to PassDesc::bounds (one
// accumulation pixel wider for the sample jitter). The whole view for directional lights.
VkRect2D lightScissor(const View& v, const PassDesc& pass, const VkRect2D& viewScissor);

// The solver slot of the pass's light constants.
inline LocalSolverSlot localSolverSlot(const GpuLightConstants& light) {
    // LightSolver: 1 PointTable, 2 Numerical, 3 FalloffTable.
    return light.localParams[3] > 2.5f   ? LocalSolverSlot::FalloffTable
           : light.localParams[3] > 1.5f ? LocalSolverSlot::Numerical
                                         : LocalSolverSlot::PointTable;
}

// Outside rendering, with the pass's constants uploaded and readable (and this frame's point
// table and falloff table, for its solver): the ray data and the integral of every accumulation pixel in
// `scissor`, left readable by the fragment stage (TYNDALL_BINDING_LIGHT_FACTOR,
// TYNDALL_BINDING_LIGHT_INTEGRAL). Pixels outside it keep stale data that no pass of the light
// reads (its passes use the same scissor).
void recordLocalFactor(View& v, VkCommandBuffer cmd, const VkRect2D& scissor,
                       LocalSolverSlot solver);
inline bool isLocalLight(const GpuLightConstants& light) {
    return light.intensity[3] != float(LightType::Directional);
}

} // namespace tyndall::vk::detail
