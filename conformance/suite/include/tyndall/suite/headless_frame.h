// A suite frame as the inputs of a frame on the headless Vulkan device
// (tyndall::vk::headless::FrameRenderer, and the peer methods' renderer on the same device): the
// one mapping from SuiteFrame, so every method on the device renders the same inputs.
#pragma once

#include <vector>

#include "tyndall/suite/suite_backend.h"
#include "tyndall/vulkan/frame_renderer.h"

namespace tyndall::suite {

// The frame's lights, each with its shadow map (borrowed: valid while `frame`'s are).
std::vector<vk::headless::FrameLight> headlessLights(const SuiteFrame& frame);

// The frame's viewer, medium, depth and colour (borrowed) and headlessLights(frame); volume and
// postprocess left at their defaults for the caller to set.
vk::headless::FrameInputs headlessInputs(const SuiteFrame& frame);

} // namespace tyndall::suite
