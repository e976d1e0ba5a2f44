// The peer methods as the conformance suite's PeerBackend: one per method, rendering on the
// suite's own headless Vulkan device (VulkanSuiteBackend::headlessDevice), so Tyndall's presets
// and the peers share the device, the validation layer and the inputs.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tyndall/peers/peer_renderer.h"
#include "tyndall/suite/peer_backend.h"

namespace tyndall::peers {

class VulkanPeerBackend : public suite::PeerBackend {
  public:
    // `device` must outlive the backend. Its validation messages are the suite backend's to
    // report (they share the device).
    VulkanPeerBackend(PeerMethod method, vk::headless::Device& device);

    bool create(std::string* error);

    std::string method() const override { return methodName(method_); }
    std::vector<std::string> settings(bool full) const override;
    std::string unsupportedReason(const suite::SuiteFrame& frame) const override;
    bool render(const suite::SuiteFrame& frame, const std::string& setting,
                suite::SuiteOutputs* out, std::string* error) override;

  private:
    PeerMethod method_;
    vk::headless::Device& device_;
    PeerRenderer renderer_;
};

} // namespace tyndall::peers
