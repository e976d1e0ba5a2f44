// The temporal stability check end to end on sunset_town: a backend that renders the ground truth
// of every frame it is given (so its jittered sequence is the truth's own) passes, and the same
// backend with a visible flicker added fails. The flicker is what the bounds exist for; the
// truth's own change under the jitter is what they must not mistake for flicker.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <string>

#include "tyndall/image/temporal_stability.h"
#include "tyndall/suite/bless.h"
#include "tyndall/suite/case_data.h"
#include "tyndall/suite/derive.h"
#include "tyndall/suite/runner.h"

using namespace tyndall;
using namespace tyndall::suite;

namespace {

constexpr const char* kCase = "sunset_town";

class TruthBackend : public SuiteBackend {
  public:
    // flicker: the in-scatter of the jittered frames is scaled by 1 + flicker, 1 - flicker, ...
    // alternately (a frame-to-frame change of 2 · flicker of the in-scatter); noise: each of
    // their samples by 1 + noise · u, u uniform in [-1, 1], new every frame. The main frame is
    // left alone so that only the temporal bounds can see either.
    TruthBackend(const CaseData& c, double flicker, double noise = 0.0)
        : case_(c), flicker_(flicker), noise_(noise) {}
    std::string name() const override { return "truth"; }
    std::string device() const override { return "the ground-truth integrator"; }
    bool beginSequence(uint32_t, uint32_t, Quality, bool, std::string*) override {
        jittered_ = 0;
        return true;
    }
    bool renderFrame(const SuiteFrame& frame, SuiteOutputs* out, std::string* error) override {
        truth::Options options;
        options.relativeTolerance = case_.manifest.provenance.relativeTolerance;
        truth::Result result;
        if (!integrateTruth(case_.scene, frame.viewer, *frame.depth, case_.shadowMaps,
                            case_.shadowDescs, options, &result, error))
            return false;
        if (frame.inScatterOnly) {
            const double scale = 1.0 + (jittered_++ % 2 == 0 ? flicker_ : -flicker_);
            for (float& v : result.inScatter.data) {
                // A 64-bit LCG (Knuth's MMIX constants): deterministic, the top 53 bits uniform.
                random_ = random_ * 6364136223846793005ull + 1442695040888963407ull;
                const double u = double(random_ >> 11) / double(1ull << 53) * 2.0 - 1.0;
                v = float(v * scale * (1.0 + noise_ * u));
            }
        }
        out->composite = composite(*frame.colour, result.transmittance, result.inScatter);
        out->inScatter = std::move(result.inScatter);
        out->transmittance = std::move(result.transmittance);
        return true;
    }
    void endSequence() override {}

  private:
    const CaseData& case_;
    double flicker_, noise_;
    int jittered_ = 0;
    uint64_t random_ = 1;
};

report::CaseResult runWith(double flicker, double noise = 0.0) {
    CaseData c;
    std::string error;
    INFO(error);
    REQUIRE(loadCase(TYNDALL_CASES_DIR, kCase, &c, &error));
    TruthBackend backend(c, flicker, noise);
    RunOptions o;
    o.casesDir = TYNDALL_CASES_DIR;
    o.outDir.clear();
    o.caseNames = {kCase};
    o.presets = {Quality::Ultra};
    o.temporalFrames = 4; // as the fast subset
    o.progress = nullptr;
    report::RunResult run;
    RunSummary summary;
    REQUIRE(runSuite(backend, o, &run, &summary, &error));
    REQUIRE(run.cases.size() == 1);
    REQUIRE(run.cases[0].temporal.measured);
    return run.cases[0];
}

double steps(double displayChange) { return displayChange / image::kDisplayStep; }

// Nothing but the temporal mean bound may fail: the main frame is the truth's.
void checkFailsTemporalMeanOnly(const report::CaseResult& r) {
    const double excess = r.temporal.meanChange - r.temporal.truthMeanChange;
    INFO("mean change " << steps(r.temporal.meanChange) << " steps, the truth's "
                        << steps(r.temporal.truthMeanChange) << ", excess " << steps(excess)
                        << " steps (bound " << kMeanFlickerSteps << ")");
    CHECK_FALSE(r.passed);
    bool temporalFailure = false;
    for (const std::string& f : r.failures) {
        INFO(f);
        CHECK(f.rfind("temporal", 0) == 0);
        temporalFailure = temporalFailure || f.rfind("temporal mean change", 0) == 0;
    }
    CHECK(temporalFailure);
    CHECK(steps(excess) > kMeanFlickerSteps);
}

} // namespace

TEST_CASE("the truth's own jittered sequence passes, and its change is a sane number") {
    const report::CaseResult r = runWith(0.0);
    INFO("sunset_town truth: mean change " << steps(r.temporal.truthMeanChange)
                                           << " display steps, p99 "
                                           << steps(r.temporal.truthP99Change) << " steps");
    for (const std::string& f : r.failures)
        INFO(f);
    CHECK(r.passed);
    // The backend's frames are the truth's: the same sequence, the same change.
    CHECK(r.temporal.meanChange == r.temporal.truthMeanChange);
    CHECK(r.temporal.p99Change == r.temporal.truthP99Change);
    // Under sub-pixel jitter of a static scene only pixels on edges change, each by at most the
    // display range (1): the mean is at most the fraction of edge samples, a few percent at
    // 320 x 180. The relative radiance measure this replaced read 15.9 (1,590 %) here.
    CHECK(r.temporal.truthMeanChange > 0.0);
    CHECK(r.temporal.truthMeanChange < 0.05);
    WARN("sunset_town truth temporal change: mean " << steps(r.temporal.truthMeanChange)
                                                    << " steps, p99 "
                                                    << steps(r.temporal.truthP99Change)
                                                    << " steps");
}

TEST_CASE("a visible flicker of the in-scatter fails the temporal bounds") {
    // +-2 % of the in-scatter, alternating: a 4 % step of the in-scatter from frame to frame, twice
    // the ~2 % luminance step (Weber fraction) at which a change is seen, in every lit pixel.
    checkFailsTemporalMeanOnly(runWith(0.02));
}

TEST_CASE("visible per-pixel noise of the in-scatter fails the temporal bounds") {
    // +-6 % uniform per sample, new every frame: two independent draws differ by 2/3 · 6 % = 4 %
    // on average, the same mean step as the flicker above, but as grain rather than a pulse.
    checkFailsTemporalMeanOnly(runWith(0.0, 0.06));
}
