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

// Adds the light's L_S along the ray to value[] and its error estimate to error[].
void integrateLight(const PreparedLight& light, const MediumConstants& constants, const RayD& ray,
                    Scratch* scratch, double value[3], double error[3]);

} // namespace tyndall::truth::internal
