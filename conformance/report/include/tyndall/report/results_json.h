// The results file: a RunResult as JSON, written by the runner and read by tyndall-chart.
//
// The document is one object: "format": "tyndall-conformance-results", "formatVersion": 3, then
// the RunResult's fields under their C++ names ("cases" an array of CaseResult objects, whose
// "gpu", "temporal" and "tolerances" are nested objects). Doubles are written in the shortest
// form that reads back as the same value; NaN and ±Inf are written as null and read back as NaN.
// Integers are exact (uint64). Strings are UTF-8 (invalid bytes are written as U+FFFD).
#pragma once

#include <string>

#include "tyndall/report/results.h"

namespace tyndall::report {

constexpr const char* kResultsFormat = "tyndall-conformance-results";
// 2: the median relative error, the off fraction and their bound; the temporal change is on the
// display (it was a relative radiance change in 1). 3: the method axis (each case's "method",
// "judged", "skipReason"); version 2 documents are still read, as Tyndall's judged results.
constexpr int kResultsFormatVersion = 3;

std::string toJson(const RunResult& run);

// Strict: the text must be valid JSON (RFC 8259, no extensions) and hold exactly the keys
// toJson writes (those of its version, 2 or 3), with the right types (a double may be null). Returns false and sets *error
// ("line L, column C: what", naming the field, e.g. "cases[1].tolerances.smape") on the first
// problem; *run is left untouched then. Never throws.
bool fromJson(const std::string& text, RunResult* run, std::string* error);

// The same through a file. Errors start with the path. Never throw.
bool writeResultsFile(const std::string& path, const RunResult& run, std::string* error);
bool readResultsFile(const std::string& path, RunResult* run, std::string* error);

} // namespace tyndall::report
