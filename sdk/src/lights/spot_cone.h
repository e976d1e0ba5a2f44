// The part of a view ray inside a spot light's cone: the interval the spot solvers integrate over
// (the talk's "interval needs to be clamped to cone intersection"). Double precision, CPU side:
// the reference for the shaders' fp32 version.
//
// A point p is inside the cone of apex c, unit axis a and cosOuter k ∈ (0, 1) iff
// dot(p − c, a) >= k |p − c|. The cone is convex (half-angle < 90°), so a ray x + t v meets it in
// one interval, possibly empty or unbounded. Squaring gives the quadratic
//   A t² + B t + C >= 0,  A = (v·a)² − k²,  B = 2 ((v·a)(w·a) − k² (w·v)),  C = (w·a)² − k² |w|²,
// w = x − c, whose solution set is the cone and its mirror nappe; the mirror lies in the half
// space dot(p − c, a) < 0, so clipping by dot(p − c, a) >= 0 leaves the cone exactly.
#pragma once

#include "tyndall/types.h"

namespace tyndall::lights {

struct RayInterval {
    double begin = 0.0, end = 0.0; // ray parameters, metres; empty when !(end > begin)
    bool empty() const { return !(end > begin); }
};

// The ray's interval inside the cone, intersected with [tMin, tMax]. `direction` and `axis` unit.
RayInterval clipToCone(const Float3& eye, const Float3& direction, const Float3& apex,
                       const Float3& axis, double cosOuter, double tMin, double tMax);

} // namespace tyndall::lights
