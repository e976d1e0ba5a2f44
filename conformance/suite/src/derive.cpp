#include "tyndall/suite/derive.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "suite_support.h"
#include "tyndall/image/metrics.h"
#include "tyndall/image/temporal_stability.h"
#include "tyndall/scene/statement.h"

namespace tyndall::suite {

double roundUp2(double v) {
    if (!(v > 0.0) || !std::isfinite(v)) return v;
    const int exponent = int(std::floor(std::log10(v))) - 1;
    // Divide by an exact power of ten so that e.g. 55 / 1000 prints as 0.055.
    if (exponent < 0) {
        const double scale = std::pow(10.0, -exponent);
        double digits = std::ceil(v * scale - 1e-9);
        return digits / scale;
    }
    const double scale = std::pow(10.0, exponent);
    return std::ceil(v / scale - 1e-9) * scale;
}

namespace {

// The tighter of a rule's bound (negative: not checked) and a target's.
double tighter(double rule, double target) { return rule < 0.0 ? target : std::min(rule, target); }

// "; target SMAPE 0.5 % met" and the like, for the rationale.
std::string targetText(const char* metric, double target, double measured) {
    if (target < 0.0) return "";
    char text[128];
    if (measured <= target)
        std::snprintf(text, sizeof text, "; target %s %.3g %% met", metric, 100.0 * target);
    else
        std::snprintf(text, sizeof text, "; target %s %.3g %% missed (%.3g %%): the rule's bound",
                      metric, 100.0 * target, 100.0 * measured);
    return text;
}

} // namespace

bool deriveTolerances(const report::CaseResult& measured, Quality preset,
                      const PresetTolerances* current, const AccuracyTarget* target,
                      DerivedTolerances* derived, std::string* error) {
    if (!measured.temporal.measured)
        return fail(error, measured.caseName + " " + presetName(preset) +
                               ": temporal stability was not measured (derive needs it)");
    PresetTolerances t;
    t.preset = preset;
    t.transmittanceMaxAbs = current ? current->transmittanceMaxAbs : 1e-3;
    report::Tolerances& b = t.bounds;
    b.maxNanInf = 0;
    const double f = measured.fractionOff;
    // The median is at the float floor while fewer than half the samples are off.
    b.p50RelativeError = kBoundaryGrowth * f < 0.5 ? kMedianBound : -1.0;
    // The 99th percentile is at most kOffRelativeError while fewer than 1 % are off.
    b.p99RelativeError = kBoundaryGrowth * f < 0.01 ? kP99Bound : -1.0;
    const double smape = roundUp2(kSmapeFloor + kBoundaryGrowth * measured.smape);
    b.smape = smape <= kGrossSmape ? smape : -1.0;
    const double meanExcess = measured.temporal.meanChange - measured.temporal.truthMeanChange;
    const double p99Excess = measured.temporal.p99Change - measured.temporal.truthP99Change;
    const double meanBound = roundUp2(kMeanFlickerSteps * image::kDisplayStep);
    b.temporalMeanChange = meanExcess <= meanBound ? meanBound : -1.0;
    b.temporalP99Change = -1.0;
    // What the rule admits from the method's error model, held to a stated target where the
    // measurement shows the preset reaches it (a target is a promise, the rule a regression
    // guard: the tighter of the two is what the preset is known to meet).
    std::string targets;
    if (target) {
        if (target->smape >= 0.0 && measured.smape <= target->smape)
            b.smape = tighter(b.smape, target->smape);
        if (target->p99RelativeError >= 0.0 && measured.p99RelativeError <= target->p99RelativeError)
            b.p99RelativeError = tighter(b.p99RelativeError, target->p99RelativeError);
        targets = targetText("SMAPE", target->smape, measured.smape) +
                  targetText("p99", target->p99RelativeError, measured.p99RelativeError);
    }

    char text[768];
    std::snprintf(text, sizeof text,
                  "derived %s: %.3g %% of samples off by > 1 %%, SMAPE %.3g %%, flicker beyond "
                  "the truth's %+.2f (mean) %+.2f (p99, not checked) display steps%s%s%s%s%s",
                  presetName(preset), 100.0 * f, 100.0 * measured.smape,
                  meanExcess / image::kDisplayStep, p99Excess / image::kDisplayStep,
                  b.p50RelativeError < 0.0 ? "; median off: 25 % or more off" : "",
                  b.p99RelativeError < 0.0 ? "; p99 off: 0.5 % or more off" : "",
                  b.smape < 0.0 ? "; SMAPE off: with its margin beyond the gross bound" : "",
                  b.temporalMeanChange < 0.0 ? "; temporal mean off: VISIBLE flicker" : "",
                  targets.c_str());
    derived->tolerances = t;
    derived->rationale = text;
    return true;
}

std::string replaceDerivedLines(const std::string& text,
                                const std::vector<DerivedTolerances>& derived) {
    std::string block;
    for (const DerivedTolerances& d : derived)
        block += "rationale " + d.rationale + "\n";
    for (const DerivedTolerances& d : derived)
        block += formatTolerance(d.tolerances);
    std::istringstream stream(text);
    std::string line, out;
    bool placed = false;
    while (std::getline(stream, line)) {
        const std::vector<std::string> tokens = scene::splitTokens(line.substr(0, line.find('#')));
        // The lines this writes: "tolerance <preset> ..." and "rationale derived <preset>: ...",
        // for the presets derived. A hand-written rationale may wrap onto a line that happens
        // to begin with the word "derived"; without the preset and its colon it is kept.
        std::string preset;
        if (tokens.size() >= 2 && tokens[0] == "tolerance") preset = tokens[1];
        if (tokens.size() >= 3 && tokens[0] == "rationale" && tokens[1] == "derived" &&
            tokens[2].size() > 1 && tokens[2].back() == ':')
            preset = tokens[2].substr(0, tokens[2].size() - 1);
        bool replaced = false;
        Quality q;
        if (!preset.empty() && parsePresetName(preset, &q))
            for (const DerivedTolerances& d : derived)
                replaced = replaced || d.tolerances.preset == q;
        if (!replaced) {
            out += line + "\n";
        } else if (!placed) {
            out += block;
            placed = true;
        }
    }
    if (!placed) out += block;
    return out;
}

} // namespace tyndall::suite
