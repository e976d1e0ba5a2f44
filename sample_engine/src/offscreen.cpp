#include "offscreen.h"

#include <cmath>
#include <cstring>

namespace engine {
namespace {

float halfToFloat(uint16_t h) {
    const uint32_t sign = uint32_t(h >> 15) & 1u, exponent = uint32_t(h >> 10) & 0x1Fu,
                   mantissa = h & 0x3FFu;
    float value;
    if (exponent == 0)
        value = std::ldexp(float(mantissa), -24);
    else if (exponent == 31)
        value = mantissa ? NAN : INFINITY;
    else
        value = std::ldexp(float(mantissa | 0x400u), int(exponent) - 25);
    return sign ? -value : value;
}

uint32_t texelBytes(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R16G16B16A16_SFLOAT:
        return 8;
    default:
        return 4; // D32_SFLOAT, R8G8B8A8
    }
}

} // namespace

bool recordReadback(Gpu& gpu, VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                    VkFormat format, uint32_t width, uint32_t height, uint32_t layers,
                    VkImageLayout layout, VkPipelineStageFlags2 srcStages, VkAccessFlags2 srcAccess,
                    VkPipelineStageFlags2 dstStages, VkAccessFlags2 dstAccess, Readback* readback,
                    std::string* error) {
    const VkDeviceSize size = VkDeviceSize(width) * height * layers * texelBytes(format);
    if (!readback->buffer.buffer &&
        !createBuffer(gpu, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true, &readback->buffer, error))
        return false;
    readback->width = width;
    readback->height = height;
    readback->layers = layers;
    readback->format = format;
    const bool transfer = layout == VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    if (!transfer)
        imageBarrier(cmd, image, aspect, layers, srcStages, srcAccess, VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_TRANSFER_READ_BIT, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {aspect, 0, 0, layers};
    copy.imageExtent = {width, height, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           readback->buffer.buffer, 1, &copy);
    if (!transfer)
        imageBarrier(cmd, image, aspect, layers, VK_PIPELINE_STAGE_2_COPY_BIT, 0, dstStages,
                     dstAccess, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, layout);
    // The host reads the buffer after the submission's fence.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    return true;
}

void destroyReadback(Gpu& gpu, Readback* readback) {
    destroyBuffer(gpu, &readback->buffer);
}

tyndall::image::Image toImage(const Readback& rb) {
    const uint32_t h = rb.height * rb.layers;
    const size_t n = size_t(rb.width) * h;
    const char* bytes = static_cast<const char*>(rb.buffer.mapped);
    if (rb.format == VK_FORMAT_D32_SFLOAT) {
        tyndall::image::Image image(rb.width, h, 1);
        std::memcpy(image.data.data(), bytes, n * sizeof(float));
        return image;
    }
    tyndall::image::Image image(rb.width, h, 3);
    for (size_t i = 0; i < n; ++i)
        for (uint32_t c = 0; c < 3; ++c) {
            if (rb.format == VK_FORMAT_R16G16B16A16_SFLOAT) {
                uint16_t v;
                std::memcpy(&v, bytes + i * 8 + c * 2, 2);
                image.data[i * 3 + c] = halfToFloat(v);
            } else {
                const uint32_t channel = rb.format == VK_FORMAT_B8G8R8A8_SRGB ? 2 - c : c;
                image.data[i * 3 + c] = float(uint8_t(bytes[i * 4 + channel])) / 255.0f;
            }
        }
    return image;
}

} // namespace engine
