// Ray casting against a scene's analytic primitives, in double precision. Brute force over the
// primitives (test scenes hold a few dozen); an alpha quad costs O(1) whatever its cell count.
#pragma once

#include <glm/glm.hpp>

#include "tyndall/scene/scene.h"

namespace tyndall::scene {

struct RayHit {
    double t = 0.0;
    glm::dvec3 normal{0.0}; // unit, facing the ray's origin
    Float3 albedo;
};

// Who casts the ray: the camera does not see shadow-only boxes; light rays do.
enum class RayKind { Camera, Light };

// Nearest hit of origin + t·dir, t in (tMin, tMax); dir non-zero, any length.
bool castRay(const Scene& scene, const glm::dvec3& origin, const glm::dvec3& dir, double tMin,
             double tMax, RayKind kind, RayHit* hit);

// Whether any primitive lies on the open segment origin + t·dir, t in (tMin, tMax).
bool occluded(const Scene& scene, const glm::dvec3& origin, const glm::dvec3& dir, double tMin,
              double tMax);

} // namespace tyndall::scene
