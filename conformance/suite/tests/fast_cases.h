// The suite's fast cases (tag `fast`, 320 x 180) through a backend at the given presets, one frame
// each: for tests of per-frame properties (brightness, the composite), no temporal sequence, no
// files written, no progress printed. Requires that the run completes; its verdicts are the
// caller's to check.
#pragma once

#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

#include "tyndall/suite/runner.h"

namespace tyndall::suite::test {

inline report::RunResult runFastCases(SuiteBackend& backend, std::vector<Quality> presets) {
    RunOptions o;
    o.casesDir = TYNDALL_CASES_DIR;
    o.outDir.clear();
    o.tags = {"fast"};
    o.presets = std::move(presets);
    o.temporalFrames = 0;
    o.progress = nullptr;
    report::RunResult run;
    RunSummary summary;
    std::string error;
    INFO(error);
    REQUIRE(runSuite(backend, o, &run, &summary, &error));
    return run;
}

} // namespace tyndall::suite::test
