// The Tyndall context and the per-frame calls (ARCHITECTURE.md §3, after the talk's workflow):
//
//     beginAccumulation(ctx, cmd, sceneDepth, viewer, medium)
//     renderVolume(ctx, cmd, shadowMap, shadowMapDesc, light, volume)   // once per light
//     endAccumulation(ctx, cmd)
//     applyLighting(ctx, cmd, sceneTarget, sceneDepth, postprocess)
//
// Threading: a context is used by one thread at a time. Calls only record work into the engine's
// command list; nothing runs on the GPU until the engine submits it. Several contexts (views:
// split screen, stereo, a reflection capture) may share one backend, each used by one thread at
// a time, and their frames may be recorded into one command list.
//
// Failure: a call that fails returns its status (and says why through the message callback) and
// abandons the frame: whatever it had recorded is incomplete (the frame's output is undefined if
// the command list is submitted), every later call of that frame answers InvalidState, and the
// next beginAccumulation starts a clean frame. No call leaves the context unusable.
//
// Render size: the context is created for a maximum size (ContextDesc::framebufferWidth/Height);
// each frame renders the rectangle ViewerDesc::viewport of it, so dynamic resolution changes the
// viewport from frame to frame with nothing recreated and no GPU wait.
#pragma once

#include <cstddef>

#include "tyndall/backend.h"
#include "tyndall/light.h"
#include "tyndall/medium.h"
#include "tyndall/postprocess.h"
#include "tyndall/shadow_map.h"
#include "tyndall/status.h"
#include "tyndall/viewer.h"
#include "tyndall/volume.h"

namespace tyndall {

// Resolution at which the scattering is accumulated, relative to the framebuffer.
enum class DownsampleMode : uint32_t { Full, Half, Quarter };

struct ContextDesc {
    uint32_t headerVersion = TYNDALL_VERSION; // leave as is: checked against the library
    // The largest scene target the context renders to, pixels, [1, 16384] each (the backend may
    // allow less: the Vulkan backend the device's maxImageDimension2D). Each frame renders the
    // rectangle ViewerDesc::viewport of it; the targets are allocated for this size.
    uint32_t framebufferWidth = 0;
    uint32_t framebufferHeight = 0;
    // Accumulation resolution: Full, Half (ceil(width / 2) x ceil(height / 2)) or Quarter.
    DownsampleMode downsample = DownsampleMode::Full;
    // Accumulation samples: 1, 2, 4 or 8, of which the backend accepts those its device supports
    // for the accumulation format (Vulkan on lavapipe: 1 and 4); resolved before the composite.
    uint32_t msaaSamples = 1;
    // The fill fallback (VolumeDesc::fillBudget): the resolution, relative to the accumulation's,
    // at which a directional light whose light volume's estimated fill is over the frame's bound
    // draws that volume: Full (the default) allocates nothing and keeps every light at the
    // accumulation's resolution; Half or Quarter add one target of that size (RGBA32F), which the
    // composite adds back in a frame that used it, upsampled as a downsampled accumulation is.
    // Only with msaaSamples 1 (docs/benchmark.md, "The fill fallback"). High: Quarter; Ultra:
    // Half.
    DownsampleMode fillFallback = DownsampleMode::Full;
    // The temporal filter of the accumulation (its own jitter, reprojection and history; see
    // ViewerDesc's temporal fields and PostprocessDesc::temporalFactor).
    bool temporalFilter = false;
    // The most lights one frame renders (renderVolume calls that reach the GPU: a light that
    // scatters nothing is skipped and not counted), [1, 1024]. Each light's constants keep their
    // own slot for the frame; a further renderVolume answers InvalidState.
    uint32_t maxLightsPerFrame = 64;
    // Separate outputs: the context also owns two framebuffer-sized (maximum size) textures that
    // each applyLighting writes, the in-scattering and the transmittance, for the engine to sample
    // (translucent surfaces, its own composite); see getOutputTextures. Costs one more full-screen
    // pass per frame and 2 × 8 bytes per pixel of the maximum size (Vulkan: R16G16B16A16_SFLOAT).
    // Needs a backend with BackendInterface::getOutputs (Unsupported otherwise).
    bool separateOutputs = false;
    // The backend that executes the plans (e.g. from tyndall::vk::createBackend). Copied; the
    // backend's userData must outlive the context.
    BackendInterface backend;
    MessageCallback messageCallback = nullptr;
    void* messageUserData = nullptr;
    // Every host allocation of the context and of its backend resources (types.h).
    AllocationCallbacks allocator;
};

struct Context; // opaque

// Creates a context; on failure *outContext is null and the message callback says why.
Status createContext(const ContextDesc& desc, Context** outContext);
// Frees the context and the backend resources it created. Null is ignored. The engine must have
// waited for every command list that used the context to finish on the GPU.
void destroyContext(Context* context);

Status beginAccumulation(Context* context, CommandList cmd, TextureHandle sceneDepth,
                         const ViewerDesc& viewer, const MediumDesc& medium);
Status renderVolume(Context* context, CommandList cmd, TextureHandle shadowMap,
                    const ShadowMapDesc& shadowMapDesc, const LightDesc& light,
                    const VolumeDesc& volume);
Status endAccumulation(Context* context, CommandList cmd);
// Composites scene · T + L into sceneTarget (dual-source blending), where sceneTarget holds the
// lit scene in linear HDR. With ContextDesc::separateOutputs it first writes the output textures
// (getOutputTextures), and sceneTarget may be null: then only the output textures are written
// (an engine that composites itself). Without separate outputs a null sceneTarget is
// InvalidArgument.
Status applyLighting(Context* context, CommandList cmd, TextureHandle sceneTarget,
                     TextureHandle sceneDepth, const PostprocessDesc& postprocess);

// The output textures of a context created with ContextDesc::separateOutputs, as the backend's
// TextureHandle (Vulkan: const tyndall::vk::Texture*), owned by the context and valid until
// destroyContext. Each frame's applyLighting writes, over the frame's viewport rectangle
// (ViewerDesc::viewport; pixels outside it are undefined), exactly the two factors its composite
// applies, so that scene · transmittance + inScatter is what it composites into sceneTarget:
//   inScatter     rgb = blend · (L + fog),        a = 0   (W·m⁻²·sr⁻¹, as the scene)
//   transmittance rgb = (1 − blend) + blend · T,  a = 1   (in [0, 1])
// with blend = PostprocessDesc::blendFactor, T = e^{-σt d}, L the in-scattering, fog that of
// PostprocessDesc::fog. They are stored as 16-bit floats (finite up to 65504): each component
// within one unit in the last place of the fp32 value the composite blends: a relative error
// below 2^-10 for magnitudes from 2^-14 up (2^-11 where the device rounds to nearest; Vulkan
// leaves the rounding direction open, and lavapipe rounds toward zero), an absolute one below
// 2^-14 under it.
//
// Synchronization, in command-list submission order: after the context's applyLighting the
// textures hold its frame, ready for the engine's reads recorded after it (Vulkan: in
// SHADER_READ_ONLY_OPTIMAL, the writes made visible to FRAGMENT_SHADER and COMPUTE_SHADER sampled
// reads by Tyndall's own barrier). The engine must have finished reading them before the
// context's next applyLighting: that frame's write waits only for fragment- and compute-shader
// reads (an engine reading them otherwise synchronizes that use itself, see backend_vulkan.h).
// A frame that fails leaves them undefined.
//
// Status::InvalidState (with a message) when the context has no separate outputs.
struct OutputTextures {
    TextureHandle inScatter = nullptr;
    TextureHandle transmittance = nullptr;
};
Status getOutputTextures(Context* context, OutputTextures* out);

// GPU time of the stages of the last frame whose timings the backend could read back, in
// milliseconds (the talk's performance table). Status::Unsupported when the backend measures none;
// valid == false until a first frame has completed.
struct FrameTimings {
    bool valid = false;
    double beginMs = 0.0;
    double renderVolumeMs = 0.0;
    double filterCompositeMs = 0.0;
    double totalMs = 0.0;
};
Status getFrameTimings(Context* context, FrameTimings* outTimings);

// What the core decided for each renderVolume call of the current (or last) frame, in call
// order: which solver it chose and why, and the screen rectangle its passes were restricted to.
struct LightReport {
    LightType type = LightType::Directional;
    LightSolver solver = LightSolver::Analytic;
    // The solver's derived error bound relative to the light's unattenuated whole-ray
    // in-scattering (PointTable), 0 for Analytic; Numerical: 0 (no closed bound, see
    // docs/accuracy.md).
    float relativeBound = 0.0f;
    // Nothing was recorded: the light's range misses the view (culled), or it scatters nothing
    // (no density, no intensity).
    bool culled = false;
    Viewport bounds; // PassDesc::bounds of its passes (width 0: the whole viewport)
};
// The reports of the frame's lights; *outReports stays valid until the next beginAccumulation.
// At most ContextDesc::maxLightsPerFrame (renderVolume calls beyond it are refused).
Status getLightReports(Context* context, const LightReport** outReports, uint32_t* outCount);

} // namespace tyndall
