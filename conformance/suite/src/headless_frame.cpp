#include "tyndall/suite/headless_frame.h"

namespace tyndall::suite {

std::vector<vk::headless::FrameLight> headlessLights(const SuiteFrame& frame) {
    std::vector<vk::headless::FrameLight> lights;
    for (const SuiteLight& l : frame.lights)
        lights.push_back({l.light, l.shadowMap, l.shadowDesc});
    return lights;
}

vk::headless::FrameInputs headlessInputs(const SuiteFrame& frame) {
    vk::headless::FrameInputs inputs;
    inputs.viewer = frame.viewer;
    inputs.medium = frame.medium;
    inputs.depth = frame.depth;
    inputs.colour = frame.colour;
    inputs.lights = headlessLights(frame);
    return inputs;
}

} // namespace tyndall::suite
