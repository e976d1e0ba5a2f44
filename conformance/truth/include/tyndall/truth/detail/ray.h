// Single-ray entry points of the ground-truth integrator, for tests that need double-precision
// results on rays of known geometry. Not part of the conformance suite's interface: a frame is
// integrated with tyndall::truth::integrate, which calls the same code per pixel.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tyndall/truth/integrator.h"

namespace tyndall::truth::detail {

struct Vec3 {
    double x = 0.0, y = 0.0, z = 0.0;
};

// The segment origin + t·direction, t in [0, length]. direction non-zero (normalized on use),
// length >= 0, metres.
struct Ray {
    Vec3 origin;
    Vec3 direction;
    double length = 0.0;
};

// A parameter range [begin, end] along a ray, metres from its origin.
struct Interval {
    double begin = 0.0, end = 0.0;
};

struct RayResult {
    double inScatter[3] = {0.0, 0.0, 0.0};     // L_S per channel, summed over the lights
    double errorBound[3] = {0.0, 0.0, 0.0};    // estimated absolute error of inScatter
    double transmittance[3] = {1.0, 1.0, 1.0}; // e^{-σt·length}
};

// L_S along one ray under `lightCount` lights, exactly as integrate() computes a pixel (and, like
// it, refused for a ray through a local light: its integral diverges).
bool integrateRay(const MediumDesc& medium, const LightInput* lights, uint32_t lightCount,
                  const Options& options, const Ray& ray, RayResult* result, std::string* error);

// The sorted, disjoint intervals of [0, ray.length] where the light contributes: its visibility
// (per its mode) intersected with its range (zFar) and, for spots, the cone. Adjacent lit pieces
// are merged.
bool litIntervals(const LightInput& light, const Options& options, const Ray& ray,
                  std::vector<Interval>* intervals, std::string* error);

// truth::canonicallyLit at a double-precision point (the walk's own precision).
bool canonicallyLit(const LightInput& light, const Vec3& worldPoint);

} // namespace tyndall::truth::detail
