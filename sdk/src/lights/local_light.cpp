#include "lights/local_light.h"

#include <algorithm>
#include <cmath>

#include "lights/point_light.h"

namespace tyndall::lights {
namespace {

constexpr double kPi = 3.14159265358979323846;

double attenuationTimesR2(const LocalLight& local, double r) {
    const double a0 = local.attenuationFactors[0], a1 = local.attenuationFactors[1],
                 a2 = local.attenuationFactors[2];
    const double poly = a0 + (a1 + a2 * r) * r;
    switch (local.attenuation) {
    case AttenuationMode::None: return 1.0;
    case AttenuationMode::InvPolynomial: return poly > 0.0 ? r * r / poly : 0.0;
    case AttenuationMode::Polynomial: return std::max(0.0, poly);
    }
    return 0.0;
}

// For points of the cone-clipped interval: its ends lie on the cone, where rounding may put x a
// little below 0; the interval already is the cone, so x is clamped, not tested (a 0 there would
// drop a Simpson end weight of a falloff that is 1 at the edge).
double spotFalloff(const SpotLight& spot, double cosAlpha) {
    const double x = (cosAlpha - spot.cosOuter) / (1.0 - spot.cosOuter);
    const double c = std::clamp(x, 0.0, 1.0);
    switch (spot.falloff) {
    case SpotFalloffMode::None: return 1.0;
    case SpotFalloffMode::Fixed: return c * c * (3.0 - 2.0 * c);
    case SpotFalloffMode::Variable: return std::pow(c, double(spot.falloffPower));
    }
    return 0.0;
}

} // namespace

RayInterval clipToSphere(const Float3& eye, const Float3& direction, const Float3& center,
                         double radius, double tMin, double tMax) {
    const PointRay ray = pointRay(eye, direction, center);
    const double half2 = radius * radius - ray.closestDistance * ray.closestDistance;
    if (!(half2 > 0.0)) return {tMin, tMin};
    const double half = std::sqrt(half2);
    return {std::max(tMin, ray.footDistance - half), std::min(tMax, ray.footDistance + half)};
}

RayInterval litInterval(const LightDesc& light, const Float3& eye, const Float3& direction,
                        double distance) {
    RayInterval range =
        clipToSphere(eye, direction, light.local.position, light.local.zFar, 0.0, distance);
    if (light.type == LightType::Spot && !range.empty())
        range = clipToCone(eye, direction, light.local.position, light.spot.direction,
                           light.spot.cosOuter, range.begin, range.end);
    return range;
}

Rgb localLightInScatter(const MediumDesc& medium, const LightDesc& light, const Float3& eye,
                        const Float3& direction, double distance, uint32_t panels) {
    const RayInterval lit = litInterval(light, eye, direction, distance);
    if (lit.empty()) return {};
    const PointRay ray = pointRay(eye, direction, light.local.position);
    const double h = ray.closestDistance;
    const double beta0 = halfAngle(ray, lit.begin), beta1 = halfAngle(ray, lit.end);
    const Rgb sigmaT = extinction(medium);
    const Float3 c = light.local.position, a = light.spot.direction;
    const uint32_t n = std::max<uint32_t>(2, panels + (panels & 1u));
    const double step = (beta1 - beta0) / n;
    Rgb sum;
    for (uint32_t k = 0; k <= n; ++k) {
        const double beta = beta0 + step * k;
        const double w = (k == 0 || k == n) ? 1.0 : (k & 1u) ? 4.0 : 2.0;
        // t = b + h tan φ with φ = 2β − π/2; r = h / sin 2β = h / cos φ.
        const double phi = 2.0 * beta - 0.5 * kPi;
        const double t = ray.footDistance + h * std::tan(phi);
        const double r = h / std::cos(phi);
        double s = attenuationTimesR2(light.local, r);
        if (light.type == LightType::Spot) {
            const double p[3] = {eye.x + t * direction.x - double(c.x),
                                 eye.y + t * direction.y - double(c.y),
                                 eye.z + t * direction.z - double(c.z)};
            s *= spotFalloff(light.spot, (p[0] * a.x + p[1] * a.y + p[2] * a.z) / r);
        }
        if (s == 0.0) continue;
        const Rgb phase = scatteringPhase(medium, std::cos(2.0 * beta));
        const double f = w * 2.0 / h * s;
        sum.r += f * light.intensity.x * phase.r * std::exp(-sigmaT.r * (t + r));
        sum.g += f * light.intensity.y * phase.g * std::exp(-sigmaT.g * (t + r));
        sum.b += f * light.intensity.z * phase.b * std::exp(-sigmaT.b * (t + r));
    }
    const double scale = step / 3.0;
    return {sum.r * scale, sum.g * scale, sum.b * scale};
}

} // namespace tyndall::lights
