// Where a light's visibility holds along a ray: canonical shadow-map visibility found exactly
// (cell walk + per-cell quadratic), analytic visibility found by sampling and bisection.
#pragma once

#include <vector>

#include "intervals.h"
#include "prepared_light.h"

namespace tyndall::truth::internal {

// Canonical visibility of one point (ShadowMap mode).
bool shadowMapLit(const PreparedLight& light, const glm::dvec3& point);

// Appends to *lit the parts of [begin, end] of `ray` that are canonically lit (ShadowMap mode),
// sorted and merged.
void shadowMapLitIntervals(const PreparedLight& light, const RayD& ray, double begin, double end,
                           Scratch* scratch, std::vector<Interval>* lit);

// Appends to *lit the parts of [begin, end] that scene::analyticallyLit reports lit: sampled at
// the centres of steps of at most `step` metres, each change refined by bisection to
// `resolution` metres. Tiny gaps below the step can be missed (see integrator.h).
void analyticLitIntervals(const PreparedLight& light, const RayD& ray, double begin, double end,
                          double step, double resolution, std::vector<Interval>* lit);

} // namespace tyndall::truth::internal
