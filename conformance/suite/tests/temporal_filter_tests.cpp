// Temporal stability of the foliage-sunset case with the temporal filter on, as an engine runs it
// (run --temporal-filter): under the suite's sub-pixel camera jitter, the p99 of the visible
// frame-to-frame change at each preset that downsamples stays within the ground truth's own p99
// change + 1 % of the display range (issue "Fast at every preset", item 7).
//
// The unit: the change is measured on the display (image::displayValue: exposure, tone curve,
// sRGB), in [0, 1]; 1 % of that range is 0.01, i.e. 2.55 8-bit steps (one step is 1/255). The
// bound is the statement in these units, not a margin fitted to a measurement. It
// compares p99s because the truth's own change is large on this case (silhouettes of leaves move
// under the jitter: its p99 is ~107 steps): the filter must not add visible change on top of it.
#include <catch2/catch.hpp>

#include <string>

#include "tyndall/image/temporal_stability.h"
#include "tyndall/suite/runner.h"
#include "tyndall/suite/vulkan_suite_backend.h"

using namespace tyndall;
using namespace tyndall::suite;

namespace {

// 1 % of the display range [0, 1] (= 2.55 display steps of image::kDisplayStep = 1/255).
constexpr double kOnePercentOfDisplay = 0.01;

} // namespace

TEST_CASE("sunset_woods with the temporal filter: p99 change within the truth's + 1 % at Low, "
          "Medium, High") {
    VulkanSuiteBackend vulkan;
    std::string error;
    INFO(error);
    REQUIRE(vulkan.create(true, &error)); // under the validation layer: its messages fail the case
    RunOptions o;
    o.casesDir = TYNDALL_CASES_DIR;
    o.outDir.clear();
    o.caseNames = {"sunset_woods"}; // at its stored size (320 x 180)
    o.presets = {Quality::Low, Quality::Medium, Quality::High};
    o.temporalFrames = 8; // as --full: 7 frame pairs
    o.temporalFilter = true;
    o.progress = nullptr;
    report::RunResult run;
    RunSummary summary;
    REQUIRE(runSuite(vulkan, o, &run, &summary, &error));
    const std::vector<std::string> late = vulkan.finish();
    for (const std::string& problem : late)
        INFO(problem);
    CHECK(late.empty());

    REQUIRE(run.cases.size() == 3);
    for (const report::CaseResult& r : run.cases) {
        const report::TemporalStability& t = r.temporal;
        INFO(r.preset << ": p99 change " << t.p99Change / image::kDisplayStep << " steps, truth "
                      << t.truthP99Change / image::kDisplayStep << "; mean "
                      << t.meanChange / image::kDisplayStep << ", truth "
                      << t.truthMeanChange / image::kDisplayStep);
        for (const std::string& f : r.failures)
            INFO(f);
        REQUIRE(t.measured);
        CHECK(t.filtered);
        CHECK(t.frames == 8);
        CHECK(t.p99Change <= t.truthP99Change + kOnePercentOfDisplay);
        // The case's own bounds (its manifest's, the mean change's among them, and no
        // validation or Tyndall messages) hold with the filter on too.
        CHECK(r.passed);
    }
}
