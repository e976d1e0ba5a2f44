// Headless mode's display target and the copies back to the host: the tone-mapped frame (PNG),
// the linear HDR frame (EXR), and for the ground-truth check the engine's depth, shadow maps and
// Tyndall's in-scattering texture, each as a tyndall::image::Image.
#pragma once

#include <string>

#include "device.h"
#include "tyndall/image/image.h"
#include "tyndall/vulkan/backend_vulkan.h"

namespace engine {

// One image copied into a host-visible buffer: every layer, layer k after layer k - 1, so a
// layered shadow map reads as its layers stacked top to bottom (the layout the ground truth and
// the conformance baker use).
struct Readback {
    Buffer buffer;
    uint32_t width = 0, height = 0, layers = 1;
    VkFormat format = VK_FORMAT_UNDEFINED;
};

// Records the copy of `image` (every layer) in `layout` into `readback` (created on first use),
// with barriers: from the stages in `srcStages` (the image's last writes or reads, made
// available by `srcAccess`) to the copy, and afterwards back to `layout` for the stages in
// `dstStages`, so the frame's next users see the image as before.
bool recordReadback(Gpu& gpu, VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                    VkFormat format, uint32_t width, uint32_t height, uint32_t layers,
                    VkImageLayout layout, VkPipelineStageFlags2 srcStages, VkAccessFlags2 srcAccess,
                    VkPipelineStageFlags2 dstStages, VkAccessFlags2 dstAccess, Readback* readback,
                    std::string* error);
void destroyReadback(Gpu& gpu, Readback* readback);

// The copy as floats: D32_SFLOAT → 1 channel, R16G16B16A16_SFLOAT → 3 channels (alpha
// dropped), R8G8B8A8 (sRGB-encoded bytes) → 3 channels of display values in [0, 1].
tyndall::image::Image toImage(const Readback& readback);

} // namespace engine
