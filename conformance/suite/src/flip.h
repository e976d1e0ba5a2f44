// HDR-FLIP through tools/hdr_flip.py when Python has the flip_evaluator module: the images go
// through EXR files in a temporary folder. Optional by design: without Python or the module the
// suite runs without FLIP (CaseResult::hasFlip false).
#pragma once

#include <string>

#include "tyndall/image/image.h"

namespace tyndall::suite {

// True when `script` exists and `python3 script --check` exits 0 (the module imports).
bool flipAvailable(const std::string& script);
// Mean HDR-FLIP of `test` against `reference` (3 channels each); false when it cannot be had.
bool hdrFlip(const std::string& script, const image::Image& reference, const image::Image& test,
             double* mean);

} // namespace tyndall::suite
