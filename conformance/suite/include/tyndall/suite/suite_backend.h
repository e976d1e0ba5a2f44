// The backend the conformance suite renders through: "render these inputs, give back in-scatter,
// transmittance, composite and stage timings". The suite ships one for Vulkan
// (vulkan_suite_backend.h); an engine team implements this on its own renderer to run the suite
// against it (docs/conformance.md).
//
// Contract: single-threaded; the suite calls beginSequence, then renderFrame once or more, then
// endSequence, for each case and preset. No call throws; failures return false and set *error.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tyndall/image/image.h"
#include "tyndall/light.h"
#include "tyndall/medium.h"
#include "tyndall/presets.h"
#include "tyndall/report/results.h"
#include "tyndall/shadow_map.h"
#include "tyndall/viewer.h"

namespace tyndall::suite {

struct SuiteLight {
    LightDesc light;
    // 1 channel, the element depth per texel centre (docs/conventions.md); null: unshadowed.
    const image::Image* shadowMap = nullptr;
    ShadowMapDesc shadowDesc; // elementCount 0 when unshadowed
};

// One frame's inputs; the pointers stay valid for the duration of renderFrame.
struct SuiteFrame {
    ViewerDesc viewer; // the viewport covers the whole frame
    MediumDesc medium;
    const image::Image* depth = nullptr;  // 1 channel camera clip depth per pixel centre
    const image::Image* colour = nullptr; // 3 channels, linear scene radiance
    std::vector<SuiteLight> lights;
    // Only SuiteOutputs::inScatter is used (the jittered frames of temporal stability): a
    // backend may leave the other outputs empty and skip the work for them. In a temporalFilter
    // sequence every frame is inScatterOnly.
    bool inScatterOnly = false;
};

struct SuiteOutputs {
    image::Image inScatter;     // 3 channels, L, W·m⁻²·sr⁻¹
    image::Image transmittance; // 3 channels, T
    image::Image composite;     // 3 channels, colour · T + L
    report::StageTimes gpu;     // valid = false when the backend measures none
    double cpuMs = 0.0;         // host time of the frame, milliseconds; 0: not measured
};

class SuiteBackend {
  public:
    virtual ~SuiteBackend() = default;

    // Short name for reports, e.g. "vulkan".
    virtual std::string name() const = 0;
    // The device and driver, for reports.
    virtual std::string device() const = 0;

    // Starts a sequence of frames of `width × height` with the SDK's quality preset (the
    // backend applies presetContext/presetVolume/presetPostprocess of it, or its own engine's
    // equivalent). State that carries from frame to frame (temporal history) lives for the
    // sequence: the suite renders warm-up and jittered frames of one case in one sequence.
    // temporalFilter: ContextDesc::temporalFilter on (the presets keep it off), with the preset's
    // PostprocessDesc::temporalFactor; the frames' viewers then carry what an engine passes with
    // it (its jitter in jitterX/Y, the previous unjittered view-projection, resetHistory on the
    // first frame), and every frame must advance the history exactly once (render the in-scatter
    // as ONE frame composited onto black, not as several frames of the same inputs).
    virtual bool beginSequence(uint32_t width, uint32_t height, Quality preset,
                               bool temporalFilter, std::string* error) = 0;
    // Renders one frame of the sequence; every output has the frame's size.
    virtual bool renderFrame(const SuiteFrame& frame, SuiteOutputs* out, std::string* error) = 0;
    virtual void endSequence() = 0;

    // What the backend's own checking (e.g. a validation layer) reported since the last call,
    // one line per kind of problem; the suite fails the case it was rendering when any is given.
    virtual std::vector<std::string> takeProblems() { return {}; }
};

} // namespace tyndall::suite
