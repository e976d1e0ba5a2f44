// The parts of a ray a light can reach at all, before visibility: a local light's range (zFar)
// and a spot's cone. Their boundaries are discontinuities of the integrand, so they become
// interval ends instead of being left to the quadrature.
#pragma once

#include <vector>

#include "intervals.h"
#include "prepared_light.h"

namespace tyndall::truth::internal {

// Fills *mask (cleared first) with the sorted, disjoint parts of [0, ray.length] where the light
// emits toward the ray: all of it for a directional light.
void emissionMask(const PreparedLight& light, const RayD& ray, std::vector<Interval>* mask);

// True iff `point` is within zFar of a local light (always for directional).
bool withinRange(const PreparedLight& light, const glm::dvec3& point);

} // namespace tyndall::truth::internal
