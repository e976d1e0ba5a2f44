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
#include "tyndall/suite/suite_backend.h"

namespace tyndall::suite {

struct RunOptions {
    std::string casesDir = "conformance/cases";
    std::string outDir = "out/conformance"; // empty: write nothing
    std::vector<std::string> caseNames;     // empty: every case (subject to tags)
    std::vector<std::string> tags;          // a case runs when it has any of them; empty: all
    std::vector<Quality> presets;           // empty: ultra, or all four with `full`
    bool full = false;
    // Jittered frames compared for temporal stability after warmupFrames; 0: not measured (the
    // temporal bounds are then not checked, and the case result says so). < 0: 4, or 8 with full.
    int temporalFrames = -1;
    uint32_t warmupFrames = 2;
    // The HDR-FLIP helper (tools/hdr_flip.py); empty: <casesDir>/../../tools/hdr_flip.py.
    std::string flipScript;
    FILE* progress = stderr; // one line per case and preset; null: quiet
    unsigned threads = 0;    // baker and integrator threads, 0: hardware concurrency
};

// What the run did besides the results: for the CLI's summary.
struct RunSummary {
    uint32_t passed = 0, failed = 0;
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

} // namespace tyndall::suite
