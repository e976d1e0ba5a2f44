// EndAccumulation: the MSAA accumulation resolved (averaged) into the single-sample accumulation,
// which is then made readable. The resolve is a rendering instance that draws nothing and
// resolves at its end (dynamic rendering's resolve attachment, VK_RESOLVE_MODE_AVERAGE_BIT: the
// mean of the samples, what the pixel's in-scattering is).
#include "recording.h"

namespace tyndall::vk::detail {

void recordResolve(View& v, VkCommandBuffer cmd) {
    if (v.low.multisampled.image) {
        const VkImageMemoryBarrier2 barriers[2] = {
            imageBarrier(v.low.multisampled.image, VK_IMAGE_ASPECT_COLOR_BIT, kColorOutput,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kColorOutput, kColorReadWrite,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
            discardToAttachment(v.accumulation)};
        pipelineBarrier(v.vk, cmd, nullptr, 0, barriers, 2);
        VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        attachment.imageView = v.low.multisampled.view;
        attachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        attachment.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        attachment.resolveImageView = v.accumulationView;
        attachment.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
        attachment.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE; // cleared again next frame
        VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
        info.renderArea = {{0, 0}, {v.low.width, v.low.height}};
        info.layerCount = 1;
        info.colorAttachmentCount = 1;
        info.pColorAttachments = &attachment;
        v.vk.vkCmdBeginRendering(cmd, &info);
        v.vk.vkCmdEndRendering(cmd);
    }
    const VkImageMemoryBarrier2 readable = attachmentToShaderRead(v.accumulation);
    pipelineBarrier(v.vk, cmd, nullptr, 0, &readable, 1);
}

} // namespace tyndall::vk::detail
