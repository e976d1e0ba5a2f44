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
    // A temporal froxel setting: the frames its history held before this one (0: the first
    // after a reset, rendered from its own samples alone); 0 for every other setting.
    uint32_t historyFrames = 0;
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
    //
    // A temporal froxel setting (temporalFrames > 0) renders one frame of a sequence: its cells
    // are sampled at the frame's jitter (point n of the Halton 2, 3, 5 sequences, in cells;
    // point 0 is the centre), blended with the setting's history as PeerSetting says (weight
    // min(kHistoryWeight, n / (n + 1)) after n frames), and the blend becomes the history. The
    // history is the renderer's, one per setting (interleaved settings keep theirs), carried
    // across setFrame calls: a moved camera is reprojected through the previous frame's
    // view-projection; a new frame size or far plane empties it. The sequence's camera is the
    // caller's to move; nothing here knows a frame's time.
    bool render(const PeerSetting& setting, PeerOutputs* out, std::string* error);
    // Empties every temporal history: the next temporal frame of each setting is its first.
    void resetHistory();
    // Empties the history of `setting` alone (others keep theirs).
    void resetHistory(const PeerSetting& setting);

  private:
    struct State;
    std::unique_ptr<State> state_;
};

// The frame the suite and the benchmark measure for one setting of the frame last set: one
// frame; for a temporal froxel setting the last of temporalFrames frames of the static frame from
// an empty history (the jitter advancing, the history carried), with hostMs the median of those
// frames' host times, one frame's cost in steady state.
bool renderMeasured(PeerRenderer& renderer, const PeerSetting& setting, PeerOutputs* out,
                    std::string* error);

} // namespace tyndall::peers
