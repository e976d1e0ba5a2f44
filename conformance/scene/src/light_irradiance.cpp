#include "light_irradiance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vector_math.h"

namespace tyndall::scene {
namespace {

double distanceAttenuation(const LocalLight& local, double d) {
    const double a0 = local.attenuationFactors[0], a1 = local.attenuationFactors[1],
                 a2 = local.attenuationFactors[2];
    switch (local.attenuation) {
    case AttenuationMode::None:
        return 1.0 / (d * d);
    case AttenuationMode::InvPolynomial:
        return 1.0 / (a0 + a1 * d + a2 * d * d);
    case AttenuationMode::Polynomial:
        return std::max(0.0, a0 + a1 * d + a2 * d * d) / (d * d);
    }
    return 0.0;
}

double spotFactor(const SpotLight& spot, double cosTheta) {
    const double cosOuter = spot.cosOuter;
    if (cosTheta < cosOuter) return 0.0;
    const double x = std::min(1.0, (cosTheta - cosOuter) / (1.0 - cosOuter));
    switch (spot.falloff) {
    case SpotFalloffMode::None:
        return 1.0;
    // The SDK does not pin the Fixed curve down yet; smoothstep is a stand-in with the documented
    // shape (1 on the axis, 0 at the edge, smooth). Only the scene colour depends on it.
    case SpotFalloffMode::Fixed:
        return x * x * (3.0 - 2.0 * x);
    case SpotFalloffMode::Variable:
        return std::pow(x, double(spot.falloffPower));
    }
    return 0.0;
}

} // namespace

Incidence incidence(const LightDesc& light, const glm::dvec3& point) {
    Incidence result;
    const glm::dvec3 intensity = toDouble(light.intensity);
    if (light.type == LightType::Directional) {
        result.propagation = glm::normalize(toDouble(light.directional.direction));
        result.irradiance = intensity;
        result.towardLight = -result.propagation;
        result.shadowTMax = std::numeric_limits<double>::infinity();
        return result;
    }
    const glm::dvec3 toPoint = point - toDouble(light.local.position);
    const double d = glm::length(toPoint);
    if (d == 0.0 || d > double(light.local.zFar)) return result; // nothing beyond zFar is lit
    result.propagation = toPoint / d;
    result.towardLight = -toPoint;
    result.shadowTMax = 1.0;
    double factor = distanceAttenuation(light.local, d);
    if (light.type == LightType::Spot)
        factor *= spotFactor(light.spot, glm::dot(glm::normalize(toDouble(light.spot.direction)),
                                                  result.propagation));
    result.irradiance = intensity * factor;
    return result;
}

} // namespace tyndall::scene
