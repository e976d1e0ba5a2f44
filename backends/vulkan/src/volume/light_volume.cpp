#include "light_volume.h"

#include "barriers.h"

namespace tyndall::vk::detail {
namespace {

// The draws shadow_volume_mesh.vert tells apart (meshPush.draw).
enum class MeshDraw : uint32_t { TileRows, Walls, FarQuads, BorderFans };

struct MeshPushConstants {
    float eyeFacingIsFront;
    MeshDraw draw;
    uint32_t level;
};

constexpr uint32_t kFarQuadDraw = kVolumeTileLevels;

void push(const View& v, VkCommandBuffer cmd, float facing, MeshDraw draw, uint32_t level) {
    const MeshPushConstants constants{facing, draw, level};
    v.vk.vkCmdPushConstants(cmd, v.pipelines.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof constants,
                            &constants);
}

} // namespace

Status createLightVolume(View& v) {
    return createDeviceBuffer(v, kVolumeTilesBytes,
                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                  VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |
                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              "light-volume tiles", &v.volumeTiles, &v.volumeTilesMemory);
}

void destroyLightVolume(View& v) {
    v.vk.vkDestroyBuffer(v.info.device, v.volumeTiles, v.info.allocator);
    v.vk.vkFreeMemory(v.info.device, v.volumeTilesMemory, v.info.allocator);
}

void classifyLightVolume(View& v, VkCommandBuffer cmd, const PassDesc& pass,
                         const Texture& shadowMap) {
    // The previous light's draws (or the previous frame's, in submission order) read the buffer.
    const VkBufferMemoryBarrier2 toReset = bufferBarrier(
        v.volumeTiles,
        VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
            VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
        VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
        VK_ACCESS_2_TRANSFER_WRITE_BIT);
    pipelineBarrier(v.vk, cmd, &toReset, 1, nullptr, 0);

    VkDrawIndirectCommand draws[kVolumeTileDraws] = {};
    for (uint32_t level = 0; level < kVolumeTileLevels; ++level)
        draws[level].vertexCount = 2 * ((kVolumeTileCells >> level) + 1); // one row's strip
    draws[kFarQuadDraw].vertexCount = 4;
    v.vk.vkCmdUpdateBuffer(cmd, v.volumeTiles, 0, sizeof draws, draws);

    const VkBufferMemoryBarrier2 toClassify =
        bufferBarrier(v.volumeTiles, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                      VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    pipelineBarrier(v.vk, cmd, &toClassify, 1, nullptr, 0);

    const bool twistRule = pass.light && pass.light->meshRefine[0] > 0.0f;
    const bool array = pass.shadowLayout == ShadowMapLayout::CascadedArray ||
                       pass.shadowLayout == ShadowMapLayout::Cube;
    v.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE,
                           (array ? v.pipelines.classifyArray : v.pipelines.classify)[twistRule]);
    pushDescriptors(v, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pass, nullptr, &shadowMap, false, true,
                    false);
    const uint32_t tiles = pass.mesh.tilesU * pass.mesh.tilesV;
    v.vk.vkCmdDispatch(cmd, (tiles + 63) / 64, 1, 1);

    // Midpoints within a fill budget (backend.h): the first dispatch left the twisted tiles as
    // candidates and summed the fill; the refine pass decides them from the whole light's sum.
    if (twistRule && pass.light->meshRefine[1] < kUnlimitedFillBudget) {
        const VkBufferMemoryBarrier2 toRefine = bufferBarrier(
            v.volumeTiles, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
            VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
            VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
        pipelineBarrier(v.vk, cmd, &toRefine, 1, nullptr, 0);
        v.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, v.pipelines.refine);
        v.vk.vkCmdDispatch(cmd, (tiles + 63) / 64, 1, 1);
    }

    const VkBufferMemoryBarrier2 toDraw =
        bufferBarrier(v.volumeTiles, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
                      VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    pipelineBarrier(v.vk, cmd, &toDraw, 1, nullptr, 0);
}

void drawLightVolume(View& v, VkCommandBuffer cmd, const MeshPlan& mesh, float facing,
                     VkPipeline fanPipeline) {
    const VkDeviceSize stride = sizeof(VkDrawIndirectCommand);
    for (uint32_t level = 0; level < kVolumeTileLevels; ++level) {
        push(v, cmd, facing, MeshDraw::TileRows, level);
        v.vk.vkCmdDrawIndirect(cmd, v.volumeTiles, level * stride, 1, uint32_t(stride));
    }
    push(v, cmd, facing, MeshDraw::FarQuads, 0);
    v.vk.vkCmdDrawIndirect(cmd, v.volumeTiles, kFarQuadDraw * stride, 1, uint32_t(stride));
    // One wall and one fan instance per border tile edge; the vertex stage drops culled tiles'.
    const uint32_t borderEdges = 2 * (mesh.tilesU + mesh.tilesV);
    push(v, cmd, facing, MeshDraw::Walls, 0);
    v.vk.vkCmdDraw(cmd, 2 * (kVolumeTileCells + 1), borderEdges, 0, 0);
    v.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, fanPipeline);
    push(v, cmd, facing, MeshDraw::BorderFans, 0);
    // A fan over at most 4 kVolumeTileCells boundary vertices (a tile alone on its row and column).
    v.vk.vkCmdDraw(cmd, 3 * 4 * kVolumeTileCells, borderEdges, 0, 0);
}

} // namespace tyndall::vk::detail
