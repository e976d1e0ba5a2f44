// How one metric compares with its tolerance: the single rule both checkTolerances and the
// report's pass/fail cells follow.
#pragma once

#include <cmath>
#include <cstdint>

namespace tyndall::report {

enum class BoundStatus { NotChecked, Within, Exceeded };

// A negative or NaN bound is not checked; a NaN value exceeds any checked bound.
inline BoundStatus boundStatus(double value, double bound) {
    if (!(bound >= 0.0)) return BoundStatus::NotChecked;
    return value <= bound ? BoundStatus::Within : BoundStatus::Exceeded;
}

// A temporal bound also fails when temporal stability was not measured.
inline BoundStatus temporalBoundStatus(bool measured, double value, double bound) {
    const BoundStatus status = boundStatus(value, bound);
    return status == BoundStatus::NotChecked || measured ? status : BoundStatus::Exceeded;
}

// The NaN/Inf count has its own "not checked" value (Tolerances::maxNanInf).
inline BoundStatus countBoundStatus(uint64_t value, uint64_t bound, uint64_t notChecked) {
    if (bound == notChecked) return BoundStatus::NotChecked;
    return value <= bound ? BoundStatus::Within : BoundStatus::Exceeded;
}

} // namespace tyndall::report
