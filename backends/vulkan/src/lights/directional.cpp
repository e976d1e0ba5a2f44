#include "directional.h"

#include "directional_factor_frag.h"
#include "pipeline/recording.h"

namespace tyndall::vk::detail {

Status createDirectionalSolver(Backend& b) {
    // Float: K multiplies both terms of every +F / -F pair; half's 2^-11 would be 1e-3 of L.
    if (Status s = createTarget(b, b.low.width, b.low.height, kAccumulationFormat,
                                VK_SAMPLE_COUNT_1_BIT, "directional light factor", &b.lightFactor);
        s != Status::Ok)
        return s;
    if (Status s = createShaderModule(b, directional_factor_frag, sizeof directional_factor_frag,
                                      &b.lightFactorFrag);
        s != Status::Ok)
        return s;
    return createPipeline(b,
                          {b.fullscreenVert, b.lightFactorFrag, kAccumulationFormat, Blend::None,
                           false, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST},
                          &b.lightFactorPipeline);
}

void destroyDirectionalSolver(Backend& b) {
    b.vk.vkDestroyPipeline(b.info.device, b.lightFactorPipeline, b.info.allocator);
    b.vk.vkDestroyShaderModule(b.info.device, b.lightFactorFrag, b.info.allocator);
    destroyTarget(b, b.lightFactor);
}

void recordDirectionalFactor(Backend& b, VkCommandBuffer cmd, const VkRect2D& viewportRect) {
    // The previous light's passes read it: their reads end before this light rewrites it.
    const VkImageMemoryBarrier2 discard = discardToAttachment(b.lightFactor.image);
    pipelineBarrier(b.vk, cmd, nullptr, 0, &discard, 1);
    Descriptors d;
    d.view(b);
    d.light(b);
    d.shaderRead(kBindingSceneDepth, b.low.accumulationDistance.view);
    drawFullscreen(b, cmd, b.lightFactor.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   accumulationBlocks(b, viewportRect), b.lightFactorPipeline, d);
    const VkImageMemoryBarrier2 readable = attachmentToShaderRead(b.lightFactor.image);
    pipelineBarrier(b.vk, cmd, nullptr, 0, &readable, 1);
}

} // namespace tyndall::vk::detail
