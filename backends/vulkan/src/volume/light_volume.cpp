#include "light_volume.h"

#include "barriers.h"
#include "light_volume_classify_comp.h"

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

void push(const Backend& b, VkCommandBuffer cmd, float facing, MeshDraw draw, uint32_t level) {
    const MeshPushConstants constants{facing, draw, level};
    b.vk.vkCmdPushConstants(cmd, b.pipelineLayout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof constants,
                            &constants);
}

} // namespace

Status createLightVolume(Backend& b) {
    if (Status s = createDeviceBuffer(b, kVolumeTilesBytes,
                                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                          VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |
                                          VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                      "light-volume tiles", &b.volumeTiles, &b.volumeTilesMemory);
        s != Status::Ok)
        return s;
    if (Status s = createShaderModule(b, light_volume_classify_comp,
                                      sizeof light_volume_classify_comp, &b.classifyComp);
        s != Status::Ok)
        return s;
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = b.classifyComp;
    info.stage.pName = "main";
    info.layout = b.pipelineLayout;
    const VkResult r = b.vk.vkCreateComputePipelines(b.info.device, VK_NULL_HANDLE, 1, &info,
                                                     b.info.allocator, &b.classifyPipeline);
    return r == VK_SUCCESS ? Status::Ok : b.fail("vkCreateComputePipelines (tile classification)", r);
}

void destroyLightVolume(Backend& b) {
    const VkDevice device = b.info.device;
    const VkAllocationCallbacks* a = b.info.allocator;
    b.vk.vkDestroyPipeline(device, b.classifyPipeline, a);
    b.vk.vkDestroyShaderModule(device, b.classifyComp, a);
    b.vk.vkDestroyBuffer(device, b.volumeTiles, a);
    b.vk.vkFreeMemory(device, b.volumeTilesMemory, a);
}

void classifyLightVolume(Backend& b, VkCommandBuffer cmd, const PassDesc& pass,
                         const Texture& shadowMap) {
    // The previous light's draws (or the previous frame's, in submission order) read the buffer.
    const VkBufferMemoryBarrier2 toReset = bufferBarrier(
        b.volumeTiles,
        VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
            VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
        VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
        VK_ACCESS_2_TRANSFER_WRITE_BIT);
    pipelineBarrier(b.vk, cmd, &toReset, 1, nullptr, 0);

    VkDrawIndirectCommand draws[kVolumeTileDraws] = {};
    for (uint32_t level = 0; level < kVolumeTileLevels; ++level)
        draws[level].vertexCount = 2 * ((kVolumeTileCells >> level) + 1); // one row's strip
    draws[kFarQuadDraw].vertexCount = 4;
    b.vk.vkCmdUpdateBuffer(cmd, b.volumeTiles, 0, sizeof draws, draws);

    const VkBufferMemoryBarrier2 toClassify =
        bufferBarrier(b.volumeTiles, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                      VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    pipelineBarrier(b.vk, cmd, &toClassify, 1, nullptr, 0);

    b.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, b.classifyPipeline);
    pushDescriptors(b, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pass, nullptr, &shadowMap, false, true,
                    false);
    const uint32_t tiles = pass.mesh.tilesU * pass.mesh.tilesV;
    b.vk.vkCmdDispatch(cmd, (tiles + 63) / 64, 1, 1);

    const VkBufferMemoryBarrier2 toDraw =
        bufferBarrier(b.volumeTiles, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
                      VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    pipelineBarrier(b.vk, cmd, &toDraw, 1, nullptr, 0);
}

void drawLightVolume(Backend& b, VkCommandBuffer cmd, const MeshPlan& mesh, float facing) {
    const VkDeviceSize stride = sizeof(VkDrawIndirectCommand);
    for (uint32_t level = 0; level < kVolumeTileLevels; ++level) {
        push(b, cmd, facing, MeshDraw::TileRows, level);
        b.vk.vkCmdDrawIndirect(cmd, b.volumeTiles, level * stride, 1, uint32_t(stride));
    }
    push(b, cmd, facing, MeshDraw::FarQuads, 0);
    b.vk.vkCmdDrawIndirect(cmd, b.volumeTiles, kFarQuadDraw * stride, 1, uint32_t(stride));
    // One wall and one fan instance per border tile edge; the vertex stage drops culled tiles'.
    const uint32_t borderEdges = 2 * (mesh.tilesU + mesh.tilesV);
    push(b, cmd, facing, MeshDraw::Walls, 0);
    b.vk.vkCmdDraw(cmd, 2 * (kVolumeTileCells + 1), borderEdges, 0, 0);
    b.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, b.volumeFanPipeline);
    push(b, cmd, facing, MeshDraw::BorderFans, 0);
    // A fan over at most 4 kVolumeTileCells boundary vertices (a tile alone on its row and column).
    b.vk.vkCmdDraw(cmd, 3 * 4 * kVolumeTileCells, borderEdges, 0, 0);
}

} // namespace tyndall::vk::detail
