#include "light_masks.h"

#include <algorithm>
#include <cmath>

namespace tyndall::truth::internal {
namespace {

bool insideCone(const PreparedLight& light, const glm::dvec3& point) {
    const glm::dvec3 d = point - light.position;
    return glm::dot(d, light.spotAxis) >= light.cosOuter * std::sqrt(glm::dot(d, d));
}

// The cone's parts of [lo, hi]: boundaries are the roots of the squared cone equation and of the
// axial coordinate (which separates the two nappes); each piece between them is classified at
// its centre by the exact test.
void coneIntervals(const PreparedLight& light, const RayD& ray, double lo, double hi,
                   std::vector<Interval>* out) {
    // In the parameter u = t − foot, measured from the ray's closest approach to the light, the
    // linear coefficient is small and the discriminant does not cancel for rays starting far from
    // the cone (t alone loses ~|t|/chord of the roots' precision).
    const double foot = glm::dot(light.position - ray.origin, ray.direction);
    const glm::dvec3 w = ray.at(foot) - light.position;
    const double c2 = light.cosOuter * light.cosOuter;
    const double da = glm::dot(ray.direction, light.spotAxis), wa = glm::dot(w, light.spotAxis);
    const double A = da * da - c2;
    const double B = 2.0 * (wa * da - c2 * glm::dot(w, ray.direction));
    const double C = wa * wa - c2 * glm::dot(w, w);
    double edges[6];
    int count = 0;
    edges[count++] = lo;
    auto add = [&](double u) {
        const double t = foot + u;
        if (std::isfinite(t) && t > lo && t < hi) edges[count++] = t;
    };
    const double scale = std::max({std::abs(A), std::abs(B), std::abs(C)});
    if (scale > 0.0) {
        if (std::abs(A) <= 1e-14 * scale) {
            if (B != 0.0) add(-C / B);
        } else {
            const double disc = B * B - 4.0 * A * C;
            if (disc >= 0.0) {
                const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
                add(q / A);
                if (q != 0.0) add(C / q);
            }
        }
    }
    if (da != 0.0) add(-wa / da);
    edges[count++] = hi;
    sortSmall(edges, size_t(count));
    for (int i = 0; i + 1 < count; ++i) {
        const double a = edges[i], b = edges[i + 1];
        if (b > a && insideCone(light, ray.at(0.5 * (a + b)))) appendInterval(out, a, b);
    }
}

} // namespace

bool withinRange(const PreparedLight& light, const glm::dvec3& point) {
    if (!light.isLocal()) return true;
    const glm::dvec3 d = point - light.position;
    return glm::dot(d, d) <= light.zFar * light.zFar;
}

void emissionMask(const PreparedLight& light, const RayD& ray, std::vector<Interval>* mask) {
    mask->clear();
    if (!(ray.length > 0.0)) return;
    if (!light.isLocal()) {
        mask->push_back({0.0, ray.length});
        return;
    }
    // Range: the chord of the zFar sphere, from the point of closest approach (stable for rays
    // passing far from the light as well as near it).
    const glm::dvec3 toLight = light.position - ray.origin;
    const double foot = glm::dot(toLight, ray.direction);
    const glm::dvec3 offset = toLight - foot * ray.direction;
    const double h2 = glm::dot(offset, offset), r2 = light.zFar * light.zFar;
    if (h2 > r2) return;
    const double halfChord = std::sqrt(r2 - h2);
    const double lo = std::max(0.0, foot - halfChord), hi = std::min(ray.length, foot + halfChord);
    if (!(hi > lo)) return;
    if (light.type == LightType::Spot)
        coneIntervals(light, ray, lo, hi, mask);
    else
        mask->push_back({lo, hi});
}

} // namespace tyndall::truth::internal
