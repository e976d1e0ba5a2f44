// Running the suite: each selected case's stored inputs through a SuiteBackend at each selected
// preset, compared with the stored references; results, images, chart and report written to a
// folder (docs/conformance.md).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "tyndall/presets.h"
#include "tyndall/report/results.h"
#include "tyndall/suite/peer_backend.h"
#include "tyndall/suite/suite_backend.h"

namespace tyndall::suite {

struct RunOptions {
    std::string casesDir = "conformance/cases";
    std::string outDir = "out/conformance"; // empty: write nothing
    std::vector<std::string> caseNames;     // empty: every case (subject to tags)
    std::vector<std::string> tags;          // a case runs when it has any of them; empty: all
    std::vector<Quality> presets;           // empty: ultra, or all four with `full`
    bool full = false;
    // The method axis. tyndall: the presets above through the SuiteBackend. peers: comparison
    // methods (not owned; they may render on the backend's device), each at its settings
    // (PeerBackend::settings(full): the ladder with `full`, else its default), after the presets
    // of each case, with the same references and metrics, never judged against the tolerances.
    bool tyndall = true;
    std::vector<PeerBackend*> peers;
    // Jittered frames compared for temporal stability after warmupFrames; 0: not measured (the
    // temporal bounds are then not checked, and the case result says so). < 0: 4, or 8 with full.
    int temporalFrames = -1;
    uint32_t warmupFrames = 2;
    // Temporal stability with ContextDesc::temporalFilter on, the way an engine runs it: one
    // sequence of its own per case and preset (the accuracy frame stays the preset's unfiltered
    // result), each frame's viewer carrying the engine's jitter (jitterX/Y), the previous
    // unjittered view-projection and resetHistory on the first frame; the jitter sequence is
    // replayed until the filter has settled (filterWarmupFrames) before the measured frames.
    bool temporalFilter = false;
    // The HDR-FLIP helper (tools/hdr_flip.py); empty: <casesDir>/../../tools/hdr_flip.py.
    std::string flipScript;
    FILE* progress = stderr; // one line per case and preset; null: quiet
    unsigned threads = 0;    // baker and integrator threads, 0: hardware concurrency
};

// What the run did besides the results: for the CLI's summary.
struct RunSummary {
    uint32_t passed = 0, failed = 0;
    uint32_t skippedResults = 0; // peer results a method could not render (CaseResult::skipReason)
    std::vector<std::string> skipped; // what --full would have added, one line each
    bool flipAvailable = false;
};

// Runs the suite. Returns false (and sets *error) only when it could not run: unreadable cases or
// manifests, a backend that fails to render, outputs it cannot write. Failed cases are results,
// not errors: see RunResult and the summary. Never throws.
bool runSuite(SuiteBackend& backend, const RunOptions& options, report::RunResult* run,
              RunSummary* summary, std::string* error);

// The radical inverse of `index` in `base` (the Halton sequence), in [0, 1). The jitter of
// temporal frame k is (halton(k + 1, 2) - 0.5, halton(k + 1, 3) - 0.5) pixels.
double halton(uint32_t index, uint32_t base);

// Frames the temporal filter runs before its output is measured, for a history weight
// temporalFactor = a in [0, 1): history' = mix(current, history, a), so after n frames the state
// the history restarted from weighs a^n in the output (the neighbourhood clamp only lowers it).
// The least n with a^n <= 1 % (kFilterSettledWeight), the unit the temporal bounds are stated in:
// 44 frames at a = 0.9 (Low), 29 at 0.85 (Medium), 21 at 0.8 (High), 0 at a = 0.
constexpr double kFilterSettledWeight = 0.01;
uint32_t filterWarmupFrames(float temporalFactor);

} // namespace tyndall::suite
