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
constexpr VkDeviceSize kVolumeTileDraws = 8; // kVolumeTileLevels tile-row draws + far quads, padded
constexpr VkDeviceSize kVolumeTilesBytes =
    kVolumeTileDraws * sizeof(VkDrawIndirectCommand) +
    sizeof(uint32_t) * VkDeviceSize(kMaxVolumeTilesPerSide) * kMaxVolumeTilesPerSide *
        (1 + kVolumeTileLevels + 1);

// The tile buffer of one context (the classification pipeline is the Device's, resources.cpp).
Status createLightVolume(View& v);
void destroyLightVolume(View& v);

// Outside rendering: resets the draws, classifies every tile of pass.mesh, and makes the result
// visible to the indirect draws and the vertex stage. The shadow map and the constants must be
// readable by the compute stage (the caller's barriers).
void classifyLightVolume(View& v, VkCommandBuffer cmd, const PassDesc& pass,
                         const Texture& shadowMap);
// Inside rendering, with the accumulation attached and the pass's descriptors pushed for
// graphics: the tiles of every level, the walls, the far quads and the border fans; the strip
// pipeline of the pass's light and layout is bound already, `fanPipeline` is its triangle-list
// twin.
void drawLightVolume(View& v, VkCommandBuffer cmd, const MeshPlan& mesh, float eyeFacingIsFront,
                     VkPipeline fanPipeline);

} // namespace tyndall::vk::detail
