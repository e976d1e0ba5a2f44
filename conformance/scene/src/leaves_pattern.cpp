#include "leaves_pattern.h"

#include <algorithm>
#include <cmath>

namespace tyndall::scene {
namespace {

// A well-mixing 32-bit integer hash (Chris Wellons' "lowbias32"): fixed arithmetic, so the
// pattern is the same on every platform and compiler.
uint32_t mix(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

double unitInterval(uint32_t bits) {
    return double(bits >> 8) * (1.0 / 16777216.0);
} // [0, 1)

// Area inside the unit cell of a disc of radius r in [1/2, √2/2] centred in it: the disc less the
// four circular segments beyond the cell's sides (each side at distance 1/2 from the centre).
double clippedDiscArea(double r) {
    const double pi = 3.14159265358979323846;
    const double segment = r * r * std::acos(0.5 / r) - 0.5 * std::sqrt(r * r - 0.25);
    return pi * r * r - 4.0 * segment;
}

} // namespace

double leafRadius(double coverage) {
    const double pi = 3.14159265358979323846;
    if (coverage <= pi / 4.0) return std::sqrt(coverage / pi);
    // clippedDiscArea rises monotonically from π/4 at r = 1/2 to 1 at r = √2/2; bisection to
    // double precision takes at most 64 halvings.
    double low = 0.5, high = std::sqrt(0.5);
    for (int i = 0; i < 64 && high - low > 1e-15; ++i) {
        const double mid = 0.5 * (low + high);
        (clippedDiscArea(mid) < coverage ? low : high) = mid;
    }
    return high;
}

bool leavesOpaque(const AlphaQuad& quad, double a, double b) {
    // Full coverage reaches the cell corners exactly, where r² = 1/2 would be decided by rounding.
    if (quad.coverage >= 1.0f) return true;
    // The radius depends only on the coverage; remembering the last one keeps the bisection out
    // of the per-ray cost. thread_local: the baker calls this from several threads.
    thread_local double cachedCoverage = -1.0, cachedRadius = 0.0;
    if (double(quad.coverage) != cachedCoverage) {
        cachedCoverage = quad.coverage;
        cachedRadius = leafRadius(quad.coverage);
    }
    const double r = cachedRadius;
    const double cells = double(quad.cells);
    const double u = a * cells, v = b * cells;
    const double last = cells - 1.0;
    const double i = std::clamp(std::floor(u), 0.0, last), j = std::clamp(std::floor(v), 0.0, last);
    const uint32_t h0 = mix(mix(mix(quad.seed) ^ uint32_t(i)) ^ uint32_t(j));
    const uint32_t h1 = mix(h0 ^ 0x9e3779b9u);
    const double jitter = std::max(0.0, 0.5 - r); // keeps a disc of r <= 1/2 inside its cell
    const double cx = 0.5 + jitter * (2.0 * unitInterval(h0) - 1.0);
    const double cy = 0.5 + jitter * (2.0 * unitInterval(h1) - 1.0);
    const double dx = (u - i) - cx, dy = (v - j) - cy;
    return dx * dx + dy * dy <= r * r;
}

bool alphaQuadOpaque(const AlphaQuad& quad, float a, float b) {
    return leavesOpaque(quad, a, b);
}

} // namespace tyndall::scene
