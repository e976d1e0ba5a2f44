#include "directional.h"

#include "pipeline/recording.h"

namespace tyndall::vk::detail {

Status createDirectionalSolver(View& v) {
    // Float: K multiplies both terms of every +F / -F pair; half's 2^-11 would be 1e-3 of L.
    return createTarget(v, v.low.width, v.low.height, kAccumulationFormat, VK_SAMPLE_COUNT_1_BIT,
                        "directional light factor", &v.lightFactor);
}

void destroyDirectionalSolver(View& v) { destroyTarget(v, v.lightFactor); }

void recordDirectionalFactor(View& v, VkCommandBuffer cmd, const VkRect2D& viewportRect) {
    // The previous light's passes read it (or the previous frame's, in submission order): their
    // reads end before this light rewrites it.
    const VkImageMemoryBarrier2 discard = discardToAttachment(v.lightFactor.image);
    pipelineBarrier(v.vk, cmd, nullptr, 0, &discard, 1);
    Descriptors d;
    d.view(v);
    d.light(v);
    d.shaderRead(kBindingSceneDepth, v.low.accumulationDistance.view);
    drawFullscreen(v, cmd, v.lightFactor.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   accumulationBlocks(v, viewportRect), v.pipelines.lightFactor, d);
    const VkImageMemoryBarrier2 readable = attachmentToShaderRead(v.lightFactor.image);
    pipelineBarrier(v.vk, cmd, nullptr, 0, &readable, 1);
}

} // namespace tyndall::vk::detail
