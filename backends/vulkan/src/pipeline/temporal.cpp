// TemporalFilter: the accumulation blended with its reprojected history (temporal_filter.frag)
// into the other of the two history targets, which this frame's Composite reads and the next
// frame's filter reprojects.
#include "recording.h"

namespace tyndall::vk::detail {

void recordTemporalFilter(View& v, VkCommandBuffer cmd, const PassDesc& pass) {
    LowResolution& low = v.low;
    const uint32_t previous = low.current, next = 1 - low.current;
    // The previous output stays readable; a history never written (first frame) is made readable
    // undefined: the constants' history.w = 0 keeps the shader from reading it.
    VkImageMemoryBarrier2 barriers[2] = {discardToAttachment(low.history[next].image)};
    uint32_t count = 1;
    if (low.historyLayout[previous] != VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)
        barriers[count++] = imageBarrier(
            low.history[previous].image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_NONE, 0,
            VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    pipelineBarrier(v.vk, cmd, nullptr, 0, barriers, count);
    low.historyLayout[previous] = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

    Descriptors d;
    d.view(v);
    d.composite(v);
    d.shaderRead(kBindingAccumulation, v.accumulationView);
    d.shaderRead(kBindingAccumulationDistance, low.accumulationDistanceTexture.view);
    d.shaderRead(kBindingHistory, low.history[previous].view);
    // The whole target: its every pixel is the next frame's history.
    const VkRect2D all{{0, 0}, {low.width, low.height}};
    drawFullscreen(v, cmd, low.history[next].view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, all,
                   v.pipelines.temporal, d);
    const VkImageMemoryBarrier2 readable = attachmentToShaderRead(low.history[next].image);
    pipelineBarrier(v.vk, cmd, nullptr, 0, &readable, 1);
    low.historyLayout[next] = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    low.current = next;
    low.filtered = true;
    (void)pass;
}

} // namespace tyndall::vk::detail
