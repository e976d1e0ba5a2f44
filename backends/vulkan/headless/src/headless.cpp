#include "tyndall/vulkan/headless.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include <dlfcn.h>
#include <link.h>

namespace tyndall::vk::headless {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

// Under AddressSanitizer: keeps the Vulkan drivers and layers the loader has loaded (and what they
// pulled in, e.g. LLVM) mapped until the process exits. LeakSanitizer reports at exit, after the
// loader has unloaded them at vkDestroyInstance; their allocations would then show as
// <unknown module>, which no suppression can name (tools/sanitizers/lsan.supp names them).
// Elsewhere a no-op.
#if defined(__SANITIZE_ADDRESS__)
#define TYNDALL_KEEP_VULKAN_MODULES 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TYNDALL_KEEP_VULKAN_MODULES 1
#endif
#endif
void keepVulkanModulesLoaded() {
#ifdef TYNDALL_KEEP_VULKAN_MODULES
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void*) {
            const char* name = info->dlpi_name;
            if (name && (std::strstr(name, "libvulkan_") || std::strstr(name, "libVkLayer")))
                // RTLD_NOLOAD: only what is loaded; RTLD_NODELETE: never unloaded. The handle is
                // kept on purpose.
                (void)dlopen(name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
            return 0;
        },
        nullptr);
#endif
}

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                         VkDebugUtilsMessageTypeFlagsEXT,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data,
                                         void* user) {
    auto* device = static_cast<Device*>(user);
    if (severity & (VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                    VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)) {
        ++device->validationMessages;
        if (device->printMessages)
            std::fprintf(stderr, "[vulkan %s] %s\n",
                         severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error"
                                                                                  : "warning",
                         data->pMessage);
    }
    return VK_FALSE;
}

bool fail(std::string* error, const std::string& text, VkResult r = VK_SUCCESS) {
    if (error)
        *error =
            r == VK_SUCCESS ? text : text + " failed (VkResult " + std::to_string(int(r)) + ")";
    return false;
}

bool hasLayer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    for (const VkLayerProperties& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

bool hasInstanceExtension(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> extensions(count);
    vkEnumerateInstanceExtensionProperties(nullptr, &count, extensions.data());
    for (const VkExtensionProperties& e : extensions)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

bool findMemoryType(VkPhysicalDevice physicalDevice, uint32_t bits, VkMemoryPropertyFlags flags,
                    uint32_t* out) {
    VkPhysicalDeviceMemoryProperties memory;
    vkGetPhysicalDeviceMemoryProperties(physicalDevice, &memory);
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
        if ((bits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & flags) == flags) {
            *out = i;
            return true;
        }
    return false;
}

// A host-visible buffer for uploads and readbacks.
struct Staging {
    Device& device;
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;

    explicit Staging(Device& d) : device(d) {}
    ~Staging() {
        if (mapped) vkUnmapMemory(device.device, memory);
        vkDestroyBuffer(device.device, buffer, nullptr);
        vkFreeMemory(device.device, memory, nullptr);
    }
    bool create(VkDeviceSize size, std::string* error) {
        VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
        info.size = size;
        info.usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
        VkResult r = vkCreateBuffer(device.device, &info, nullptr, &buffer);
        if (r != VK_SUCCESS) return fail(error, "vkCreateBuffer (staging)", r);
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(device.device, buffer, &req);
        VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        alloc.allocationSize = req.size;
        if (!findMemoryType(device.physicalDevice, req.memoryTypeBits,
                            VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                            &alloc.memoryTypeIndex))
            return fail(error, "no host-visible coherent memory type");
        r = vkAllocateMemory(device.device, &alloc, nullptr, &memory);
        if (r != VK_SUCCESS) return fail(error, "vkAllocateMemory (staging)", r);
        r = vkBindBufferMemory(device.device, buffer, memory, 0);
        if (r != VK_SUCCESS) return fail(error, "vkBindBufferMemory (staging)", r);
        r = vkMapMemory(device.device, memory, 0, VK_WHOLE_SIZE, 0, &mapped);
        return r == VK_SUCCESS || fail(error, "vkMapMemory (staging)", r);
    }
};

bool isDepth(VkFormat format) {
    return format == VK_FORMAT_D32_SFLOAT;
}

// Readback reads 32-bit floats (depth, R32G32B32A32_SFLOAT) and 16-bit ones
// (R16G16B16A16_SFLOAT, Tyndall's output textures).
bool isHalf(VkFormat format) {
    return format == VK_FORMAT_R16G16B16A16_SFLOAT;
}

// An IEEE 754 binary16 value, exactly (every half is a float).
float halfToFloat(uint16_t h) {
    const float sign = (h & 0x8000u) ? -1.0f : 1.0f;
    const int exponent = (h >> 10) & 0x1f;
    const float mantissa = float(h & 0x3ffu);
    if (exponent == 0) return sign * std::ldexp(mantissa, -24); // zero and subnormals
    if (exponent == 31)
        return mantissa == 0.0f ? sign * std::numeric_limits<float>::infinity()
                                : std::numeric_limits<float>::quiet_NaN();
    return sign * std::ldexp(1024.0f + mantissa, exponent - 25);
}

// The stages and accesses that use an image in `layout` here: uploads and readbacks copy, Tyndall
// samples depth (fragment, vertex and compute shaders) and blends into colour targets.
struct LayoutUse {
    VkPipelineStageFlags2 stages;
    VkAccessFlags2 reads, writes;
};

LayoutUse useOf(VkImageLayout layout) {
    switch (layout) {
    case VK_IMAGE_LAYOUT_UNDEFINED:
        return {VK_PIPELINE_STAGE_2_NONE, 0, 0};
    case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL:
        return {VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_ACCESS_2_TRANSFER_WRITE_BIT};
    case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL:
        return {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, 0};
    case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL:
        return {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
    default: // the read-only layouts Tyndall samples
        return {VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, 0};
    }
}

// Everything the previous use of the image did, before what the next one does.
void transition(VkCommandBuffer cmd, const Texture& image, VkImageLayout from, VkImageLayout to) {
    const LayoutUse before = useOf(from), after = useOf(to);
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = before.stages;
    b.srcAccessMask = before.writes;
    b.dstStageMask = after.stages;
    b.dstAccessMask = after.reads | after.writes;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image.image;
    b.subresourceRange = {VkImageAspectFlags(isDepth(image.format) ? VK_IMAGE_ASPECT_DEPTH_BIT
                                                                   : VK_IMAGE_ASPECT_COLOR_BIT),
                          0, 1, 0, image.layers};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
}

VkBufferImageCopy copyRegion(const Texture& image) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VkImageAspectFlags(isDepth(image.format) ? VK_IMAGE_ASPECT_DEPTH_BIT
                                                                        : VK_IMAGE_ASPECT_COLOR_BIT),
                               0, 0, image.layers};
    region.imageExtent = {image.width, image.height, 1};
    return region;
}

// Components per texel.
uint32_t texelFloats(const Texture& image) {
    return isDepth(image.format) ? 1 : 4;
}

// layers > 0: a 2D-array image of that many layers with a 2D_ARRAY view; 0: a 2D image.
bool createImage(Device& device, VkFormat format, uint32_t width, uint32_t height,
                 VkImageUsageFlags usage, VkImageLayout layout, DeviceImage* out,
                 std::string* error, uint32_t layers = 0) {
    *out = DeviceImage{};
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = 1;
    info.arrayLayers = std::max(layers, 1u);
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                 VK_IMAGE_USAGE_SAMPLED_BIT;
    VkResult r = vkCreateImage(device.device, &info, nullptr, &out->image);
    if (r != VK_SUCCESS) return fail(error, "vkCreateImage", r);
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device.device, out->image, &req);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    if (!findMemoryType(device.physicalDevice, req.memoryTypeBits,
                        VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, &alloc.memoryTypeIndex))
        return fail(error, "no device-local memory type for an image");
    r = vkAllocateMemory(device.device, &alloc, nullptr, &out->memory);
    if (r != VK_SUCCESS) return fail(error, "vkAllocateMemory (image)", r);
    r = vkBindImageMemory(device.device, out->image, out->memory, 0);
    if (r != VK_SUCCESS) return fail(error, "vkBindImageMemory", r);
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = out->image;
    view.viewType = layers > 0 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {
        VkImageAspectFlags(isDepth(format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT),
        0, 1, 0, std::max(layers, 1u)};
    r = vkCreateImageView(device.device, &view, nullptr, &out->view);
    if (r != VK_SUCCESS) return fail(error, "vkCreateImageView", r);
    out->texture = {out->image, out->view, format, layout, width, height, std::max(layers, 1u)};
    return true;
}

bool uploadFrom(Device& device, const DeviceImage& target, const image::Image& pixels,
                VkImageLayout from, std::string* error) {
    const Texture& t = target.texture;
    const uint32_t floats = texelFloats(t);
    // Layers stacked top to bottom: the rows of layer 0, then layer 1's, as the copy reads them.
    if (pixels.width != t.width || pixels.height != t.height * t.layers)
        return fail(error, "upload: image size differs from the target's");
    if (floats == 1 ? pixels.channels != 1 : pixels.channels != 3 && pixels.channels != 4)
        return fail(error, "upload: depth takes 1 channel, colour 3 or 4");
    Staging staging(device);
    const size_t texels = size_t(t.width) * t.height * t.layers;
    if (!staging.create(texels * floats * sizeof(float), error)) return false;
    auto* dst = static_cast<float*>(staging.mapped);
    for (size_t i = 0; i < texels; ++i)
        for (uint32_t c = 0; c < floats; ++c)
            dst[i * floats + c] = c < pixels.channels ? pixels.data[i * pixels.channels + c] : 1.0f;
    return device.submitAndWait(
        [&](VkCommandBuffer cmd) {
            transition(cmd, t, from, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
            const VkBufferImageCopy region = copyRegion(t);
            vkCmdCopyBufferToImage(cmd, staging.buffer, target.image,
                                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
            transition(cmd, t, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, t.layout);
        },
        error);
}

} // namespace

bool Device::create(const DeviceOptions& options, std::string* error) {
    printMessages = options.printMessages;
    if (options.validation && !hasLayer(kValidationLayer))
        return fail(error, std::string(kValidationLayer) + " is not installed");

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "tyndall-headless";
    app.apiVersion = VK_API_VERSION_1_3;
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                    VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = onMessage;
    messengerInfo.pUserData = this;
    const VkValidationFeatureEnableEXT syncValidation =
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &syncValidation;
    // VK_EXT_debug_utils carries the validation messenger, and the backend's labels and names
    // (InitInfo::debugUtils) whenever the loader or the layer offers it.
    debugUtils = options.validation || hasInstanceExtension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    std::vector<const char*> extensions;
    if (debugUtils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    instanceInfo.pApplicationInfo = &app;
    if (options.validation) {
        // Chained as well, so instance creation and destruction are covered.
        instanceInfo.pNext = &messengerInfo;
        if (options.synchronizationValidation) {
            messengerInfo.pNext = &features;
            extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
        }
        instanceInfo.enabledLayerCount = 1;
        instanceInfo.ppEnabledLayerNames = &kValidationLayer;
    }
    instanceInfo.enabledExtensionCount = uint32_t(extensions.size());
    instanceInfo.ppEnabledExtensionNames = extensions.data();
    VkResult r = vkCreateInstance(&instanceInfo, nullptr, &instance);
    if (r != VK_SUCCESS) return fail(error, "vkCreateInstance", r);
    keepVulkanModulesLoaded();
    if (options.validation) {
        messengerInfo.pNext = nullptr;
        auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
        if (!createMessenger) return fail(error, "vkCreateDebugUtilsMessengerEXT is missing");
        r = createMessenger(instance, &messengerInfo, nullptr, &messenger);
        if (r != VK_SUCCESS) return fail(error, "vkCreateDebugUtilsMessengerEXT", r);
    }

    // A Vulkan 1.3 device with a graphics queue; a real GPU before a CPU implementation.
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(instance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(instance, &count, devices.data());
    int bestScore = -1;
    for (VkPhysicalDevice candidate : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(candidate, &p);
        if (p.apiVersion < VK_API_VERSION_1_3) continue;
        uint32_t familyCount = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(candidate, &familyCount, nullptr);
        std::vector<VkQueueFamilyProperties> families(familyCount);
        vkGetPhysicalDeviceQueueFamilyProperties(candidate, &familyCount, families.data());
        for (uint32_t f = 0; f < familyCount; ++f) {
            if (!(families[f].queueFlags & VK_QUEUE_GRAPHICS_BIT)) continue;
            const int score = p.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU     ? 3
                              : p.deviceType == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU ? 2
                              : p.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU            ? 0
                                                                                       : 1;
            if (score > bestScore) {
                bestScore = score;
                physicalDevice = candidate;
                queueFamily = f;
                properties = p;
            }
            break;
        }
    }
    if (!physicalDevice) return fail(error, "no Vulkan 1.3 device with a graphics queue");

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = queueFamily;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    enabled13_ = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    enabled13_.dynamicRendering = VK_TRUE;
    enabled13_.synchronization2 = VK_TRUE;
    enabled_ = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &enabled13_};
    enabled_.features.dualSrcBlend = options.disableDualSrcBlend ? VK_FALSE : VK_TRUE;
    enabled_.features.depthClamp = options.disableDepthClamp ? VK_FALSE : VK_TRUE;
    // Not required by the backend: tools (tyndall-bench) count the light volume's primitives and
    // fragments with a pipeline-statistics query where the device offers one. Read it back from
    // initInfo().enabledFeatures before creating such a query.
    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(physicalDevice, &supported);
    enabled_.features.pipelineStatisticsQuery = supported.pipelineStatisticsQuery;
    const char* deviceExtensions[] = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
    VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &enabled_};
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    deviceInfo.enabledExtensionCount = 1;
    deviceInfo.ppEnabledExtensionNames = deviceExtensions;
    r = vkCreateDevice(physicalDevice, &deviceInfo, nullptr, &device);
    if (r != VK_SUCCESS) return fail(error, "vkCreateDevice", r);
    keepVulkanModulesLoaded();
    vkGetDeviceQueue(device, queueFamily, 0, &queue);

    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    poolInfo.queueFamilyIndex = queueFamily;
    r = vkCreateCommandPool(device, &poolInfo, nullptr, &commandPool);
    if (r != VK_SUCCESS) return fail(error, "vkCreateCommandPool", r);
    return true;
}

void Device::destroy() {
    if (device) {
        vkDeviceWaitIdle(device);
        vkDestroyCommandPool(device, commandPool, nullptr);
        vkDestroyDevice(device, nullptr);
    }
    if (messenger) {
        auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroyMessenger) destroyMessenger(instance, messenger, nullptr);
    }
    if (instance) vkDestroyInstance(instance, nullptr);
    commandPool = VK_NULL_HANDLE;
    device = VK_NULL_HANDLE;
    messenger = VK_NULL_HANDLE;
    instance = VK_NULL_HANDLE;
    physicalDevice = VK_NULL_HANDLE;
    queue = VK_NULL_HANDLE;
    debugUtils = false;
}

InitInfo Device::initInfo() const {
    InitInfo info;
    info.instance = instance;
    info.physicalDevice = physicalDevice;
    info.device = device;
    info.queue = queue;
    info.queueFamily = queueFamily;
    info.getInstanceProcAddr = vkGetInstanceProcAddr;
    info.debugUtils = debugUtils;
    info.enabledFeatures = &enabled_;
    // The scene targets createColorTarget makes.
    static constexpr VkFormat kSceneTargetFormats[] = {VK_FORMAT_R32G32B32A32_SFLOAT};
    info.sceneTargetFormats = kSceneTargetFormats;
    info.sceneTargetFormatCount = 1;
    return info;
}

bool Device::submitAndWait(const std::function<void(VkCommandBuffer)>& record, std::string* error,
                           double* hostMs) {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = commandPool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkResult r = vkAllocateCommandBuffers(device, &alloc, &cmd);
    if (r != VK_SUCCESS) return fail(error, "vkAllocateCommandBuffers", r);
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VkFence fence = VK_NULL_HANDLE;
    const char* step = "vkBeginCommandBuffer";
    r = vkBeginCommandBuffer(cmd, &begin);
    if (r == VK_SUCCESS) {
        record(cmd);
        step = "vkEndCommandBuffer";
        r = vkEndCommandBuffer(cmd);
    }
    if (r == VK_SUCCESS) {
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        step = "vkCreateFence";
        r = vkCreateFence(device, &fenceInfo, nullptr, &fence);
    }
    const auto start = std::chrono::steady_clock::now();
    if (r == VK_SUCCESS) {
        VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &cmd;
        step = "vkQueueSubmit";
        r = vkQueueSubmit(queue, 1, &submit, fence);
    }
    if (r == VK_SUCCESS) {
        step = "vkWaitForFences";
        r = vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX);
    }
    if (hostMs)
        *hostMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                      .count();
    vkDestroyFence(device, fence, nullptr);
    vkFreeCommandBuffers(device, commandPool, 1, &cmd);
    return r == VK_SUCCESS || fail(error, step, r);
}

bool createDepthImage(Device& device, const image::Image& depth, VkImageLayout layout,
                      DeviceImage* out, std::string* error, uint32_t layers) {
    if (depth.channels != 1) return fail(error, "createDepthImage: the image must have 1 channel");
    if (layers > 0 && depth.height % layers != 0)
        return fail(error, "createDepthImage: the height must be a multiple of the layers");
    if (!createImage(device, VK_FORMAT_D32_SFLOAT, depth.width,
                     layers > 0 ? depth.height / layers : depth.height,
                     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, layout, out, error, layers) ||
        !uploadFrom(device, *out, depth, VK_IMAGE_LAYOUT_UNDEFINED, error)) {
        destroyImage(device, out);
        return false;
    }
    return true;
}

bool createColorTarget(Device& device, const image::Image& colour, DeviceImage* out,
                       std::string* error) {
    if (!createImage(device, VK_FORMAT_R32G32B32A32_SFLOAT, colour.width, colour.height,
                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     out, error) ||
        !uploadFrom(device, *out, colour, VK_IMAGE_LAYOUT_UNDEFINED, error)) {
        destroyImage(device, out);
        return false;
    }
    return true;
}

bool upload(Device& device, const DeviceImage& target, const image::Image& pixels,
            std::string* error) {
    return uploadFrom(device, target, pixels, target.texture.layout, error);
}

bool readback(Device& device, const DeviceImage& source, uint32_t channels, image::Image* out,
              std::string* error) {
    return readback(device, source.texture, channels, out, error);
}

bool readback(Device& device, const Texture& t, uint32_t channels, image::Image* out,
              std::string* error) {
    const uint32_t floats = texelFloats(t);
    if (floats == 4 && channels != 3 && channels != 4)
        return fail(error, "readback: colour images read back as 3 or 4 channels");
    if (!isDepth(t.format) && !isHalf(t.format) && t.format != VK_FORMAT_R32G32B32A32_SFLOAT)
        return fail(error, "readback: VkFormat " + std::to_string(int(t.format)) +
                               " is not D32_SFLOAT, R32G32B32A32_SFLOAT or R16G16B16A16_SFLOAT");
    const size_t componentBytes = isHalf(t.format) ? sizeof(uint16_t) : sizeof(float);
    Staging staging(device);
    const size_t texels = size_t(t.width) * t.height;
    if (!staging.create(texels * floats * componentBytes, error)) return false;
    const bool ok = device.submitAndWait(
        [&](VkCommandBuffer cmd) {
            transition(cmd, t, t.layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
            const VkBufferImageCopy region = copyRegion(t);
            vkCmdCopyImageToBuffer(cmd, t.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   staging.buffer, 1, &region);
            VkMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
            toHost.srcStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
            toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
            toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
            toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
            VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
            dep.memoryBarrierCount = 1;
            dep.pMemoryBarriers = &toHost;
            vkCmdPipelineBarrier2(cmd, &dep);
            transition(cmd, t, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, t.layout);
        },
        error);
    if (!ok) return false;
    const uint32_t outChannels = floats == 1 ? 1 : channels;
    *out = image::Image(t.width, t.height, outChannels);
    if (isHalf(t.format)) {
        const auto* src = static_cast<const uint16_t*>(staging.mapped);
        for (size_t i = 0; i < texels; ++i)
            for (uint32_t c = 0; c < outChannels; ++c)
                out->data[i * outChannels + c] = halfToFloat(src[i * floats + c]);
        return true;
    }
    const auto* src = static_cast<const float*>(staging.mapped);
    for (size_t i = 0; i < texels; ++i)
        for (uint32_t c = 0; c < outChannels; ++c)
            out->data[i * outChannels + c] = src[i * floats + c];
    return true;
}

void destroyImage(Device& device, DeviceImage* image) {
    if (!image || !device.device) return;
    vkDestroyImageView(device.device, image->view, nullptr);
    vkDestroyImage(device.device, image->image, nullptr);
    vkFreeMemory(device.device, image->memory, nullptr);
    *image = DeviceImage{};
}

bool createComputePipeline(Device& device, const uint32_t* code, size_t bytes,
                           VkPipelineLayout layout, VkPipeline* out, std::string* error) {
    VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    moduleInfo.codeSize = bytes;
    moduleInfo.pCode = code;
    VkShaderModule module = VK_NULL_HANDLE;
    VkResult r = vkCreateShaderModule(device.device, &moduleInfo, nullptr, &module);
    if (r != VK_SUCCESS) return fail(error, "vkCreateShaderModule", r);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    info.layout = layout;
    r = vkCreateComputePipelines(device.device, VK_NULL_HANDLE, 1, &info, nullptr, out);
    vkDestroyShaderModule(device.device, module, nullptr);
    return r == VK_SUCCESS || fail(error, "vkCreateComputePipelines", r);
}

} // namespace tyndall::vk::headless
