// The low-resolution pipeline's resources: the distance targets, the MSAA accumulation, the
// history targets and the pipelines of the depth copy, the distance downsample and the temporal
// filter.
#include <string>

#include "distance_downsample_frag.h"
#include "recording.h"
#include "scene_distance_copy_frag.h"
#include "temporal_filter_frag.h"

namespace tyndall::vk::detail {
Status createTarget(Backend& b, uint32_t width, uint32_t height, VkFormat format,
                    VkSampleCountFlagBits samples, const char* name, Target* out) {
    const Functions& vk = b.vk;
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
                  (samples == VK_SAMPLE_COUNT_1_BIT ? VkImageUsageFlags(VK_IMAGE_USAGE_SAMPLED_BIT) : 0u);
    image.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkResult r = vk.vkCreateImage(b.info.device, &image, b.info.allocator, &out->image);
    if (r != VK_SUCCESS) return b.fail((std::string("vkCreateImage (") + name + ")").c_str(), r);
    VkMemoryRequirements req;
    vk.vkGetImageMemoryRequirements(b.info.device, out->image, &req);
    if (Status s = allocateDeviceMemory(b, req, &out->memory); s != Status::Ok) return s;
    r = vk.vkBindImageMemory(b.info.device, out->image, out->memory, 0);
    if (r != VK_SUCCESS) return b.fail("vkBindImageMemory (low-resolution target)", r);
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = out->image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    r = vk.vkCreateImageView(b.info.device, &view, b.info.allocator, &out->view);
    if (r != VK_SUCCESS) return b.fail("vkCreateImageView (low-resolution target)", r);
    out->width = width, out->height = height;
    return Status::Ok;
}

void destroyTarget(Backend& b, Target& t) {
    b.vk.vkDestroyImageView(b.info.device, t.view, b.info.allocator);
    b.vk.vkDestroyImage(b.info.device, t.image, b.info.allocator);
    b.vk.vkFreeMemory(b.info.device, t.memory, b.info.allocator);
    t = Target{};
}

namespace {

// The sample counts the device renders R32G32B32A32_SFLOAT colour attachments with.
VkSampleCountFlags supportedSamples(const Backend& b) {
    VkImageFormatProperties properties{};
    const VkResult r = b.vk.vkGetPhysicalDeviceImageFormatProperties(
        b.info.physicalDevice, kAccumulationFormat, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_OPTIMAL,
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0, &properties);
    if (r != VK_SUCCESS) return VK_SAMPLE_COUNT_1_BIT;
    VkPhysicalDeviceProperties device;
    b.vk.vkGetPhysicalDeviceProperties(b.info.physicalDevice, &device);
    return properties.sampleCounts & device.limits.framebufferColorSampleCounts;
}

} // namespace

Status checkLowResolution(Backend& b, const BackendResourceDesc& desc) {
    uint32_t factor = 0;
    for (uint32_t f : {1u, 2u, 4u})
        if (desc.accumulationWidth == (desc.framebufferWidth + f - 1) / f &&
            desc.accumulationHeight == (desc.framebufferHeight + f - 1) / f)
            factor = factor ? factor : f;
    if (!factor) {
        b.report(Severity::Error, "vulkan backend: accumulation size " +
                                      std::to_string(desc.accumulationWidth) + " x " +
                                      std::to_string(desc.accumulationHeight) +
                                      " is not the framebuffer's divided by 1, 2 or 4 (rounded up)");
        return Status::InvalidArgument;
    }
    const VkSampleCountFlags supported = supportedSamples(b);
    const uint32_t n = desc.msaaSamples;
    if (n == 0 || (n & (n - 1)) != 0 || n > 64 || !(supported & n)) {
        std::string list;
        for (uint32_t s = 1; s <= 64; s <<= 1)
            if (supported & s) list += (list.empty() ? "" : ", ") + std::to_string(s);
        b.report(Severity::Error, "vulkan backend: msaaSamples = " + std::to_string(n) +
                                      " is not supported by this device for the accumulation "
                                      "format (supported: " + list + ")");
        return Status::Unsupported;
    }
    b.low.factor = factor;
    b.low.width = desc.accumulationWidth;
    b.low.height = desc.accumulationHeight;
    b.low.samples = VkSampleCountFlagBits(n);
    b.low.temporal = desc.temporalHistory;
    return Status::Ok;
}

Status createLowResolution(Backend& b) {
    LowResolution& low = b.low;
    const VkSampleCountFlagBits one = VK_SAMPLE_COUNT_1_BIT;
    // The accumulation passes' scene distance, at accumulation resolution (the composite
    // un-projects its own pixels' depth, so no framebuffer-sized copy is kept).
    if (Status s = createTarget(b, low.width, low.height, kDistanceFormat, one,
                                "accumulation distance", &low.accumulationDistance);
        s != Status::Ok)
        return s;
    const Target& accumulationDistance = low.accumulationDistance;
    low.accumulationDistanceTexture = {accumulationDistance.image, accumulationDistance.view,
                                       kDistanceFormat, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                       low.width, low.height};
    if (low.samples != one)
        if (Status s = createTarget(b, low.width, low.height, kAccumulationFormat, low.samples,
                                    "multisampled accumulation", &low.multisampled);
            s != Status::Ok)
            return s;
    if (low.temporal)
        for (Target& h : low.history)
            if (Status s = createTarget(b, low.width, low.height, kAccumulationFormat, one,
                                        "temporal history", &h);
                s != Status::Ok)
                return s;

    // The depth copy: the plain copy at factor 1, the block's nearest texel otherwise.
    const bool blocks = low.factor > 1;
    if (Status s = createShaderModule(
            b, blocks ? distance_downsample_frag : scene_distance_copy_frag,
            blocks ? sizeof distance_downsample_frag : sizeof scene_distance_copy_frag,
            &low.depthCopyFrag);
        s != Status::Ok)
        return s;
    const VkPrimitiveTopology list = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    if (Status s = createPipeline(b, {b.fullscreenVert, low.depthCopyFrag,
                                      kDistanceFormat, Blend::None, false, list},
                                  &low.depthCopyPipeline);
        s != Status::Ok)
        return s;
    if (low.temporal)
        if (Status s = createShaderModule(b, temporal_filter_frag, sizeof temporal_filter_frag,
                                          &low.temporalFrag);
            s != Status::Ok)
            return s;
    if (low.temporal)
        if (Status s = createPipeline(b, {b.fullscreenVert, low.temporalFrag, kAccumulationFormat,
                                          Blend::None, false, list},
                                      &low.temporalPipeline);
            s != Status::Ok)
            return s;
    return Status::Ok;
}

void destroyLowResolution(Backend& b) {
    LowResolution& low = b.low;
    for (VkPipeline p : {low.depthCopyPipeline, low.temporalPipeline})
        b.vk.vkDestroyPipeline(b.info.device, p, b.info.allocator);
    for (VkShaderModule m : {low.depthCopyFrag, low.temporalFrag})
        b.vk.vkDestroyShaderModule(b.info.device, m, b.info.allocator);
    for (Target* t : {&low.accumulationDistance, &low.multisampled,
                      &low.history[0], &low.history[1]})
        destroyTarget(b, *t);
    low = LowResolution{};
}

VkImage accumulationRenderImage(const Backend& b) {
    return b.low.multisampled.image ? b.low.multisampled.image : b.accumulation;
}

VkImageView accumulationRenderView(const Backend& b) {
    return b.low.multisampled.view ? b.low.multisampled.view : b.accumulationView;
}

void accumulationViewport(const Backend& b, const GpuViewConstants& view, VkViewport* viewport,
                          VkRect2D* scissor) {
    const float inv = 1.0f / float(b.low.factor);
    *viewport = {view.viewport[0] * inv - view.accumulation[2],
                 view.viewport[1] * inv - view.accumulation[3],
                 view.viewport[2] * inv,
                 view.viewport[3] * inv,
                 0.0f,
                 1.0f};
    // The framebuffer rectangle the view covers, clamped as viewportRect (passes.cpp) clamps it.
    const auto clampTo = [](float v, uint32_t hi) {
        return v <= 0.0f ? 0u : v >= float(hi) ? hi : uint32_t(v);
    };
    VkRect2D rect;
    rect.offset.x = int32_t(clampTo(view.viewport[0], b.framebufferWidth));
    rect.offset.y = int32_t(clampTo(view.viewport[1], b.framebufferHeight));
    rect.extent.width = clampTo(view.viewport[2], b.framebufferWidth - uint32_t(rect.offset.x));
    rect.extent.height = clampTo(view.viewport[3], b.framebufferHeight - uint32_t(rect.offset.y));
    *scissor = accumulationBlocks(b, rect);
}

} // namespace tyndall::vk::detail
