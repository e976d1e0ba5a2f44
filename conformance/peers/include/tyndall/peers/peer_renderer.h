// The peer methods on the Vulkan headless device the suite and the benchmark already use
// (tyndall::vk::headless::Device): compute passes over storage buffers, the frame's camera depth
// and shadow maps copied in once per frame, the result read back. Every light type and shadow
// layout (directional: Single, cascades, none; spot: its perspective map; omni: cube, dual
// paraboloid, none), up to 32 lights; unsupportedReason says when a frame exceeds that, for the
// caller to report the case as skipped.
//
// Single-threaded. No call throws; failures return false and set *error. The Device must outlive
// the renderer.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tyndall/image/image.h"
#include "tyndall/peers/peer_settings.h"
#include "tyndall/vulkan/frame_renderer.h"
#include "tyndall/vulkan/headless.h"

namespace tyndall::peers {

struct PeerOutputs {
    image::Image inScatter;     // 3 channels, L, W·m⁻²·sr⁻¹
    image::Image transmittance; // 3 channels, T = e^{-σt d}
    // Host time from vkQueueSubmit of the method's passes (one command buffer) to its fence,
    // milliseconds: the cost to compare with (on a CPU device, the rendering itself).
    double hostMs = 0.0;
};

// Empty when the peer methods can render a frame with these lights, else the reason, one line
// ("33 lights (the peer methods take up to 32)").
std::string unsupportedReason(const std::vector<vk::headless::FrameLight>& lights);

class PeerRenderer {
  public:
    PeerRenderer();
    ~PeerRenderer();
    PeerRenderer(const PeerRenderer&) = delete;
    PeerRenderer& operator=(const PeerRenderer&) = delete;

    // Pipelines and the descriptor set on `device`.
    bool create(vk::headless::Device& device, std::string* error);
    void destroy();

    // Takes a frame's viewer, medium, camera depth and lights (volume and postprocess are not
    // used; the depth bias is 0, as in the suite's references) and copies the depth and shadow
    // maps into the renderer's buffers. Fails with unsupportedReason for lights it cannot render.
    bool setFrame(const vk::headless::FrameInputs& inputs, std::string* error);
    // Renders the frame last set with `setting` and reads the result back.
    bool render(const PeerSetting& setting, PeerOutputs* out, std::string* error);

  private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace tyndall::peers
