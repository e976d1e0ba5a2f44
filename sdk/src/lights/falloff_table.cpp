#include "lights/falloff_table.h"

#include <algorithm>
#include <cmath>

namespace tyndall::lights {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;

// x = a0 + a1 C + a2 S; S(x) = 3x² − 2x³ expanded, then S² = 1 − C², C S² = C − C³,
// S³ = S − C² S. `abs`: every term in absolute value (the majorant).
void expand(double a0, double a1, double a2, bool abs, double* c) {
    const double terms[kLutMoments][4] = {
        {3 * a0 * a0, 3 * a2 * a2, -2 * a0 * a0 * a0, -6 * a0 * a2 * a2},  // 1
        {6 * a0 * a1, -6 * a0 * a0 * a1, -6 * a1 * a2 * a2, 0.0},          // C
        {6 * a0 * a2, -6 * a0 * a0 * a2, -2 * a2 * a2 * a2, 0.0},          // S
        {3 * a1 * a1, -3 * a2 * a2, -6 * a0 * a1 * a1, 6 * a0 * a2 * a2},  // C²
        {6 * a1 * a2, -12 * a0 * a1 * a2, 0.0, 0.0},                       // C S
        {-2 * a1 * a1 * a1, 6 * a1 * a2 * a2, 0.0, 0.0},                   // C³
        {-6 * a1 * a1 * a2, 2 * a2 * a2 * a2, 0.0, 0.0}};                  // C² S
    for (uint32_t k = 0; k < kLutMoments; ++k) {
        c[k] = 0.0;
        for (double term : terms[k]) c[k] += abs ? std::abs(term) : term;
    }
}

} // namespace

void fixedFalloffCoefficients(double cosOuter, double p, double q, double* c) {
    const double m = 1.0 / (1.0 - cosOuter);
    expand(-cosOuter * m, p * m, q * m, false, c);
}

double fixedFalloffCoefficientMajorant(double cosOuter) {
    const double m = 1.0 / (1.0 - cosOuter);
    double c[kLutMoments];
    expand(cosOuter * m, m, m, true, c);
    double sum = 0.0;
    for (double v : c) sum += v;
    return sum;
}

double fixedFalloffLutErrorBound(const PointLutCells& cells, double cosOuter) {
    const uint32_t n = cells.directions, m = cells.distances;
    const double hx = 1.0 / (n - 1), hy = 1.0 / (m - 1);
    const double slope = 1.0 / (1.0 - cosOuter); // max |dx/dφ|
    const double delta = 2.0 * slope * kHalfPi * hx;
    const double sMax = std::max(1.0, 3.0 * delta * delta + 2.0 * delta * delta * delta);
    const double dMax = 2.0 * slope * std::max(1.5, 6.0 * delta * (1.0 + delta));
    double worst = 0.0, gMax = 0.0;
    for (double v : cells.nodes) gMax = std::max(gMax, v);
    for (uint32_t j = 0; j + 1 < m; ++j)
        for (uint32_t i = 0; i + 1 < n; ++i) {
            const size_t k = size_t(j) * (n - 1) + i;
            const double xx = hx * hx / 8.0 * kHalfPi * kHalfPi;
            const double taylor =
                sMax * (xx * cells.maxDerivative[k] + hy * hy / 8.0 * cells.maxAbsGyy[k]) +
                dMax * xx * cells.maxIntegrand[k];
            const double variation = sMax * ((cells.node(i + 1, j) - cells.node(i, j)) +
                                             (cells.node(i + 1, j) - cells.node(i + 1, j + 1)));
            worst = std::max(worst, std::min(taylor, variation));
        }
    return worst + 16.0 * 0x1p-24 * fixedFalloffCoefficientMajorant(cosOuter) * gMax;
}

Rgb fixedFalloffInScatter(const MediumDesc& medium, const LightDesc& light, const Float3& eye,
                          const Float3& direction, double a, double t, const PointLightLut* luts) {
    const Float3& c = light.local.position;
    const PointRay ray = pointRay(eye, direction, c);
    const double b = ray.footDistance, h = ray.closestDistance;
    // ŵ: from the foot point x + b v to the light.
    const double w[3] = {(double(c.x) - eye.x - b * direction.x) / h,
                         (double(c.y) - eye.y - b * direction.y) / h,
                         (double(c.z) - eye.z - b * direction.z) / h};
    const Float3& axis = light.spot.direction;
    const double p = -(axis.x * w[0] + axis.y * w[1] + axis.z * w[2]);
    const double q = double(axis.x) * direction.x + double(axis.y) * direction.y +
                     double(axis.z) * direction.z;
    double coefficients[kLutMoments];
    fixedFalloffCoefficients(light.spot.cosOuter, p, q, coefficients);

    const Rgb sigmaT = extinction(medium);
    const double beta0 = halfAngle(ray, a), beta1 = halfAngle(ray, t);
    const double sigma[3] = {sigmaT.r, sigmaT.g, sigmaT.b};
    const double intensity[3] = {light.intensity.x, light.intensity.y, light.intensity.z};
    double out[3] = {0.0, 0.0, 0.0};
    for (int ch = 0; ch < 3; ++ch) {
        const double tau = sigma[ch] * h;
        const double scale = intensity[ch] * std::exp(-sigma[ch] * b) / h;
        for (uint32_t i = 0; i < std::min(medium.phaseTermCount, kMaxPhaseTerms); ++i) {
            const Float3& d = medium.phaseTerms[i].density;
            const double density = ch == 0 ? d.x : ch == 1 ? d.y : d.z;
            if (density == 0.0) continue;
            double difference = 0.0;
            for (uint32_t k = 0; k < kLutMoments; ++k) {
                const PointLightLut& lut = luts[i * kLutMoments + k];
                difference += coefficients[k] * (samplePointLightLut(lut, beta1, tau) -
                                                 samplePointLightLut(lut, beta0, tau));
            }
            out[ch] += scale * density * difference;
        }
    }
    return {out[0], out[1], out[2]};
}

} // namespace tyndall::lights
