// The engine's own Vulkan objects: instance (with the validation layer and its synchronization
// validation when asked), physical device, logical device with the features Tyndall's backend
// needs, one graphics queue, and the small utilities every other file uses (images, buffers,
// barriers, one-time submits). Nothing here comes from Tyndall: an engine already has this.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace engine {

struct GpuOptions {
    bool validation = false;                     // VK_LAYER_KHRONOS_validation with sync validation
    bool printMessages = true;                   // print each validation message to stderr
    std::vector<const char*> instanceExtensions; // e.g. what GLFW needs for a surface
    bool swapchain = false;                      // enable VK_KHR_swapchain on the device
};

struct Gpu {
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    uint32_t timestampBits = 0; // the queue family's timestampValidBits (0: no timestamps)
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memory{};
    bool debugUtils = false;
    bool printMessages = true;
    // Warnings and errors the validation layer reported (its messenger callback counts them).
    std::atomic<uint32_t> validationMessages{0};
    PFN_vkCmdPushDescriptorSetKHR cmdPushDescriptorSet = nullptr;
    // The feature chain passed to vkCreateDevice, kept for tyndall::vk::InitInfo::enabledFeatures.
    VkPhysicalDeviceFeatures2 features2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    VkPhysicalDeviceVulkan13Features features13{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkCommandPool transientPool = VK_NULL_HANDLE;
};

// Creates everything above. On failure returns false with *error saying which step.
bool createGpu(const GpuOptions& options, Gpu* gpu, std::string* error);
void destroyGpu(Gpu* gpu);

// An image with its own memory and views: `view` covers every layer (2D, or 2D array when
// layers > 1); `layerViews[k]` is a 2D view of layer k (render targets of layered shadow maps).
struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    std::vector<VkImageView> layerViews;
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t width = 0, height = 0, layers = 1;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
};
bool createImage(Gpu& gpu, uint32_t width, uint32_t height, uint32_t layers, VkFormat format,
                 VkImageUsageFlags usage, Image* image, std::string* error);
void destroyImage(Gpu& gpu, Image* image);

struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr; // host-visible buffers stay mapped
    VkDeviceSize size = 0;
};
// hostVisible: HOST_VISIBLE | HOST_COHERENT, mapped; otherwise DEVICE_LOCAL.
bool createBuffer(Gpu& gpu, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
                  Buffer* buffer, std::string* error);
void destroyBuffer(Gpu& gpu, Buffer* buffer);

// One image barrier (synchronization2) over every layer and the image's aspect.
void imageBarrier(VkCommandBuffer cmd, const Image& image, VkPipelineStageFlags2 srcStage,
                  VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess, VkImageLayout oldLayout, VkImageLayout newLayout);
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, uint32_t layers,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                  VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess, VkImageLayout oldLayout,
                  VkImageLayout newLayout);
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

// Dynamic-rendering attachments. A colour target in COLOR_ATTACHMENT_OPTIMAL, stored (a CLEAR
// clears to zero); a depth target in DEPTH_ATTACHMENT_OPTIMAL cleared to 1 and stored; a depth
// target in DEPTH_READ_ONLY_OPTIMAL, loaded and never written back (tests only).
VkRenderingAttachmentInfo colorAttachment(VkImageView view, VkAttachmentLoadOp load);
VkRenderingAttachmentInfo clearedDepth(VkImageView view);
VkRenderingAttachmentInfo readOnlyDepth(VkImageView view);
// Begins one layer of dynamic rendering over `area` into `color` and/or `depth` (either may be
// null) and sets the viewport and the scissor (`area`) the pass draws with.
void beginRendering(VkCommandBuffer cmd, const VkRect2D& area, const VkViewport& viewport,
                    const VkRenderingAttachmentInfo* color, const VkRenderingAttachmentInfo* depth);

// One descriptor each, for push-descriptor sets: imageWrite a COMBINED_IMAGE_SAMPLER.
VkWriteDescriptorSet imageWrite(uint32_t binding, const VkDescriptorImageInfo* image);
VkWriteDescriptorSet bufferWrite(uint32_t binding, VkDescriptorType type,
                                 const VkDescriptorBufferInfo* buffer);

// Records `record` into a one-time command buffer, submits it and waits for the queue.
template <typename F> bool submitNow(Gpu& gpu, F&& record);
VkCommandBuffer beginOneTime(Gpu& gpu);
bool endOneTime(Gpu& gpu, VkCommandBuffer cmd);
template <typename F> bool submitNow(Gpu& gpu, F&& record) {
    VkCommandBuffer cmd = beginOneTime(gpu);
    if (!cmd) return false;
    record(cmd);
    return endOneTime(gpu, cmd);
}

VkShaderModule createShader(Gpu& gpu, const uint32_t* code, size_t bytes);
// A binary semaphore; VK_NULL_HANDLE when creation fails.
VkSemaphore createSemaphore(Gpu& gpu);

std::string vkError(const char* what, VkResult r);

} // namespace engine
