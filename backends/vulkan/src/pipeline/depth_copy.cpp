// BeginAccumulation's depth copy (the talk's): the engine's depth is read once, by one full-screen
// pass at framebuffer resolution that writes the distance eye -> scene point; a second, small
// pass at accumulation resolution takes each block's minimum (distance_downsample.frag says why).
// Every later pass of the frame reads these distances and un-projects no depth.
#include "recording.h"

namespace tyndall::vk::detail {

void recordDepthCopy(Backend& b, VkCommandBuffer cmd, const PassDesc&, const Texture& depth,
                     const VkRect2D& viewportRect) {
    LowResolution& low = b.low;
    const VkImageMemoryBarrier2 discard = discardToAttachment(low.distance.image);
    pipelineBarrier(b.vk, cmd, nullptr, 0, &discard, 1);
    Descriptors copy;
    copy.view(b);
    copy.image(kBindingSceneDepth, depth.view, depth.layout);
    drawFullscreen(b, cmd, low.distance.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   viewportRect, low.distancePipeline, copy);
    VkImageMemoryBarrier2 barriers[2] = {attachmentToShaderRead(low.distance.image)};
    if (low.factor == 1) {
        pipelineBarrier(b.vk, cmd, nullptr, 0, barriers, 1);
        return;
    }
    barriers[1] = discardToAttachment(low.accumulationDistance.image);
    pipelineBarrier(b.vk, cmd, nullptr, 0, barriers, 2);
    Descriptors downsample;
    downsample.view(b);
    downsample.shaderRead(kBindingSceneDepth, low.distance.view);
    drawFullscreen(b, cmd, low.accumulationDistance.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   accumulationBlocks(b, viewportRect), low.downsamplePipeline, downsample);
    const VkImageMemoryBarrier2 readable = attachmentToShaderRead(low.accumulationDistance.image);
    pipelineBarrier(b.vk, cmd, nullptr, 0, &readable, 1);
}

} // namespace tyndall::vk::detail
