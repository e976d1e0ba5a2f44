// Temporal stability of a frame sequence (ARCHITECTURE.md §4): how much what a viewer sees changes
// from one frame to the next, e.g. over jittered frames of a static scene after warm-up. A stable
// result changes little; TAA-jitter flicker in a low-resolution buffer shows up as large changes.
//
// The change is taken on the display, not on radiance: each sample goes through the preview's
// exposure and tone curve (displayValue) first. A relative radiance change |b − a| / (|a| + eps)
// reads pixels that jitter across a silhouette between ~0 and lit as changes of thousands of
// percent (a mean of ~1,500 % on sunset_town, for the truth as much as for the method), while a
// 5 % flicker of the whole frame, plainly visible, reads as 5 %. On the display both are what
// they look like: the silhouette pixel changes by at most the full display range (1) in a few
// pixels, the flicker by several 8-bit steps in every pixel (docs/conformance.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tyndall/image/image.h"

namespace tyndall::image {

// The percentile reported as TemporalStability::p99Change.
constexpr double kTemporalChangePercentile = 99.0;
// One step of an 8-bit display, in displayValue units: the unit the temporal bounds are written in.
constexpr double kDisplayStep = 1.0 / 255.0;

struct TemporalStability {
    // Mean over every sample (channel of a pixel) and consecutive pair of frames of
    // |displayValue(B[k+1] + f[k+1]) − displayValue(B[k] + f[k])|, in [0, 1].
    double meanChange = 0.0;
    double p99Change = 0.0;      // kTemporalChangePercentile-th percentile of the same, [0, 1]
    uint64_t sampleCount = 0;    // finite sample pairs the change was taken over
    uint64_t nonFiniteCount = 0; // sample pairs skipped because either f value is NaN or ±Inf
};

// frames: the sequence f[0..N-1] (e.g. the in-scatter L), at least 2, all of one width, height
// and channel count. backgrounds: what each frame is added to before display (e.g. the scene
// colour times the transmittance, so that the viewer's composite colour · T + L is what is
// measured), one per frame of the same size; empty: black. exposure: the preview exposure, > 0
// and finite; use one exposure for every sequence that is to be compared (e.g. the truth's and a
// backend's). A pair where either frame value is not finite is only counted. With no finite pair
// the change is 0 (nonFiniteCount says why). Otherwise returns false and sets *error.
// Memory: one double per sample pair (8 · (N-1) · width · height · channels bytes), because the
// percentile needs them all. Never throws.
bool computeTemporalStability(const std::vector<Image>& frames,
                              const std::vector<Image>& backgrounds, float exposure,
                              TemporalStability* stability, std::string* error);

} // namespace tyndall::image
