#include "tyndall/peers/vulkan_peer_backend.h"

#include <chrono>

#include "tyndall/suite/headless_frame.h"

namespace tyndall::peers {

VulkanPeerBackend::VulkanPeerBackend(PeerMethod method, vk::headless::Device& device)
    : method_(method), device_(device) {}

bool VulkanPeerBackend::create(std::string* error) { return renderer_.create(device_, error); }

std::vector<std::string> VulkanPeerBackend::settings(bool full) const {
    std::vector<std::string> labels;
    for (const PeerSetting& s : settingLadder(method_, full))
        labels.push_back(settingLabel(s));
    return labels;
}

std::string VulkanPeerBackend::unsupportedReason(const suite::SuiteFrame& frame) const {
    return peers::unsupportedReason(suite::headlessLights(frame));
}

bool VulkanPeerBackend::render(const suite::SuiteFrame& frame, const std::string& setting,
                               suite::SuiteOutputs* out, std::string* error) {
    const auto start = std::chrono::steady_clock::now();
    const PeerSetting* chosen = nullptr;
    const std::vector<PeerSetting> ladder = settingLadder(method_, true);
    for (const PeerSetting& s : ladder)
        if (settingLabel(s) == setting) chosen = &s;
    if (!chosen) {
        if (error) *error = "no " + method() + " setting '" + setting + "'";
        return false;
    }
    const vk::headless::FrameInputs inputs = suite::headlessInputs(frame);
    PeerOutputs result;
    if (!renderer_.setFrame(inputs, error) || !renderMeasured(renderer_, *chosen, &result, error))
        return false;
    out->composite = result.inScatter;
    if (frame.colour && frame.colour->data.size() == result.inScatter.data.size())
        for (size_t i = 0; i < out->composite.data.size(); ++i)
            out->composite.data[i] += frame.colour->data[i] * result.transmittance.data[i];
    out->inScatter = std::move(result.inScatter);
    out->transmittance = std::move(result.transmittance);
    out->gpu = report::StageTimes{};
    out->gpu.renderVolumeMs = out->gpu.totalMs = result.hostMs;
    out->gpu.valid = true;
    out->cpuMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return true;
}

} // namespace tyndall::peers
