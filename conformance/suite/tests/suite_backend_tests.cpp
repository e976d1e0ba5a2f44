// The runner through fake SuiteBackends on a stored case: one that returns the reference itself
// (every metric 0, the case passes) and one that returns NaN (the case fails on its NaN count);
// one that records what it is asked to render (the temporal filter's sequence).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "tyndall/scene/scene.h"
#include "tyndall/suite/case_data.h"
#include "tyndall/suite/runner.h"

using namespace tyndall;
using namespace tyndall::suite;

namespace {

constexpr const char* kCase = "sunset_town";

// Gives back the case's stored references whatever it is asked to render.
class ReferenceBackend : public SuiteBackend {
  public:
    explicit ReferenceBackend(const CaseData& c) : case_(c) {}
    std::string name() const override { return "fake"; }
    std::string device() const override { return "the stored references"; }
    bool beginSequence(uint32_t width, uint32_t height, Quality, bool, std::string*) override {
        began = width == case_.scene.camera.width && height == case_.scene.camera.height;
        return true;
    }
    bool renderFrame(const SuiteFrame& frame, SuiteOutputs* out, std::string*) override {
        framesSeen += frame.depth && frame.colour && frame.lights.size() == 1 &&
                      frame.lights[0].shadowMap != nullptr;
        out->inScatter = case_.inScatter;
        out->transmittance = case_.transmittance;
        out->composite = case_.composite;
        out->gpu.valid = true;
        out->gpu.totalMs = out->gpu.renderVolumeMs = 1.0;
        out->cpuMs = 2.0;
        poison(out);
        return true;
    }
    void endSequence() override {}
    std::vector<std::string> takeProblems() override { return problems; }

    bool began = false;
    int framesSeen = 0;
    std::vector<std::string> problems;

  protected:
    virtual void poison(SuiteOutputs*) {}
    const CaseData& case_;
};

class NanBackend : public ReferenceBackend {
  public:
    using ReferenceBackend::ReferenceBackend;

  private:
    void poison(SuiteOutputs* out) override {
        out->inScatter.at(3, 4, 1) = std::numeric_limits<float>::quiet_NaN();
        out->inScatter.at(5, 6, 0) = std::numeric_limits<float>::infinity();
    }
};

RunOptions options() {
    RunOptions o;
    o.casesDir = TYNDALL_CASES_DIR;
    o.outDir.clear(); // write nothing
    o.caseNames = {kCase};
    o.temporalFrames = 0;
    o.progress = nullptr;
    return o;
}

CaseData storedCase() {
    CaseData c;
    std::string error;
    INFO(error);
    REQUIRE(loadCase(TYNDALL_CASES_DIR, kCase, &c, &error));
    return c;
}

} // namespace

TEST_CASE("a backend that returns the reference passes with every metric 0") {
    const CaseData c = storedCase();
    ReferenceBackend backend(c);
    report::RunResult run;
    RunSummary summary;
    std::string error;
    INFO(error);
    REQUIRE(runSuite(backend, options(), &run, &summary, &error));
    CHECK(backend.began);
    CHECK(backend.framesSeen == 1);
    REQUIRE(run.cases.size() == 1);
    const report::CaseResult& r = run.cases[0];
    CHECK(r.caseName == kCase);
    CHECK(r.preset == "ultra");
    CHECK(r.backend == "fake");
    CHECK(r.smape == 0.0);
    CHECK(r.relMse == 0.0);
    CHECK(r.p99RelativeError == 0.0);
    CHECK(r.maxAbsoluteError == 0.0);
    CHECK(r.nanInfCount == 0);
    CHECK(r.gpu.valid);
    CHECK(r.cpuMs == 2.0);
    CHECK_FALSE(r.temporal.measured);
    CHECK(r.passed);
    CHECK(r.failures.empty());
    CHECK(summary.passed == 1);
    CHECK(summary.failed == 0);
}

TEST_CASE("a backend that returns NaN fails on its NaN/Inf count") {
    const CaseData c = storedCase();
    NanBackend backend(c);
    report::RunResult run;
    RunSummary summary;
    std::string error;
    REQUIRE(runSuite(backend, options(), &run, &summary, &error));
    REQUIRE(run.cases.size() == 1);
    const report::CaseResult& r = run.cases[0];
    CHECK(r.nanInfCount == 2);
    CHECK_FALSE(r.passed);
    REQUIRE_FALSE(r.failures.empty());
    CHECK(r.failures[0].find("NaN") != std::string::npos);
    CHECK(summary.failed == 1);
}

TEST_CASE("a problem the backend's own checking reports fails the case") {
    const CaseData c = storedCase();
    ReferenceBackend backend(c);
    backend.problems = {"the validation layer reported 1 message(s)"};
    report::RunResult run;
    RunSummary summary;
    std::string error;
    REQUIRE(runSuite(backend, options(), &run, &summary, &error));
    REQUIRE(run.cases.size() == 1);
    CHECK_FALSE(run.cases[0].passed);
    CHECK(run.cases[0].failures.back() == "fake: the validation layer reported 1 message(s)");
}

TEST_CASE("every preset is run with --full, and unknown cases are an error") {
    const CaseData c = storedCase();
    ReferenceBackend backend(c);
    RunOptions o = options();
    o.full = true;
    report::RunResult run;
    RunSummary summary;
    std::string error;
    REQUIRE(runSuite(backend, o, &run, &summary, &error));
    REQUIRE(run.cases.size() == 4);
    CHECK(run.cases[0].preset == "low");
    CHECK(run.cases[3].preset == "ultra");
    CHECK(summary.skipped.empty());
    o.caseNames = {"no_such_case"};
    CHECK_FALSE(runSuite(backend, o, &run, &summary, &error));
    CHECK(error.find("no_such_case: no such case") != std::string::npos);
}

TEST_CASE("the Halton jitter sequence") {
    CHECK(halton(1, 2) == 0.5);
    CHECK(halton(2, 2) == 0.25);
    CHECK(halton(3, 2) == 0.75);
    CHECK(halton(1, 3) == Approx(1.0 / 3.0));
    CHECK(halton(2, 3) == Approx(2.0 / 3.0));
    CHECK(halton(4, 3) == Approx(1.0 / 9.0 + 1.0 / 3.0));
}

namespace {

// Records what the runner asks for: each sequence's temporalFilter flag and each frame's viewer.
class RecordingBackend : public ReferenceBackend {
  public:
    using ReferenceBackend::ReferenceBackend;
    bool beginSequence(uint32_t width, uint32_t height, Quality preset, bool temporalFilter,
                       std::string* error) override {
        sequences.push_back({temporalFilter, {}, {}});
        return ReferenceBackend::beginSequence(width, height, preset, temporalFilter, error);
    }
    bool renderFrame(const SuiteFrame& frame, SuiteOutputs* out, std::string* error) override {
        sequences.back().viewers.push_back(frame.viewer);
        sequences.back().inScatterOnly.push_back(frame.inScatterOnly);
        return ReferenceBackend::renderFrame(frame, out, error);
    }
    struct Sequence {
        bool temporalFilter;
        std::vector<ViewerDesc> viewers;
        std::vector<bool> inScatterOnly;
    };
    std::vector<Sequence> sequences;
};

// viewProjection with the engine jitter taken out the way ViewerDesc documents it: the image
// moved by +jitter pixels is an NDC translation of 2 · jitter / size applied after the matrix.
double maxDifferenceWithoutJitter(const ViewerDesc& v) {
    double worst = 0.0;
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row) {
            double m = double(v.viewProjection.m[column * 4 + row]);
            const double w = double(v.viewProjection.m[column * 4 + 3]);
            if (row == 0) m -= 2.0 * double(v.jitterX) / double(v.viewport.width) * w;
            if (row == 1) m -= 2.0 * double(v.jitterY) / double(v.viewport.height) * w;
            const double expected = double(v.previousViewProjection.m[column * 4 + row]);
            worst = std::max(worst, std::fabs(m - expected));
        }
    return worst;
}

} // namespace

TEST_CASE("the settling rule of the temporal filter's warm-up") {
    // a^n <= 1 % < a^(n-1): the least n at which the restart state weighs at most 1 %.
    for (float a : {0.5f, 0.8f, 0.85f, 0.9f, 0.95f}) {
        const uint32_t n = filterWarmupFrames(a);
        INFO("a = " << a << ", n = " << n);
        CHECK(std::pow(double(a), double(n)) <= kFilterSettledWeight);
        CHECK(std::pow(double(a), double(n) - 1.0) > kFilterSettledWeight);
    }
    CHECK(filterWarmupFrames(0.9f) == 44);
    CHECK(filterWarmupFrames(0.85f) == 29);
    CHECK(filterWarmupFrames(0.8f) == 21);
    CHECK(filterWarmupFrames(0.0f) == 0);
}

TEST_CASE("with --temporal-filter the runner drives the filter the way an engine does") {
    const CaseData c = storedCase();
    RecordingBackend backend(c);
    RunOptions o = options();
    o.presets = {Quality::Low};
    o.temporalFrames = 2;
    o.warmupFrames = 2;
    o.temporalFilter = true;
    report::RunResult run;
    RunSummary summary;
    std::string error;
    INFO(error);
    REQUIRE(runSuite(backend, o, &run, &summary, &error));
    REQUIRE(run.cases.size() == 1);
    CHECK(run.cases[0].temporal.measured);
    CHECK(run.cases[0].temporal.filtered);
    CHECK(run.cases[0].temporal.frames == 2);

    // The accuracy frame in an unfiltered sequence of its own, the jittered frames in a filtered
    // one.
    REQUIRE(backend.sequences.size() == 2);
    CHECK_FALSE(backend.sequences[0].temporalFilter);
    REQUIRE(backend.sequences[0].viewers.size() == 1);
    CHECK_FALSE(backend.sequences[0].inScatterOnly[0]);
    const RecordingBackend::Sequence& s = backend.sequences[1];
    CHECK(s.temporalFilter);
    // The prepared sequence (2 warm-up + 2 measured frames) replayed until at least
    // filterWarmupFrames(Low's 0.9) = 44 frames precede the 2 measured: 12 passes of 4.
    const uint32_t settle = filterWarmupFrames(presetPostprocess(Quality::Low).temporalFactor);
    const size_t period = 4, passes = 1 + (settle - 2 + period - 1) / period;
    REQUIRE(s.viewers.size() == passes * period);
    CHECK(s.viewers.size() - 2 >= settle);

    const Float4x4 unjittered = scene::viewerDesc(c.scene.camera).viewProjection;
    for (size_t n = 0; n < s.viewers.size(); ++n) {
        const ViewerDesc& v = s.viewers[n];
        const uint32_t k = uint32_t(n % period);
        INFO("frame " << n);
        CHECK(s.inScatterOnly[n]);
        CHECK(v.resetHistory == (n == 0));
        CHECK(v.jitterX == float(halton(k + 1, 2) - 0.5));
        CHECK(v.jitterY == float(halton(k + 1, 3) - 0.5));
        CHECK(std::memcmp(&v.previousViewProjection, &unjittered, sizeof unjittered) == 0);
        // The jitter the viewer states is the one inside its matrices: taken out, they are the
        // unjittered camera's (to float rounding of entries of magnitude <= ~2).
        CHECK(maxDifferenceWithoutJitter(v) < 1e-5);
    }
}
