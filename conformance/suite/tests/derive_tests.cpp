// The tolerance rule of docs/conformance.md, on measured numbers written out here, and the
// rewriting of a manifest's derived lines.
#include <catch2/catch.hpp>

#include <string>

#include "tyndall/image/temporal_stability.h"
#include "tyndall/suite/derive.h"

using namespace tyndall;
using namespace tyndall::suite;

namespace {

report::CaseResult measuredCase(double smape, double fractionOff, double meanExcessSteps,
                                double p99ExcessSteps) {
    report::CaseResult r;
    r.caseName = "c";
    r.smape = smape;
    r.fractionOff = fractionOff;
    r.temporal.measured = true;
    r.temporal.truthMeanChange = 2.0 * image::kDisplayStep;
    r.temporal.truthP99Change = 100.0 * image::kDisplayStep;
    r.temporal.meanChange = r.temporal.truthMeanChange + meanExcessSteps * image::kDisplayStep;
    r.temporal.p99Change = r.temporal.truthP99Change + p99ExcessSteps * image::kDisplayStep;
    return r;
}

} // namespace

TEST_CASE("roundUp2 rounds up to two significant digits") {
    CHECK(roundUp2(0.0543) == 0.055);
    CHECK(roundUp2(0.055) == 0.055);
    CHECK(roundUp2(0.0050001) == 0.0051);
    CHECK(roundUp2(0.25 / 255.0) == 0.00099);
    CHECK(roundUp2(12.1) == 13.0);
    CHECK(roundUp2(0.0) == 0.0);
}

TEST_CASE("derived bounds: a preset with few boundary samples gets every bound") {
    // sunset_town at medium, as measured: 1.9 % of samples off, SMAPE 0.105 %.
    DerivedTolerances d;
    std::string error;
    REQUIRE(deriveTolerances(measuredCase(0.00105, 0.019, 0.0, 0.0), Quality::Medium, nullptr,
                             nullptr, &d, &error));
    const report::Tolerances& b = d.tolerances.bounds;
    CHECK(b.smape == roundUp2(0.005 + 2.0 * 0.00105)); // 0.0071
    CHECK(b.smape == 0.0071);
    CHECK(b.p50RelativeError == 0.01); // 2 · 1.9 % < 50 %
    CHECK(b.p99RelativeError < 0.0);   // 2 · 1.9 % >= 1 %: more than 1 % may be off
    CHECK(b.maxNanInf == 0);
    CHECK(d.tolerances.transmittanceMaxAbs == 0.001);
    CHECK(b.temporalMeanChange == roundUp2(0.25 / 255.0));
    CHECK(b.temporalP99Change < 0.0); // on silhouettes: never checked (derive.h)
    CHECK(d.rationale.rfind("derived medium: 1.9 % of samples off", 0) == 0);
    // A 10 % bright backend: SMAPE >= 0.1 / 2.1 = 4.8 % on the exact samples alone, median 10 %.
    CHECK(0.1 / 2.1 > b.smape);
    CHECK(0.1 > b.p50RelativeError);
}

TEST_CASE("derived bounds: what a preset cannot reach is not checked, and says so") {
    DerivedTolerances d;
    std::string error;
    // sunset_woods at low: 85 % off, SMAPE 30 %, visible flicker of 1.6 steps beyond the truth.
    REQUIRE(deriveTolerances(measuredCase(0.301, 0.852, 1.58, 40.0), Quality::Low, nullptr, nullptr,
                             &d, &error));
    const report::Tolerances& b = d.tolerances.bounds;
    CHECK(b.p50RelativeError < 0.0);
    CHECK(b.p99RelativeError < 0.0);
    CHECK(b.smape < 0.0); // 0.005 + 2 · 0.301 is looser than the gross bound: not checked
    CHECK(b.temporalMeanChange < 0.0);
    CHECK(d.rationale.find("VISIBLE flicker") != std::string::npos);
    CHECK(d.rationale.find("median off") != std::string::npos);
    CHECK(d.rationale.find("SMAPE off") != std::string::npos);
    // Just within the gross bound with the margin: checked.
    REQUIRE(deriveTolerances(measuredCase(0.16, 0.9, 0.0, 0.0), Quality::Low, nullptr, nullptr, &d,
                             &error));
    CHECK(d.tolerances.bounds.smape == 0.33);

    report::CaseResult unmeasured = measuredCase(0.01, 0.01, 0.0, 0.0);
    unmeasured.temporal.measured = false;
    CHECK_FALSE(deriveTolerances(unmeasured, Quality::Low, nullptr, nullptr, &d, &error));
    CHECK(error.find("c low: temporal stability was not measured") != std::string::npos);
}

TEST_CASE("derived bounds: a target tightens what it is met on and leaves the rule elsewhere") {
    DerivedTolerances d;
    std::string error;
    // lamp_fence_cube at high, as measured: 4.86 % off, SMAPE 0.0861 %, p99 2.32 %. The rule
    // alone: SMAPE 0.005 + 2 · 0.000861 -> 0.0068, p99 off (2 · 4.86 % >= 1 %).
    report::CaseResult r = measuredCase(0.000861, 0.0486, 0.0, 0.0);
    r.p99RelativeError = 0.0232;
    REQUIRE(deriveTolerances(r, Quality::High, nullptr, nullptr, &d, &error));
    CHECK(d.tolerances.bounds.smape == 0.0068);
    CHECK(d.tolerances.bounds.p99RelativeError < 0.0);
    REQUIRE(deriveTolerances(r, Quality::High, nullptr, &kLocalLightHighTarget, &d, &error));
    CHECK(d.tolerances.bounds.smape == 0.005);            // met: the target is tighter
    CHECK(d.tolerances.bounds.p99RelativeError == 0.03);  // met: checked at the target
    CHECK(d.tolerances.bounds.p50RelativeError == 0.01);  // untouched by the target
    CHECK(d.rationale.find("target SMAPE 0.5 % met; target p99 3 % met") != std::string::npos);
    // spot_window at high: p99 3.09 % misses the target, so p99 keeps the rule's "off".
    r.p99RelativeError = 0.0309;
    REQUIRE(deriveTolerances(r, Quality::High, nullptr, &kLocalLightHighTarget, &d, &error));
    CHECK(d.tolerances.bounds.smape == 0.005);
    CHECK(d.tolerances.bounds.p99RelativeError < 0.0);
    CHECK(d.rationale.find("target p99 3 % missed (3.09 %)") != std::string::npos);
    // Where the rule checks p99 too: light_near_camera at high (0 % off, SMAPE 0.0117 %): the
    // rule's p99 0.05 and SMAPE 0.0053 against the target's 0.03 and 0.005.
    r = measuredCase(0.000117, 0.0, 0.0, 0.0);
    r.p99RelativeError = 0.00064;
    REQUIRE(deriveTolerances(r, Quality::High, nullptr, &kLocalLightHighTarget, &d, &error));
    CHECK(d.tolerances.bounds.p99RelativeError == 0.03);
    CHECK(d.tolerances.bounds.smape == 0.005);
    // A rule bound tighter than a met target stays.
    const AccuracyTarget loose{0.5, 0.5};
    REQUIRE(deriveTolerances(r, Quality::High, nullptr, &loose, &d, &error));
    CHECK(d.tolerances.bounds.p99RelativeError == 0.05);
    CHECK(d.tolerances.bounds.smape == 0.0053);
    // A SMAPE bound the rule turned off (beyond the gross bound) is not turned on by a target
    // the measurement misses.
    r = measuredCase(0.2, 0.9, 0.0, 0.0);
    r.p99RelativeError = 2.0;
    REQUIRE(deriveTolerances(r, Quality::Low, nullptr, &kLocalLightHighTarget, &d, &error));
    CHECK(d.tolerances.bounds.smape < 0.0);
    CHECK(d.tolerances.bounds.p99RelativeError < 0.0);
}

TEST_CASE("replaceDerivedLines replaces the derived presets' lines and keeps the rest") {
    const std::string text = "# comment\n"
                             "note n\n"
                             "rationale by hand, a sentence whose next line happens to begin\n"
                             "rationale derived from a measurement (a hand-written line)\n"
                             "rationale derived low: old\n"
                             "tolerance low smape 0.3333\n"
                             "tolerance ultra smape 0.01\n"
                             "provenance x\n";
    DerivedTolerances d;
    d.tolerances.preset = Quality::Low;
    d.tolerances.bounds.smape = 0.055;
    d.rationale = "derived low: new";
    const std::string out = replaceDerivedLines(text, {d});
    CHECK(out == "# comment\n"
                 "note n\n"
                 "rationale by hand, a sentence whose next line happens to begin\n"
                 "rationale derived from a measurement (a hand-written line)\n"
                 "rationale derived low: new\n" +
                     formatTolerance(d.tolerances) +
                     "tolerance ultra smape 0.01\n"
                     "provenance x\n");
}
