// createBackend: adopts the engine's objects, loads the commands, checks the requirements listed
// in backend_vulkan.h, and hands out the function table.
#include "tyndall/vulkan/backend_vulkan.h"

#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "backend_state.h"

namespace tyndall::vk {
namespace {

using detail::Device;

// createBackend's failures: printf style, formatted on the stack.
struct Reporter {
    const InitInfo& info;
    Status operator()(Status status, const char* format, ...) const TYNDALL_PRINTF(3, 4) {
        if (info.messageCallback) {
            char text[detail::kMessageChars];
            int length = std::snprintf(text, sizeof text, "tyndall::vk::createBackend: ");
            va_list arguments;
            va_start(arguments, format);
            std::vsnprintf(text + length, sizeof text - size_t(length), format, arguments);
            va_end(arguments);
            info.messageCallback(Severity::Error, text, info.messageUserData);
        }
        return status;
    }
};

// The features the engine enabled (when it told us) or the device supports.
struct Features {
    bool dynamicRendering = false, synchronization2 = false, dualSrcBlend = false,
         depthClamp = false;
};

Features enabledFeatures(const VkPhysicalDeviceFeatures2& chain) {
    Features f;
    f.dualSrcBlend = chain.features.dualSrcBlend == VK_TRUE;
    f.depthClamp = chain.features.depthClamp == VK_TRUE;
    for (auto* s = static_cast<const VkBaseInStructure*>(chain.pNext); s; s = s->pNext) {
        if (s->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES) {
            auto* v13 = reinterpret_cast<const VkPhysicalDeviceVulkan13Features*>(s);
            f.dynamicRendering |= v13->dynamicRendering == VK_TRUE;
            f.synchronization2 |= v13->synchronization2 == VK_TRUE;
        } else if (s->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES) {
            auto* dr = reinterpret_cast<const VkPhysicalDeviceDynamicRenderingFeatures*>(s);
            f.dynamicRendering |= dr->dynamicRendering == VK_TRUE;
        } else if (s->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SYNCHRONIZATION_2_FEATURES) {
            auto* s2 = reinterpret_cast<const VkPhysicalDeviceSynchronization2Features*>(s);
            f.synchronization2 |= s2->synchronization2 == VK_TRUE;
        }
    }
    return f;
}

Status checkDevice(const InitInfo& info, Device& b, const Reporter& fail) {
    const detail::Functions& vk = b.vk;
    VkPhysicalDeviceProperties properties;
    vk.vkGetPhysicalDeviceProperties(info.physicalDevice, &properties);
    if (properties.apiVersion < VK_API_VERSION_1_3)
        return fail(Status::Unsupported,
                    "the physical device '%s' supports Vulkan %u.%u; Tyndall needs Vulkan 1.3",
                    properties.deviceName, VK_API_VERSION_MAJOR(properties.apiVersion),
                    VK_API_VERSION_MINOR(properties.apiVersion));

    Features features;
    const char* featureSource = "enabled on the device (InitInfo::enabledFeatures)";
    if (info.enabledFeatures) {
        features = enabledFeatures(*info.enabledFeatures);
    } else {
        VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
        VkPhysicalDeviceFeatures2 supported{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v13};
        vk.vkGetPhysicalDeviceFeatures2(info.physicalDevice, &supported);
        features = enabledFeatures(supported);
        featureSource = "supported by the physical device";
    }
    const struct {
        bool present;
        const char* name;
    } required[] = {{features.dynamicRendering, "dynamicRendering (Vulkan 1.3)"},
                    {features.synchronization2, "synchronization2 (Vulkan 1.3)"},
                    {features.dualSrcBlend, "dualSrcBlend (the composite's blend)"},
                    {features.depthClamp, "depthClamp (light-volume faces before the near plane)"}};
    for (const auto& r : required)
        if (!r.present)
            return fail(Status::Unsupported, "the device feature %s is required but not %s",
                        r.name, featureSource);

    // Host arrays through the engine's callbacks, for this call only.
    detail::HostMemory scratch = b.host;
    scratch.scope = VK_SYSTEM_ALLOCATION_SCOPE_COMMAND;
    uint32_t count = 0;
    vk.vkEnumerateDeviceExtensionProperties(info.physicalDevice, nullptr, &count, nullptr);
    VkExtensionProperties* extensions = scratch.array<VkExtensionProperties>(count);
    if (!extensions) return fail(Status::OutOfMemory, "host allocation failed");
    vk.vkEnumerateDeviceExtensionProperties(info.physicalDevice, nullptr, &count, extensions);
    bool pushDescriptor = false;
    for (uint32_t i = 0; i < count; ++i)
        pushDescriptor |=
            std::strcmp(extensions[i].extensionName, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME) == 0;
    scratch.free(extensions);
    if (!pushDescriptor)
        return fail(Status::Unsupported,
                    "the device extension " VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME
                    " is required but not supported by the physical device");

    VkFormatProperties format;
    vk.vkGetPhysicalDeviceFormatProperties(info.physicalDevice, detail::kAccumulationFormat,
                                           &format);
    const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT |
                                        VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT |
                                        VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
    if ((format.optimalTilingFeatures & needed) != needed)
        return fail(Status::Unsupported,
                    "VK_FORMAT_R32G32B32A32_SFLOAT must support blended colour attachments and "
                    "sampling (the accumulation target)");

    count = 0;
    vk.vkGetPhysicalDeviceQueueFamilyProperties(info.physicalDevice, &count, nullptr);
    if (info.queueFamily >= count)
        return fail(Status::InvalidArgument,
                    "InitInfo::queueFamily = %u, the device has %u queue families",
                    info.queueFamily, count);
    VkQueueFamilyProperties* families = scratch.array<VkQueueFamilyProperties>(count);
    if (!families) return fail(Status::OutOfMemory, "host allocation failed");
    vk.vkGetPhysicalDeviceQueueFamilyProperties(info.physicalDevice, &count, families);
    const VkQueueFamilyProperties family = families[info.queueFamily];
    scratch.free(families);
    if (!(family.queueFlags & VK_QUEUE_GRAPHICS_BIT))
        return fail(Status::InvalidArgument, "InitInfo::queueFamily must be a graphics family");
    const uint32_t bits = family.timestampValidBits;
    b.timestampsSupported = bits > 0 && properties.limits.timestampPeriod > 0.0f;
    b.timestampMask = bits >= 64 ? ~uint64_t(0) : (uint64_t(1) << bits) - 1;
    b.timestampPeriodNs = double(properties.limits.timestampPeriod);
    vk.vkGetPhysicalDeviceMemoryProperties(info.physicalDevice, &b.memoryProperties);
    b.maxImageDimension2D = properties.limits.maxImageDimension2D;
    b.deviceType = properties.deviceType;
    VkPhysicalDeviceVulkan11Properties v11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES};
    VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &v11};
    vk.vkGetPhysicalDeviceProperties2(info.physicalDevice, &properties2);
    b.maxMemoryAllocationSize = v11.maxMemoryAllocationSize;

    // The sample counts the device renders the accumulation format with.
    VkImageFormatProperties accumulation{};
    b.accumulationSampleCounts = VK_SAMPLE_COUNT_1_BIT;
    if (vk.vkGetPhysicalDeviceImageFormatProperties(
            info.physicalDevice, detail::kAccumulationFormat, VK_IMAGE_TYPE_2D,
            VK_IMAGE_TILING_OPTIMAL, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0,
            &accumulation) == VK_SUCCESS)
        b.accumulationSampleCounts =
            accumulation.sampleCounts & properties.limits.framebufferColorSampleCounts;

    // The scene-target formats: each composited onto with a blend.
    if (info.sceneTargetFormatCount < 1 || info.sceneTargetFormatCount > kMaxSceneTargetFormats ||
        !info.sceneTargetFormats)
        return fail(Status::InvalidArgument,
                    "InitInfo::sceneTargetFormats must list 1 to %u formats (the scene targets "
                    "applyLighting composites onto); count = %u",
                    kMaxSceneTargetFormats, info.sceneTargetFormatCount);
    for (uint32_t i = 0; i < info.sceneTargetFormatCount; ++i) {
        const VkFormat f = info.sceneTargetFormats[i];
        VkFormatProperties target;
        vk.vkGetPhysicalDeviceFormatProperties(info.physicalDevice, f, &target);
        if (!(target.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT))
            return fail(Status::Unsupported,
                        "InitInfo::sceneTargetFormats[%u] (VkFormat %d) does not support blended "
                        "colour attachments",
                        i, int(f));
        b.sceneTargetFormats[i] = f;
    }
    b.sceneTargetFormatCount = info.sceneTargetFormatCount;
    return Status::Ok;
}

} // namespace

Status createBackend(const InitInfo& info, BackendInterface* out) {
    if (!out) return Status::InvalidArgument;
    *out = BackendInterface{};
    const Reporter fail{info};
    if (!info.instance) return fail(Status::InvalidArgument, "InitInfo::instance must not be null");
    if (!info.physicalDevice)
        return fail(Status::InvalidArgument, "InitInfo::physicalDevice must not be null");
    if (!info.device) return fail(Status::InvalidArgument, "InitInfo::device must not be null");
    if (!info.queue) return fail(Status::InvalidArgument, "InitInfo::queue must not be null");
    if (info.framesInFlight < 1 || info.framesInFlight > detail::kMaxFramesInFlight)
        return fail(Status::InvalidArgument, "InitInfo::framesInFlight = %u, must lie in [1, %u]",
                    info.framesInFlight, detail::kMaxFramesInFlight);

    // The backend's own state through the engine's Vulkan allocation callbacks.
    detail::HostMemory host;
    host.vulkan = info.allocator;
    Device* b = host.create<Device>();
    if (!b) return fail(Status::OutOfMemory, "host allocation failed");
    b->host = host;
    b->info = info;
    b->info.enabledFeatures = nullptr; // read during this call only
    b->info.sceneTargetFormats = nullptr;
    b->messageCallback = info.messageCallback;
    b->messageUserData = info.messageUserData;
    const PFN_vkGetInstanceProcAddr gipa =
        info.getInstanceProcAddr ? info.getInstanceProcAddr : vkGetInstanceProcAddr;
    Status status = Status::Ok;
    if (const char* missing = detail::loadInstanceFunctions(gipa, info.instance, &b->vk))
        status = fail(Status::Unsupported, "the instance command %s could not be loaded", missing);
    if (status == Status::Ok && info.debugUtils)
        if (const char* missing = detail::loadDebugUtilsFunctions(gipa, info.instance, &b->vk))
            status = fail(Status::Unsupported,
                          "InitInfo::debugUtils is set but the instance command %s could not be "
                          "loaded: create the instance with " VK_EXT_DEBUG_UTILS_EXTENSION_NAME,
                          missing);
    if (status == Status::Ok) status = checkDevice(info, *b, fail);
    if (status == Status::Ok)
        if (const char* missing = detail::loadDeviceFunctions(info.device, &b->vk))
            status = fail(Status::Unsupported,
                          "the device command %s could not be loaded: create the instance with "
                          "apiVersion >= 1.3 and enable " VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME
                          " on the device",
                          missing);
    if (status != Status::Ok) {
        host.destroy(b);
        return status;
    }
    status = detail::createDeviceObjects(*b);
    if (status != Status::Ok) {
        detail::destroyDeviceObjects(*b); // ignores what was not created
        host.destroy(b);
        return status;
    }

    out->version = kBackendInterfaceVersion;
    out->name = "vulkan";
    out->userData = b;
    out->createResources = detail::createResources;
    out->destroyResources = detail::destroyResources;
    out->recordPass = detail::recordPass;
    out->readTimings = detail::readTimings;
    out->abandonFrame = detail::abandonFrame;
    out->getOutputs = detail::getOutputs;
    // A CPU implementation (lavapipe) filters a bilinear look-up in software: measured there, a
    // lamp whose point table makes 6 look-ups per fragment renders in the time of its numerical
    // rule's 5 nodes (docs/accuracy.md, "Solver costs"). A GPU filters in its texture units while
    // a node is ~40 arithmetic instructions (HG phase, three exponentials, the falloff): 4 is an
    // estimate from that count, not a measurement.
    out->numericalNodeCost = b->deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU ? 1.2f : 4.0f;
    return Status::Ok;
}

void destroyBackend(BackendInterface* backend) {
    if (!backend) return;
    if (auto* b = static_cast<Device*>(backend->userData)) {
        // Contexts must be destroyed first (their resources use the shared pipelines).
        if (b->viewCount != 0)
            b->report(Severity::Error,
                      "tyndall::vk::destroyBackend: %u context(s) still use this backend; "
                      "destroy them first (their resources are leaked)",
                      b->viewCount);
        detail::destroyDeviceObjects(*b);
        const detail::HostMemory host = b->host;
        host.destroy(b);
    }
    *backend = BackendInterface{};
}

} // namespace tyndall::vk
