// Composite: the one full-screen pass at framebuffer resolution (composite.frag): upsampling of
// the accumulation (or of the temporal filter's output), transmittance and fog from the pixel's
// own distance (from the engine's depth), dual-source blend onto the engine's target. With
// separate outputs, WriteOutputs draws the same factors (composite_outputs.frag) into the
// context's two output textures.
#include "recording.h"

namespace tyndall::vk::detail {
namespace {

// What both passes read: the accumulation (this frame's filtered history when the temporal filter
// ran), its distance and the engine's depth.
Descriptors compositeInputs(const View& v, const Texture& sceneDepth) {
    const LowResolution& low = v.low;
    Descriptors d;
    d.view(v);
    d.composite(v);
    d.image(kBindingSceneDepth, sceneDepth.view, sceneDepth.layout);
    d.shaderRead(kBindingAccumulation,
                 low.filtered ? low.history[low.current].view : v.accumulationView);
    d.shaderRead(kBindingAccumulationDistance, low.accumulationDistanceTexture.view);
    // The fill fallback (volume/light_volume.h), read by the composite that adds it back; without
    // one the distance stands in for the binding no pipeline reads.
    const bool fallback = low.fillFallback.image != VK_NULL_HANDLE;
    d.shaderRead(kBindingFillFallback,
                 fallback ? low.fillFallback.view : low.accumulationDistanceTexture.view);
    d.shaderRead(kBindingFillFallbackDistance, fallback ? low.fillFallbackDistance.view
                                                        : low.accumulationDistanceTexture.view);
    return d;
}

constexpr VkPipelineStageFlags2 kEngineReads =
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;

} // namespace

void recordComposite(View& v, VkCommandBuffer cmd, const PassDesc&, CompositeDraw draw,
                     const Texture& target, const Texture& sceneDepth,
                     const VkRect2D& viewportRect) {
    drawFullscreen(v, cmd, target.view, target.layout, viewportRect, draw.pipeline,
                   compositeInputs(v, sceneDepth), draw.fallback);
    v.low.filtered = false;
}

Status createOutputs(View& v) {
    // Sampled by the engine; TRANSFER_SRC so that it may also copy them (a capture, a readback).
    const VkImageUsageFlags copyable = VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    if (Status s = createTarget(v, v.framebufferWidth, v.framebufferHeight, kOutputFormat,
                                VK_SAMPLE_COUNT_1_BIT, "in-scattering output", &v.inScatter,
                                copyable);
        s != Status::Ok)
        return s;
    if (Status s = createTarget(v, v.framebufferWidth, v.framebufferHeight, kOutputFormat,
                                VK_SAMPLE_COUNT_1_BIT, "transmittance output", &v.transmittance,
                                copyable);
        s != Status::Ok)
        return s;
    return Status::Ok;
}

void finishOutputs(View& v) {
    // The layout they are in for the engine (from the first applyLighting on).
    const auto texture = [](const Target& t) {
        return Texture{t.image, t.view, kOutputFormat, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       t.width, t.height};
    };
    v.inScatterTexture = texture(v.inScatter);
    v.transmittanceTexture = texture(v.transmittance);
}

void destroyOutputs(View& v) {
    destroyTarget(v, v.inScatter);
    destroyTarget(v, v.transmittance);
    v.inScatterTexture = v.transmittanceTexture = Texture{};
}

void recordOutputs(View& v, VkCommandBuffer cmd, CompositeDraw draw, const Texture& sceneDepth,
                   const VkRect2D& viewportRect) {
    // The previous frame's contents are discarded (UNDEFINED: only the viewport's pixels are
    // written, the rest is left undefined) once the engine's shader reads of them are done.
    VkImageMemoryBarrier2 barriers[2];
    const VkImage images[2] = {v.inScatter.image, v.transmittance.image};
    for (uint32_t i = 0; i < 2; ++i)
        barriers[i] = imageBarrier(images[i], VK_IMAGE_ASPECT_COLOR_BIT, kEngineReads, 0,
                                   VK_IMAGE_LAYOUT_UNDEFINED, kColorOutput,
                                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    pipelineBarrier(v.vk, cmd, nullptr, 0, barriers, 2);
    // No blending and every pixel of the area written: nothing to load.
    const VkImageView views[2] = {v.inScatter.view, v.transmittance.view};
    drawFullscreen(v, cmd, views, 2, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_ATTACHMENT_LOAD_OP_DONT_CARE, viewportRect, draw.pipeline,
                   compositeInputs(v, sceneDepth), draw.fallback);
    for (uint32_t i = 0; i < 2; ++i)
        barriers[i] = imageBarrier(images[i], VK_IMAGE_ASPECT_COLOR_BIT, kColorOutput,
                                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kEngineReads,
                                   VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    pipelineBarrier(v.vk, cmd, nullptr, 0, barriers, 2);
}

} // namespace tyndall::vk::detail
