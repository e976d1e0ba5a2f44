// tyndall-bench's engine side: one quality preset's Tyndall context on the headless device,
// recording frames into the tool's own command buffers the way an engine does (inputs uploaded
// once, then only the four per-frame calls per frame), with a pipeline-statistics query the
// engine — not the backend — places around the light volume: begun after beginAccumulation,
// before the first renderVolume, ended after endAccumulation.
//
// Single-threaded. No call throws; failures return false and set *error, naming the call.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "tyndall/context.h"
#include "tyndall/presets.h"
#include "tyndall/vulkan/headless.h"

namespace tyndall::bench {

// What the statistics query counted between its begin and end (every draw recorded there: the
// light-volume meshes and the full-screen terms renderVolume adds, e.g. the scene-depth term).
struct PipelineCounts {
    bool valid = false;                  // false: the device has no pipelineStatisticsQuery
    uint64_t vertexInvocations = 0;      // vertex shader invocations
    uint64_t clippingInvocations = 0;    // primitives that reached the clipping stage
    uint64_t clippingPrimitives = 0;     // primitives clipping passed on to the rasterizer
    uint64_t fragmentInvocations = 0;    // fragment shader invocations
};

// One light as the frame gets it; the shadow map is a device image, null when unshadowed.
struct BenchLight {
    LightDesc light;
    const vk::headless::DeviceImage* shadowMap = nullptr;
    ShadowMapDesc shadowDesc;
};

// One frame's inputs, already on the device. Pointers must stay valid while frames execute.
struct BenchFrame {
    ViewerDesc viewer;
    MediumDesc medium;
    const vk::headless::DeviceImage* depth = nullptr; // DEPTH_STENCIL_READ_ONLY_OPTIMAL
    std::vector<BenchLight> lights;
};

class PresetFrames {
  public:
    PresetFrames() = default;
    PresetFrames(const PresetFrames&) = delete;
    PresetFrames& operator=(const PresetFrames&) = delete;
    ~PresetFrames() { destroy(); }

    // A backend and a context with presetContext(quality, width, height), the preset's volume and
    // postprocess descriptors, and the statistics query when the device enabled
    // pipelineStatisticsQuery. `device` must outlive this object. A fill bound (--fill-fallback,
    // --fill-budget: ContextDesc::fillFallback, VolumeDesc::fillBudget) replaces the preset's.
    bool create(vk::headless::Device& device, Quality quality, uint32_t width, uint32_t height,
                std::string* error, DownsampleMode fillFallback = DownsampleMode::Full,
                float fillBudget = 0.0f);
    // Waits for the device to be idle first (the context may be in use).
    void destroy();

    Quality quality() const { return quality_; }

    // Records one frame into `cmd`, compositing onto `target` (a colour target of the frame's
    // size in COLOR_ATTACHMENT_OPTIMAL, e.g. from vk::headless::createColorTarget). A failed
    // Tyndall call is remembered and returned by finishFrame; recording goes on so the command
    // buffer stays valid.
    void record(VkCommandBuffer cmd, const BenchFrame& frame,
                const vk::headless::DeviceImage& target);
    // After the frame's submission completed: whether every call succeeded, the GPU stage times
    // (timings->valid false when the device has no timestamps) and the statistics.
    bool finishFrame(FrameTimings* timings, PipelineCounts* counts, std::string* error);

  private:
    static void onMessage(Severity severity, const char* text, void* user);

    vk::headless::Device* device_ = nullptr;
    Quality quality_ = Quality::Ultra;
    BackendInterface backend_{};
    Context* context_ = nullptr;
    VolumeDesc volume_;
    PostprocessDesc postprocess_;
    VkQueryPool statistics_ = VK_NULL_HANDLE;
    Status status_ = Status::Ok;
    std::string failedCall_;
    std::vector<std::string> messages_;
};

} // namespace tyndall::bench
