#include "tyndall/vulkan/frame_renderer.h"

#include <chrono>
#include <memory>

namespace tyndall::vk::headless {
namespace {

// T is recovered as (composite − L) / S from a target filled with S. A large power of two keeps
// S·T well above L in float (so the subtraction loses little of T) and scales exactly.
constexpr float kTransmittanceTarget = 65536.0f;

bool fail(std::string* error, const std::string& text) {
    if (error) *error = text;
    return false;
}

// Device images that destroy themselves: a failed step cannot leak them.
struct ScopedImage {
    Device& device;
    DeviceImage image;
    explicit ScopedImage(Device& d) : device(d) {}
    ~ScopedImage() { destroyImage(device, &image); }
};

} // namespace

void FrameRenderer::onMessage(Severity severity, const char* text, void* user) {
    if (severity == Severity::Warning || severity == Severity::Error)
        static_cast<FrameRenderer*>(user)->messages_.emplace_back(text);
}

bool FrameRenderer::create(Device& device, const ContextDesc& desc, std::string* error) {
    destroy();
    device_ = &device;
    InitInfo info = device.initInfo();
    info.messageCallback = &FrameRenderer::onMessage;
    info.messageUserData = this;
    Status status = createBackend(info, &backend_);
    if (status != Status::Ok)
        return fail(error, std::string("createBackend: ") + toString(status) +
                               (messages_.empty() ? "" : ": " + messages_.back()));
    ContextDesc contextDesc = desc;
    contextDesc.backend = backend_;
    contextDesc.messageCallback = &FrameRenderer::onMessage;
    contextDesc.messageUserData = this;
    status = createContext(contextDesc, &context_);
    if (status != Status::Ok) {
        destroy();
        return fail(error, std::string("createContext: ") + toString(status) +
                               (messages_.empty() ? "" : ": " + messages_.back()));
    }
    width_ = desc.framebufferWidth;
    height_ = desc.framebufferHeight;
    return true;
}

void FrameRenderer::destroy() {
    destroyContext(context_);
    context_ = nullptr;
    destroyBackend(&backend_);
}

bool FrameRenderer::render(const FrameInputs& in, const image::Image& target,
                           image::Image* composite, std::string* error) {
    return renderFrame(in, &target, composite, error);
}

bool FrameRenderer::renderOutputs(const FrameInputs& in, const image::Image* target,
                                  image::Image* composite, image::Image* inScatter,
                                  image::Image* transmittance, std::string* error) {
    if (!renderFrame(in, target, composite, error)) return false;
    OutputTextures outputs;
    const Status status = getOutputTextures(context_, &outputs);
    if (status != Status::Ok)
        return fail(error, std::string("getOutputTextures: ") + toString(status) +
                               (messages_.empty() ? "" : ": " + messages_.back()));
    return readback(*device_, *static_cast<const Texture*>(outputs.inScatter), 4, inScatter,
                    error) &&
           readback(*device_, *static_cast<const Texture*>(outputs.transmittance), 4,
                    transmittance, error);
}

bool FrameRenderer::renderFrame(const FrameInputs& in, const image::Image* target,
                                image::Image* composite, std::string* error) {
    if (!context_) return fail(error, "FrameRenderer::render: not created");
    if (!in.depth || in.depth->width != width_ || in.depth->height != height_ ||
        in.depth->channels != 1)
        return fail(error, "FrameRenderer::render: the depth must be 1 channel of " +
                               std::to_string(width_) + "×" + std::to_string(height_));
    Device& device = *device_;
    ScopedImage depth(device), scene(device);
    std::vector<std::unique_ptr<ScopedImage>> shadowStorage;
    if (!createDepthImage(device, *in.depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                          &depth.image, error) ||
        (target && !createColorTarget(device, *target, &scene.image, error)))
        return false;
    for (const FrameLight& light : in.lights) {
        shadowStorage.push_back(std::make_unique<ScopedImage>(device));
        // CascadedArray and Cube: the layers stacked top to bottom in the image, one layer per
        // element, read through a 2D-array view (a cube's six faces too).
        const bool layered = light.shadowDesc.layout == ShadowMapLayout::CascadedArray ||
                             light.shadowDesc.layout == ShadowMapLayout::Cube;
        const uint32_t layers = light.shadowMap && layered
                                    ? light.shadowMap->height / light.shadowDesc.height
                                    : 0;
        if (light.shadowMap &&
            !createDepthImage(device, *light.shadowMap, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                              &shadowStorage.back()->image, error, layers))
            return false;
    }

    const size_t firstMessage = messages_.size();
    Status status = Status::Ok;
    const char* failedCall = "";
    auto check = [&](Status s, const char* call) {
        if (status == Status::Ok && s != Status::Ok) status = s, failedCall = call;
    };
    const bool submitted = device.submitAndWait(
        [&](VkCommandBuffer cmd) {
            check(beginAccumulation(context_, cmd, &depth.image.texture, in.viewer, in.medium),
                  "beginAccumulation");
            for (size_t i = 0; i < in.lights.size() && status == Status::Ok; ++i) {
                const FrameLight& light = in.lights[i];
                check(renderVolume(context_, cmd,
                                   light.shadowMap ? &shadowStorage[i]->image.texture : nullptr,
                                   light.shadowDesc, light.light, in.volume),
                      "renderVolume");
            }
            // A failed call leaves the frame open; closing it keeps the context usable.
            check(endAccumulation(context_, cmd), "endAccumulation");
            check(applyLighting(context_, cmd, target ? &scene.image.texture : nullptr,
                                &depth.image.texture, in.postprocess),
                  "applyLighting");
        },
        error);
    if (!submitted) return false;
    if (status != Status::Ok)
        return fail(error, std::string(failedCall) + ": " + toString(status) +
                               (messages_.size() > firstMessage ? ": " + messages_[firstMessage]
                                                                : ""));
    return !target || readback(device, scene.image, 3, composite, error);
}

bool FrameRenderer::renderSeparated(const FrameInputs& in, FrameOutputs* out,
                                    std::string* error) {
    const image::Image black(width_, height_, 3, 0.0f);
    if (!render(in, black, &out->inScatter, error)) return false;
    image::Image bright;
    if (!render(in, image::Image(width_, height_, 3, kTransmittanceTarget), &bright, error))
        return false;
    out->transmittance = image::Image(width_, height_, 3);
    for (size_t i = 0; i < bright.data.size(); ++i)
        out->transmittance.data[i] = (bright.data[i] - out->inScatter.data[i]) / kTransmittanceTarget;

    const auto start = std::chrono::steady_clock::now();
    if (!render(in, in.colour ? *in.colour : black, &out->composite, error)) return false;
    out->cpuMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return timings(&out->timings, error);
}

bool FrameRenderer::timings(FrameTimings* out, std::string* error) {
    if (!context_) return fail(error, "FrameRenderer::timings: not created");
    const Status status = getFrameTimings(context_, out);
    if (status == Status::Ok || status == Status::Unsupported) return true;
    return fail(error, std::string("getFrameTimings: ") + toString(status));
}

} // namespace tyndall::vk::headless
