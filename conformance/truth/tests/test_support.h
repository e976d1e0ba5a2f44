// Shared helpers of the ground-truth tests: media, lights, rays, and the phase functions written
// out independently of the medium model, so that the closed forms check it too.
#pragma once

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "tyndall/truth/detail/ray.h"
#include "tyndall/truth/integrator.h"

namespace truth_test {

using namespace tyndall;
using truth::detail::Ray;
using truth::detail::RayResult;
using truth::detail::Vec3;

constexpr double kPi = 3.14159265358979323846;
constexpr double kEps = std::numeric_limits<double>::epsilon();

inline double phase(PhaseFunction f, double c, double g) {
    switch (f) {
    case PhaseFunction::Isotropic:
        return 1.0 / (4.0 * kPi);
    case PhaseFunction::Rayleigh:
        return 3.0 / (16.0 * kPi) * (1.0 + c * c);
    case PhaseFunction::HenyeyGreenstein:
        return (1.0 - g * g) / (4.0 * kPi * std::pow(1.0 + g * g - 2.0 * g * c, 1.5));
    case PhaseFunction::MieHazy:
        return (0.5 + 4.5 * std::pow((1.0 + c) / 2.0, 8.0)) / (4.0 * kPi);
    case PhaseFunction::MieMurky:
        return (0.5 + 16.5 * std::pow((1.0 + c) / 2.0, 32.0)) / (4.0 * kPi);
    }
    return 0.0;
}

inline double channel(const Float3& v, int c) {
    return c == 0 ? v.x : c == 1 ? v.y : v.z;
}

// Σ σs,i p_i(cos θ) of channel c.
inline double scatteringPhase(const MediumDesc& m, double cosTheta, int c) {
    double sum = 0.0;
    for (uint32_t i = 0; i < m.phaseTermCount; ++i)
        sum += channel(m.phaseTerms[i].density, c) *
               phase(m.phaseTerms[i].function, cosTheta, m.phaseTerms[i].eccentricity);
    return sum;
}

inline double extinction(const MediumDesc& m, int c) {
    double s = channel(m.absorption, c);
    for (uint32_t i = 0; i < m.phaseTermCount; ++i)
        s += channel(m.phaseTerms[i].density, c);
    return s;
}

// ∫_a^b e^{-σ t} dt, exact for every σ >= 0.
inline double expIntegral(double sigma, double a, double b) {
    if (sigma == 0.0) return b - a;
    return std::exp(-sigma * a) * -std::expm1(-sigma * (b - a)) / sigma;
}

inline MediumDesc isotropicMedium(Float3 scattering, Float3 absorption) {
    MediumDesc m;
    m.absorption = absorption;
    m.phaseTermCount = 1;
    m.phaseTerms[0].function = PhaseFunction::Isotropic;
    m.phaseTerms[0].density = scattering;
    return m;
}

inline truth::LightInput directionalLight(Float3 direction, Float3 irradiance) {
    truth::LightInput in;
    in.light.type = LightType::Directional;
    in.light.directional.direction = direction;
    in.light.intensity = irradiance;
    return in;
}

inline Vec3 normalized(Vec3 v) {
    const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return {v.x / n, v.y / n, v.z / n};
}

inline double dot(Vec3 a, Vec3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

inline Ray makeRay(Vec3 origin, Vec3 direction, double length) {
    Ray r;
    r.origin = origin;
    r.direction = normalized(direction);
    r.length = length;
    return r;
}

// Tight options: the tests compare against the integrator's own bound, so they want it small.
inline truth::Options tightOptions() {
    truth::Options o;
    o.relativeTolerance = 1e-10;
    o.absoluteTolerance = 1e-300;
    o.threads = 1;
    return o;
}

// |got − expected| within the stated error bound plus `ulps` roundings of the value.
inline bool withinBound(double got, double expected, double bound, double ulps = 16.0) {
    return std::abs(got - expected) <= bound + ulps * kEps * std::abs(expected);
}

} // namespace truth_test
