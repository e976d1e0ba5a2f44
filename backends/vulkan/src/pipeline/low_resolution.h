// The Vulkan backend's low-resolution pipeline (ARCHITECTURE.md §3, `pipeline/`): the scene
// distance targets written by the depth copy, the MSAA accumulation and its resolve, the temporal
// filter's history, and the upsampling composite. Resources live in View::low
// (createResources → destroyResources); the recorders are called by passes.cpp.
#pragma once

#include <vulkan/vulkan.h>

#include "tyndall/backend.h"
#include "tyndall/vulkan/backend_vulkan.h"

namespace tyndall::vk::detail {

struct Common;
struct View;

constexpr VkFormat kDistanceFormat = VK_FORMAT_R32_SFLOAT; // metres from the eye

// A Tyndall-owned image with one view.
struct Target {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t width = 0, height = 0;
    VkMemoryRequirements requirements{};
    const char* name = nullptr; // static text: in messages and object names
};

// A colour target of the context's own (sampled when single-sampled, and usable as `extraUsage`
// says). Creates the image only: bindTargets then places every target of the context in one
// device allocation and creates the views, so `view` is null until then.
Status createTarget(View& v, uint32_t width, uint32_t height, VkFormat format,
                    VkSampleCountFlagBits samples, const char* name, Target* out,
                    VkImageUsageFlags extraUsage = 0);
// One allocation for all the context's targets (View::targetMemory), each bound at its aligned
// offset, then their views.
Status bindTargets(View& v);
void destroyTarget(const Common& c, Target& t);

struct LowResolution {
    uint32_t factor = 1; // framebuffer pixels per accumulation pixel along each axis
    uint32_t width = 0, height = 0; // accumulation size
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    bool temporal = false;

    // Scene distance at accumulation resolution, written by the depth copy, read by the
    // accumulation passes, the temporal filter and the bilateral upsampling.
    Target accumulationDistance;
    // The accumulation passes bind this at TYNDALL_BINDING_SCENE_DEPTH (shader-read layout from
    // BeginAccumulation on); a Texture so the mesh pass's descriptor code takes it as it took the
    // engine's depth.
    Texture accumulationDistanceTexture;
    // MSAA accumulation (samples > 1), resolved into View::accumulation at EndAccumulation.
    Target multisampled;
    // Temporal filter: history[current] is this frame's output, the other the previous frame's.
    Target history[2];
    VkImageLayout historyLayout[2] = {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_UNDEFINED};
    uint32_t current = 0;
    bool filtered = false; // this frame's TemporalFilter ran: Composite reads history[current]
    // The fill fallback (BackendResourceDesc::fillFallbackFactor, volume/light_volume.h): the
    // lights over their fill bound (volume and scene term), at 1/fallbackFactor of the
    // accumulation's resolution; cleared at BeginAccumulation, read by the composite. No image
    // when the factor is 1.
    uint32_t fallbackFactor = 1;
    Target fillFallback;
    // Its distances (R32F): per fallback pixel the nearest or farthest scene distance of its
    // block, the depth copy's checkerboard; written at BeginAccumulation.
    Target fillFallbackDistance;
};

// createResources: checks the requested resolution and sample count against the device, then
// creates the targets (the pipelines are the Device's).
Status checkLowResolution(View& v, const BackendResourceDesc& desc);
Status createLowResolution(View& v);
// Once the targets are bound: what the passes read them through.
void finishLowResolution(View& v);
void destroyLowResolution(View& v);

// The image the accumulation passes render into (multisampled or not).
VkImage accumulationRenderImage(const View& v);
VkImageView accumulationRenderView(const View& v);
// The accumulation passes' viewport and scissor: the view's viewport divided by the factor and
// shifted by minus this frame's jitter (so the pixel centre (i + 0.5, j + 0.5) rasterizes the
// view at the jittered sample position scene_distance.glsl un-projects), the scissor the
// accumulation pixels whose blocks meet the viewport.
void accumulationViewport(const View& v, const GpuViewConstants& view, VkViewport* viewport,
                          VkRect2D* scissor);

// BeginAccumulation's depth copy: sceneDepth → accumulationDistance (the block minimum when
// downsampled) in one pass at accumulation resolution, left in SHADER_READ_ONLY_OPTIMAL for the
// frame.
void recordDepthCopy(View& v, VkCommandBuffer cmd, const PassDesc& pass, const Texture& depth,
                     const VkRect2D& viewportRect);
// EndAccumulation: MSAA resolve (when samples > 1) and the accumulation made readable.
void recordResolve(View& v, VkCommandBuffer cmd);
// TemporalFilter (constants already uploaded): accumulation + history[previous] →
// history[current], which the frame's Composite then reads.
void recordTemporalFilter(View& v, VkCommandBuffer cmd, const PassDesc& pass);
// The composite's pipeline and, with a fill fallback, its twin that adds the fallback back
// (null without one): the frame draws one of them, as the gate passes chose
// (volume/light_volume.h).
struct CompositeDraw {
    VkPipeline pipeline = VK_NULL_HANDLE, fallback = VK_NULL_HANDLE;
};
// Composite: the one full-screen pass (upsampling, transmittance, fog, dual-source blend) onto
// the engine's target, with the target format's pipelines.
void recordComposite(View& v, VkCommandBuffer cmd, const PassDesc& pass, CompositeDraw draw,
                     const Texture& target, const Texture& sceneDepth,
                     const VkRect2D& viewportRect);

// Separate outputs (BackendResourceDesc::separateOutputs): the two framebuffer-sized textures,
// View::inScatter and View::transmittance, created with the context's resources.
Status createOutputs(View& v);
void finishOutputs(View& v); // once the targets are bound: the Textures getOutputs hands out
void destroyOutputs(View& v);
// WriteOutputs: the composite's two factors over the viewport rectangle into the output textures
// (the pipeline of `quality`), left in SHADER_READ_ONLY_OPTIMAL for the engine's fragment and
// compute shaders. Reads what Composite reads, so it leaves the temporal filter's output in place
// for the frame's Composite.
void recordOutputs(View& v, VkCommandBuffer cmd, CompositeDraw draw, const Texture& sceneDepth,
                   const VkRect2D& viewportRect);

} // namespace tyndall::vk::detail
