#include <catch2/catch.hpp>

#include "adaptive_simpson.h"

#include <algorithm>
#include <cmath>

#include "lights/local_light.h"
#include "lights/point_light.h"

using namespace tyndall;
using namespace tyndall::lights;

namespace {

// Adaptive Simpson in t (independent of the β form under test): |S2 − S| <= 15 ε per piece, with
// ε = 1e-13 of the peak integrand times the length, far below the 1e-7 asserted.
using tyndall::testing::integrateT;

// conformance/truth/include/tyndall/truth/integrator.h's E = intensity · A(r) · S(cos α), in t.
double directInScatter(const MediumDesc& medium, const LightDesc& light, const Float3& eye,
                       const Float3& dir, double distance, int channel) {
    const Rgb sigmaT = extinction(medium);
    const double st = channel == 0 ? sigmaT.r : channel == 1 ? sigmaT.g : sigmaT.b;
    const double in = channel == 0 ? light.intensity.x : channel == 1 ? light.intensity.y
                                                                      : light.intensity.z;
    const LocalLight& l = light.local;
    const auto f = [&](double t) {
        const double p[3] = {eye.x + t * dir.x - double(l.position.x),
                             eye.y + t * dir.y - double(l.position.y),
                             eye.z + t * dir.z - double(l.position.z)};
        const double r2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2], r = std::sqrt(r2);
        if (r > l.zFar) return 0.0;
        const double a0 = l.attenuationFactors[0], a1 = l.attenuationFactors[1],
                     a2 = l.attenuationFactors[2];
        double e = 1.0 / r2;
        if (l.attenuation == AttenuationMode::InvPolynomial) {
            const double d = a0 + a1 * r + a2 * r2;
            e = d > 0.0 ? 1.0 / d : 0.0;
        } else if (l.attenuation == AttenuationMode::Polynomial) {
            e = std::max(0.0, a0 + a1 * r + a2 * r2) / r2;
        }
        if (light.type == LightType::Spot) {
            const Float3 a = light.spot.direction;
            const double cosA = (p[0] * a.x + p[1] * a.y + p[2] * a.z) / r;
            const double x = (cosA - light.spot.cosOuter) / (1.0 - light.spot.cosOuter);
            if (x < 0.0) return 0.0;
            if (light.spot.falloff == SpotFalloffMode::Fixed) e *= x * x * (3.0 - 2.0 * x);
            if (light.spot.falloff == SpotFalloffMode::Variable)
                e *= std::pow(x, double(light.spot.falloffPower));
        }
        const double cosTheta = -(p[0] * dir.x + p[1] * dir.y + p[2] * dir.z) / r;
        const Rgb sp = scatteringPhase(medium, cosTheta);
        const double s = channel == 0 ? sp.r : channel == 1 ? sp.g : sp.b;
        return s * in * e * std::exp(-st * (t + r));
    };
    const RayInterval lit = litInterval(light, eye, dir, distance);
    if (lit.empty()) return 0.0;
    const double foot = std::clamp(pointRay(eye, dir, l.position).footDistance, lit.begin, lit.end);
    const double eps = 1e-13 * std::max({f(lit.begin), f(foot), f(lit.end)}) * (lit.end - lit.begin);
    return integrateT(f, lit.begin, foot, eps) + integrateT(f, foot, lit.end, eps);
}

} // namespace

TEST_CASE("local lights: the β quadrature equals the model in t for every attenuation and falloff") {
    MediumDesc medium;
    medium.absorption = {0.02f, 0.03f, 0.05f};
    medium.phaseTermCount = 2;
    medium.phaseTerms[0] = {PhaseFunction::HenyeyGreenstein, {0.05f, 0.08f, 0.12f}, 0.4f};
    medium.phaseTerms[1] = {PhaseFunction::Rayleigh, {0.01f, 0.02f, 0.04f}, 0.0f};
    const Float3 eye = {0.0f, 0.0f, 0.0f}, dir = {0.0f, 0.0f, 1.0f};
    LightDesc light;
    light.intensity = {10.0f, 20.0f, 30.0f};
    light.local.position = {0.4f, 1.5f, 6.0f};
    light.local.zFar = 8.0f;
    light.spot.direction = {0.0f, -0.9701425f, 0.2425356f}; // down and away from the eye, unit
    light.spot.cosOuter = 0.8f;
    const AttenuationMode attenuations[] = {AttenuationMode::None, AttenuationMode::InvPolynomial,
                                            AttenuationMode::Polynomial};
    const SpotFalloffMode falloffs[] = {SpotFalloffMode::None, SpotFalloffMode::Fixed,
                                        SpotFalloffMode::Variable};
    for (const LightType type : {LightType::Omni, LightType::Spot})
        for (const AttenuationMode attenuation : attenuations)
            for (const SpotFalloffMode falloff : falloffs) {
                if (type == LightType::Omni && falloff != SpotFalloffMode::None) continue;
                light.type = type;
                light.local.attenuation = attenuation;
                light.local.attenuationFactors[0] = 1.0f;
                light.local.attenuationFactors[1] = 0.5f;
                light.local.attenuationFactors[2] = attenuation == AttenuationMode::Polynomial
                                                        ? -0.01f
                                                        : 0.25f;
                light.spot.falloff = falloff;
                light.spot.falloffPower = 3.0f;
                // 4096 panels: Simpson's h⁴ term for this integrand, bounded with bounded
                // derivatives in β (x³ and smoothstep are C¹ or smoother inside the cone), is far
                // below the 1e-7 asserted.
                const Rgb beta = localLightInScatter(medium, light, eye, dir, 20.0, 4096);
                const double b[3] = {beta.r, beta.g, beta.b};
                for (int c = 0; c < 3; ++c) {
                    const double d = directInScatter(medium, light, eye, dir, 20.0, c);
                    CHECK(d > 0.0);
                    INFO("type " << int(type) << " att " << int(attenuation) << " fall " << int(falloff) << " ch " << c << " beta " << b[c] << " direct " << d);
                    CHECK(std::abs(b[c] - d) <= 1e-7 * d);
                }
            }
}

TEST_CASE("local lights: with no attenuation and no falloff the quadrature meets the point light") {
    MediumDesc medium;
    medium.absorption = {0.02f, 0.03f, 0.05f};
    medium.phaseTermCount = 1;
    medium.phaseTerms[0] = {PhaseFunction::Isotropic, {0.05f, 0.08f, 0.12f}, 0.0f};
    LightDesc light;
    light.type = LightType::Omni;
    light.intensity = {1.0f, 2.0f, 3.0f};
    light.local.position = {0.3f, 0.0f, 4.0f};
    light.local.zFar = 1000.0f;
    const Float3 eye = {0.0f, 0.0f, 0.0f}, dir = {0.0f, 0.0f, 1.0f};
    const Rgb beta = localLightInScatter(medium, light, eye, dir, 10.0, 4096);
    const Rgb exact =
        pointLightInScatter(medium, light.intensity, pointRay(eye, dir, light.local.position), 10.0);
    CHECK(std::abs(beta.r - exact.r) <= 1e-9 * exact.r);
    CHECK(std::abs(beta.g - exact.g) <= 1e-9 * exact.g);
    CHECK(std::abs(beta.b - exact.b) <= 1e-9 * exact.b);
}

TEST_CASE("local lights: the range clips the ray to the light's sphere") {
    const RayInterval r = clipToSphere({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {3.0f, 0.0f, 5.0f},
                                       5.0, 0.0, 100.0);
    CHECK(std::abs(r.begin - 1.0) < 1e-12);
    CHECK(std::abs(r.end - 9.0) < 1e-12);
    CHECK(clipToSphere({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {6.0f, 0.0f, 5.0f}, 5.0, 0.0, 100.0)
              .empty());
}
