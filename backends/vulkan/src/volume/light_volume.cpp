#include "light_volume.h"

#include <algorithm>

#include "../pipeline/recording.h"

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
constexpr uint32_t kWallsDraw = kVolumeTileLevels + 1;
constexpr uint32_t kFansDraw = kVolumeTileLevels + 2;
constexpr VkDeviceSize kDrawBytes = sizeof(VkDrawIndirectCommand);

void computeBarrier(const View& v, VkCommandBuffer cmd) {
    const VkBufferMemoryBarrier2 b = bufferBarrier(
        v.volumeTiles, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
        VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    pipelineBarrier(v.vk, cmd, &b, 1, nullptr, 0);
}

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
            VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
        VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
        VK_ACCESS_2_TRANSFER_WRITE_BIT);
    pipelineBarrier(v.vk, cmd, &toReset, 1, nullptr, 0);

    // Every slot but the frame's: the accumulation's draws, the fallback's (all empty until the
    // gate pass moves them), the control word (fill 0, pixel factor 1) and the scene term's move
    // (empty unless the gate pass fills it).
    VkDrawIndirectCommand draws[kFallbackSceneDraw + 1] = {};
    for (uint32_t level = 0; level < kVolumeTileLevels; ++level)
        draws[level].vertexCount = 2 * ((kVolumeTileCells >> level) + 1); // one row's strip
    draws[kFarQuadDraw].vertexCount = 4;
    // One wall and one fan instance per border tile edge; the vertex stage drops culled tiles'.
    const uint32_t borderEdges = 2 * (pass.mesh.tilesU + pass.mesh.tilesV);
    draws[kWallsDraw] = {2 * (kVolumeTileCells + 1), borderEdges, 0, 0};
    // A fan over at most 4 kVolumeTileCells boundary vertices (a tile alone on its row and column).
    draws[kFansDraw] = {3 * 4 * kVolumeTileCells, borderEdges, 0, 0};
    draws[kControlSlot].firstVertex = 1;
    draws[kNegateSceneDraw] = draws[kFallbackSceneDraw] = {3, 0, 0, 0}; // full-screen triangles
    v.vk.vkCmdUpdateBuffer(cmd, v.volumeTiles, 0, sizeof draws, draws);

    const VkBufferMemoryBarrier2 toClassify =
        bufferBarrier(v.volumeTiles, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                      VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    pipelineBarrier(v.vk, cmd, &toClassify, 1, nullptr, 0);

    const bool twistRule = pass.light && pass.light->meshRefine[0] > 0.0f;
    const bool bounded = fillBounded(v, pass);
    const bool array = pass.shadowLayout == ShadowMapLayout::CascadedArray ||
                       pass.shadowLayout == ShadowMapLayout::Cube;
    v.vk.vkCmdBindPipeline(
        cmd, VK_PIPELINE_BIND_POINT_COMPUTE,
        (array ? v.pipelines.classifyArray : v.pipelines.classify)[twistRule || bounded]);
    pushDescriptors(v, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pass, nullptr, &shadowMap, false, true,
                    false);
    const uint32_t tiles = pass.mesh.tilesU * pass.mesh.tilesV;
    v.vk.vkCmdDispatch(cmd, (tiles + 63) / 64, 1, 1);

    // Midpoints within a fill budget (backend.h): the first dispatch left the twisted tiles as
    // candidates and summed the fill; the refine pass decides them from the whole light's sum.
    if (twistRule && pass.light->meshRefine[1] < kUnlimitedFillBudget) {
        computeBarrier(v, cmd);
        v.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, v.pipelines.refine);
        v.vk.vkCmdDispatch(cmd, (tiles + 63) / 64, 1, 1);
    }
    // The fill bound (backend.h): once every tile is appended, one invocation moves the draws of a
    // light over it to the fallback's slots.
    if (bounded) {
        computeBarrier(v, cmd);
        v.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, v.pipelines.gate);
        v.vk.vkCmdDispatch(cmd, 1, 1, 1);
    }

    // The draws, the vertex stage, and the fallback's scene term's fragments (its factor k).
    const VkBufferMemoryBarrier2 toDraw =
        bufferBarrier(v.volumeTiles, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                          VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    pipelineBarrier(v.vk, cmd, &toDraw, 1, nullptr, 0);
}

bool fillBounded(const View& v, const PassDesc& pass) {
    return v.low.fillFallback.image && pass.light &&
           pass.light->meshRefine[2] < kUnlimitedFillBudget;
}

void drawLightVolume(View& v, VkCommandBuffer cmd, uint32_t firstDraw, float facing,
                     VkPipeline fanPipeline) {
    const auto draw = [&](uint32_t slot) {
        v.vk.vkCmdDrawIndirect(cmd, v.volumeTiles, (firstDraw + slot) * kDrawBytes, 1,
                               uint32_t(kDrawBytes));
    };
    for (uint32_t level = 0; level < kVolumeTileLevels; ++level) {
        push(v, cmd, facing, MeshDraw::TileRows, level);
        draw(level);
    }
    push(v, cmd, facing, MeshDraw::FarQuads, 0);
    draw(kFarQuadDraw);
    push(v, cmd, facing, MeshDraw::Walls, 0);
    draw(kWallsDraw);
    v.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, fanPipeline);
    push(v, cmd, facing, MeshDraw::BorderFans, 0);
    draw(kFansDraw);
}

void beginFillFallback(View& v, VkCommandBuffer cmd, const Texture& depth,
                       const VkRect2D& viewportRect) {
    // The previous frame's composite read its draws.
    const VkBufferMemoryBarrier2 toReset =
        bufferBarrier(v.volumeTiles, VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, 0,
                      VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    pipelineBarrier(v.vk, cmd, &toReset, 1, nullptr, 0);
    const VkDrawIndirectCommand draws[2] = {{3, 1, 0, 0}, {3, 0, 0, 0}};
    v.vk.vkCmdUpdateBuffer(cmd, v.volumeTiles, kCompositeDraw * kDrawBytes, sizeof draws, draws);
    const Target& fallback = v.low.fillFallback;
    if (!fallback.image) return;
    // Its distances: the depth copy's block pass at f k framebuffer pixels a fallback pixel, over
    // the fallback pixels whose blocks meet the view.
    const Target& distance = v.low.fillFallbackDistance;
    const VkImageMemoryBarrier2 discard = discardToAttachment(distance.image);
    pipelineBarrier(v.vk, cmd, nullptr, 0, &discard, 1);
    const uint32_t f = v.low.factor * v.low.fallbackFactor;
    const uint32_t x0 = uint32_t(viewportRect.offset.x) / f, y0 = uint32_t(viewportRect.offset.y) / f;
    const uint32_t x1 = std::min((uint32_t(viewportRect.offset.x) + viewportRect.extent.width +
                                  f - 1) / f, distance.width);
    const uint32_t y1 = std::min((uint32_t(viewportRect.offset.y) + viewportRect.extent.height +
                                  f - 1) / f, distance.height);
    const VkRect2D blocks{{int32_t(x0), int32_t(y0)}, {x1 > x0 ? x1 - x0 : 0, y1 > y0 ? y1 - y0 : 0}};
    Descriptors copy;
    copy.view(v);
    copy.image(kBindingSceneDepth, depth.view, depth.layout);
    drawFullscreen(v, cmd, distance.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, blocks,
                   v.pipelines.fallbackDistance, copy);
    const VkImageMemoryBarrier2 readable = attachmentToShaderRead(distance.image);
    pipelineBarrier(v.vk, cmd, nullptr, 0, &readable, 1);

    const VkImageMemoryBarrier2 toClear = discardToAttachment(fallback.image);
    pipelineBarrier(v.vk, cmd, nullptr, 0, &toClear, 1);
    VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    attachment.imageView = fallback.view;
    attachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, {fallback.width, fallback.height}};
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &attachment;
    v.vk.vkCmdBeginRendering(cmd, &info);
    v.vk.vkCmdEndRendering(cmd);
}

void endFillFallback(View& v, VkCommandBuffer cmd) {
    // The reset's and the gate passes' writes of the composite's draws.
    const VkBufferMemoryBarrier2 toComposite = bufferBarrier(
        v.volumeTiles,
        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
        VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
        VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
    pipelineBarrier(v.vk, cmd, &toComposite, 1, nullptr, 0);
    if (!v.low.fillFallback.image) return;
    const VkImageMemoryBarrier2 readable = attachmentToShaderRead(v.low.fillFallback.image);
    pipelineBarrier(v.vk, cmd, nullptr, 0, &readable, 1);
}

void fallbackViewport(const View& v, const VkViewport& viewport, VkViewport* out,
                      VkRect2D* scissor) {
    const float k = float(v.low.fallbackFactor);
    *out = {viewport.x / k, viewport.y / k, viewport.width / k, viewport.height / k,
            viewport.minDepth, viewport.maxDepth};
    *scissor = {{0, 0}, {v.low.fillFallback.width, v.low.fillFallback.height}};
}

} // namespace tyndall::vk::detail
