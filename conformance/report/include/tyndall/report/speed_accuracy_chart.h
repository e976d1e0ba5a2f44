// The speed-vs-accuracy chart of a run: where each (preset, case) lands between cost and error.
#pragma once

#include <string>

#include "tyndall/report/results.h"

namespace tyndall::report {

// A self-contained SVG document (no external resources, no scripts), to save as a file or to put
// inline in HTML. One point per case result: x = per-frame time in milliseconds (gpu.totalMs when
// gpu.valid, else cpuMs), y = SMAPE, both on log scales with a tick and label per decade; one
// colour and marker shape per preset (in order of first appearance) with a legend; a ring marks a
// result that failed a tolerance. A result with no usable time (neither > 0 and finite) or a NaN
// SMAPE is left out, and a note under the chart says how many; a SMAPE <= 0 is drawn hollow at
// a floor one decade below the smallest positive SMAPE (1e-6 if there is none) and a note says
// so. Equal values give an axis two decades wide centred on them.
//
// Machine-readable for tests and tools: each point is `<g class="point" data-case=".."
// data-preset=".." data-ms=".." data-smape=".." transform="translate(X Y)">` (X, Y its centre in
// SVG units), each major tick a `<line class="x-tick"|"y-tick" data-decade="K" ..>` at 10^K.
// Never throws.
std::string speedAccuracySvg(const RunResult& run);

// The chart of one case across the method axis: every result of `caseName` (Tyndall's presets
// and the peer methods' settings, CaseResult::method), one colour, marker shape and line per
// method joining its points in the order of the results (the presets Low to Ultra, a peer's
// ladder coarse to fine), and the case's Pareto front: the results no other result of the case
// beats in both time and SMAPE (one at least as fast and at least as accurate, better in one),
// drawn as a thick grey staircase behind the points, each front point ringed in black. Skipped
// results (skipReason) are named in a note. Axes, time and floor as speedAccuracySvg. Each point
// is `<g class="point" data-method=".." data-preset=".." data-pareto="1"|"0" data-ms=".."
// data-smape=".." transform="translate(X Y)">`. Never throws.
std::string speedAccuracyCaseSvg(const RunResult& run, const std::string& caseName);

// Writes speedAccuracySvg(run) to `path`, replacing the file in one step. Returns false and sets
// *error (naming the file) on failure. Never throws.
bool writeSpeedAccuracySvg(const std::string& path, const RunResult& run, std::string* error);

} // namespace tyndall::report
