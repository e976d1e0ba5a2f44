// tyndall-bench's figures (docs/benchmark.md says what each means) and their two outputs: the
// aligned table on stdout and the JSON file. Plain data; the tool fills it, nothing here measures.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "peer_comparison.h"
#include "preset_frames.h"
#include "scaling_sweep.h"
#include "tyndall/image/metrics.h"
#include "tyndall/presets.h"

namespace tyndall::bench {

// One preset on one case: medians over the measured frames (each median is taken on its own, so
// the stages need not add up to the total exactly).
struct PresetResult {
    Quality preset = Quality::Ultra;
    uint32_t frames = 0;          // measured frames with valid GPU timings
    bool gpuValid = false;        // the device wrote timestamps
    double beginMs = 0.0;         // GPU, beginAccumulation
    double renderVolumeMs = 0.0;  // GPU, every renderVolume
    double filterCompositeMs = 0.0; // GPU, endAccumulation + applyLighting
    double totalMs = 0.0;         // GPU, the whole frame
    double hostMs = 0.0;          // host wall time, vkQueueSubmit to the fence
    double ratio = 0.0;           // totalMs / the reference pass's GPU median (NaN: no timestamps)
    double hostRatio = 0.0;       // hostMs / the reference pass's host median
    PipelineCounts counts;        // the last frame's (the same every frame of a static scene)
    image::Metrics error;         // the last frame's in-scatter against the truth
};

struct CaseResult {
    std::string name;
    uint32_t width = 0, height = 0;
    std::string truthSource;     // "stored reference", "cache" or "integrated"
    double truthSeconds = 0.0;   // integrator time when integrated in this run, else 0
    double eps = 0.0;            // the metrics' radiance floor (the manifest's)
    bool referenceGpuValid = false;
    double referenceMs = 0.0;     // GPU median of the reference pass
    double referenceHostMs = 0.0; // host median of the reference pass
    std::vector<PresetResult> presets;
    std::vector<PeerResult> peers; // --peers: every setting that ran, in ladder order
    std::vector<PeerSkip> peerSkips; // --peers: methods that cannot render the case
};

struct BenchRun {
    std::string device;  // the device line the tool printed
    std::string command; // the command line, as run
    std::string size;    // "WxH" or "stored"
    uint32_t repeat = 0, warmup = 0;
    bool statistics = false; // pipeline-statistics queries were available
    // The host's 1-minute load average before the first case and after the last (NaN: unknown):
    // other work on the machine slows a CPU rasterizer's frames unevenly.
    double loadBefore = NAN, loadAfter = NAN;
    std::vector<CaseResult> cases;
    std::vector<SweepResult> sweeps; // --sweep: the sweeps, instead of cases
};

// One figure of the per-preset summary: the case it comes from and its value.
struct CaseFigure {
    std::string name;
    double value = 0.0;
};
struct PresetSummary {
    Quality preset = Quality::Ultra;
    uint32_t cases = 0;
    CaseFigure medianRatio, worstRatio; // GPU total / reference pass
    CaseFigure medianSmape, worstSmape; // in-scatter SMAPE, fraction
    CaseFigure medianP99, worstP99;     // in-scatter p99 relative error, fraction
};

// Per preset, over the cases that ran it. The median is the case at rank ⌊(n − 1)/2⌋ of the
// sorted values (a real case, nameable; the lower middle for an even count); the worst is the
// largest. NaN values (no timestamps) rank last.
std::vector<PresetSummary> summarize(const BenchRun& run);

void printTable(FILE* out, const BenchRun& run, const std::vector<PresetSummary>& summary);
// Writes the run and its summary as one JSON object ("format": "tyndall-bench",
// "formatVersion": 1; docs/benchmark.md). Errors name the path.
bool writeJson(const std::string& path, const BenchRun& run,
               const std::vector<PresetSummary>& summary, std::string* error);

} // namespace tyndall::bench
