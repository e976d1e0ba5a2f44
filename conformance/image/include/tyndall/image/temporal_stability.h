// Temporal stability of a frame sequence (ARCHITECTURE.md §4): how much each pixel changes from
// one frame to the next, e.g. over jittered frames of a static scene after warm-up. A stable
// result changes little; TAA-jitter flicker in a low-resolution buffer shows up as large changes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tyndall/image/image.h"

namespace tyndall::image {

// The percentile reported as TemporalStability::p99Change.
constexpr double kTemporalChangePercentile = 99.0;

struct TemporalStability {
    double meanChange = 0.0;     // mean of |f[k+1] - f[k]| / (|f[k]| + eps), >= 0
    double p99Change = 0.0;      // kTemporalChangePercentile-th percentile of the same, >= 0
    uint64_t sampleCount = 0;    // finite sample pairs the change was taken over
    uint64_t nonFiniteCount = 0; // sample pairs skipped because either value is NaN or ±Inf
};

// The relative change |f[k+1] - f[k]| / (|f[k]| + eps) of every sample (each channel of each
// pixel) over every consecutive pair of frames, k = 0 .. N-2: mean and percentile over all of
// them together. A pair where either value is not finite is only counted. `eps` is a radiance
// floor in the images' units, as for computeMetrics: > 0 and finite.
// frames: at least 2, all with the same width, height and channel count; otherwise returns false
// and sets *error. With no finite pair the change is 0 (nonFiniteCount says why).
// Memory: one double per sample pair (8 · (N-1) · width · height · channels bytes), because the
// percentile needs them all. Never throws.
bool computeTemporalStability(const std::vector<Image>& frames, double eps,
                              TemporalStability* stability, std::string* error);

} // namespace tyndall::image
