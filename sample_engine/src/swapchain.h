// The window's swapchain: created for the surface's current extent and recreated when the window
// is resized (the framebuffer-size callback, VK_ERROR_OUT_OF_DATE_KHR or VK_SUBOPTIMAL_KHR).
#pragma once

#include <string>
#include <vector>

#include "device.h"

namespace engine {

struct Swapchain {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    VkSwapchainKHR swapchain = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_B8G8R8A8_SRGB;
    VkExtent2D extent{};
    std::vector<VkImage> images;
    std::vector<VkImageView> views;
    // One per image: signalled by the frame that renders into it, waited for by its present
    // (per image, not per frame: a present may hold it until the image is acquired again).
    std::vector<VkSemaphore> renderFinished;
};

// The surface's preferred sRGB format, chosen before the renderer's pipelines are created.
VkFormat chooseSurfaceFormat(Gpu& gpu, VkSurfaceKHR surface);
// (Re)creates the swapchain for `width` x `height` (clamped to the surface's limits); waits for
// the device first when one exists.
bool createSwapchain(Gpu& gpu, Swapchain* swapchain, uint32_t width, uint32_t height,
                     std::string* error);
// Destroys the swapchain and its views and semaphores (not the surface).
void destroySwapchain(Gpu& gpu, Swapchain* swapchain);

} // namespace engine
