// Small recording helpers shared by every pass of the backend (passes.cpp, pipeline/, lights/,
// volume/).
#pragma once

#include "../backend_state.h"
#include "../barriers.h"
#include "../volume/light_volume.h"

namespace tyndall::vk::detail {

// Push descriptors of the bindings in constants.glsl, collected then pushed in one call (every
// pass of the backend builds its set with this).
struct Descriptors {
    VkWriteDescriptorSet writes[13]; // at most one per binding
    VkDescriptorBufferInfo buffers[4];
    VkDescriptorImageInfo images[8];
    uint32_t count = 0, bufferCount = 0, imageCount = 0;

    void buffer(VkBuffer buffer, uint32_t binding, VkDescriptorType type, VkDeviceSize offset,
                VkDeviceSize size) {
        buffers[bufferCount] = {buffer, offset, size};
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstBinding = binding;
        w.descriptorCount = 1;
        w.descriptorType = type;
        w.pBufferInfo = &buffers[bufferCount++];
        writes[count++] = w;
    }
    // The constant blocks of this frame's ring slot (the light's: the current pass's light).
    void constants(const View& v, uint32_t binding, VkDeviceSize offset, VkDeviceSize size) {
        buffer(v.constants.buffer, binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, offset, size);
    }
    void view(const View& v) {
        constants(v, 0, v.constants.viewOffset(), sizeof(GpuViewConstants));
    }
    void light(const View& v) {
        constants(v, 1, v.constants.lightOffset(v.constants.currentLight),
                  sizeof(GpuLightConstants));
    }
    void composite(const View& v) {
        constants(v, 2, v.constants.compositeOffset(), sizeof(GpuCompositeConstants));
    }
    // A sampled texture (its binding's immutable sampler), or another image descriptor type.
    void image(uint32_t binding, VkImageView view, VkImageLayout layout,
               VkDescriptorType type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER) {
        images[imageCount] = {VK_NULL_HANDLE, view, layout};
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstBinding = binding;
        w.descriptorCount = 1;
        w.descriptorType = type;
        w.pImageInfo = &images[imageCount++];
        writes[count++] = w;
    }
    void shaderRead(uint32_t binding, VkImageView view) {
        image(binding, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    }
    // A storage image, written by a compute pass in GENERAL.
    void storageImage(uint32_t binding, VkImageView view) {
        image(binding, view, VK_IMAGE_LAYOUT_GENERAL, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
    }
    void push(const View& v, VkCommandBuffer cmd,
              VkPipelineBindPoint bindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS) const {
        v.vk.vkCmdPushDescriptorSetKHR(cmd, bindPoint, v.pipelines.layout, 0, count, writes);
    }
};

// Binding numbers (constants.glsl).
constexpr uint32_t kBindingSceneDepth = 3;
constexpr uint32_t kBindingShadowMap = 4;
constexpr uint32_t kBindingAccumulation = 5;
constexpr uint32_t kBindingAccumulationDistance = 6;
constexpr uint32_t kBindingHistory = 7;
constexpr uint32_t kBindingVolumeTiles = 8;
constexpr uint32_t kBindingLightFactor = 9;
constexpr uint32_t kBindingPointTable = 10;      // sampled, the linear sampler
constexpr uint32_t kBindingLightIntegral = 11;   // a local light's integral (lights/local.h)
constexpr uint32_t kBindingPointTableStore = 12; // storage image, its compute pass (and the falloff table's)
constexpr uint32_t kBindingFalloffTable = 13;    // sampled, the linear sampler
constexpr uint32_t kBindingFillFallback = 14;    // volume/light_volume.h
constexpr uint32_t kBindingFillFallbackDistance = 15;

constexpr VkPipelineStageFlags2 kColorOutput = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkAccessFlags2 kColorReadWrite =
    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;

// A Tyndall target rewritten this frame: its previous contents are discarded once earlier
// fragment-shader reads of it are done.
inline VkImageMemoryBarrier2 discardToAttachment(VkImage image) {
    return imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                        0, VK_IMAGE_LAYOUT_UNDEFINED, kColorOutput, kColorReadWrite,
                        VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
}
// Attachment writes made readable by later fragment shaders.
inline VkImageMemoryBarrier2 attachmentToShaderRead(VkImage image) {
    return imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, kColorOutput,
                        VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                        VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                        VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

// One full-screen triangle (fullscreen.vert) into the `count` attachments `views` (<= 2) over
// `area`, with `pipeline`, loading them with `load`. With a `fallback` pipeline (the composite of
// a context with a fill fallback), two indirect draws instead, the one of them the frame's gate
// passes left an instance (volume/light_volume.h, kCompositeDraw and kFallbackCompositeDraw).
inline void drawFullscreen(const View& v, VkCommandBuffer cmd, const VkImageView* views,
                           uint32_t count, VkImageLayout layout, VkAttachmentLoadOp load,
                           const VkRect2D& area, VkPipeline pipeline,
                           const Descriptors& descriptors, VkPipeline fallback = VK_NULL_HANDLE) {
    if (area.extent.width == 0 || area.extent.height == 0) return; // a view outside the target
    VkRenderingAttachmentInfo attachments[2];
    for (uint32_t i = 0; i < count && i < 2; ++i) {
        attachments[i] = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        attachments[i].imageView = views[i];
        attachments[i].imageLayout = layout;
        attachments[i].loadOp = load;
        attachments[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    }
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = area;
    info.layerCount = 1;
    info.colorAttachmentCount = count < 2 ? count : 2;
    info.pColorAttachments = attachments;
    v.vk.vkCmdBeginRendering(cmd, &info);
    v.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    descriptors.push(v, cmd);
    const VkViewport viewport{float(area.offset.x),      float(area.offset.y),
                              float(area.extent.width), float(area.extent.height),
                              0.0f,                     1.0f};
    v.vk.vkCmdSetViewport(cmd, 0, 1, &viewport);
    v.vk.vkCmdSetScissor(cmd, 0, 1, &area);
    if (fallback) {
        const VkDeviceSize stride = sizeof(VkDrawIndirectCommand);
        v.vk.vkCmdDrawIndirect(cmd, v.volumeTiles, kCompositeDraw * stride, 1, uint32_t(stride));
        v.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, fallback);
        v.vk.vkCmdDrawIndirect(cmd, v.volumeTiles, kFallbackCompositeDraw * stride, 1,
                               uint32_t(stride));
    } else {
        v.vk.vkCmdDraw(cmd, 3, 1, 0, 0);
    }
    v.vk.vkCmdEndRendering(cmd);
}

// The same into one attachment: every pixel of `area` is written (no blending) or blended onto
// the engine's target, and LOAD keeps what lies outside the area and what the blend reads.
inline void drawFullscreen(const View& v, VkCommandBuffer cmd, VkImageView view,
                           VkImageLayout layout, const VkRect2D& area, VkPipeline pipeline,
                           const Descriptors& descriptors, VkPipeline fallback = VK_NULL_HANDLE) {
    drawFullscreen(v, cmd, &view, 1, layout, VK_ATTACHMENT_LOAD_OP_LOAD, area, pipeline,
                   descriptors, fallback);
}

// The viewer's viewport, clamped to the context's maximum size (the accumulation has its size).
inline VkRect2D viewportRect(const View& v, const GpuViewConstants& view) {
    const auto clampTo = [](float x, uint32_t hi) {
        return x <= 0.0f ? 0u : x >= float(hi) ? hi : uint32_t(x);
    };
    VkRect2D r;
    r.offset.x = int32_t(clampTo(view.viewport[0], v.framebufferWidth));
    r.offset.y = int32_t(clampTo(view.viewport[1], v.framebufferHeight));
    r.extent.width = clampTo(view.viewport[2], v.framebufferWidth - uint32_t(r.offset.x));
    r.extent.height = clampTo(view.viewport[3], v.framebufferHeight - uint32_t(r.offset.y));
    return r;
}

// The accumulation pixels whose f x f blocks meet the framebuffer rectangle `rect`.
inline VkRect2D accumulationBlocks(const View& v, const VkRect2D& rect) {
    const uint32_t f = v.low.factor;
    const uint32_t x0 = uint32_t(rect.offset.x) / f, y0 = uint32_t(rect.offset.y) / f;
    uint32_t x1 = (uint32_t(rect.offset.x) + rect.extent.width + f - 1) / f;
    uint32_t y1 = (uint32_t(rect.offset.y) + rect.extent.height + f - 1) / f;
    x1 = x1 < v.low.width ? x1 : v.low.width;
    y1 = y1 < v.low.height ? y1 : v.low.height;
    VkRect2D r;
    r.offset = {int32_t(x0), int32_t(y0)};
    r.extent = {x1 > x0 ? x1 - x0 : 0, y1 > y0 ? y1 - y0 : 0};
    return r;
}

} // namespace tyndall::vk::detail
