// The participating medium: a homogeneous mix of up to kMaxPhaseTerms scattering terms plus
// absorption, all per RGB channel (ARCHITECTURE.md §2).
#pragma once

#include "tyndall/types.h"

namespace tyndall {

constexpr uint32_t kMaxPhaseTerms = 4;

// The largest |g| of Henyey-Greenstein. Its fp32 evaluation keeps a relative error of a few
// rounding units at any |g| < 1 (both terms of (1 ∓ g)² ± 2g (1 ∓ cos θ) are >= 0), but the
// lobe narrows to about 1 - |g| radians, and the fp32 directions it is evaluated at (the view ray
// un-projected, the light direction rounded: δθ ≈ 5 · 2^-24 ≈ 3e-7 rad) then move p by up to
// 1.5 δθ / (1 - |g|) relative (the largest |d ln p / dθ| is 1.5 √|g| / (1 - |g|)): 4.5e-4 at
// 0.999, below the half references' rounding of the conformance suite (2^-11 ≈ 4.9e-4); at
// 0.9999 it would be ten times that.
constexpr float kMaxEccentricity = 0.999f;

// Each phase function p(cos θ) integrates to 1 over the sphere; θ is the angle between the light's
// propagation direction and the direction toward the eye (cos θ = 1: looking into the light).
enum class PhaseFunction : uint32_t {
    Isotropic,        // 1 / (4π)
    Rayleigh,         // 3 / (16π) · (1 + cos²θ)
    HenyeyGreenstein, // (1 - g²) / (4π (1 + g² - 2 g cos θ)^{3/2}); g = eccentricity
    MieHazy,          // 1/(4π) · (1/2 + 9/2 · c⁸),   c = (1 + cos θ) / 2
    MieMurky,         // 1/(4π) · (1/2 + 33/2 · c³²), c = (1 + cos θ) / 2
};

struct PhaseTerm {
    PhaseFunction function = PhaseFunction::Isotropic;
    // Scattering coefficient σs of this term, m⁻¹ per channel, each >= 0 and finite.
    Float3 density;
    // Henyey-Greenstein g, in [-kMaxEccentricity, kMaxEccentricity]; g > 0 scatters forward.
    // Ignored by the other functions. Cost: the first frame that uses a new value with a local
    // light whose solver may be a table computes that table's error bound on the CPU (~40 ms of
    // one core; then kept for the process). Animate g in steps, not continuously.
    float eccentricity = 0.0f;
};

struct MediumDesc {
    // Absorption coefficient σa, m⁻¹ per channel, each >= 0 and finite.
    Float3 absorption;
    // Number of used entries in phaseTerms, [0, kMaxPhaseTerms]. Extinction σt = σa + Σ σs,i.
    uint32_t phaseTermCount = 0;
    PhaseTerm phaseTerms[kMaxPhaseTerms];
};

// Rayleigh scattering of air at sea level, m⁻¹ (CIE RGB, from the talk).
constexpr Float3 kRayleighSeaLevel = {0.596e-5f, 1.324e-5f, 3.310e-5f};

} // namespace tyndall
