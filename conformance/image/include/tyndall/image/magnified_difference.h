// A display image of where and how much a test image differs from its reference, for reports.
#pragma once

#include "tyndall/image/image.h"

namespace tyndall::image {

// The radiance floor magnifiedDifference uses unless told otherwise (image units).
constexpr double kDefaultDifferenceEps = 1e-4;

// A 3-channel display image (values in [0, 1], for writePng8) of the same width and height:
// per pixel, t = scale · max over channels of |x - y| / (|y| + eps) (x: test, y: reference),
// clamped to [0, 1], mapped onto the false-colour ramp black (t = 0) → red (1/3) → yellow (2/3)
// → white (1). With scale = 10 a 10 % relative error is already white. A pixel where any test or
// reference sample is NaN or ±Inf is magenta (1, 0, 1), a colour the ramp never takes.
// scale: > 0 and finite; eps: > 0 and finite, in image units (see computeMetrics).
// Returns an empty image (0 × 0 × 0) if the images differ in size or channel count, have no
// channels, or scale or eps are invalid. Never throws.
Image magnifiedDifference(const Image& test, const Image& ref, double scale,
                          double eps = kDefaultDifferenceEps);

} // namespace tyndall::image
