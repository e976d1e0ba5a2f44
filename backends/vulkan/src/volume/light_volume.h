// The light volume of one ShadowVolumeMesh pass (VolumeMesh::TiledHeightfield, backend.h): the
// compute pass that classifies the grid's tiles against the shadow map and the view, and the
// draws that generate the classified mesh from the tile buffer (shadow_volume_mesh.vert).
#pragma once

#include "backend_state.h"

namespace tyndall::vk::detail {

// The tile buffer's size: the indirect draws, then the level of each tile and one list of tile
// indices per level and for the far quads (constants.glsl, TYNDALL_DECLARE_VOLUME_TILES), for the
// largest grid the core plans.
constexpr uint32_t kMaxVolumeTilesPerSide =
    (kMaxVolumeMeshCells + kVolumeTileCells - 1) / kVolumeTileCells;
// The header (constants.glsl): the mesh's draws into the accumulation, the same into the fill
// fallback, the light's control word and the frame's two composite draws.
constexpr uint32_t kMeshDraws = kVolumeTileLevels + 3; // tile rows, far quads, walls, fans
constexpr uint32_t kFallbackDraws = kMeshDraws;        // the first fallback slot
constexpr uint32_t kControlSlot = 2 * kMeshDraws;
constexpr uint32_t kNegateSceneDraw = kControlSlot + 1;   // minus the scene term, accumulation
constexpr uint32_t kFallbackSceneDraw = kControlSlot + 2; // the scene term at the fallback's rays
constexpr uint32_t kCompositeDraw = kFallbackSceneDraw + 1;   // without the fallback
constexpr uint32_t kFallbackCompositeDraw = kCompositeDraw + 1; // adding it back
constexpr VkDeviceSize kVolumeTileDraws = kFallbackCompositeDraw + 1;
constexpr VkDeviceSize kVolumeTilesBytes =
    kVolumeTileDraws * sizeof(VkDrawIndirectCommand) +
    sizeof(uint32_t) * VkDeviceSize(kMaxVolumeTilesPerSide) * kMaxVolumeTilesPerSide *
        (1 + kVolumeTileLevels + 1);

// The tile buffer of one context (the classification pipeline is the Device's, resources.cpp).
Status createLightVolume(View& v);
void destroyLightVolume(View& v);

// Outside rendering: resets the draws, classifies every tile of pass.mesh (and, under a fill
// bound, moves the draws to the fallback's slots when the light is over it), and makes the
// result visible to the indirect draws and the vertex stage. The shadow map and the constants
// must be readable by the compute stage (the caller's barriers).
void classifyLightVolume(View& v, VkCommandBuffer cmd, const PassDesc& pass,
                         const Texture& shadowMap);
// Whether the pass's light is under a fill bound (GpuLightConstants::meshRefine.z), so that its
// draws may have gone to the fill fallback.
bool fillBounded(const View& v, const PassDesc& pass);
// Inside rendering, with the pass's target attached (the accumulation for firstDraw 0, the fill
// fallback for kFallbackDraws) and its descriptors pushed for graphics: the tiles of every level,
// the far quads, the walls and the border fans, each an indirect draw whose instance count the
// classification wrote; the strip pipeline of the pass's light and layout is bound already,
// `fanPipeline` is its triangle-list twin.
void drawLightVolume(View& v, VkCommandBuffer cmd, uint32_t firstDraw, float eyeFacingIsFront,
                     VkPipeline fanPipeline);

// The fill fallback's frame (pipeline/low_resolution.h): at BeginAccumulation the frame's
// composite draws are reset (the one without the fallback) and the fallback, if the context has
// one, cleared; at EndAccumulation the draws are made readable as indirect commands and the
// fallback by the composite's fragment stage.
// `depth` and `viewportRect` as for the depth copy: the fallback's distances are its block copy.
void beginFillFallback(View& v, VkCommandBuffer cmd, const Texture& depth,
                       const VkRect2D& viewportRect);
void endFillFallback(View& v, VkCommandBuffer cmd);
// The fallback's viewport for the accumulation's `viewport`: scaled by 1/k, so that fallback
// pixel a's centre rasterizes the centre of accumulation pixels k a ... k a + k - 1; the scissor
// is the whole fallback.
void fallbackViewport(const View& v, const VkViewport& viewport, VkViewport* out,
                      VkRect2D* scissor);

} // namespace tyndall::vk::detail
