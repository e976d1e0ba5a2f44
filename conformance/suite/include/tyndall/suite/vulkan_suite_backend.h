// The suite's backend for Vulkan: Tyndall's Vulkan backend on a headless device
// (tyndall::vk::headless::Device + FrameRenderer), with the Khronos validation layer unless told
// otherwise. Every validation message counts as a problem of the case being rendered, and
// finish() reports those raised while the device is destroyed (leaks).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tyndall/suite/suite_backend.h"

namespace tyndall::vk::headless {
class Device;
} // namespace tyndall::vk::headless

namespace tyndall::suite {

class VulkanSuiteBackend : public SuiteBackend {
  public:
    VulkanSuiteBackend();
    ~VulkanSuiteBackend() override;

    // Creates the device. validation: VK_LAYER_KHRONOS_validation with synchronization
    // validation (creation fails when the layer is missing).
    bool create(bool validation, std::string* error);
    // Destroys the device; returns the validation messages raised since the last takeProblems(),
    // destruction included.
    std::vector<std::string> finish();
    // The headless device (after create), for comparison methods that render on it beside the
    // backend (conformance/peers): its validation messages are this backend's takeProblems.
    vk::headless::Device& headlessDevice();

    std::string name() const override { return "vulkan"; }
    std::string device() const override;
    bool beginSequence(uint32_t width, uint32_t height, Quality preset, bool temporalFilter,
                       std::string* error) override;
    bool renderFrame(const SuiteFrame& frame, SuiteOutputs* out, std::string* error) override;
    void endSequence() override;
    std::vector<std::string> takeProblems() override;

  private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace tyndall::suite
