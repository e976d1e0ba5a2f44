// HDR-safe error metrics of a test image against a reference image (ARCHITECTURE.md §4).
//
// Every metric is taken per sample (each channel of each pixel counts once) over the samples whose
// test value is finite; non-finite test samples are only counted. `eps` is a radiance floor in the
// images' own units (e.g. W·m⁻²·sr⁻¹): differences between values well below it are weighed as
// absolute rather than relative errors, so near-black pixels cannot dominate a relative metric.
// Choose it around the smallest radiance that matters visually, > 0.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tyndall/image/image.h"

namespace tyndall::image {

// The percentile reported as Metrics::relErrorP99.
constexpr double kRelErrorPercentile = 99.0;
// The relative error |x - y| / (|y| + eps) above which Metrics::fractionOff counts a sample: 1 %,
// 16 times the float floor of an exact result against a half reference (2^-11 rounding of the
// reference plus ~1e-4 of fp32 un-projection, docs/conformance.md).
constexpr double kOffRelativeError = 0.01;

struct Metrics {
    double smape = 0.0;          // mean |x - y| / (|x| + |y| + eps), in [0, 1]
    double relMse = 0.0;         // mean (x - y)² / (y² + eps)
    double relErrorP99 = 0.0;    // kRelErrorPercentile-th percentile of |x - y| / (|y| + eps)
    double relErrorP50 = 0.0;    // the median of the same: the error of the typical sample
    double fractionOff = 0.0;    // fraction of the samples with |x - y| / (|y| + eps) > kOffRelativeError
    double maxAbsError = 0.0;    // max |x - y|, image units
    uint64_t nonFiniteCount = 0; // NaN or ±Inf samples in the test image
    uint64_t sampleCount = 0;    // finite samples the other metrics were taken over
};

// x: test sample, y: reference sample. The images must have the same width, height and channel
// count, and the reference must be finite everywhere; otherwise returns false and sets *error.
// With no finite test sample the means and the percentile are 0 (nonFiniteCount says why).
// eps: > 0 and finite. Never throws.
bool computeMetrics(const Image& test, const Image& ref, double eps, Metrics* metrics,
                    std::string* error);

// The p-th percentile, p in [0, 100], interpolating linearly between the closest ranks (rank
// p/100·(n-1) of the sorted values). NaN for an empty vector; p is clamped to [0, 100].
double percentile(std::vector<double> values, double p);

} // namespace tyndall::image
