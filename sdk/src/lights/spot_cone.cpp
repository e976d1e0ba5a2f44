#include "lights/spot_cone.h"

#include <algorithm>
#include <cmath>

namespace tyndall::lights {
namespace {

double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

RayInterval intersect(RayInterval a, double lo, double hi) {
    return {std::max(a.begin, lo), std::min(a.end, hi)};
}

} // namespace

RayInterval clipToCone(const Float3& eye, const Float3& direction, const Float3& apex,
                       const Float3& axis, double cosOuter, double tMin, double tMax) {
    const double w[3] = {double(eye.x) - apex.x, double(eye.y) - apex.y, double(eye.z) - apex.z};
    const double v[3] = {direction.x, direction.y, direction.z};
    const double a[3] = {axis.x, axis.y, axis.z};
    const double k2 = cosOuter * cosOuter;
    const double va = dot(v, a), wa = dot(w, a), wv = dot(w, v), ww = dot(w, w);
    const double qa = va * va - k2, qb = 2.0 * (va * wa - k2 * wv), qc = wa * wa - k2 * ww;

    // The half space dot(w + t v, a) >= 0 as an interval of t.
    RayInterval half = {-INFINITY, INFINITY};
    if (va > 0.0) half.begin = -wa / va;
    else if (va < 0.0) half.end = -wa / va;
    else if (wa < 0.0) return {tMin, tMin};

    // The quadratic's solution set, as at most two intervals; the half space keeps one of them.
    RayInterval parts[2] = {{0.0, 0.0}, {0.0, 0.0}};
    const double scale = std::abs(qa) + std::abs(qb) + std::abs(qc);
    if (std::abs(qa) <= 1e-12 * scale) {
        // The ray is parallel to a generator: linear, B t + C >= 0.
        if (qb > 0.0) parts[0] = {-qc / qb, INFINITY};
        else if (qb < 0.0) parts[0] = {-INFINITY, -qc / qb};
        else if (qc >= 0.0) parts[0] = {-INFINITY, INFINITY};
    } else {
        const double disc = qb * qb - 4.0 * qa * qc;
        if (disc < 0.0) {
            // No crossing: all t or none, by the sign of A.
            if (qa > 0.0) parts[0] = {-INFINITY, INFINITY};
        } else {
            // The root pair without cancellation: q = −(B + sign(B)√disc)/2, roots q/A and C/q.
            const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
            double r0 = q / qa, r1 = q != 0.0 ? qc / q : 0.0;
            if (r0 > r1) std::swap(r0, r1);
            if (qa < 0.0) parts[0] = {r0, r1};
            else {
                parts[0] = {-INFINITY, r0};
                parts[1] = {r1, INFINITY};
            }
        }
    }
    RayInterval result = {tMin, tMin};
    for (const RayInterval& part : parts) {
        const RayInterval clipped = intersect(intersect(part, half.begin, half.end), tMin, tMax);
        if (!clipped.empty() && (result.empty() || clipped.end - clipped.begin > result.end - result.begin))
            result = clipped;
    }
    return result;
}

} // namespace tyndall::lights
