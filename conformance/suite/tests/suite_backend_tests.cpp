// The runner through fake SuiteBackends on a stored case: one that returns the reference itself
// (every metric 0, the case passes) and one that returns NaN (the case fails on its NaN count).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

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
    bool beginSequence(uint32_t width, uint32_t height, Quality, std::string*) override {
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
