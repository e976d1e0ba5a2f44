// tyndall-bench's peer methods (conformance/peers: a per-pixel ray march, a froxel grid): their
// figures per case and setting, measured in the same rounds as the presets, and the comparison
// the benchmark prints (docs/benchmark.md "Peer methods"): for each preset, the cheapest setting
// of each peer whose error is equal or lower, and the time ratio between them.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "tyndall/image/metrics.h"
#include "tyndall/peers/peer_settings.h"
#include "json.h" // conformance/report's writer (see tools/CMakeLists.txt)

namespace tyndall::bench {

struct CaseResult;
struct BenchRun;

// One peer setting on one case: host times (vkQueueSubmit to the fence) are medians over the
// measured frames, the error the last frame's.
struct PeerResult {
    peers::PeerSetting setting;
    std::string label;      // peers::settingLabel
    uint32_t frames = 0;    // measured frames
    double hostMs = 0.0;    // median host time of the method's passes
    double hostRatio = 0.0; // hostMs / the reference pass's host median
    image::Metrics error;
};

// A method the benchmark could not run on a case, and why (e.g. a light type it lacks).
struct PeerSkip {
    std::string method;
    std::string reason;
};

// For one preset of one case and one peer method: the cheapest of its settings whose SMAPE is at
// most the preset's, or within 1 % of it (null: none on the ladder reaches it), and the time
// ratio peer / preset of host medians measured in the same rounds.
struct PeerMatch {
    const PeerResult* match = nullptr;
    double timeRatio = 0.0; // match->hostMs / preset host ms
    const PeerResult* finest = nullptr; // the setting of least SMAPE (when none matches)
};
PeerMatch matchPreset(const CaseResult& c, size_t preset, peers::PeerMethod method);

// The peers' rows, the comparison per case and preset, and the goals of docs/benchmark.md
// (met or not) over the cases that ran.
void printPeerTables(FILE* out, const BenchRun& run);
report::json::Value peersJson(const CaseResult& c);

} // namespace tyndall::bench
