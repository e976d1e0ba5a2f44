#include "swapchain.h"

#include <algorithm>

namespace engine {

VkFormat chooseSurfaceFormat(Gpu& gpu, VkSurfaceKHR surface) {
    uint32_t count = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(gpu.physicalDevice, surface, &count, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(count);
    vkGetPhysicalDeviceSurfaceFormatsKHR(gpu.physicalDevice, surface, &count, formats.data());
    for (const VkSurfaceFormatKHR& f : formats)
        if ((f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) &&
            f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
            return f.format;
    return formats.empty() ? VK_FORMAT_B8G8R8A8_SRGB : formats[0].format;
}

void destroySwapchain(Gpu& gpu, Swapchain* s) {
    for (VkImageView v : s->views)
        vkDestroyImageView(gpu.device, v, nullptr);
    for (VkSemaphore m : s->renderFinished)
        vkDestroySemaphore(gpu.device, m, nullptr);
    s->views.clear();
    s->renderFinished.clear();
    s->images.clear();
    if (s->swapchain) vkDestroySwapchainKHR(gpu.device, s->swapchain, nullptr);
    s->swapchain = VK_NULL_HANDLE;
}

bool createSwapchain(Gpu& gpu, Swapchain* s, uint32_t width, uint32_t height, std::string* error) {
    vkDeviceWaitIdle(gpu.device);
    VkSurfaceCapabilitiesKHR caps;
    vkGetPhysicalDeviceSurfaceCapabilitiesKHR(gpu.physicalDevice, s->surface, &caps);
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == UINT32_MAX) extent = {width, height};
    extent.width = std::clamp(extent.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height =
        std::clamp(extent.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    uint32_t modeCount = 0;
    vkGetPhysicalDeviceSurfacePresentModesKHR(gpu.physicalDevice, s->surface, &modeCount, nullptr);
    std::vector<VkPresentModeKHR> modes(modeCount);
    vkGetPhysicalDeviceSurfacePresentModesKHR(gpu.physicalDevice, s->surface, &modeCount,
                                              modes.data());
    // MAILBOX where there is one (no tearing, no waiting on a CPU rasterizer), else FIFO.
    VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
    if (std::find(modes.begin(), modes.end(), VK_PRESENT_MODE_MAILBOX_KHR) != modes.end())
        mode = VK_PRESENT_MODE_MAILBOX_KHR;
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = s->surface;
    info.minImageCount = std::max(caps.minImageCount, 3u);
    if (caps.maxImageCount) info.minImageCount = std::min(info.minImageCount, caps.maxImageCount);
    info.imageFormat = s->format;
    info.imageColorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = mode;
    info.clipped = VK_TRUE;
    info.oldSwapchain = s->swapchain;
    VkSwapchainKHR created = VK_NULL_HANDLE;
    VkResult r = vkCreateSwapchainKHR(gpu.device, &info, nullptr, &created);
    destroySwapchain(gpu, s);
    if (r != VK_SUCCESS) {
        if (error) *error = vkError("vkCreateSwapchainKHR", r);
        return false;
    }
    s->swapchain = created;
    s->extent = extent;
    uint32_t count = 0;
    vkGetSwapchainImagesKHR(gpu.device, s->swapchain, &count, nullptr);
    s->images.resize(count);
    vkGetSwapchainImagesKHR(gpu.device, s->swapchain, &count, s->images.data());
    for (VkImage image : s->images) {
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = s->format;
        view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView v = VK_NULL_HANDLE;
        vkCreateImageView(gpu.device, &view, nullptr, &v);
        s->views.push_back(v);
        s->renderFinished.push_back(createSemaphore(gpu));
    }
    return true;
}

} // namespace engine
