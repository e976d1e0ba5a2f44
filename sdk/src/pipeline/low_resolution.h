// The low-resolution pipeline's planning (ARCHITECTURE.md §3, `pipeline/`): the accumulation
// size, the temporal filter's jitter sequence and reprojection constants, and the upsampling
// constants. Pure functions plus the little state the temporal filter carries between frames.
#pragma once

#include <cstdint>

#include "tyndall/backend.h"
#include "tyndall/context.h"

namespace tyndall::detail {

// 1, 2 or 4: framebuffer pixels per accumulation pixel along each axis.
uint32_t downsampleFactor(DownsampleMode mode);
// Accumulation pixels along an axis of `framebufferSize` pixels: ceil(size / factor), so every
// framebuffer pixel lies in some accumulation pixel's block.
uint32_t accumulationSize(uint32_t framebufferSize, DownsampleMode mode);

// The radical inverse of `index` in `base` (Halton), in [0, 1).
double halton(uint32_t index, uint32_t base);
// Jitter sequence length: Halton(2, 3) points 1 .. kJitterPeriod, then it repeats.
constexpr uint32_t kJitterPeriod = 16;
// The accumulation jitter of frame `index` (counted from the last history reset), in
// accumulation pixels, each coordinate in [-0.5, 0.5).
void accumulationJitter(uint32_t index, float* x, float* y);

// The engine's world → clip with its own jitter (ViewerDesc::jitterX/Y, framebuffer pixels)
// taken out: the NDC translation by -2 jitter / viewport size applied after viewProjection.
Float4x4 removeEngineJitter(const Float4x4& viewProjection, const ViewerDesc& viewer);

// Fills GpuViewConstants::accumulation and ::engineJitter.
void setAccumulationView(GpuViewConstants* view, DownsampleMode mode, float jitterX, float jitterY,
                         const ViewerDesc& viewer);

// What the temporal filter carries from one frame to the next (per context).
struct TemporalState {
    bool historyValid = false; // the history targets hold the previous composited frame
    uint32_t frame = 0;        // frames since the last reset: indexes the jitter sequence
    double previousEye[3] = {0, 0, 0};
    Viewport previousViewport; // the history's layout
    // Of the frame being recorded (beginAccumulation → applyLighting).
    bool useHistory = false;
    double eye[3] = {0, 0, 0};
    Viewport viewport;
    Float4x4 previousViewProjection; // rebased to this frame's eye (camera-relative)
};

// At beginAccumulation: decides whether this frame may read the history and its jitter; rebases
// the previous view-projection. Returns this frame's jitter (0, 0 without the temporal filter).
void beginTemporalFrame(TemporalState* state, bool temporalFilter, const ViewerDesc& viewer,
                        float* jitterX, float* jitterY);
// At applyLighting, once the frame's passes are recorded: the history now holds this frame.
void endTemporalFrame(TemporalState* state);

// Relative distance scale of the bilateral weight (GpuCompositeConstants::upsample.z): samples on
// one smooth surface differ by a few per cent between neighbouring accumulation pixels, across a
// silhouette by tens of per cent or more.
constexpr float kBilateralDistanceScale = 0.1f;

// Fills GpuCompositeConstants::upsample, ::previousViewProjection and ::history.
void setPipelineComposite(GpuCompositeConstants* constants, const PostprocessDesc& postprocess,
                          DownsampleMode mode, const TemporalState& temporal);

} // namespace tyndall::detail
