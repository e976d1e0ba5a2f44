// The results of one conformance run: what the runner fills in, case by case, and what the JSON
// file, the speed-vs-accuracy chart and the HTML report are made from.
//
// Plain structs with safe defaults; the runner owns them. Metric definitions are those of
// tyndall::image::computeMetrics and computeTemporalStability (ARCHITECTURE.md §4). A metric the
// runner could not compute is NaN (written to JSON as null).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace tyndall::report {

// Per-frame GPU time of the three frame stages (ARCHITECTURE.md §1), milliseconds, >= 0.
struct StageTimes {
    double beginMs = 0.0;
    double renderVolumeMs = 0.0;
    double filterCompositeMs = 0.0;
    double totalMs = 0.0; // the whole frame, measured, not necessarily the sum of the stages
    bool valid = false;   // false: the backend gave no GPU timing and the times mean nothing
};

// A value for Tolerances::maxNanInf that turns the NaN/Inf check off.
constexpr uint64_t kNanInfNotChecked = std::numeric_limits<uint64_t>::max();

// The bounds a case must stay within; a case passes when every checked metric is <= its bound.
// A negative (or NaN) double bound means the metric is not checked. The defaults check nothing but
// the NaN/Inf count, which must be 0.
struct Tolerances {
    double smape = -1.0;              // bound on CaseResult::smape, [0, 1]
    double relMse = -1.0;             // bound on CaseResult::relMse
    double p99RelativeError = -1.0;   // bound on CaseResult::p99RelativeError
    double p50RelativeError = -1.0;   // bound on CaseResult::p50RelativeError
    double maxAbsoluteError = -1.0;   // bound on CaseResult::maxAbsoluteError, image units
    uint64_t maxNanInf = 0;           // bound on CaseResult::nanInfCount; kNanInfNotChecked: none
    double temporalMeanChange = -1.0; // bound on TemporalStability::meanChange
    double temporalP99Change = -1.0;  // bound on TemporalStability::p99Change
};

// Frame-to-frame change over jittered frames of a static scene after warm-up, on the display
// (tyndall::image::computeTemporalStability: the preview's exposure and tone curve, [0, 1], one
// 8-bit step = 1/255).
struct TemporalStability {
    bool measured = false; // false: the other fields mean nothing
    uint32_t frames = 0;   // frames compared (frames - 1 consecutive pairs)
    double meanChange = 0.0;
    double p99Change = 0.0;
    // The ground truth's own change under the same jitter (edges move, so the truth changes too);
    // the temporal bounds are this plus the manifest's excess.
    double truthMeanChange = 0.0;
    double truthP99Change = 0.0;
    bool filtered = false; // rendered with the temporal filter on (run --temporal-filter)
};

// The method axis of a run: Tyndall's presets are "tyndall"; a peer method (what a team would
// otherwise ship, suite/peer_backend.h) has its own name, e.g. "march" or "froxel".
constexpr const char* kTyndallMethod = "tyndall";

// One case rendered with one quality preset (or one peer method's setting) on one backend,
// compared with its stored reference.
struct CaseResult {
    std::string caseName;
    std::string note;   // what the case stresses, one line
    std::string preset; // the preset's name, or for a peer method its setting ("march 64")
    std::string backend;
    std::string method = kTyndallMethod;
    // false: a measurement, not checked against the case's tolerances (peer methods; only a
    // render failure or a NaN/Inf fails it).
    bool judged = true;
    // Not empty: the method could not render the case, and why (e.g. a light type it does not
    // implement). The metrics mean nothing then; the result counts as neither passed nor failed.
    std::string skipReason;

    double smape = 0.0; // [0, 1]
    double relMse = 0.0;
    double p99RelativeError = 0.0; // 99th percentile of |x - y| / (|y| + eps)
    double p50RelativeError = 0.0; // median of the same: the typical sample's error
    double fractionOff = 0.0;      // fraction of samples whose relative error exceeds 1 %
    double maxAbsoluteError = 0.0; // image units (W·m⁻²·sr⁻¹)
    uint64_t nanInfCount = 0;      // non-finite samples in the result
    bool hasFlip = false;          // false: HDR-FLIP was not available, flipMean means nothing
    double flipMean = 0.0;

    StageTimes gpu;
    double cpuMs = 0.0; // CPU time of the frame on the host, milliseconds, >= 0; 0: not measured
    TemporalStability temporal;
    Tolerances tolerances;

    bool passed = false;               // set by checkTolerances (or the runner)
    std::vector<std::string> failures; // one line each; empty when passed

    // PNG files relative to the folder of the JSON file / HTML report (absolute paths are used as
    // they are); empty: none. The difference image is a magnifiedDifference.
    std::string referenceImage;
    std::string resultImage;
    std::string differenceImage;
};

struct RunResult {
    std::string tyndallVersion; // e.g. "0.1.0"
    std::string backend;        // e.g. "vulkan"
    std::string device;         // e.g. the GPU's name and driver version
    std::string startedAt;      // ISO 8601, e.g. "2016-03-16T14:05:00Z"
    std::vector<CaseResult> cases;
};

// Compares every checked metric of `result` with its bound in result.tolerances and replaces
// result.failures with one message per metric out of bounds, naming the metric, its value and the
// bound, e.g. "SMAPE 0.0132 > 0.01"; sets result.passed = failures.empty(). A NaN metric that is
// checked fails ("SMAPE NaN, bound 0.01"), and so does a checked temporal bound when
// result.temporal.measured is false ("temporal mean change not measured, bound 0.05"). Values
// are printed with as many digits as it takes to tell them from the bound. Never throws.
void checkTolerances(CaseResult& result);

} // namespace tyndall::report
