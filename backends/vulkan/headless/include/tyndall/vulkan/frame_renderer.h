// Renders whole frames through Tyndall's public API on a headless Device, the way an engine
// would: upload the scene depth, shadow maps and scene colour, record the four per-frame calls
// into one command buffer, submit, read back. For tools, tests and the conformance runner.
//
// Not part of the backend. Single-threaded. No call throws; failures return false and set *error
// (with the context's own message when a Tyndall call failed).
#pragma once

#include <string>
#include <vector>

#include "tyndall/context.h"
#include "tyndall/image/image.h"
#include "tyndall/vulkan/headless.h"

namespace tyndall::vk::headless {

struct FrameLight {
    LightDesc light;
    // 1-channel shadow map (texel depths) and its description; null: an unshadowed light.
    const image::Image* shadowMap = nullptr;
    ShadowMapDesc shadowDesc;
};

struct FrameInputs {
    ViewerDesc viewer;
    MediumDesc medium;
    const image::Image* depth = nullptr;  // 1 channel camera clip depth, the frame's size
    const image::Image* colour = nullptr; // 3 channels, the lit scene; null: black
    std::vector<FrameLight> lights;
    VolumeDesc volume;
    PostprocessDesc postprocess;
};

struct FrameOutputs {
    image::Image composite;     // 3 channels: scene · T + L
    image::Image inScatter;     // 3 channels: L (composited onto black)
    image::Image transmittance; // 3 channels: T (recovered from a composite onto a bright target)
    FrameTimings timings;       // the GPU stages of the composite frame (valid when measured)
    // Host time of the composite frame: uploads, recording, execution (on a CPU device: the
    // rendering itself) and readback, milliseconds.
    double cpuMs = 0.0;
};

class FrameRenderer {
public:
    FrameRenderer() = default;
    FrameRenderer(const FrameRenderer&) = delete;
    FrameRenderer& operator=(const FrameRenderer&) = delete;
    ~FrameRenderer() { destroy(); }

    // A Vulkan backend and a context for frames of `desc.framebufferWidth × Height` (desc's
    // backend and callbacks are filled in here; take the rest from a preset). `device` must
    // outlive the renderer.
    bool create(Device& device, const ContextDesc& desc, std::string* error);
    void destroy();

    // One frame composited onto `target` (3 channels, the frame's size).
    bool render(const FrameInputs& inputs, const image::Image& target, image::Image* composite,
                std::string* error);
    // The composite onto inputs.colour plus L and T separately: three frames with the same inputs.
    bool renderSeparated(const FrameInputs& inputs, FrameOutputs* outputs, std::string* error);
    // For a context created with ContextDesc::separateOutputs: one frame composited onto `target`
    // into *composite, or with target null one that composites nothing (applyLighting without a
    // scene target; *composite untouched), then the context's output textures
    // (getOutputTextures) read back, 4 channels each.
    bool renderOutputs(const FrameInputs& inputs, const image::Image* target,
                       image::Image* composite, image::Image* inScatter,
                       image::Image* transmittance, std::string* error);
    // The newest GPU timings the backend has read back.
    bool timings(FrameTimings* out, std::string* error);

    // The context the frames render with (getLightReports after a frame, say).
    Context* context() const { return context_; }

    // Messages of the context and backend so far (errors and warnings).
    const std::vector<std::string>& messages() const { return messages_; }

private:
    static void onMessage(Severity severity, const char* text, void* user);
    // render with an optional target (null: no scene target, nothing read back).
    bool renderFrame(const FrameInputs& inputs, const image::Image* target,
                     image::Image* composite, std::string* error);

    Device* device_ = nullptr;
    BackendInterface backend_{};
    Context* context_ = nullptr;
    uint32_t width_ = 0, height_ = 0;
    std::vector<std::string> messages_;
};

} // namespace tyndall::vk::headless
