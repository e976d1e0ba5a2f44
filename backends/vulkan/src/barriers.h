// One-line synchronization2 helpers.
#pragma once

#include <vulkan/vulkan.h>

#include "functions.h"

namespace tyndall::vk::detail {

inline VkImageMemoryBarrier2 imageBarrier(VkImage image, VkImageAspectFlags aspect,
                                          VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                                          VkImageLayout oldLayout, VkPipelineStageFlags2 dstStage,
                                          VkAccessFlags2 dstAccess, VkImageLayout newLayout) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    b.oldLayout = oldLayout;
    b.newLayout = newLayout;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {aspect, 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS};
    return b;
}

inline VkBufferMemoryBarrier2 bufferBarrier(VkBuffer buffer, VkPipelineStageFlags2 srcStage,
                                            VkAccessFlags2 srcAccess,
                                            VkPipelineStageFlags2 dstStage,
                                            VkAccessFlags2 dstAccess) {
    VkBufferMemoryBarrier2 b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.buffer = buffer;
    b.offset = 0;
    b.size = VK_WHOLE_SIZE;
    return b;
}

inline void pipelineBarrier(const Functions& vk, VkCommandBuffer cmd,
                            const VkBufferMemoryBarrier2* buffers, uint32_t bufferCount,
                            const VkImageMemoryBarrier2* images, uint32_t imageCount) {
    VkDependencyInfo info{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    info.bufferMemoryBarrierCount = bufferCount;
    info.pBufferMemoryBarriers = buffers;
    info.imageMemoryBarrierCount = imageCount;
    info.pImageMemoryBarriers = images;
    vk.vkCmdPipelineBarrier2(cmd, &info);
}

// The aspects a barrier on an image of this format must name (depth and stencil together for
// combined formats, as layouts of both aspects are kept together).
inline VkImageAspectFlags aspectsOf(VkFormat format) {
    switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D32_SFLOAT:
        return VK_IMAGE_ASPECT_DEPTH_BIT;
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
        return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    case VK_FORMAT_S8_UINT:
        return VK_IMAGE_ASPECT_STENCIL_BIT;
    default:
        return VK_IMAGE_ASPECT_COLOR_BIT;
    }
}

} // namespace tyndall::vk::detail
