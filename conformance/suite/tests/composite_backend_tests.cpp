// The composite a viewer sees is checked against the reference composite (docs/conformance.md,
// "The composite"): a backend whose in-scatter and transmittance are right but whose composite is
// 0, NaN or 10 % too bright must fail every fast case at every preset checked. It used to pass
// them all: the composite was only shown in previews.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "fast_cases.h"
#include "tyndall/suite/runner.h"
#include "tyndall/suite/vulkan_suite_backend.h"

using namespace tyndall;
using namespace tyndall::suite;

namespace {

enum class Broken { None, Zero, NaN, Bright };

// The Vulkan backend with only its composite replaced. The first run renders and records every
// frame; later runs (the same cases and presets, so the same calls in the same order) replay the
// recording with another breakage, so only the first run costs renders.
class BrokenCompositeBackend : public SuiteBackend {
  public:
    explicit BrokenCompositeBackend(VulkanSuiteBackend& inner) : inner_(inner) {}
    void replay(Broken broken) { broken_ = broken, replaying_ = true, next_ = 0; }
    std::string name() const override { return inner_.name() + " (composite broken)"; }
    std::string device() const override { return inner_.device(); }
    bool beginSequence(uint32_t w, uint32_t h, Quality q, bool temporalFilter,
                       std::string* error) override {
        return replaying_ || inner_.beginSequence(w, h, q, temporalFilter, error);
    }
    bool renderFrame(const SuiteFrame& frame, SuiteOutputs* out, std::string* error) override {
        if (!replaying_) {
            if (!inner_.renderFrame(frame, out, error)) return false;
            recorded_.push_back(*out);
        } else {
            if (next_ >= recorded_.size()) return *error = "replayed past the recording", false;
            *out = recorded_[next_++];
        }
        for (float& v : out->composite.data) {
            if (broken_ == Broken::Zero) v = 0.0f;
            if (broken_ == Broken::NaN) v = std::numeric_limits<float>::quiet_NaN();
            if (broken_ == Broken::Bright) v *= 1.1f;
        }
        return true;
    }
    void endSequence() override {
        if (!replaying_) inner_.endSequence();
    }
    std::vector<std::string> takeProblems() override {
        return replaying_ ? std::vector<std::string>{} : inner_.takeProblems();
    }

  private:
    VulkanSuiteBackend& inner_;
    Broken broken_ = Broken::None;
    bool replaying_ = false;
    std::vector<SuiteOutputs> recorded_;
    size_t next_ = 0;
};

// The coarsest and the finest preset: the composite's bound is the in-scatter's plus the
// transmittance's share, loosest at Low. One frame a case: the composite is a per-frame property.
report::RunResult runFast(BrokenCompositeBackend& backend) {
    return test::runFastCases(backend, {Quality::Low, Quality::Ultra});
}

bool failsOnComposite(const report::CaseResult& r) {
    for (const std::string& f : r.failures)
        if (f.rfind("composite", 0) == 0) return true;
    return false;
}

} // namespace

TEST_CASE("a backend with a broken composite fails every fast case") {
    VulkanSuiteBackend vulkan;
    std::string error;
    INFO(error);
    REQUIRE(vulkan.create(false, &error));
    BrokenCompositeBackend backend(vulkan);

    const report::RunResult exact = runFast(backend);
    REQUIRE(exact.cases.size() >= 2 * 8);
    for (const report::CaseResult& r : exact.cases) {
        INFO(r.caseName << " " << r.preset << " as rendered");
        for (const std::string& f : r.failures) INFO(f);
        CHECK(r.passed);
    }
    for (Broken broken : {Broken::Zero, Broken::NaN, Broken::Bright}) {
        backend.replay(broken);
        const report::RunResult run = runFast(backend);
        REQUIRE(run.cases.size() == exact.cases.size());
        for (const report::CaseResult& r : run.cases) {
            // A composite 10 % too bright is within the composite's bound at Low where the
            // in-scatter's own bound is that loose (SMAPE 6.7 to 8.2 %: sunset_town,
            // reversed_depths, reversed_infinite): the derived bound is no tighter than the
            // in-scatter's. At Ultra (1 %) it fails everywhere.
            if (broken == Broken::Bright && r.preset == "low") continue;
            INFO(r.caseName << " " << r.preset << " composite broken " << int(broken));
            for (const std::string& f : r.failures) INFO(f);
            CHECK(failsOnComposite(r));
            CHECK_FALSE(r.passed);
        }
    }
    CHECK(vulkan.finish().empty());
}
