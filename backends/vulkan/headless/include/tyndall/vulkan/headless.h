// A headless Vulkan "engine" for tests and tools: an instance (optionally with the Khronos
// validation layer and a messenger that counts its warnings and errors; with VK_EXT_debug_utils
// wherever it is offered, so the backend's labels and object names are exercised), a device
// with what the Vulkan backend requires (plus pipelineStatisticsQuery where the device has it, for
// tools that count primitives and fragments), a command pool, and images made from
// tyndall::image::Image. Not part of the backend: the backend adopts an engine's objects and
// never creates its own.
//
// Ownership: a Device owns everything it creates; DeviceImage objects must be destroyed (with
// destroyImage) before the Device. Single-threaded. No call throws; failures return false and
// set *error.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include <vulkan/vulkan.h>

#include "tyndall/image/image.h"
#include "tyndall/vulkan/backend_vulkan.h"

namespace tyndall::vk::headless {

struct DeviceOptions {
    // Enable VK_LAYER_KHRONOS_validation and count its messages (creation fails without it).
    bool validation = true;
    // With validation: also the layer's synchronization validation (hazards between commands).
    bool synchronizationValidation = true;
    bool printMessages = true; // print every counted message to stderr
    // Leave these required features off (to test the backend's checks).
    bool disableDualSrcBlend = false;
    bool disableDepthClamp = false;
};

class Device {
  public:
    Device() = default;
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;
    ~Device() { destroy(); }

    bool create(const DeviceOptions& options, std::string* error);
    // Waits for the device to be idle and destroys everything. Validation messages raised while
    // destroying (e.g. leaked objects) are still counted.
    void destroy();

    // The backend's InitInfo for this device (enabledFeatures points into this object).
    InitInfo initInfo() const;

    // Records `record` into a fresh primary command buffer, submits it and waits.
    // Records with `record` into a fresh command buffer, submits it and waits for its fence.
    // hostMs (optional): the host time from submission to the fence, milliseconds.
    bool submitAndWait(const std::function<void(VkCommandBuffer)>& record, std::string* error,
                       double* hostMs = nullptr);

    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    VkCommandPool commandPool = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties{};
    // The instance has VK_EXT_debug_utils (initInfo().debugUtils).
    bool debugUtils = false;

    // Validation-layer warnings and errors seen so far (tests: REQUIRE(validationMessages == 0)).
    std::atomic<uint32_t> validationMessages{0};
    bool printMessages = true;

  private:
    VkPhysicalDeviceVulkan13Features enabled13_{};
    VkPhysicalDeviceFeatures2 enabled_{};
};

struct DeviceImage {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    Texture texture; // what an engine passes to Tyndall (as a TextureHandle: &texture)
};

// D32_SFLOAT depth from a 1-channel image (values uploaded verbatim to the depth aspect), left in
// `layout` (a readable depth layout).
// layers > 0: a 2D-array texture of that many layers (stacked top to bottom in `depth`) with a
// 2D_ARRAY view, as a CascadedArray shadow map takes it.
bool createDepthImage(Device& device, const image::Image& depth, VkImageLayout layout,
                      DeviceImage* out, std::string* error, uint32_t layers = 0);
// R32G32B32A32_SFLOAT colour target from a 3- or 4-channel image (alpha 1 when absent), left in
// COLOR_ATTACHMENT_OPTIMAL.
bool createColorTarget(Device& device, const image::Image& colour, DeviceImage* out,
                       std::string* error);
// Replaces the contents of an image made by one of the functions above (same size; same channel
// rule). The image returns to its layout.
bool upload(Device& device, const DeviceImage& target, const image::Image& pixels,
            std::string* error);
// Reads an image back: depth as 1 channel, colour as `channels` (3 or 4) channels.
bool readback(Device& device, const DeviceImage& source, uint32_t channels, image::Image* out,
              std::string* error);
// The same for any texture of a readable format (D32_SFLOAT, R32G32B32A32_SFLOAT, or
// R16G16B16A16_SFLOAT, its halves converted to float exactly) with usage TRANSFER_SRC, e.g.
// Tyndall's output textures (getOutputTextures). The image returns to t.layout; the readback waits
// for the device.
bool readback(Device& device, const Texture& t, uint32_t channels, image::Image* out,
              std::string* error);
void destroyImage(Device& device, DeviceImage* image);

// A compute pipeline from SPIR-V (`bytes` long, entry point "main") with `layout`, for shaders
// beside the backend's (probes in tests, the peer methods); the shader module is destroyed once
// the pipeline is made. The caller destroys *out.
bool createComputePipeline(Device& device, const uint32_t* code, size_t bytes,
                           VkPipelineLayout layout, VkPipeline* out, std::string* error);

} // namespace tyndall::vk::headless
