// The directional light's solver (ARCHITECTURE.md §1: F(d) = E Σ σs,i p_i(θ) (1 - e^{-σt d}) / σt,
// θ constant along a ray). Its angular part K = E Σ σs,i p_i(θ) depends on the pixel's ray alone,
// so it is evaluated once per accumulation pixel and light, into a target of its own (with the
// pixel's scene distance in w: one fetch per fragment), before the light's accumulation passes; ScatteringToSceneDepth and every face of the light volume then
// only multiply K by the transmittance integral at their distance. On a fragment-bound volume
// (several faces per pixel) that removes the phase functions and the ray from the hot shader.
#pragma once

#include "backend_state.h"

namespace tyndall::vk::detail {

// The light-factor target of one context (its pipeline is the Device's, resources.cpp).
Status createDirectionalSolver(View& v);
void destroyDirectionalSolver(View& v);

// Outside rendering, with the pass's constants uploaded and readable: K of every accumulation
// pixel the view covers, left readable by the fragment stage (binding TYNDALL_BINDING_LIGHT_FACTOR).
// `viewportRect`: the view's rectangle of the framebuffer.
void recordDirectionalFactor(View& v, VkCommandBuffer cmd, const VkRect2D& viewportRect);

} // namespace tyndall::vk::detail
