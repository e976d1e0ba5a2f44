// A comparison method the suite measures beside Tyndall's presets (the method axis of a run:
// RunOptions::peers): what a team would otherwise ship, e.g. a per-pixel ray march or a froxel
// grid, at a ladder of its own settings. The suite ships them for Vulkan (conformance/peers).
//
// Peer results are measurements, not pass/fail: they are compared with the same references and
// metrics as the presets, and never judged against the presets' tolerances; a peer that fails to
// render, or whose result has a NaN or Inf, is reported as failed. A frame the method cannot
// render (a light type it does not implement) is a skipped result with the reason.
//
// Contract: single-threaded; no call throws; failures return false and set *error.
#pragma once

#include <string>
#include <vector>

#include "tyndall/suite/suite_backend.h"

namespace tyndall::suite {

class PeerBackend {
  public:
    virtual ~PeerBackend() = default;

    // The method's short name for reports and the CLI, e.g. "march".
    virtual std::string method() const = 0;
    // The settings a run measures, cheapest first, as labels ("march 64"); full: the whole
    // ladder, otherwise the method's usual default alone.
    virtual std::vector<std::string> settings(bool full) const = 0;
    // Empty when the method can render `frame`, else why not (one line, for the skipped result).
    virtual std::string unsupportedReason(const SuiteFrame& frame) const = 0;
    // Renders one frame at the setting with that label: in-scatter, transmittance and composite
    // (colour · T + L) of the frame's size. gpu.totalMs (valid) is the method's own time: its
    // passes in one command buffer, host time from submission to the fence (no uploads, no
    // readback; a CPU device's timestamps misread compute after graphics work), the stage it
    // charts and compares on; cpuMs the whole call.
    virtual bool render(const SuiteFrame& frame, const std::string& setting, SuiteOutputs* out,
                        std::string* error) = 0;
    // What the method's own checking (a validation layer) reported since the last call.
    virtual std::vector<std::string> takeProblems() { return {}; }
};

} // namespace tyndall::suite
