#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "sample_run.h"
#include "tyndall/report/results_json.h"

using namespace tyndall::report;

namespace {

RunResult trickyRun() {
    RunResult run;
    run.tyndallVersion = "0.1.0";
    run.backend = "vulkan";
    run.device = "GPU \"Quoted\" \\ back\\slash, tab\t, newline\n, bell\x07, NUL " +
                 std::string(1, '\0') + " end";
    run.startedAt = "2016-03-16T14:05:00Z";
    CaseResult a = sampleCase("sunset through the woods", "high", 1.234567890123, 0.0123);
    a.note = "unicode: σ_t → 0, 光, 😀; html <b>&amp;</b>";
    a.relMse = std::numeric_limits<double>::quiet_NaN();
    a.p99RelativeError = std::numeric_limits<double>::infinity(); // written null, read NaN
    a.maxAbsoluteError = 0.1 + 0.2;                               // needs all 17 digits
    a.p50RelativeError = 0.001;
    a.fractionOff = 1.0 / 3.0;
    a.tolerances.p50RelativeError = 0.01;
    a.nanInfCount = std::numeric_limits<uint64_t>::max();
    a.hasFlip = true;
    a.flipMean = 5e-324; // the smallest subnormal
    a.temporal = {true, 16, 0.002, 0.04, 0.001, 0.03, true};
    a.tolerances.maxNanInf = kNanInfNotChecked;
    a.tolerances.temporalP99Change = 0.05;
    a.failures = {"SMAPE 0.0123 > 0.01", "line\nbreak"};
    a.referenceImage = "images/sunset reference.png";
    a.resultImage = "images/sunset-result.png";
    run.cases.push_back(a);
    CaseResult b = sampleCase("thin walls", "low", 0.5, 0.0);
    b.gpu.valid = false;
    b.cpuMs = -0.0;
    run.cases.push_back(b);
    return run;
}

bool sameDouble(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || (a == b && std::signbit(a) == std::signbit(b));
}

void checkSameCase(const CaseResult& a, const CaseResult& b) {
    CHECK(a.caseName == b.caseName);
    CHECK(a.note == b.note);
    CHECK(a.preset == b.preset);
    CHECK(a.backend == b.backend);
    CHECK(sameDouble(a.smape, b.smape));
    CHECK(sameDouble(a.relMse, b.relMse));
    CHECK(sameDouble(a.maxAbsoluteError, b.maxAbsoluteError));
    CHECK(sameDouble(a.p50RelativeError, b.p50RelativeError));
    CHECK(sameDouble(a.fractionOff, b.fractionOff));
    CHECK(sameDouble(a.tolerances.p50RelativeError, b.tolerances.p50RelativeError));
    CHECK(a.nanInfCount == b.nanInfCount);
    CHECK(a.hasFlip == b.hasFlip);
    CHECK(sameDouble(a.flipMean, b.flipMean));
    CHECK(sameDouble(a.gpu.beginMs, b.gpu.beginMs));
    CHECK(sameDouble(a.gpu.renderVolumeMs, b.gpu.renderVolumeMs));
    CHECK(sameDouble(a.gpu.filterCompositeMs, b.gpu.filterCompositeMs));
    CHECK(sameDouble(a.gpu.totalMs, b.gpu.totalMs));
    CHECK(a.gpu.valid == b.gpu.valid);
    CHECK(sameDouble(a.cpuMs, b.cpuMs));
    CHECK(a.temporal.measured == b.temporal.measured);
    CHECK(a.temporal.frames == b.temporal.frames);
    CHECK(a.temporal.filtered == b.temporal.filtered);
    CHECK(sameDouble(a.temporal.meanChange, b.temporal.meanChange));
    CHECK(sameDouble(a.temporal.p99Change, b.temporal.p99Change));
    CHECK(sameDouble(a.temporal.truthMeanChange, b.temporal.truthMeanChange));
    CHECK(sameDouble(a.temporal.truthP99Change, b.temporal.truthP99Change));
    CHECK(sameDouble(a.tolerances.smape, b.tolerances.smape));
    CHECK(sameDouble(a.tolerances.relMse, b.tolerances.relMse));
    CHECK(sameDouble(a.tolerances.p99RelativeError, b.tolerances.p99RelativeError));
    CHECK(sameDouble(a.tolerances.maxAbsoluteError, b.tolerances.maxAbsoluteError));
    CHECK(a.tolerances.maxNanInf == b.tolerances.maxNanInf);
    CHECK(sameDouble(a.tolerances.temporalMeanChange, b.tolerances.temporalMeanChange));
    CHECK(sameDouble(a.tolerances.temporalP99Change, b.tolerances.temporalP99Change));
    CHECK(a.passed == b.passed);
    CHECK(a.failures == b.failures);
    CHECK(a.referenceImage == b.referenceImage);
    CHECK(a.resultImage == b.resultImage);
    CHECK(a.differenceImage == b.differenceImage);
}

// toJson of the sample run with `from` replaced by `to` (which must occur).
std::string edited(const std::string& from, const std::string& to) {
    std::string text = toJson(trickyRun());
    const size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

std::string readError(const std::string& text) {
    RunResult run;
    std::string error;
    return fromJson(text, &run, &error) ? std::string() : error;
}

} // namespace

TEST_CASE("results JSON round trip keeps every field, tricky strings and NaN") {
    const RunResult run = trickyRun();
    const std::string text = toJson(run);
    RunResult back;
    std::string error;
    REQUIRE(fromJson(text, &back, &error));
    CHECK(error.empty());
    CHECK(back.tyndallVersion == run.tyndallVersion);
    CHECK(back.backend == run.backend);
    CHECK(back.device == run.device);
    CHECK(back.startedAt == run.startedAt);
    REQUIRE(back.cases.size() == run.cases.size());
    // Infinity is written as null and comes back as NaN; everything else is identical.
    CHECK(std::isnan(back.cases[0].p99RelativeError));
    back.cases[0].p99RelativeError = run.cases[0].p99RelativeError;
    for (size_t i = 0; i < run.cases.size(); ++i)
        checkSameCase(back.cases[i], run.cases[i]);
    CHECK(toJson(back).size() > 0);
    // The text itself: escapes, null, exact integers and the shortest round-trip doubles.
    CHECK(text.find(R"("GPU \"Quoted\" \\ back\\slash, tab\t, newline\n, bell\u0007, NUL )"
                    R"(\u0000 end")") != std::string::npos);
    CHECK(text.find("\"relMse\": null") != std::string::npos);
    CHECK(text.find("\"nanInfCount\": 18446744073709551615") != std::string::npos);
    CHECK(text.find("\"maxAbsoluteError\": 0.30000000000000004") != std::string::npos);
    CHECK(text.find("σ_t → 0, 光, 😀") != std::string::npos); // UTF-8 stays readable
}

TEST_CASE("results JSON: an empty run round-trips") {
    RunResult back;
    back.backend = "stale";
    REQUIRE(fromJson(toJson(RunResult()), &back, nullptr));
    CHECK(back.backend.empty());
    CHECK(back.cases.empty());
}

TEST_CASE("results JSON: wrong documents are rejected naming the field, line and column") {
    CHECK(readError("{\n  \"format\": 1,\n}") == "line 3, column 1: trailing comma in an object");
    CHECK(readError("[]") == "line 1, column 1: expected an object");
    CHECK(readError(edited("\"format\": \"tyndall-conformance-results\"",
                           "\"format\": \"something-else\"")) ==
          "line 2, column 13: format: expected \"tyndall-conformance-results\"");
    CHECK(readError(edited("\"formatVersion\": 3", "\"formatVersion\": 1")) ==
          "line 3, column 20: formatVersion: version 1 is not supported (this reader knows "
          "versions 2 and 3)");
    const std::string wrongType = readError(edited("\"smape\": 0.01,", "\"smape\": \"0.01\","));
    CHECK(wrongType.find("cases[0].tolerances.smape: expected a number or null") !=
          std::string::npos);
    CHECK(wrongType.rfind("line ", 0) == 0);
    CHECK(readError(edited("\"frames\": 16", "\"frames\": 4294967296"))
              .find("cases[0].temporal.frames: expected an integer in [0, 4294967295]") !=
          std::string::npos);
    CHECK(readError(edited("\"frames\": 16", "\"frames\": 1.5"))
              .find("cases[0].temporal.frames: expected an integer") != std::string::npos);
    CHECK(readError(edited("\"passed\": false", "\"passed\": 0"))
              .find("cases[0].passed: expected true or false") != std::string::npos);
    CHECK(readError(edited("\"caseName\": \"sunset through the woods\",", ""))
              .find("cases[0]: missing key \"caseName\"") != std::string::npos);
    CHECK(readError(edited("\"cpuMs\":", "\"cpuMS\": 1, \"cpuMs\":"))
              .find("cases[0]: unknown key \"cpuMS\"") != std::string::npos);
    CHECK(readError(edited("\"failures\": [", "\"failures\": [1, "))
              .find("cases[0].failures[0]: expected a string") != std::string::npos);

    RunResult untouched;
    untouched.backend = "kept";
    CHECK_FALSE(fromJson("{", &untouched, nullptr));
    CHECK(untouched.backend == "kept");
}

TEST_CASE("results file: errors name the file") {
    const std::string path = (scratchFolder() / "results.json").string();
    std::string error;
    REQUIRE(writeResultsFile(path, trickyRun(), &error));
    RunResult back;
    REQUIRE(readResultsFile(path, &back, &error));
    CHECK(back.cases.size() == 2);

    const std::string missing = (scratchFolder() / "missing.json").string();
    CHECK_FALSE(readResultsFile(missing, &back, &error));
    CHECK(error.rfind(missing + ": cannot open", 0) == 0);
    CHECK_FALSE(writeResultsFile((scratchFolder() / "no-such-dir" / "r.json").string(), trickyRun(),
                                 &error));
    CHECK(error.find("no-such-dir") != std::string::npos);
}
