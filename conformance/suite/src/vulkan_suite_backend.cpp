#include "tyndall/suite/vulkan_suite_backend.h"

#include "tyndall/suite/headless_frame.h"
#include "tyndall/vulkan/frame_renderer.h"
#include "tyndall/vulkan/headless.h"

namespace tyndall::suite {

struct VulkanSuiteBackend::State {
    vk::headless::Device device;
    vk::headless::FrameRenderer renderer;
    bool validation = false;
    bool inSequence = false;
    VolumeDesc volume;
    PostprocessDesc postprocess;
    uint32_t reportedMessages = 0; // validation messages already returned by takeProblems
    size_t reportedRendererMessages = 0;
};

VulkanSuiteBackend::VulkanSuiteBackend() : state_(std::make_unique<State>()) {}
VulkanSuiteBackend::~VulkanSuiteBackend() {
    finish();
}

bool VulkanSuiteBackend::create(bool validation, std::string* error) {
    vk::headless::DeviceOptions options;
    options.validation = validation;
    state_->validation = validation;
    return state_->device.create(options, error);
}

std::vector<std::string> VulkanSuiteBackend::finish() {
    endSequence();
    state_->device.destroy();
    return takeProblems();
}

vk::headless::Device& VulkanSuiteBackend::headlessDevice() { return state_->device; }

std::string VulkanSuiteBackend::device() const {
    const VkPhysicalDeviceProperties& p = state_->device.properties;
    return std::string(p.deviceName) + ", Vulkan " +
           std::to_string(VK_API_VERSION_MAJOR(p.apiVersion)) + "." +
           std::to_string(VK_API_VERSION_MINOR(p.apiVersion)) + "." +
           std::to_string(VK_API_VERSION_PATCH(p.apiVersion)) + ", driver " +
           std::to_string(p.driverVersion) +
           (state_->validation ? ", validation layer on" : ", validation layer OFF");
}

bool VulkanSuiteBackend::beginSequence(uint32_t width, uint32_t height, Quality preset,
                                       bool temporalFilter, std::string* error) {
    endSequence();
    ContextDesc desc = presetContext(preset, width, height);
    desc.temporalFilter = temporalFilter;
    if (!state_->renderer.create(state_->device, desc, error)) return false;
    state_->volume = presetVolume(preset);
    state_->postprocess = presetPostprocess(preset);
    state_->inSequence = true;
    return true;
}

bool VulkanSuiteBackend::renderFrame(const SuiteFrame& frame, SuiteOutputs* out,
                                     std::string* error) {
    if (!state_->inSequence) {
        if (error) *error = "renderFrame outside a sequence";
        return false;
    }
    vk::headless::FrameInputs inputs = headlessInputs(frame);
    inputs.volume = state_->volume;
    inputs.postprocess = state_->postprocess;
    vk::headless::FrameOutputs outputs;
    if (frame.inScatterOnly) {
        // L alone is the composite onto black: one frame instead of renderSeparated's three
        // (with the temporal filter each frame advances the history once, as in an engine).
        const image::Image black(frame.depth->width, frame.depth->height, 3, 0.0f);
        if (!state_->renderer.render(inputs, black, &outputs.inScatter, error) ||
            !state_->renderer.timings(&outputs.timings, error))
            return false;
    } else if (!state_->renderer.renderSeparated(inputs, &outputs, error)) {
        return false;
    }
    out->inScatter = std::move(outputs.inScatter);
    out->transmittance = std::move(outputs.transmittance);
    out->composite = std::move(outputs.composite);
    out->gpu.valid = outputs.timings.valid;
    out->gpu.beginMs = outputs.timings.beginMs;
    out->gpu.renderVolumeMs = outputs.timings.renderVolumeMs;
    out->gpu.filterCompositeMs = outputs.timings.filterCompositeMs;
    out->gpu.totalMs = outputs.timings.totalMs;
    out->cpuMs = outputs.cpuMs;
    return true;
}

void VulkanSuiteBackend::endSequence() {
    if (!state_->inSequence) return;
    // The renderer's messages (context and backend warnings) go with the sequence.
    state_->renderer.destroy();
    state_->inSequence = false;
}

std::vector<std::string> VulkanSuiteBackend::takeProblems() {
    std::vector<std::string> problems;
    const uint32_t count = state_->device.validationMessages.load();
    if (count > state_->reportedMessages)
        problems.push_back("the validation layer reported " +
                           std::to_string(count - state_->reportedMessages) +
                           " message(s) (printed above)");
    state_->reportedMessages = count;
    const std::vector<std::string>& messages = state_->renderer.messages();
    for (size_t i = state_->reportedRendererMessages; i < messages.size(); ++i)
        problems.push_back("Tyndall: " + messages[i]);
    state_->reportedRendererMessages = messages.size();
    return problems;
}

} // namespace tyndall::suite
