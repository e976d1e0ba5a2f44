// One ray's in-scattering under prepared lights: the per-pixel kernel of integrate().
#pragma once

#include <vector>

#include "intervals.h"
#include "prepared_light.h"
#include "quadrature.h"

namespace tyndall::truth::internal {

struct MediumConstants {
    const MediumDesc* medium = nullptr;
    double sigmaT[3] = {0.0, 0.0, 0.0}; // extinction, m⁻¹
    QuadratureSettings quadrature;
    uint32_t analyticSamples = 512;
};

MediumConstants mediumConstants(const MediumDesc& medium, const Options& options);

// Checks Options; false + message when unusable.
bool validateOptions(const Options& options, std::string* error);

// The parts of [0, ray.length] where `light` contributes (emission mask ∩ visibility), into *out.
void contributingIntervals(const PreparedLight& light, const MediumConstants& constants,
                           const RayD& ray, Scratch* scratch, std::vector<Interval>* out);

// True where the ray passes through a local light to within the rounding of its single-precision
// inputs (closest approach on the segment [0, length] at most 8·2⁻²⁴ of |origin| + length +
// |light|; a spot only where the ray runs through its apex inside the cone): its 1/r²
// in-scattering integral diverges on the exact ray, and any value for the rounded one would be
// set by the rounding. *distance receives the closest approach, metres.
bool passesThroughLight(const PreparedLight& light, const RayD& ray, double* distance);

// Adds the light's L_S along the ray to value[] and its error estimate to error[].
void integrateLight(const PreparedLight& light, const MediumConstants& constants, const RayD& ray,
                    Scratch* scratch, double value[3], double error[3]);

} // namespace tyndall::truth::internal
