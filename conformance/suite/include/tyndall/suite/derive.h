// Deriving a case's coarse-preset tolerances (low, medium, high) from a measured run by the rule of
// docs/conformance.md ("How tolerances are derived"), so they can be re-derived whenever the
// presets change: `tyndall-conformance derive-tolerances`. Ultra's bounds come from the method's
// exactness argument and are written by hand; cases tagged `exact` (every bound 0) are not
// derived.
#pragma once

#include <string>
#include <vector>

#include "tyndall/report/results.h"
#include "tyndall/suite/manifest.h"

namespace tyndall::suite {

// The rule's constants (docs/conformance.md argues each).
// Growth of the boundary part of the error (the fraction of samples a coarse grid gets wrong and
// the SMAPE they carry) allowed before a bound trips: both scale with the grid's stride, one
// preset level doubles or halves it, so a bound holds through one level's change.
constexpr double kBoundaryGrowth = 2.0;
// Bound on the median relative error where it is checked, and the SMAPE an exact backend may
// have on top of the boundary part (kOffRelativeError / 2: SMAPE halves a relative error).
constexpr double kMedianBound = 0.01;
constexpr double kSmapeFloor = 0.005;
// Bound on the p99 relative error where fewer than 1 % of the samples can be off.
constexpr double kP99Bound = 0.05;
// The gross bound: SMAPE 1/3 is "within a factor 2 of the truth on average". A derived SMAPE bound
// looser than it is not written: the preset gets no SMAPE bound (its rationale says so).
constexpr double kGrossSmape = 0.3333;
// Visible flicker beyond the truth's, in 8-bit display steps (image::kDisplayStep): a mean over
// the frame of a quarter step. The p99 change is not bounded: it sits on silhouette samples (the
// truth's own is 3 to 100 steps), so its difference measures where edges fall, not flicker, and
// varies by steps with the frames sampled (sunset_town at low: +2.7 steps over 4 frames, -0.15
// over 8).
constexpr double kMeanFlickerSteps = 0.25;

// An accuracy target a preset is held to where it reaches it: the derived bound is then the
// tighter of the rule's and the target's (a target the measurement misses leaves the rule's bound,
// and the rationale says it was missed). Negative: no target for that metric.
struct AccuracyTarget {
    double smape = -1.0;
    double p99RelativeError = -1.0;
};
// The local lights' target at High (SMAPE <= 0.5 %, p99 <= 3 %): the cases with a spot or an omni
// light are held to it at High wherever the GPU path meets it.
constexpr AccuracyTarget kLocalLightHighTarget{0.005, 0.03};

struct DerivedTolerances {
    PresetTolerances tolerances;
    std::string rationale; // one `rationale derived <preset>: ...` line's text after `rationale `
};

// The bounds of `measured` (a run of the case at `preset` with temporal frames measured) by the
// rule, each tightened to `target` (may be null) where the measurement meets it.
// transmittanceMaxAbs is taken from `current` (the manifest's entry, or 1e-3 when null).
// Returns false and sets *error when the run did not measure temporal stability. Never throws.
bool deriveTolerances(const report::CaseResult& measured, Quality preset,
                      const PresetTolerances* current, const AccuracyTarget* target,
                      DerivedTolerances* derived, std::string* error);

// `text` (a manifest) with the `tolerance` lines of the derived presets and every earlier
// `rationale derived ...` line replaced by `derived` (rationale lines first), written where the
// first replaced line was (appended when none was); every other line is kept byte for byte.
std::string replaceDerivedLines(const std::string& text,
                                const std::vector<DerivedTolerances>& derived);

// v rounded up to two significant digits (0.0543 -> 0.055); 0 stays 0.
double roundUp2(double v);

} // namespace tyndall::suite
