// The medium model, CPU side: extinction, phase functions and the phase look-up table, with the
// conventions of ARCHITECTURE.md §2. Double precision: the ground truth uses the same functions.
#pragma once

#include <cstdint>
#include <vector>

#include "tyndall/medium.h"

namespace tyndall {

struct Rgb {
    double r = 0.0, g = 0.0, b = 0.0;
};

// p(cos θ) of one phase function, sr⁻¹; integrates to 1 over the sphere. `g` is used by
// Henyey-Greenstein only and must lie in (-1, 1).
double evaluatePhase(PhaseFunction function, double cosTheta, double g);

// σt = σa + Σ σs,i per channel, m⁻¹.
Rgb extinction(const MediumDesc& medium);
// Σ σs,i per channel, m⁻¹.
Rgb totalScattering(const MediumDesc& medium);
// Σ σs,i · p_i(cos θ) per channel: the medium's scattering toward the eye, m⁻¹·sr⁻¹.
Rgb scatteringPhase(const MediumDesc& medium, double cosTheta);

// (1 - e^{-σ d}) / σ, exact as σ → 0 (returns d - σd²/2 + ... there), for σ >= 0, d >= 0.
double transmittanceIntegral(double sigma, double distance);

// scatteringPhase sampled at `size` angles θ_k = π·k/(size-1) (uniform in angle, which resolves
// forward peaks better than uniform in cos θ). Row-major RGB triples, m⁻¹·sr⁻¹.
struct PhaseLut {
    uint32_t size = 0;
    std::vector<float> rgb; // 3 * size floats
    // Largest relative error of linear interpolation in θ found at the midpoints between samples.
    double maxRelativeInterpolationError = 0.0;
};
PhaseLut buildPhaseLut(const MediumDesc& medium, uint32_t size);
// Linear interpolation in θ of the table; cosTheta in [-1, 1].
Rgb samplePhaseLut(const PhaseLut& lut, double cosTheta);

} // namespace tyndall
