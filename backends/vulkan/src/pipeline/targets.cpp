// The low-resolution pipeline's resources: the distance target, the MSAA accumulation and the
// history targets of one context (their pipelines are the Device's, resources.cpp).
#include <cstdio>
#include <initializer_list>

#include "debug_labels.h"
#include "recording.h"

namespace tyndall::vk::detail {
namespace {

uint32_t texelBytes(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R32_SFLOAT:
        return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
        return 8;
    default: // VK_FORMAT_R32G32B32A32_SFLOAT
        return 16;
    }
}

} // namespace

Status createTarget(View& v, uint32_t width, uint32_t height, VkFormat format,
                    VkSampleCountFlagBits samples, const char* name, Target* out,
                    VkImageUsageFlags extraUsage) {
    if (v.targetCount == kMaxViewTargets) {
        v.report(Severity::Error, "vulkan backend: more than %u targets in one context",
                 kMaxViewTargets);
        return Status::BackendError;
    }
    const Functions& vk = v.vk;
    VkImageCreateInfo image{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    image.imageType = VK_IMAGE_TYPE_2D;
    image.format = format;
    image.extent = {width, height, 1};
    image.mipLevels = 1;
    image.arrayLayers = 1;
    image.samples = samples;
    image.tiling = VK_IMAGE_TILING_OPTIMAL;
    // Multisampled targets are only rendered into and resolved; the rest are also sampled.
    image.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                  (samples == VK_SAMPLE_COUNT_1_BIT ? VkImageUsageFlags(VK_IMAGE_USAGE_SAMPLED_BIT) : 0u) |
                  extraUsage;
    image.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    // The device's limits for such an image, checked before it is created: a request beyond them
    // is invalid, not merely failing.
    VkImageFormatProperties limits{};
    VkResult r = vk.vkGetPhysicalDeviceImageFormatProperties(
        v.info.physicalDevice, format, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_OPTIMAL, image.usage, 0,
        &limits);
    const VkDeviceSize bytes = VkDeviceSize(width) * height * texelBytes(format) * samples;
    if (r != VK_SUCCESS || width > limits.maxExtent.width || height > limits.maxExtent.height ||
        !(limits.sampleCounts & samples) || bytes > limits.maxResourceSize) {
        v.report(Severity::Error,
                 "vulkan backend: the %s target (%u x %u, %llu bytes) exceeds what the device "
                 "allows for its format (maxExtent %u x %u, maxResourceSize %llu): make "
                 "ContextDesc.framebufferWidth / framebufferHeight smaller",
                 name, width, height, (unsigned long long)bytes, limits.maxExtent.width,
                 limits.maxExtent.height, (unsigned long long)limits.maxResourceSize);
        return r == VK_SUCCESS ? Status::OutOfMemory : Status::Unsupported;
    }
    r = vk.vkCreateImage(v.info.device, &image, v.info.allocator, &out->image);
    if (r != VK_SUCCESS) return v.fail("vkCreateImage", name, r);
    nameObject(v, VK_OBJECT_TYPE_IMAGE, handleBits(out->image), "%s", name);
    vk.vkGetImageMemoryRequirements(v.info.device, out->image, &out->requirements);
    out->format = format;
    out->width = width, out->height = height;
    out->name = name;
    v.targets[v.targetCount++] = out;
    return Status::Ok;
}

Status bindTargets(View& v) {
    const Functions& vk = v.vk;
    // Placed one after another at their alignments, in one memory type they all accept.
    VkMemoryRequirements all{0, 1, ~0u};
    VkDeviceSize offsets[kMaxViewTargets];
    for (uint32_t i = 0; i < v.targetCount; ++i) {
        const VkMemoryRequirements& r = v.targets[i]->requirements;
        const VkDeviceSize alignment = r.alignment ? r.alignment : 1;
        offsets[i] = (all.size + alignment - 1) / alignment * alignment;
        all.size = offsets[i] + r.size;
        all.alignment = all.alignment > alignment ? all.alignment : alignment;
        all.memoryTypeBits &= r.memoryTypeBits;
    }
    if (v.targetCount == 0) return Status::Ok;
    if (all.memoryTypeBits == 0) {
        v.report(Severity::Error, "vulkan backend: the context's targets share no memory type");
        return Status::Unsupported;
    }
    if (Status s = allocateMemory(v, all, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, &v.targetMemory);
        s != Status::Ok)
        return s;
    nameObject(v, VK_OBJECT_TYPE_DEVICE_MEMORY, handleBits(v.targetMemory), "targets memory");
    for (uint32_t i = 0; i < v.targetCount; ++i) {
        Target& t = *v.targets[i];
        VkResult r = vk.vkBindImageMemory(v.info.device, t.image, v.targetMemory, offsets[i]);
        if (r != VK_SUCCESS) return v.fail("vkBindImageMemory", t.name, r);
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = t.image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = t.format;
        view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        r = vk.vkCreateImageView(v.info.device, &view, v.info.allocator, &t.view);
        if (r != VK_SUCCESS) return v.fail("vkCreateImageView", t.name, r);
        nameObject(v, VK_OBJECT_TYPE_IMAGE_VIEW, handleBits(t.view), "%s view", t.name);
    }
    return Status::Ok;
}

// The memory is the context's (View::targetMemory), freed with it.
void destroyTarget(const Common& v, Target& t) {
    v.vk.vkDestroyImageView(v.info.device, t.view, v.info.allocator);
    v.vk.vkDestroyImage(v.info.device, t.image, v.info.allocator);
    t = Target{};
}

Status checkLowResolution(View& v, const BackendResourceDesc& desc) {
    uint32_t factor = 0;
    for (uint32_t f : {1u, 2u, 4u})
        if (desc.accumulationWidth == (desc.framebufferWidth + f - 1) / f &&
            desc.accumulationHeight == (desc.framebufferHeight + f - 1) / f)
            factor = factor ? factor : f;
    if (!factor) {
        v.report(Severity::Error,
                 "vulkan backend: accumulation size %u x %u is not the framebuffer's divided by "
                 "1, 2 or 4 (rounded up)",
                 desc.accumulationWidth, desc.accumulationHeight);
        return Status::InvalidArgument;
    }
    const VkSampleCountFlags supported = v.device->accumulationSampleCounts;
    const uint32_t n = desc.msaaSamples;
    if (n == 0 || (n & (n - 1)) != 0 || n > 64 || !(supported & n)) {
        char list[64] = "";
        size_t used = 0;
        for (uint32_t s = 1; s <= 64; s <<= 1)
            if (supported & s)
                used += size_t(std::snprintf(list + used, sizeof list - used, "%s%u",
                                             used ? ", " : "", s));
        v.report(Severity::Error,
                 "vulkan backend: msaaSamples = %u is not supported by this device for the "
                 "accumulation format (supported: %s)",
                 n, list);
        return Status::Unsupported;
    }
    const uint32_t k = desc.fillFallbackFactor;
    if ((k != 1 && k != 2 && k != 4) || (k > 1 && n != 1)) {
        v.report(Severity::Error,
                 "vulkan backend: fillFallbackFactor = %u must be 1, 2 or 4, and 1 with "
                 "msaaSamples = %u",
                 k, n);
        return Status::InvalidArgument;
    }
    v.low.fallbackFactor = k;
    v.low.factor = factor;
    v.low.width = desc.accumulationWidth;
    v.low.height = desc.accumulationHeight;
    v.low.samples = VkSampleCountFlagBits(n);
    v.low.temporal = desc.temporalHistory;
    return Status::Ok;
}

Status createLowResolution(View& v) {
    LowResolution& low = v.low;
    const VkSampleCountFlagBits one = VK_SAMPLE_COUNT_1_BIT;
    // The accumulation passes' scene distance, at accumulation resolution (the composite
    // un-projects its own pixels' depth, so no framebuffer-sized copy is kept).
    if (Status s = createTarget(v, low.width, low.height, kDistanceFormat, one,
                                "accumulation distance", &low.accumulationDistance);
        s != Status::Ok)
        return s;
    if (low.samples != one)
        if (Status s = createTarget(v, low.width, low.height, kAccumulationFormat, low.samples,
                                    "multisampled accumulation", &low.multisampled);
            s != Status::Ok)
            return s;
    if (low.fallbackFactor > 1) {
        const uint32_t k = low.fallbackFactor;
        if (Status s = createTarget(v, (low.width + k - 1) / k, (low.height + k - 1) / k,
                                    kAccumulationFormat, one, "fill fallback", &low.fillFallback);
            s != Status::Ok)
            return s;
        if (Status s = createTarget(v, (low.width + k - 1) / k, (low.height + k - 1) / k,
                                    kDistanceFormat, one, "fill fallback distance",
                                    &low.fillFallbackDistance);
            s != Status::Ok)
            return s;
    }
    if (low.temporal)
        for (uint32_t i = 0; i < 2; ++i)
            if (Status s = createTarget(v, low.width, low.height, kAccumulationFormat, one,
                                        i == 0 ? "temporal history 0" : "temporal history 1",
                                        &low.history[i]);
                s != Status::Ok)
                return s;
    return Status::Ok;
}

void finishLowResolution(View& v) {
    LowResolution& low = v.low;
    const Target& accumulationDistance = low.accumulationDistance;
    low.accumulationDistanceTexture = {accumulationDistance.image, accumulationDistance.view,
                                       kDistanceFormat, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                       low.width, low.height};
}

void destroyLowResolution(View& v) {
    LowResolution& low = v.low;
    for (Target* t : {&low.accumulationDistance, &low.multisampled, &low.history[0],
                      &low.history[1], &low.fillFallback, &low.fillFallbackDistance})
        destroyTarget(v, *t);
    low = LowResolution{};
}

VkImage accumulationRenderImage(const View& v) {
    return v.low.multisampled.image ? v.low.multisampled.image : v.accumulation;
}

VkImageView accumulationRenderView(const View& v) {
    return v.low.multisampled.view ? v.low.multisampled.view : v.accumulationView;
}

void accumulationViewport(const View& v, const GpuViewConstants& view, VkViewport* viewport,
                          VkRect2D* scissor) {
    const float inv = 1.0f / float(v.low.factor);
    *viewport = {view.viewport[0] * inv - view.accumulation[2],
                 view.viewport[1] * inv - view.accumulation[3],
                 view.viewport[2] * inv,
                 view.viewport[3] * inv,
                 0.0f,
                 1.0f};
    *scissor = accumulationBlocks(v, viewportRect(v, view));
}

} // namespace tyndall::vk::detail
