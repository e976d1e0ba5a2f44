// A backend whose in-scatter is 10 % too bright must fail every preset of every fast case: the
// bounds must mean something at the coarse presets too (docs/conformance.md). The same wrapper
// with scale 1 must pass, so the failure is the brightness and not the wrapper.
#include <catch2/catch.hpp>

#include <string>

#include "fast_cases.h"
#include "tyndall/suite/runner.h"
#include "tyndall/suite/vulkan_suite_backend.h"

using namespace tyndall;
using namespace tyndall::suite;

namespace {

// The Vulkan backend with its in-scatter scaled by `scale` (and the composite by the same L).
class ScaledBackend : public SuiteBackend {
  public:
    ScaledBackend(VulkanSuiteBackend& inner, float scale) : inner_(inner), scale_(scale) {}
    std::string name() const override { return inner_.name() + " x" + std::to_string(scale_); }
    std::string device() const override { return inner_.device(); }
    bool beginSequence(uint32_t w, uint32_t h, Quality q, bool temporalFilter,
                       std::string* error) override {
        return inner_.beginSequence(w, h, q, temporalFilter, error);
    }
    bool renderFrame(const SuiteFrame& frame, SuiteOutputs* out, std::string* error) override {
        if (!inner_.renderFrame(frame, out, error)) return false;
        for (size_t i = 0; i < out->inScatter.data.size(); ++i) {
            const float extra = (scale_ - 1.0f) * out->inScatter.data[i];
            out->inScatter.data[i] += extra;
            if (i < out->composite.data.size()) out->composite.data[i] += extra;
        }
        return true;
    }
    void endSequence() override { inner_.endSequence(); }
    std::vector<std::string> takeProblems() override { return inner_.takeProblems(); }

  private:
    VulkanSuiteBackend& inner_;
    float scale_;
};

// Every preset, one frame a case: brightness is a per-frame property.
report::RunResult runFast(VulkanSuiteBackend& vulkan, float scale) {
    ScaledBackend backend(vulkan, scale);
    return test::runFastCases(backend,
                              {Quality::Low, Quality::Medium, Quality::High, Quality::Ultra});
}

} // namespace

TEST_CASE("a backend 10 % too bright fails every preset of every fast case") {
    VulkanSuiteBackend vulkan;
    std::string error;
    INFO(error);
    // Without the validation layer: the fast subset runs these cases under it already.
    REQUIRE(vulkan.create(false, &error));

    const report::RunResult exact = runFast(vulkan, 1.0f);
    REQUIRE(exact.cases.size() >= 4 * 2);
    for (const report::CaseResult& r : exact.cases) {
        INFO(r.caseName << " " << r.preset << " unscaled");
        for (const std::string& f : r.failures)
            INFO(f);
        CHECK(r.passed);
    }

    const report::RunResult bright = runFast(vulkan, 1.1f);
    REQUIRE(bright.cases.size() == exact.cases.size());
    for (const report::CaseResult& r : bright.cases) {
        INFO(r.caseName << " " << r.preset << " 10 % bright: SMAPE " << r.smape << ", median "
                        << r.p50RelativeError << ", p99 " << r.p99RelativeError);
        if (r.caseName == "zero_density") {
            // No medium: L is exactly 0 and so is 1.1 L. Nothing is there to detect, and that it
            // is exactly nothing is what the case checks.
            CHECK(r.smape == 0.0);
            CHECK(r.passed);
            continue;
        }
        CHECK_FALSE(r.passed);
    }
    CHECK(vulkan.finish().empty());
}
