#include "local.h"

#include <algorithm>

#include "pipeline/recording.h"

namespace tyndall::vk::detail {

Status createLocalSolver(View& v) {
    // Float, as the light factor: the integral is one term of every +F / -F pair beyond e.
    return createTarget(v, v.low.width, v.low.height, kAccumulationFormat, VK_SAMPLE_COUNT_1_BIT,
                        "local light integral", &v.lightIntegral);
}

void destroyLocalSolver(View& v) { destroyTarget(v, v.lightIntegral); }

VkRect2D lightScissor(const View& v, const PassDesc& pass, const VkRect2D& viewScissor) {
    if (pass.bounds.width == 0 || pass.bounds.height == 0) return viewScissor;
    VkRect2D bounds;
    bounds.offset = {int32_t(pass.bounds.x), int32_t(pass.bounds.y)};
    bounds.extent = {pass.bounds.width, pass.bounds.height};
    VkRect2D r = accumulationBlocks(v, bounds);
    // One pixel wider: accumulation pixel i samples the ray at f (i + 0.5 + jitter), |jitter| <=
    // 0.5, which may lie in the block beside it.
    const int32_t x0 = std::max(viewScissor.offset.x, r.offset.x - 1);
    const int32_t y0 = std::max(viewScissor.offset.y, r.offset.y - 1);
    const int32_t x1 = std::min(viewScissor.offset.x + int32_t(viewScissor.extent.width),
                                r.offset.x + int32_t(r.extent.width) + 1);
    const int32_t y1 = std::min(viewScissor.offset.y + int32_t(viewScissor.extent.height),
                                r.offset.y + int32_t(r.extent.height) + 1);
    r.offset = {x0, y0};
    r.extent = {uint32_t(std::max(0, x1 - x0)), uint32_t(std::max(0, y1 - y0))};
    return r;
}

void recordLocalFactor(View& v, VkCommandBuffer cmd, const VkRect2D& scissor,
                       LocalSolverSlot solver) {
    // The previous light's passes read the targets (or the previous frame's, in submission
    // order): their reads end before this light rewrites them.
    const VkImageMemoryBarrier2 discard[2] = {discardToAttachment(v.lightFactor.image),
                                              discardToAttachment(v.lightIntegral.image)};
    pipelineBarrier(v.vk, cmd, nullptr, 0, discard, 2);
    Descriptors d;
    d.view(v);
    d.light(v);
    d.shaderRead(kBindingSceneDepth, v.low.accumulationDistance.view);
    if (solver != LocalSolverSlot::Numerical) d.shaderRead(kBindingPointTable, v.pointTable.view);
    if (solver == LocalSolverSlot::FalloffTable)
        d.shaderRead(kBindingFalloffTable, v.falloffTable.view);
    const VkImageView views[2] = {v.lightFactor.view, v.lightIntegral.view};
    drawFullscreen(v, cmd, views, 2, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_ATTACHMENT_LOAD_OP_LOAD, scissor, v.pipelines.localFactor[uint32_t(solver)],
                   d);
    const VkImageMemoryBarrier2 readable[2] = {attachmentToShaderRead(v.lightFactor.image),
                                               attachmentToShaderRead(v.lightIntegral.image)};
    pipelineBarrier(v.vk, cmd, nullptr, 0, readable, 2);
}

} // namespace tyndall::vk::detail
