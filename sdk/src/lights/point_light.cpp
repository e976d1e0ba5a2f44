#include "lights/point_light.h"

#include "lights/quadrature.h"

#include <algorithm>
#include <cmath>

namespace tyndall::lights {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHalfPi = 0.5 * kPi;

// Refines until the halves agree with the whole to `tolerance`, or to the rounding of the sum
// itself (4e-16 of it: a tolerance below that, which halving reaches after ~10 levels on a large
// piece, is never met and would recurse to the depth limit, 2^depth evaluations for nothing; the
// floor adds at most 4e-16 of the integral overall).
template <class F>
double adaptive(const F& f, double a, double b, double whole, double tolerance, int depth) {
    const double m = 0.5 * (a + b);
    const double left = gauss5(f, a, m), right = gauss5(f, m, b);
    const double difference = std::abs(left + right - whole);
    if (depth <= 0 || difference <= tolerance || difference <= 4e-16 * std::abs(left + right))
        return left + right;
    return adaptive(f, a, m, left, 0.5 * tolerance, depth - 1) +
           adaptive(f, m, b, right, 0.5 * tolerance, depth - 1);
}

// 64 equal pieces of [a, b] by 5-point Gauss–Legendre: the scale the tolerances are relative to.
template <class F> double estimate(const F& f, double a, double b) {
    double sum = 0.0;
    for (int k = 0; k < 64; ++k) sum += gauss5(f, a + (b - a) * k / 64.0, a + (b - a) * (k + 1) / 64.0);
    return sum;
}

// ∫_a^b f for the positive integrands here, to an absolute `tolerance` (> 0): `pieces` equal
// pieces first (the forward peak of a strongly forward-scattering phase function is narrower than
// a piece only for g > 0.97, where the refinement finds it), each refined adaptively. The depth
// limit only caps the work where rounding noise (~1e-16 of the piece) exceeds the tolerance.
template <class F> double integrate(const F& f, double a, double b, double tolerance, int pieces) {
    if (!(b > a)) return 0.0;
    const double step = (b - a) / pieces;
    double sum = 0.0;
    for (int k = 0; k < pieces; ++k) {
        const double lo = a + k * step, hi = a + (k + 1) * step;
        sum += adaptive(f, lo, hi, gauss5(f, lo, hi), tolerance / pieces, 24);
    }
    return sum;
}

// The distance axis y = √τ / (1 + √τ): τ = (y / (1 − y))². Near τ = 0 the square root spends
// rows where G bends most (G(π/2, τ) falls like τ ln(1/τ)); toward τ → ∞ the nodes reach
// τ ≈ (M − 1)² before y = 1, so the last cell's oscillation, at most 2p(1)/τ, is small.
double tauOf(double y) {
    if (y >= 1.0) return INFINITY;
    const double q = y / (1.0 - y);
    return q * q;
}
double tauSlope(double y) { return 2.0 * y / ((1.0 - y) * (1.0 - y) * (1.0 - y)); }
double tauCurvature(double y) {
    const double q = (1.0 - y) * (1.0 - y);
    return (2.0 + 4.0 * y) / (q * q);
}

// G at the nodes, row by row (cumulative along β); τ = ∞ (y = 1) is the limit 0.
std::vector<double> nodeValues(PhaseFunction function, double g, uint32_t n, uint32_t m,
                               uint32_t moment = 0) {
    std::vector<double> nodes(size_t(n) * m, 0.0);
    std::vector<double> betas(n);
    for (uint32_t i = 0; i < n; ++i) betas[i] = kHalfPi * i / (n - 1);
    for (uint32_t j = 0; j + 1 < m; ++j)
        pointLutRow(function, g, tauOf(double(j) / (m - 1)), betas.data(), n, &nodes[size_t(j) * n],
                    moment);
    return nodes;
}

double lerp(double a, double b, double s) { return a + (b - a) * s; }

} // namespace

PointRay pointRay(const Float3& eye, const Float3& direction, const Float3& lightPosition) {
    const double cx = double(lightPosition.x) - eye.x, cy = double(lightPosition.y) - eye.y,
                 cz = double(lightPosition.z) - eye.z;
    const double b = cx * direction.x + cy * direction.y + cz * direction.z;
    // The cross product's length, not |c − x − b v|: no cancellation when the light is far along
    // the ray and close to it.
    const double px = cy * direction.z - cz * direction.y, py = cz * direction.x - cx * direction.z,
                 pz = cx * direction.y - cy * direction.x;
    return {b, std::sqrt(px * px + py * py + pz * pz)};
}

double halfAngle(const PointRay& ray, double t) {
    return 0.5 * std::atan2(t - ray.footDistance, ray.closestDistance) + 0.25 * kPi;
}

double lutDirectionCoordinate(double beta) { return std::clamp(beta / kHalfPi, 0.0, 1.0); }

double lutDistanceCoordinate(double tau) {
    if (!(tau < INFINITY)) return 1.0;
    const double root = std::sqrt(std::max(tau, 0.0));
    return std::clamp(root / (1.0 + root), 0.0, 1.0);
}

namespace {

// p(cos 2β) from the half angle without cancellation: 1 − cos θ = 2 sin²β and 1 + cos θ =
// 2 cos²β. Through cos 2β itself a forward-scattering HG term's denominator (1 − g)² + 2g(1 −
// cos θ) loses 1 − cos θ to rounding near θ = 0 (1e-9 relative at β = 2e-4), noise the adaptive
// quadrature then chases to its depth limit (g = 0.95 took minutes instead of milliseconds).
double halfAnglePhase(PhaseFunction function, double g, double beta) {
    const double s = std::sin(beta), c = std::cos(beta);
    const double oneMinus = 2.0 * s * s, onePlus = 2.0 * c * c;
    switch (function) {
    case PhaseFunction::HenyeyGreenstein: {
        const double denom = g >= 0.0 ? (1.0 - g) * (1.0 - g) + 2.0 * g * oneMinus
                                      : (1.0 + g) * (1.0 + g) - 2.0 * g * onePlus;
        return (1.0 - g) * (1.0 + g) / (4.0 * kPi) / (denom * std::sqrt(denom));
    }
    case PhaseFunction::MieHazy:
    case PhaseFunction::MieMurky: {
        // (1 + cos θ) / 2 = cos²β
        const double half = c * c;
        const double h2 = half * half, h4 = h2 * h2, h8 = h4 * h4;
        if (function == PhaseFunction::MieHazy) return (0.5 + 4.5 * h8) / (4.0 * kPi);
        const double h16 = h8 * h8;
        return (0.5 + 16.5 * h16 * h16) / (4.0 * kPi);
    }
    default: return evaluatePhase(function, (c - s) * (c + s), g);
    }
}

double halfAngleTangent(double beta) { return std::tan(std::min(beta, kHalfPi)); }

// f = 2 p e^{-τ tan β} from p(cos 2β) and tan β, so a caller holding those for many τ pays one
// exp per value. τ·tan β is 0 at τ = 0 even where tan β overflows at β = π/2.
double integrandOf(double phase, double tangent, double tau) {
    const double optical = tau > 0.0 ? tau * tangent : 0.0;
    return 2.0 * phase * std::exp(-optical);
}

} // namespace

double pointLutIntegrand(PhaseFunction function, double g, double beta, double tau) {
    return integrandOf(halfAnglePhase(function, g, beta), halfAngleTangent(beta), tau);
}

double pointLutExact(PhaseFunction function, double g, double beta, double tau) {
    const auto f = [&](double b) { return pointLutIntegrand(function, g, b, tau); };
    const double to = std::clamp(beta, 0.0, kHalfPi);
    return integrate(f, 0.0, to, 1e-13 * estimate(f, 0.0, kHalfPi) + 1e-300, 64);
}

double lutMoment(uint32_t moment, double beta) {
    // C = cos φ = sin 2β and S = sin φ = −cos 2β, φ = 2β − π/2.
    const double c = std::sin(2.0 * beta), s = -std::cos(2.0 * beta);
    switch (moment) {
    case 1: return c;
    case 2: return s;
    case 3: return c * c;
    case 4: return c * s;
    case 5: return c * c * c;
    case 6: return c * c * s;
    default: return 1.0;
    }
}

void pointLutRow(PhaseFunction function, double g, double tau, const double* betas, uint32_t count,
                 double* values, uint32_t moment) {
    const auto g0 = [&](double b) { return pointLutIntegrand(function, g, b, tau); };
    const auto f = [&](double b) { return g0(b) * lutMoment(moment, b); };
    // Each step to 1e-13 of the whole row over the number of steps: the sum to 1e-13 of G(π/2, τ)
    // (which bounds every moment's row too: |m_k| <= 1).
    const double tolerance = 1e-13 * estimate(g0, 0.0, kHalfPi) / std::max<uint32_t>(count, 1) + 1e-300;
    double sum = 0.0, previous = 0.0;
    for (uint32_t k = 0; k < count; ++k) {
        const double beta = std::clamp(betas[k], previous, kHalfPi);
        sum += integrate(f, previous, beta, tolerance, 2);
        values[k] = sum;
        previous = beta;
    }
}

PointLightLut buildPointLightLut(PhaseFunction function, double g, uint32_t directions,
                                 uint32_t distances, uint32_t moment) {
    PointLightLut lut;
    lut.directions = std::max<uint32_t>(directions, 2);
    lut.distances = std::max<uint32_t>(distances, 2);
    lut.values.resize(size_t(lut.directions) * lut.distances);
    const std::vector<double> nodes =
        nodeValues(function, g, lut.directions, lut.distances, moment);
    for (size_t k = 0; k < nodes.size(); ++k) lut.values[k] = float(nodes[k]);
    return lut;
}

double samplePointLightLut(const PointLightLut& lut, double beta, double tau) {
    const double fx = lutDirectionCoordinate(beta) * (lut.directions - 1);
    const double fy = lutDistanceCoordinate(tau) * (lut.distances - 1);
    const uint32_t i = std::min(uint32_t(fx), lut.directions - 2);
    const uint32_t j = std::min(uint32_t(fy), lut.distances - 2);
    const double sx = fx - i, sy = fy - j;
    const auto at = [&](uint32_t ii, uint32_t jj) {
        return double(lut.values[size_t(jj) * lut.directions + ii]);
    };
    return lerp(lerp(at(i, j), at(i + 1, j), sx), lerp(at(i, j + 1), at(i + 1, j + 1), sx), sy);
}

PointLutCells pointLutCells(PhaseFunction function, double g, uint32_t directions,
                            uint32_t distances) {
    PointLutCells c;
    const uint32_t n = c.directions = std::max<uint32_t>(directions, 2);
    const uint32_t m = c.distances = std::max<uint32_t>(distances, 2);
    const double hx = 1.0 / (n - 1), hy = 1.0 / (m - 1);
    c.nodes = nodeValues(function, g, n, m);
    const size_t cells = size_t(n - 1) * (m - 1);
    c.maxDerivative.assign(cells, 0.0);
    c.maxIntegrand.assign(cells, 0.0);
    c.maxGyy.assign(cells, 0.0);
    c.maxAbsGyy.assign(cells, 0.0);

    // ∂²G/∂x² = (π/2)² ∂f/∂β with f = ∂G/∂β (no quadrature); ∂²G/∂y² = ∫_0^β ∂²f/∂y² with
    // ∂²f/∂y² = f · (w² τ'² − w τ''), w = tan β, τ' = dτ/dy, τ'' = d²τ/dy². Both maxima are taken
    // over sampled points of each cell: kSamples² interior points (odd multiples of 1/(2 kSamples))
    // for ∂²G/∂x²; for ∂²G/∂y², kSamples rows and the kSub + 1 piece ends along β of a cumulative
    // quadrature per row. Signed for G: the two terms of ∂²f/∂y² cancel where G is nearly linear
    // in y (G ≈ 2p(1)/τ as τ → ∞ is smooth in y), so |∫| and not ∫|·|; a weighted table's
    // ∫ s ∂²f/∂y² has no such cancellation to rely on, so ∫|·| too.
    constexpr int kSamples = 4;
    constexpr int kSub = 16;
    // The quadrature's β nodes are the same on every row: p(cos 2β) and tan β are computed once
    // per node (gauss5's order, 5 per piece), so a row costs one exp per node. The values, and so
    // the sums, are those of evaluating pointLutIntegrand at each node.
    const size_t pieces = size_t(n - 1) * kSub;
    std::vector<double> phase2(pieces * 5), tangent(pieces * 5), halfWidth(pieces);
    for (uint32_t i = 0; i + 1 < n; ++i)
        for (int s = 0; s < kSub; ++s) {
            const size_t piece = size_t(i) * kSub + s;
            const double a = (i + double(s) / kSub) * hx * kHalfPi;
            const double b = (i + double(s + 1) / kSub) * hx * kHalfPi;
            const double mid = 0.5 * (a + b), r = 0.5 * (b - a);
            const double betas[5] = {mid, mid - r * kGauss5Nodes[1], mid + r * kGauss5Nodes[1],
                                     mid - r * kGauss5Nodes[2], mid + r * kGauss5Nodes[2]};
            halfWidth[piece] = r;
            for (int q = 0; q < 5; ++q) {
                phase2[piece * 5 + q] = halfAnglePhase(function, g, betas[q]);
                tangent[piece * 5 + q] = halfAngleTangent(betas[q]);
            }
        }
    for (uint32_t j = 0; j + 1 < m; ++j) {
        for (int sy = 0; sy < kSamples; ++sy) {
            const double y = (j + (sy + 0.5) / kSamples) * hy;
            const double tau = tauOf(y), d1 = tauSlope(y), d2 = tauCurvature(y);
            double sum = 0.0, absSum = 0.0;
            for (uint32_t i = 0; i + 1 < n; ++i) {
                const size_t k = size_t(j) * (n - 1) + i;
                c.maxGyy[k] = std::max(c.maxGyy[k], std::abs(sum));
                c.maxAbsGyy[k] = std::max(c.maxAbsGyy[k], absSum);
                for (int s = 0; s < kSub; ++s) {
                    const size_t piece = size_t(i) * kSub + s;
                    double fyy[5];
                    for (int q = 0; q < 5; ++q) {
                        const double w = tangent[piece * 5 + q];
                        const double f = integrandOf(phase2[piece * 5 + q], w, tau);
                        fyy[q] = f * (w * w * d1 * d1 - w * d2);
                    }
                    const double r = halfWidth[piece];
                    const double* weight = kGauss5Weights;
                    double value = weight[0] * fyy[0], absPiece = weight[0] * std::abs(fyy[0]);
                    for (int q = 1; q < 3; ++q) {
                        value += weight[q] * (fyy[2 * q - 1] + fyy[2 * q]);
                        absPiece += weight[q] * (std::abs(fyy[2 * q - 1]) + std::abs(fyy[2 * q]));
                    }
                    sum += value * r;
                    absSum += absPiece * r;
                    c.maxGyy[k] = std::max(c.maxGyy[k], std::abs(sum));
                    c.maxAbsGyy[k] = std::max(c.maxAbsGyy[k], absSum);
                }
            }
        }
    }
    // ∂f/∂β by central differences at the kSamples² interior points, and f at the kSamples + 1
    // points along β of the cell's lowest τ: p and tan β once per point, as above.
    const double d = 1e-4 * hx * kHalfPi;
    const size_t points = size_t(n - 1) * kSamples, edges = size_t(n - 1) * (kSamples + 1);
    std::vector<double> phaseBelow(points), phaseAbove(points), tanBelow(points), tanAbove(points);
    std::vector<double> phaseEdge(edges), tanEdge(edges);
    for (uint32_t i = 0; i + 1 < n; ++i) {
        for (int sx = 0; sx < kSamples; ++sx) {
            const size_t q = size_t(i) * kSamples + sx;
            const double beta = (i + (sx + 0.5) / kSamples) * hx * kHalfPi;
            phaseBelow[q] = halfAnglePhase(function, g, beta - d);
            phaseAbove[q] = halfAnglePhase(function, g, beta + d);
            tanBelow[q] = halfAngleTangent(beta - d);
            tanAbove[q] = halfAngleTangent(beta + d);
        }
        for (int sx = 0; sx <= kSamples; ++sx) {
            const size_t q = size_t(i) * (kSamples + 1) + sx;
            const double beta = (i + double(sx) / kSamples) * hx * kHalfPi;
            phaseEdge[q] = halfAnglePhase(function, g, beta);
            tanEdge[q] = halfAngleTangent(beta);
        }
    }
    for (uint32_t j = 0; j + 1 < m; ++j)
        for (uint32_t i = 0; i + 1 < n; ++i) {
            const size_t k = size_t(j) * (n - 1) + i;
            for (int sx = 0; sx < kSamples; ++sx)
                for (int sy = 0; sy < kSamples; ++sy) {
                    const size_t q = size_t(i) * kSamples + sx;
                    const double tau = tauOf((j + (sy + 0.5) / kSamples) * hy);
                    const double fb = (integrandOf(phaseAbove[q], tanAbove[q], tau) -
                                       integrandOf(phaseBelow[q], tanBelow[q], tau)) /
                                      (2.0 * d);
                    c.maxDerivative[k] = std::max(c.maxDerivative[k], std::abs(fb));
                }
            // f is largest at the cell's lowest τ (it decreases in τ); along β, at a sample or an
            // edge of that row.
            const double tau = tauOf(j * hy);
            for (int sx = 0; sx <= kSamples; ++sx) {
                const size_t q = size_t(i) * (kSamples + 1) + sx;
                c.maxIntegrand[k] =
                    std::max(c.maxIntegrand[k], integrandOf(phaseEdge[q], tanEdge[q], tau));
            }
        }
    return c;
}

double pointLightLutErrorBound(PhaseFunction function, double g, uint32_t directions,
                               uint32_t distances, uint32_t* worstCell) {
    const PointLutCells c = pointLutCells(function, g, directions, distances);
    const uint32_t n = c.directions, m = c.distances;
    const double hx = 1.0 / (n - 1), hy = 1.0 / (m - 1);
    double worst = 0.0;
    for (uint32_t j = 0; j + 1 < m; ++j) {
        for (uint32_t i = 0; i + 1 < n; ++i) {
            const size_t k = size_t(j) * (n - 1) + i;
            const double taylor = hx * hx / 8.0 * kHalfPi * kHalfPi * c.maxDerivative[k] +
                                  hy * hy / 8.0 * c.maxGyy[k];
            const double oscillation = c.node(i + 1, j) - c.node(i, j + 1);
            // The stored nodes are floats: each within 2^-24 of its value, and bilinear weights
            // sum to 1.
            const double rounding = 0x1p-24 * c.node(i + 1, j);
            const double cell = std::min(taylor, oscillation) + rounding;
            if (cell > worst && worstCell) {
                worstCell[0] = i;
                worstCell[1] = j;
            }
            worst = std::max(worst, cell);
        }
    }
    return worst;
}

Rgb pointLightInScatter(const MediumDesc& medium, const Float3& intensity, const PointRay& ray,
                        double t, const PointLightLut* luts) {
    const Rgb sigmaT = extinction(medium);
    const double h = ray.closestDistance;
    const double beta0 = halfAngle(ray, 0.0), beta1 = halfAngle(ray, t);
    const double sigma[3] = {sigmaT.r, sigmaT.g, sigmaT.b};
    const double light[3] = {intensity.x, intensity.y, intensity.z};
    double out[3] = {0.0, 0.0, 0.0};
    for (int c = 0; c < 3; ++c) {
        const double tau = sigma[c] * h;
        const double scale = light[c] * std::exp(-sigma[c] * ray.footDistance) / h;
        for (uint32_t k = 0; k < std::min(medium.phaseTermCount, kMaxPhaseTerms); ++k) {
            const PhaseTerm& term = medium.phaseTerms[k];
            const double density[3] = {term.density.x, term.density.y, term.density.z};
            if (density[c] == 0.0) continue;
            double difference;
            if (luts) {
                difference = samplePointLightLut(luts[k], beta1, tau) -
                             samplePointLightLut(luts[k], beta0, tau);
            } else {
                const auto f = [&](double b) {
                    return pointLutIntegrand(term.function, term.eccentricity, b, tau);
                };
                difference = integrate(f, beta0, beta1, 1e-13 * estimate(f, beta0, beta1) + 1e-300, 64);
            }
            out[c] += scale * density[c] * difference;
        }
    }
    return {out[0], out[1], out[2]};
}

} // namespace tyndall::lights
