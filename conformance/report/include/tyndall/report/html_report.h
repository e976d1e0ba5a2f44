// The HTML report of a run: one self-contained file to open in any browser or attach to a ticket.
#pragma once

#include <string>

#include "tyndall/report/results.h"

namespace tyndall::report {

// Writes one HTML file with no external resources: a summary (passed and failed counts, backend,
// device, Tyndall version, start time, one row per result linking to its section), `svgChart`
// inline (SVG markup such as speedAccuracySvg's, inserted as it is: it must come from a trusted
// source; an XML declaration in front is dropped), then a section per result: every metric with
// its tolerance and pass/fail, the failure messages, the stage timings and temporal stability,
// and the reference, result and difference images embedded as base64 data:image/png.
// Image paths are relative to the folder of `path` (absolute ones are used as they are); a
// missing or unreadable file, or one that is not a PNG, gets a visible note in its place and does
// not fail the call. All text from `run` is HTML-escaped.
// Returns false and sets *error (naming the file) only if the file cannot be written; the file
// is replaced in one step, never left half-written. Never throws.
bool writeHtmlReport(const std::string& path, const RunResult& run, const std::string& svgChart,
                     std::string* error);

} // namespace tyndall::report
