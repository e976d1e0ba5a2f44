// The point-light solver (omni lights and spots without falloff): the in-scattering of an
// isotropic point source along a view ray through a two-dimensional look-up table, after the
// talk's "all terms can be expressed with respect to direction and distance". Double precision,
// CPU side: the reference the GPU table and the frame tests are checked against.
//
// Model (docs/conventions.md, conformance/truth/include/tyndall/truth/integrator.h), a ray from the
// eye x in unit direction v, a light of intensity I at c, AttenuationMode::None (E = I / r²):
//   L(t) = ∫_0^t σs·p(cos θ)·I/r²·e^{-σt (t' + r)} dt',  r = |x + t'v − c|,  cos θ = −(t' − b)/r,
// with b = dot(c − x, v) the ray parameter of the foot point and h = |(c − x) − b v| > 0 the ray's
// closest distance to the light. With u = t' − b = h tan φ (φ ∈ (−π/2, π/2) the angle at the
// light between the foot point and the sample) and the half angle β = φ/2 + π/4 ∈ (0, π/2):
//   dt'/r² = dφ / h,   cos θ = −sin φ = cos 2β (β is half the scattering angle θ),
//   t' + r = b + h (tan φ + sec φ) = b + h tan β,
// so, per phase term i and channel,
//   L(t) = I · e^{-σt b} / h · Σ_i σs,i · [G_i(β(t), σt h) − G_i(β(0), σt h)],
//   G(β, τ) = ∫_0^β 2 p(cos 2β') e^{-τ tan β'} dβ'.
// G depends only on the phase function and the dimensionless optical distance τ = σt h, not on
// the light, the ray or σt itself: one table per phase term serves every channel and every light.
// It changes when the medium's phase terms change, which is why a compute pass refills it per
// frame (the talk's "numerically integrate with CS"); the extinction is in the τ axis and in the
// factor e^{-σt b}, so the table holds it exactly (no "no extinction" assumption).
//
// The table (PointLightLut): axes x = β / (π/2) ∈ [0, 1] (direction: half the scattering angle)
// and y = √τ / (1 + √τ) ∈ [0, 1] (distance: τ ∈ [0, ∞), y = 1 is τ = ∞ where G = 0), nodes at
// x_i = i / (N − 1), y_j = j / (M − 1) (N = kPointLutDirections, M = kPointLutDistances),
// bilinear interpolation between nodes (a GPU samples node (i, j) at texel centre
// ((i + 0.5) / N, (j + 0.5) / M)). G is monotone: increasing in x (the integrand is >= 0),
// decreasing in τ (tan β >= 0).
//
// Error bound of the interpolation, per cell (derived in pointLightLutErrorBound):
//   |G_lut − G| <= min( hx²/8 · max|∂²G/∂x²| + hy²/8 · max|∂²G/∂y²|,       (Taylor, smooth part)
//                       G(x_{i+1}, y_j) − G(x_i, y_{j+1}) )                   (monotone: oscillation)
// plus the fp32 rounding of the stored nodes. The oscillation term takes over at the two corners
// where G is not smooth: τ → ∞ at β → 0 (G ≈ (2p(1)/τ)(1 − e^{-τβ})) and τ → 0 at β → π/2
// (∂G/∂τ = −∫ 2p tan β' e^{-τ tan β'} dβ' diverges logarithmically); the √τ axis puts rows
// where each corner needs them. At 128 × 64 the bound is 7.8e-4 for the isotropic phase function
// (G ≤ 0.25), measured 2.4e-4 (docs/accuracy.md, "Point lights", for the other functions). The
// radiance error of one lookup pair is I·σs·e^{-σt b}/h · 2·bound.
//
// fp32 on a GPU: e^{-σt b} alone overflows for a light far behind the eye (σt b < −88) while the
// difference of G it multiplies underflows; their product, ≤ e^{-σt r(0)}, is representable. The
// table as defined serves σt·|b| up to ~80 for b < 0; beyond, the light's whole contribution is
// below e^{-80} of its intensity, and the shader skips it.
#pragma once

#include <cstdint>
#include <vector>

#include "tyndall/medium.h"
#include "tyndall/medium_model.h"
#include "tyndall/types.h"

namespace tyndall::lights {

constexpr uint32_t kPointLutDirections = 128; // N, nodes along x = β / (π/2)
constexpr uint32_t kPointLutDistances = 64;   // M, nodes along y = √τ / (1 + √τ)

// A view ray against a point light: b = dot(c − x, v) (metres, any sign), h = closest distance
// (metres, >= 0). `direction` must be unit length.
struct PointRay {
    double footDistance = 0.0;    // b
    double closestDistance = 0.0; // h
};
PointRay pointRay(const Float3& eye, const Float3& direction, const Float3& lightPosition);

// β ∈ [0, π/2] of the sample at ray parameter t: atan2(t − b, h) / 2 + π/4 (finite for h = 0).
double halfAngle(const PointRay& ray, double t);
// Table coordinates of (β, τ), each in [0, 1].
double lutDirectionCoordinate(double beta);
double lutDistanceCoordinate(double tau);

// ∂G/∂β = 2 p(cos 2β) e^{-τ tan β}, and G itself by adaptive quadrature to ~1e-13 of G(π/2, τ).
double pointLutIntegrand(PhaseFunction function, double g, double beta, double tau);
double pointLutExact(PhaseFunction function, double g, double beta, double tau);
// The moments of the Fixed spot falloff's table (falloff_table.h): m_0 = 1 (G itself) and
// m_1 ... m_6 = C, S, C², C S, C³, C² S, with C = cos φ = sin 2β and S = sin φ = −cos 2β the
// direction from the light to the sample in the ray's plane (φ the angle at the light from the
// foot point). |m_k| <= 1.
constexpr uint32_t kLutMoments = 7;
double lutMoment(uint32_t moment, double beta);

// G_k(β_k, τ) = ∫_0^β 2 p(cos 2β') m_k(β') e^{-τ tan β'} dβ' for increasing β_0 <= β_1 <= ...,
// cumulatively (one pass along the row); moment 0 is G.
void pointLutRow(PhaseFunction function, double g, double tau, const double* betas, uint32_t count,
                 double* values, uint32_t moment = 0);

// G of one phase function at the nodes, row-major [j][i] (distance rows of direction nodes),
// rounded to float as the texture stores it.
struct PointLightLut {
    uint32_t directions = kPointLutDirections;
    uint32_t distances = kPointLutDistances;
    std::vector<float> values;
};
// `moment` > 0: the table of G_k instead (falloff_table.h).
PointLightLut buildPointLightLut(PhaseFunction function, double g,
                                 uint32_t directions = kPointLutDirections,
                                 uint32_t distances = kPointLutDistances, uint32_t moment = 0);
// Bilinear interpolation at (β, τ), β ∈ [0, π/2], τ >= 0.
double samplePointLightLut(const PointLightLut& lut, double beta, double tau);

// What the bounds are built from, per cell (i, j) of the table (index j (N − 1) + i), with
// f = ∂G/∂β = 2p e^{-τ tan β}: max |∂f/∂β| and max f over the cell, max |∂²G/∂y²| (signed
// integral) and max ∫_0^β |∂²f/∂y²| dβ', and the nodes of G in double precision.
struct PointLutCells {
    uint32_t directions = 0, distances = 0;
    std::vector<double> nodes; // [j][i], N × M
    std::vector<double> maxDerivative, maxIntegrand, maxGyy, maxAbsGyy; // [j][i], (N−1) × (M−1)
    double node(uint32_t i, uint32_t j) const { return nodes[size_t(j) * directions + i]; }
};
PointLutCells pointLutCells(PhaseFunction function, double g,
                            uint32_t directions = kPointLutDirections,
                            uint32_t distances = kPointLutDistances);

// The derived bound above, the largest over the table's cells: absolute, in units of G.
// `worstCell`, when not null, receives (i, j) of the cell that sets it.
double pointLightLutErrorBound(PhaseFunction function, double g,
                               uint32_t directions = kPointLutDirections,
                               uint32_t distances = kPointLutDistances,
                               uint32_t* worstCell = nullptr);

// L(t) of a point light with AttenuationMode::None, per channel, W·m⁻²·sr⁻¹: exact (G by
// adaptive quadrature) when `luts` is null, else through the tables (one per phase term of
// `medium`, in order). `intensity` W·sr⁻¹; `t` >= 0 metres. The ray must miss the light (h > 0).
Rgb pointLightInScatter(const MediumDesc& medium, const Float3& intensity, const PointRay& ray,
                        double t, const PointLightLut* luts = nullptr);

} // namespace tyndall::lights
