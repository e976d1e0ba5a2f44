#include <catch2/catch.hpp>

#include <string>
#include <utility>

#include "tyndall/suite/manifest.h"

using namespace tyndall;
using namespace tyndall::suite;

namespace {

Manifest sample() {
    Manifest m;
    m.note = "shafts through a wall's windows, camera in the sun";
    m.rationale = {"first line of the argument", "second line: 2 % because ..."};
    m.expectedHard = true;
    m.tags = {"fast", "shadowed"};
    m.eps = 1.2345678901234567e-5;
    PresetTolerances ultra;
    ultra.preset = Quality::Ultra;
    ultra.bounds.smape = 0.01;
    ultra.bounds.p99RelativeError = 0.05;
    ultra.bounds.p50RelativeError = 0.01;
    ultra.bounds.maxAbsoluteError = 0.0;
    ultra.bounds.temporalMeanChange = 0.04;
    ultra.bounds.temporalP99Change = 0.1;
    ultra.transmittanceMaxAbs = 1e-3;
    PresetTolerances low;
    low.preset = Quality::Low;
    low.bounds.maxNanInf = report::kNanInfNotChecked;
    low.bounds.relMse = 0.25;
    m.tolerances = {ultra, low};
    m.provenance.present = true;
    m.provenance.integratorVersion = "1.0";
    m.provenance.relativeTolerance = 1e-6;
    m.provenance.maxRelativeErrorBound = 3.0000000000000004e-7;
    m.provenance.seconds = 0.21;
    m.provenance.sceneHash = 0x0123456789abcdefull;
    m.provenance.blessedAt = "2016-03-16T14:05:00Z";
    m.provenance.referencePixel = "half";
    return m;
}

std::string parseError(const std::string& text) {
    Manifest m;
    std::string error;
    CHECK_FALSE(parseManifest(text, "case.manifest", &m, &error));
    return error;
}

} // namespace

TEST_CASE("a manifest reads back equal after formatting") {
    const Manifest m = sample();
    const std::string text = formatManifest(m);
    Manifest back;
    std::string error;
    INFO(text);
    REQUIRE(parseManifest(text, "round trip", &back, &error));
    CHECK(back == m);
    CHECK(formatManifest(back) == text);
    // A field changed is a different manifest.
    back.tolerances[0].bounds.smape = 0.02;
    CHECK(back != m);
}

TEST_CASE("comments, blank lines, tabs and CRLF are accepted; fields may come in any order") {
    const std::string text = "# a comment\r\n\r\nnote\tsome note  # trailing comment\r\n"
                             "tolerance ultra p99 0.05 smape 0.01\r\n"
                             "metric eps 1e-6\r\n";
    Manifest m;
    std::string error;
    REQUIRE(parseManifest(text, "x", &m, &error));
    CHECK(m.note == "some note");
    REQUIRE(m.tolerances.size() == 1);
    CHECK(m.tolerances[0].bounds.smape == 0.01);
    CHECK(m.tolerances[0].bounds.p99RelativeError == 0.05);
    CHECK(m.tolerances[0].bounds.relMse < 0.0);   // not given: not checked
    CHECK(m.tolerances[0].bounds.maxNanInf == 0); // the default: none allowed
    CHECK(tolerancesFor(m, Quality::Low) == nullptr);
    CHECK(m.eps == 1e-6);
}

TEST_CASE("bad lines are rejected with the file, the line and the field") {
    CHECK(parseError("note n\ntolerance ultra smape x\n") ==
          "case.manifest:2: tolerance: field 'smape' needs a finite number or 'off', got 'x'");
    CHECK(parseError("note n\ntolerance ultra smape -1\n") ==
          "case.manifest:2: tolerance: field 'smape' must be >= 0, got '-1'");
    CHECK(parseError("note n\ntolerance ultra smape 0.1 smape 0.2\n") ==
          "case.manifest:2: tolerance: field 'smape' given twice");
    CHECK(parseError("note n\ntolerance ultra colour 1\n") ==
          "case.manifest:2: tolerance: unknown field 'colour'");
    CHECK(parseError("note n\ntolerance extreme smape 1\n") ==
          "case.manifest:2: tolerance: unknown preset 'extreme' (low, medium, high or ultra)");
    CHECK(parseError("note n\ntolerance ultra\ntolerance ultra\n") ==
          "case.manifest:3: tolerance: preset 'ultra' given twice");
    CHECK(parseError("note n\ntolerance ultra nan_inf 1.5\n") ==
          "case.manifest:2: tolerance: field 'nan_inf' needs a non-negative integer or 'off', "
          "got '1.5'");
    CHECK(parseError("note n\nmetric eps 0\n").rfind(
              "case.manifest:2: metric: field 'eps' must lie in [1e-09, 65504]", 0) == 0);
    CHECK(parseError("note n\nmetric\n") == "case.manifest:2: metric: missing field 'eps'");
    CHECK(parseError("note n\nnote m\n") == "case.manifest:2: note: given twice (at most once)");
    CHECK(parseError("note n\nexpected easy\n") ==
          "case.manifest:2: expected: unknown expectation 'easy' (hard)");
    CHECK(parseError("note n\nbogus 1\n") == "case.manifest:2: unknown keyword 'bogus'");
    CHECK(parseError("tags fast\n") == "case.manifest: missing 'note' (what the case stresses)");
    CHECK(parseError("note n\ntags fast fast\n") == "case.manifest:2: tags: a tag is given twice");
    CHECK(parseError("note n\nprovenance integrator 1.0\n") ==
          "case.manifest:2: provenance: missing field 'relative_tolerance'");
    CHECK(parseError("note n\nprovenance scene_fnv1a 12\n") ==
          "case.manifest:2: provenance: field 'scene_fnv1a' needs 16 hexadecimal digits, got "
          "'12'");
    CHECK(parseError("note n\nprovenance blessed yesterday\n") ==
          "case.manifest:2: provenance: field 'blessed' needs a UTC time YYYY-MM-DDTHH:MM:SSZ, "
          "got 'yesterday'");
    CHECK(parseError("note n\nprovenance reference double\n") ==
          "case.manifest:2: provenance: field 'reference' must be 'half' or 'float', got 'double'");
    CHECK(parseError("note n\ntolerance ultra smape\n") ==
          "case.manifest:2: tolerance: field 'smape' needs a value, the line ends");
}

TEST_CASE("blessing replaces only the metric and provenance lines") {
    const std::string handWritten = "# hand-written comment\nnote n\n"
                                    "metric eps 1   # old\n"
                                    "tolerance ultra smape 0.01  # 1 %: exact method\n";
    Manifest blessed;
    std::string error;
    REQUIRE(parseManifest(handWritten, "x", &blessed, &error));
    blessed.eps = 0.5;
    blessed.provenance = sample().provenance;
    const std::string text = replaceBlessedLines(handWritten, blessed);
    CHECK(text == "# hand-written comment\nnote n\nmetric eps 0.5\n"
                  "tolerance ultra smape 0.01  # 1 %: exact method\n"
                  "provenance integrator 1.0 relative_tolerance 1e-06 max_relative_error_bound "
                  "3.0000000000000004e-07 seconds 0.21 scene_fnv1a 0123456789abcdef blessed "
                  "2016-03-16T14:05:00Z reference half\n");
    Manifest back;
    REQUIRE(parseManifest(text, "x", &back, &error));
    CHECK(back == blessed);
}

TEST_CASE("blessing a manifest without eps writes no metric line, so the text still parses") {
    // Found by the manifest fuzz target: `metric eps 0` (an unset eps) was written and refused.
    const std::string handWritten = "note n\ntolerance ultra smape 0.01\n";
    Manifest unblessed;
    std::string error;
    REQUIRE(parseManifest(handWritten, "x", &unblessed, &error));
    REQUIRE(unblessed.eps == 0.0);
    const std::string text = replaceBlessedLines(handWritten, unblessed);
    CHECK(text == handWritten);
    Manifest back;
    REQUIRE(parseManifest(text, "x", &back, &error));
    CHECK(back == unblessed);
    // A metric line whose replacement has no eps is dropped rather than written as eps 0.
    unblessed.eps = 0.0;
    CHECK(replaceBlessedLines("note n\nmetric eps 1\n", unblessed) == "note n\n");
}

TEST_CASE("FNV-1a 64 matches its published test vectors") {
    CHECK(fnv1a64("") == 0xcbf29ce484222325ull);
    CHECK(fnv1a64("a") == 0xaf63dc4c8601ec8cull);
    CHECK(fnv1a64("foobar") == 0x85944171f73967e8ull);
}

TEST_CASE("no manifest number can switch a check off: each is bounded, naming the field") {
    // eps 1e308 made SMAPE ~2e-310 %, so every bound passed; a subnormal eps was accepted too.
    const std::pair<const char*, const char*> bad[] = {
        {"metric eps 1e308", "'eps'"},
        {"metric eps 4e-320", "'eps'"},
        {"metric eps 1e-12", "'eps'"},
        {"metric eps 65505", "'eps'"},
        {"tolerance ultra smape 0.34", "'smape'"},
        {"tolerance ultra smape 1e300", "'smape'"},
        {"tolerance ultra p99 1.5", "'p99'"},
        {"tolerance ultra p50 2", "'p50'"},
        {"tolerance ultra relmse 10", "'relmse'"},
        {"tolerance ultra max_abs 1e30", "'max_abs'"},
        {"tolerance ultra nan_inf 100000000", "'nan_inf'"},
        {"tolerance ultra transmittance_max_abs 1", "'transmittance_max_abs'"},
        {"tolerance ultra temporal_mean_excess 1", "'temporal_mean_excess'"},
        {"tolerance ultra temporal_p99_excess 0.5", "'temporal_p99_excess'"},
        {"provenance relative_tolerance 0", "'relative_tolerance'"},
        {"provenance relative_tolerance 1e-300", "'relative_tolerance'"},
        {"provenance relative_tolerance 0.5", "'relative_tolerance'"},
    };
    for (const auto& [line, field] : bad) {
        const std::string error = parseError(std::string("note n\n") + line + "\n");
        INFO(line << " -> " << error);
        CHECK(error.rfind("case.manifest:2: ", 0) == 0);
        CHECK((error.find(std::string("field ") + field + " must lie in [") != std::string::npos ||
               error.find(std::string("field ") + field + " must be at most ") !=
                   std::string::npos));
    }
    // The bounds every stored case uses stay legal, and so do the limits themselves and 'off'.
    Manifest m;
    std::string error;
    CHECK(parseManifest("note n\nmetric eps 1e-9\ntolerance ultra smape 0.3333333333333333 "
                        "p99 1 p50 0.01 relmse off max_abs 65504 nan_inf 0 "
                        "transmittance_max_abs 0.1 temporal_mean_excess 0.00099 "
                        "temporal_p99_excess off\n",
                        "case.manifest", &m, &error));
    INFO(error);
}
