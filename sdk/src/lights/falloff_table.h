// The Fixed spot falloff's table solver (the talk's "Fixed falloff: use modified point LUT"):
// the point table of point_light.h and six more, of the moments of the direction to the sample.
//
// Along a view ray (point_light.h: foot point b, closest distance h, φ the angle at the light from
// the foot point, β = φ/2 + π/4), the unit direction from the light to the sample is
// −cos φ ŵ + sin φ v, ŵ the unit vector from the foot point to the light. So the cosine to the
// spot axis a is
//   cos α = P C + Q S,   C = cos φ = sin 2β,  S = sin φ = −cos 2β,  P = −a·ŵ,  Q = a·v,
// linear in (C, S) with per-ray coefficients, and the Fixed falloff S(x) = x²(3 − 2x),
// x = (cos α − k) / (1 − k), k = cosOuter, is a cubic in (C, S). With S² = 1 − C² it is exactly
//   S = Σ_{k=0..6} c_k m_k(β),   m = (1, C, S, C², C S, C³, C² S)   (lutMoment),
// and on the cone-clipped interval (where x ∈ [0, 1] and S is the falloff) the in-scattering is
//   L = I e^{-σt b} / h · Σ_i σs,i Σ_k c_k [G_{i,k}(β(t), σt h) − G_{i,k}(β(a), σt h)],
//   G_{i,k}(β, τ) = ∫_0^β 2 p_i(cos 2β') m_k(β') e^{-τ tan β'} dβ',
// seven tables of (β, τ) per phase term, filled as the point table is. The c_k depend on the ray,
// not on τ: one set per evaluation serves every channel and phase term.
//
// Error bound (fixedFalloffLutErrorBound), per look-up, in units of G like the point table's:
// bilinear interpolation is linear, so the seven interpolation errors combine into that of
// H = Σ c_k G_k = ∫_0^β f s̃ (f = 2p e^{-τ tan β}, s̃ the cubic). A difference H(β_t) − H(β_a)
// does not change when the function of τ alone H(β_L, τ) is subtracted (β_L the table column at
// or below β_a: its interpolation is the same at both ends), so what is interpolated is
// ∫_{β_L}^β f s̃, over the lit interval widened by at most one cell on each side, where
// x ∈ [−δ, 1], δ = 2 hβ / (1 − k) (|dx/dβ| <= 2 / (1 − k), hβ = (π/2)/(N − 1)), so
// |s̃| <= S = max(1, 3δ² + 2δ³) and |ds̃/dβ| <= D = 2/(1 − k) · max(3/2, 6δ(1 + δ)). Per cell,
//   min( S (hx²/8 (π/2)² max|∂f/∂β| + hy²/8 max ∫_0^β|∂²f/∂y²|) + D hx²/8 (π/2)² max f,  (Taylor)
//        S ([G(x_{i+1}, y_j) − G(x_i, y_j)] + [G(x_{i+1}, y_j) − G(x_{i+1}, y_{j+1})]) ) (variation)
// (f decreases in τ, so a path along β is longest on the cell's first row and one along τ on its
// last column), plus the rounding: fp32 nodes, coefficients and sums, 16 · 2^-24 of Σ|c_k| G_max
// per look-up (the table fill's own fp32 error is 6.2 · 2^-24 of G(π/2, τ), point_table.comp).
//
// The coefficients grow like (1/(1 − k))³: the cubic, exact on the cone, is large outside it, and
// its moments are differenced. So the rounding term, not the interpolation, limits the table to
// wide cones: measured in docs/accuracy.md ("Spot lights with Fixed falloff"); the solver choice
// takes the numerical rule where the bound exceeds the budget.
#pragma once

#include <cstdint>

#include "lights/point_light.h"
#include "tyndall/light.h"

namespace tyndall::lights {

// c[0..6] of S(x(P C + Q S)) in the moments m_0..m_6; |P|, |Q| <= 1, cosOuter ∈ (0, 1).
void fixedFalloffCoefficients(double cosOuter, double p, double q, double* c);
// A majorant of Σ_k |c_k| over every ray (|P|, |Q| <= 1): each coefficient's terms in absolute
// value.
double fixedFalloffCoefficientMajorant(double cosOuter);

// The bound above, absolute in units of G, from the point table's cells (pointLutCells).
double fixedFalloffLutErrorBound(const PointLutCells& cells, double cosOuter);

// L over [a, t] (a part of the lit interval) of a spot with Fixed falloff, AttenuationMode::None,
// per channel, W·m⁻²·sr⁻¹, through `luts` (kLutMoments tables per phase term of `medium`,
// luts[term * kLutMoments + moment]) in double arithmetic: the CPU model of the shader. `eye`,
// unit `direction`, the spot's position, unit axis, cosOuter and intensity.
Rgb fixedFalloffInScatter(const MediumDesc& medium, const LightDesc& light, const Float3& eye,
                          const Float3& direction, double a, double t, const PointLightLut* luts);

} // namespace tyndall::lights
