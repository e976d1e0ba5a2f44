// tyndall-bench's scaling sweeps (docs/benchmark.md "Scaling sweeps"): one case's frame cost
// against one input's size, per method, and the exponent of a power law fitted to it. The tool
// measures the points (main.cpp, the same interleaved rounds as every case); this file holds the
// figures, the fit and their two outputs.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "json.h" // conformance/report's writer (see tools/CMakeLists.txt)

namespace tyndall::bench {

// What a sweep varies: the output's pixels, the shadow map's texels per side (x: its texels),
// the number of directional lights.
enum class SweepAxis : uint32_t { Resolution, Shadow, Lights };

// "resolution", "shadow", "lights".
const char* sweepAxisName(SweepAxis axis);
// The name as --sweep takes it -> the axis; false for anything else.
bool parseSweepAxis(const std::string& name, SweepAxis* axis);

// The least-squares line through (log x, log y): y ≈ a · x^exponent. r2 is the coefficient of
// determination of that line in log space, [0, 1] (1: the points lie on a power law). Points
// whose y is NaN (not measured) are left out; NaN for both with fewer than two points left, a
// non-positive or infinite value, or x all equal.
struct PowerFit {
    double exponent = 0.0;
    double r2 = 0.0;
};
PowerFit fitPowerLaw(const std::vector<double>& x, const std::vector<double>& y);

// One method's host medians at every point of a sweep (NaN: not measured there) and their fit.
struct SweepSeries {
    std::string method; // "Tyndall High", "march 64", "froxel 12px x64 t16"
    std::vector<double> hostMs;
    PowerFit fit;
};

struct SweepResult {
    SweepAxis axis = SweepAxis::Resolution;
    std::string caseName; // the case the scene comes from
    std::string scene;    // what was varied and what was held, one line
    std::string xName;    // what x counts: "pixels", "shadow texels", "lights"
    std::vector<std::string> points; // per point: "1280x720", "2048^2", "8"
    std::vector<double> x;           // per point, the fit's abscissa
    std::vector<double> referenceHostMs; // per point: the reference pass's host median
    std::vector<SweepSeries> series;
};

// Fills every series' fit from its times.
void fitSweep(SweepResult* sweep);
// Per sweep: a table of host ms per point and method, then per method its exponent and r².
void printSweeps(FILE* out, const std::vector<SweepResult>& sweeps, uint32_t repeat);
report::json::Value sweepsJson(const std::vector<SweepResult>& sweeps);

} // namespace tyndall::bench
