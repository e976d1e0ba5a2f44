// A conformance case's manifest (case.manifest): what the case stresses, its tags, the metric's
// radiance floor, the tolerances per quality preset and the provenance of the stored references.
// Line-based text like the scene format (docs/conformance.md); every parse error is
// "<file>:<line>: <keyword>: <what>" and names the field. Never throws.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tyndall/presets.h"
#include "tyndall/report/results.h"

namespace tyndall::suite {

// The ranges a manifest's numbers must lie in (docs/conformance.md, "Bounds on the manifest"): a
// manifest is data, and a bound that cannot fail, or a radiance floor that swamps every
// difference (`metric eps 1e308`), would switch the checks off.
constexpr double kMinEps = 1e-9;              // bless's floor for a black reference
constexpr double kMaxHalf = 65504.0;          // the largest half: no reference exceeds it
constexpr double kMaxSmapeBound = 1.0 / 3.0;  // "within a factor 2 on average"
constexpr double kMaxRelativeBound = 1.0;     // p99, p50, relmse
constexpr double kMaxTransmittanceBound = 0.1;
constexpr double kMaxTemporalBound = 0.1;     // display units: a tenth of the range
constexpr uint64_t kMaxNanInfBound = uint64_t(3) << 23; // samples of the largest frame
constexpr double kMinRelativeTolerance = 1e-9, kMaxRelativeTolerance = 1e-2;
// How far the stored eps may be from bless's rule (radianceFloor of the stored in-scatter): a
// factor 2 either way; loadCase checks it against the reference.
constexpr double kEpsRuleFactor = 2.0;

// The bounds one preset's result is checked against.
struct PresetTolerances {
    Quality preset = Quality::Ultra;
    // In-scatter bounds against the reference in-scatter (negative: not checked) and the NaN/Inf
    // bound. temporalMeanChange / temporalP99Change are the EXCESS allowed over the ground truth's
    // own frame-to-frame change under the same jitter; the runner adds the truth's change before
    // checking (report::checkTolerances then sees absolute bounds).
    report::Tolerances bounds;
    // Bound on max |T - T_ref| over every sample of the transmittance; negative: not checked.
    double transmittanceMaxAbs = -1.0;
};

// How the stored references were made (written by `tyndall-conformance bless`).
struct Provenance {
    bool present = false;
    std::string integratorVersion;       // truth::kIntegratorVersion
    double relativeTolerance = 0.0;      // truth::Options::relativeTolerance
    double maxRelativeErrorBound = 0.0;  // truth::Result::maxRelativeErrorBound over the frame
    double seconds = 0.0;                // integrator time
    uint64_t sceneHash = 0;              // 64-bit FNV-1a of the scene file's bytes
    std::string blessedAt;               // ISO 8601 UTC, e.g. 2016-03-16T14:05:00Z
    std::string referencePixel = "half"; // storage of inscatter/transmittance.exr: half | float
};

struct Manifest {
    std::string note;                   // what the case stresses, one line (required)
    std::vector<std::string> rationale; // the argument for the bounds, one entry per line
    bool expectedHard = false;          // a known-hard case: its bounds come from a stated model
    std::vector<std::string> tags;      // e.g. "fast": the ctest subset
    // Radiance floor of every metric (image::computeMetrics' eps), W·m⁻²·sr⁻¹, > 0; 0: not set
    // yet (bless sets it, by the rule in docs/conformance.md).
    double eps = 0.0;
    std::vector<PresetTolerances> tolerances; // at most one entry per preset
    Provenance provenance;
};

// On failure returns false and sets *error to "<source>:<line>: <what>". Never throws.
bool parseManifest(const std::string& text, const std::string& sourceName, Manifest* manifest,
                   std::string* error);
bool loadManifest(const std::string& path, Manifest* manifest, std::string* error);
// Text that parseManifest reads back equal (doubles in their shortest exact form).
std::string formatManifest(const Manifest& manifest);
// One `tolerance` statement with every field, ending in a newline.
std::string formatTolerance(const PresetTolerances& tolerances);

bool operator==(const Manifest& a, const Manifest& b);
bool operator!=(const Manifest& a, const Manifest& b);

// The entry for `preset`, or null when the manifest has none (then only NaN/Inf is checked).
const PresetTolerances* tolerancesFor(const Manifest& manifest, Quality preset);
bool hasTag(const Manifest& manifest, const std::string& tag);

// `text` (a manifest file's contents) with its `metric` and `provenance` statements replaced by
// those of `blessed` (appended when absent); every other line, comments included, is kept byte
// for byte, so a blessing's diff shows only what bless changed.
std::string replaceBlessedLines(const std::string& text, const Manifest& blessed);

// 64-bit FNV-1a of `bytes`.
uint64_t fnv1a64(const std::string& bytes);

// Preset names as the manifest and the CLI spell them: low, medium, high, ultra.
const char* presetName(Quality preset);
bool parsePresetName(const std::string& name, Quality* preset);

} // namespace tyndall::suite
