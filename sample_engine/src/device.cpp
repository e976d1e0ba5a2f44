#include "device.h"

#include <cstdio>
#include <cstring>

namespace engine {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                         VkDebugUtilsMessageTypeFlagsEXT,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data,
                                         void* user) {
    auto* gpu = static_cast<Gpu*>(user);
    if (severity & (VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                    VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)) {
        ++gpu->validationMessages;
        if (gpu->printMessages) std::fprintf(stderr, "[validation] %s\n", data->pMessage);
    }
    return VK_FALSE;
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

bool fail(std::string* error, const std::string& text) {
    if (error) *error = text;
    return false;
}

uint32_t findMemory(const Gpu& gpu, uint32_t typeBits, VkMemoryPropertyFlags want) {
    for (uint32_t i = 0; i < gpu.memory.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (gpu.memory.memoryTypes[i].propertyFlags & want) == want)
            return i;
    return UINT32_MAX;
}

// Allocates memory for `req` from the first type with every flag of `want`. On failure returns
// false with *error set: `noType` when no type fits, else the vkAllocateMemory result.
bool allocateMemory(Gpu& gpu, const VkMemoryRequirements& req, VkMemoryPropertyFlags want,
                    const char* noType, VkDeviceMemory* memory, std::string* error) {
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = findMemory(gpu, req.memoryTypeBits, want);
    if (alloc.memoryTypeIndex == UINT32_MAX) return fail(error, noType);
    const VkResult r = vkAllocateMemory(gpu.device, &alloc, nullptr, memory);
    if (r != VK_SUCCESS) return fail(error, vkError("vkAllocateMemory", r));
    return true;
}

VkRenderingAttachmentInfo attachment(VkImageView view, VkImageLayout layout,
                                     VkAttachmentLoadOp load, VkAttachmentStoreOp store) {
    VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    a.imageView = view;
    a.imageLayout = layout;
    a.loadOp = load;
    a.storeOp = store;
    return a;
}

// A write of one descriptor of `type` at `binding`; the caller points it at its resource.
VkWriteDescriptorSet oneDescriptor(uint32_t binding, VkDescriptorType type) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    return w;
}

} // namespace

std::string vkError(const char* what, VkResult r) {
    return std::string(what) + " failed (VkResult " + std::to_string(int(r)) + ")";
}

bool createGpu(const GpuOptions& options, Gpu* gpu, std::string* error) {
    gpu->printMessages = options.printMessages;
    if (options.validation && !hasLayer(kValidationLayer))
        return fail(error, std::string(kValidationLayer) + " is not installed");

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "tyndall-sample-engine";
    app.apiVersion = VK_API_VERSION_1_3; // Tyndall's backend needs core 1.3 commands
    std::vector<const char*> extensions = options.instanceExtensions;
    // debug_utils carries the validation messenger and gives Tyndall's passes their labels.
    gpu->debugUtils = options.validation;
    if (gpu->debugUtils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                    VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = onMessage;
    messengerInfo.pUserData = gpu;
    const VkValidationFeatureEnableEXT syncValidation =
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &syncValidation;
    VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    instanceInfo.pApplicationInfo = &app;
    if (options.validation) {
        // The messenger in the chain also reports what instance creation itself finds.
        messengerInfo.pNext = &features;
        instanceInfo.pNext = &messengerInfo;
        extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
        instanceInfo.enabledLayerCount = 1;
        instanceInfo.ppEnabledLayerNames = &kValidationLayer;
    }
    instanceInfo.enabledExtensionCount = uint32_t(extensions.size());
    instanceInfo.ppEnabledExtensionNames = extensions.data();
    VkResult r = vkCreateInstance(&instanceInfo, nullptr, &gpu->instance);
    if (r != VK_SUCCESS) return fail(error, vkError("vkCreateInstance", r));
    if (options.validation) {
        messengerInfo.pNext = nullptr;
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(gpu->instance, "vkCreateDebugUtilsMessengerEXT"));
        if (!create) return fail(error, "vkCreateDebugUtilsMessengerEXT is missing");
        r = create(gpu->instance, &messengerInfo, nullptr, &gpu->messenger);
        if (r != VK_SUCCESS) return fail(error, vkError("vkCreateDebugUtilsMessengerEXT", r));
    }

    uint32_t count = 0;
    vkEnumeratePhysicalDevices(gpu->instance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(gpu->instance, &count, devices.data());
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        if (p.apiVersion < VK_API_VERSION_1_3) continue;
        uint32_t familyCount = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(d, &familyCount, nullptr);
        std::vector<VkQueueFamilyProperties> families(familyCount);
        vkGetPhysicalDeviceQueueFamilyProperties(d, &familyCount, families.data());
        for (uint32_t f = 0; f < familyCount; ++f)
            if ((families[f].queueFlags & VK_QUEUE_GRAPHICS_BIT) &&
                (families[f].queueFlags & VK_QUEUE_COMPUTE_BIT)) {
                gpu->physicalDevice = d;
                gpu->queueFamily = f;
                gpu->timestampBits = families[f].timestampValidBits;
                gpu->properties = p;
                break;
            }
        if (gpu->physicalDevice) break;
    }
    if (!gpu->physicalDevice) return fail(error, "no Vulkan 1.3 device with a graphics queue");
    vkGetPhysicalDeviceMemoryProperties(gpu->physicalDevice, &gpu->memory);

    // What Tyndall's backend requires (backend_vulkan.h), plus what the engine itself uses.
    gpu->features13.dynamicRendering = VK_TRUE;
    gpu->features13.synchronization2 = VK_TRUE;
    gpu->features2.pNext = &gpu->features13;
    gpu->features2.features.dualSrcBlend = VK_TRUE;
    gpu->features2.features.depthClamp = VK_TRUE;
    gpu->features2.features.shaderClipDistance = VK_TRUE; // the paraboloid shadow pass
    std::vector<const char*> deviceExtensions = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
    if (options.swapchain) deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = gpu->queueFamily;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    deviceInfo.pNext = &gpu->features2;
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    deviceInfo.enabledExtensionCount = uint32_t(deviceExtensions.size());
    deviceInfo.ppEnabledExtensionNames = deviceExtensions.data();
    r = vkCreateDevice(gpu->physicalDevice, &deviceInfo, nullptr, &gpu->device);
    if (r != VK_SUCCESS) return fail(error, vkError("vkCreateDevice", r));
    vkGetDeviceQueue(gpu->device, gpu->queueFamily, 0, &gpu->queue);
    gpu->cmdPushDescriptorSet = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
        vkGetDeviceProcAddr(gpu->device, "vkCmdPushDescriptorSetKHR"));
    if (!gpu->cmdPushDescriptorSet) return fail(error, "vkCmdPushDescriptorSetKHR is missing");

    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    poolInfo.queueFamilyIndex = gpu->queueFamily;
    r = vkCreateCommandPool(gpu->device, &poolInfo, nullptr, &gpu->transientPool);
    if (r != VK_SUCCESS) return fail(error, vkError("vkCreateCommandPool", r));
    return true;
}

void destroyGpu(Gpu* gpu) {
    if (gpu->device) {
        vkDeviceWaitIdle(gpu->device);
        if (gpu->transientPool) vkDestroyCommandPool(gpu->device, gpu->transientPool, nullptr);
        vkDestroyDevice(gpu->device, nullptr);
    }
    if (gpu->messenger) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(gpu->instance, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(gpu->instance, gpu->messenger, nullptr);
    }
    if (gpu->instance) vkDestroyInstance(gpu->instance, nullptr);
    gpu->device = VK_NULL_HANDLE;
    gpu->instance = VK_NULL_HANDLE;
    gpu->messenger = VK_NULL_HANDLE;
}

bool createImage(Gpu& gpu, uint32_t width, uint32_t height, uint32_t layers, VkFormat format,
                 VkImageUsageFlags usage, Image* image, std::string* error) {
    const bool depth = format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D16_UNORM;
    image->format = format;
    image->width = width;
    image->height = height;
    image->layers = layers;
    image->aspect = depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = 1;
    info.arrayLayers = layers;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    VkResult r = vkCreateImage(gpu.device, &info, nullptr, &image->image);
    if (r != VK_SUCCESS) return fail(error, vkError("vkCreateImage", r));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(gpu.device, image->image, &req);
    if (!allocateMemory(gpu, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                        "no device-local memory type", &image->memory, error))
        return false;
    vkBindImageMemory(gpu.device, image->image, image->memory, 0);
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = image->image;
    view.viewType = layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {image->aspect, 0, 1, 0, layers};
    r = vkCreateImageView(gpu.device, &view, nullptr, &image->view);
    if (r != VK_SUCCESS) return fail(error, vkError("vkCreateImageView", r));
    image->layerViews.assign(layers, VK_NULL_HANDLE);
    for (uint32_t k = 0; k < layers; ++k) {
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.subresourceRange = {image->aspect, 0, 1, k, 1};
        r = vkCreateImageView(gpu.device, &view, nullptr, &image->layerViews[k]);
        if (r != VK_SUCCESS) return fail(error, vkError("vkCreateImageView", r));
    }
    return true;
}

void destroyImage(Gpu& gpu, Image* image) {
    for (VkImageView v : image->layerViews)
        if (v) vkDestroyImageView(gpu.device, v, nullptr);
    if (image->view) vkDestroyImageView(gpu.device, image->view, nullptr);
    if (image->image) vkDestroyImage(gpu.device, image->image, nullptr);
    if (image->memory) vkFreeMemory(gpu.device, image->memory, nullptr);
    *image = Image{};
}

bool createBuffer(Gpu& gpu, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
                  Buffer* buffer, std::string* error) {
    buffer->size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    VkResult r = vkCreateBuffer(gpu.device, &info, nullptr, &buffer->buffer);
    if (r != VK_SUCCESS) return fail(error, vkError("vkCreateBuffer", r));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(gpu.device, buffer->buffer, &req);
    if (!allocateMemory(gpu, req,
                        hostVisible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                          VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                    : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                        "no suitable memory type", &buffer->memory, error))
        return false;
    vkBindBufferMemory(gpu.device, buffer->buffer, buffer->memory, 0);
    if (hostVisible) {
        r = vkMapMemory(gpu.device, buffer->memory, 0, VK_WHOLE_SIZE, 0, &buffer->mapped);
        if (r != VK_SUCCESS) return fail(error, vkError("vkMapMemory", r));
    }
    return true;
}

void destroyBuffer(Gpu& gpu, Buffer* buffer) {
    if (buffer->buffer) vkDestroyBuffer(gpu.device, buffer->buffer, nullptr);
    if (buffer->memory) vkFreeMemory(gpu.device, buffer->memory, nullptr);
    *buffer = Buffer{};
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, uint32_t layers,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                  VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess, VkImageLayout oldLayout,
                  VkImageLayout newLayout) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    b.oldLayout = oldLayout;
    b.newLayout = newLayout;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {aspect, 0, 1, 0, layers};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
}

void imageBarrier(VkCommandBuffer cmd, const Image& image, VkPipelineStageFlags2 srcStage,
                  VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess, VkImageLayout oldLayout, VkImageLayout newLayout) {
    imageBarrier(cmd, image.image, image.aspect, image.layers, srcStage, srcAccess, dstStage,
                 dstAccess, oldLayout, newLayout);
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
}

VkCommandBuffer beginOneTime(Gpu& gpu) {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = gpu.transientPool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    if (vkAllocateCommandBuffers(gpu.device, &alloc, &cmd) != VK_SUCCESS) return VK_NULL_HANDLE;
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkBeginCommandBuffer(cmd, &begin);
    return cmd;
}

bool endOneTime(Gpu& gpu, VkCommandBuffer cmd) {
    vkEndCommandBuffer(cmd);
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    const bool ok = vkQueueSubmit(gpu.queue, 1, &submit, VK_NULL_HANDLE) == VK_SUCCESS &&
                    vkQueueWaitIdle(gpu.queue) == VK_SUCCESS;
    vkFreeCommandBuffers(gpu.device, gpu.transientPool, 1, &cmd);
    return ok;
}

VkShaderModule createShader(Gpu& gpu, const uint32_t* code, size_t bytes) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = bytes;
    info.pCode = code;
    VkShaderModule module = VK_NULL_HANDLE;
    vkCreateShaderModule(gpu.device, &info, nullptr, &module);
    return module;
}

VkRenderingAttachmentInfo colorAttachment(VkImageView view, VkAttachmentLoadOp load) {
    return attachment(view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, load,
                      VK_ATTACHMENT_STORE_OP_STORE);
}

VkRenderingAttachmentInfo clearedDepth(VkImageView view) {
    VkRenderingAttachmentInfo a =
        attachment(view, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_CLEAR,
                   VK_ATTACHMENT_STORE_OP_STORE);
    a.clearValue.depthStencil = {1.0f, 0};
    return a;
}

VkRenderingAttachmentInfo readOnlyDepth(VkImageView view) {
    return attachment(view, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL, VK_ATTACHMENT_LOAD_OP_LOAD,
                      VK_ATTACHMENT_STORE_OP_NONE);
}

void beginRendering(VkCommandBuffer cmd, const VkRect2D& area, const VkViewport& viewport,
                    const VkRenderingAttachmentInfo* color,
                    const VkRenderingAttachmentInfo* depth) {
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = area;
    info.layerCount = 1;
    info.colorAttachmentCount = color ? 1 : 0;
    info.pColorAttachments = color;
    info.pDepthAttachment = depth;
    vkCmdBeginRendering(cmd, &info);
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &area);
}

VkWriteDescriptorSet imageWrite(uint32_t binding, const VkDescriptorImageInfo* image) {
    VkWriteDescriptorSet w = oneDescriptor(binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
    w.pImageInfo = image;
    return w;
}

VkWriteDescriptorSet bufferWrite(uint32_t binding, VkDescriptorType type,
                                 const VkDescriptorBufferInfo* buffer) {
    VkWriteDescriptorSet w = oneDescriptor(binding, type);
    w.pBufferInfo = buffer;
    return w;
}

VkSemaphore createSemaphore(Gpu& gpu) {
    VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore semaphore = VK_NULL_HANDLE;
    vkCreateSemaphore(gpu.device, &info, nullptr, &semaphore);
    return semaphore;
}

} // namespace engine
