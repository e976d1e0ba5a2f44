// BeginAccumulation's depth copy (the talk's): the engine's depth is read once, by one full-screen
// pass at accumulation resolution that writes the distance eye -> scene point, the minimum over
// each 2x2 / 4x4 block when downsampled (distance_downsample.frag says why). The accumulation
// passes read it and un-project no depth; the composite un-projects only its own pixel's.
#include "recording.h"

namespace tyndall::vk::detail {

void recordDepthCopy(View& v, VkCommandBuffer cmd, const PassDesc&, const Texture& depth,
                     const VkRect2D& viewportRect) {
    LowResolution& low = v.low;
    const VkImageMemoryBarrier2 discard = discardToAttachment(low.accumulationDistance.image);
    pipelineBarrier(v.vk, cmd, nullptr, 0, &discard, 1);
    Descriptors copy;
    copy.view(v);
    copy.image(kBindingSceneDepth, depth.view, depth.layout);
    drawFullscreen(v, cmd, low.accumulationDistance.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   accumulationBlocks(v, viewportRect), v.pipelines.depthCopy, copy);
    const VkImageMemoryBarrier2 readable = attachmentToShaderRead(low.accumulationDistance.image);
    pipelineBarrier(v.vk, cmd, nullptr, 0, &readable, 1);
}

} // namespace tyndall::vk::detail
