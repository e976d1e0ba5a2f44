// The point-light table (sdk/src/lights/point_light.h, the talk's "numerically integrate with
// CS"): G_i(β, τ) = ∫_0^β 2 p_i(cos 2β') e^{-τ tan β'} dβ' of the medium's phase terms i, one per
// channel of a 128 × 64 RGBA32F image (x: the direction nodes β = (π/2) i / 127, y: the distance
// nodes √τ / (1 + √τ) = j / 63). It depends only on the medium's phase terms, which may change
// every frame, so a compute pass (shaders/point_table.comp: its quadrature and measured error)
// refills it each frame before the first local light reads it; the fragment shaders of local
// lights sample it bilinearly at texel centres (binding TYNDALL_BINDING_POINT_TABLE, its linear
// sampler).
#pragma once

#include "backend_state.h"

namespace tyndall::vk::detail {

constexpr uint32_t kPointTableDirections = 128; // tyndall::lights::kPointLutDirections
constexpr uint32_t kPointTableDistances = 64;   // tyndall::lights::kPointLutDistances
constexpr VkFormat kPointTableFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
// The Fixed falloff's six moment tables (sdk/src/lights/falloff_table.h) in one image, moment k
// in rows kPointTableDistances (k − 1) + j: the point table's layout stacked, so that a bilinear
// look-up at a row's texel centre never reaches the next block.
constexpr uint32_t kFalloffMoments = 6;

// The table of one context, a target of the context's allocation (createTarget, before
// bindTargets). Usage STORAGE (the compute pass writes it), SAMPLED (local lights read it) and
// TRANSFER_SRC (so that it can be copied out: tests, captures); its pipeline is the Device's
// (resources.cpp).
Status createPointTable(View& v);
void destroyPointTable(View& v);
Status createFalloffTable(View& v);
void destroyFalloffTable(View& v);

// Outside rendering, with this frame's view constants in the constant ring (every pass after
// BeginAccumulation): refills the table from the medium's phase terms (view.phaseScattering[i].w,
// view.phaseParams[i].x, view.mediumParams.x), in its own label region. Its barriers: the
// previous contents are discarded once earlier fragment-shader reads of them are done (earlier
// lights, earlier frames, in submission order), and the table is left in
// SHADER_READ_ONLY_OPTIMAL, its writes visible to SHADER_SAMPLED_READ in FRAGMENT_SHADER. Any
// other reader is the caller's to synchronize from FRAGMENT_SHADER on.
void recordPointTable(View& v, VkCommandBuffer cmd);
// The same for the falloff table (its own pipeline, the same barriers and readers).
void recordFalloffTable(View& v, VkCommandBuffer cmd);

} // namespace tyndall::vk::detail
