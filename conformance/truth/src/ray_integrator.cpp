#include "ray_integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "light_masks.h"
#include "tyndall/medium_model.h"
#include "visibility.h"

namespace tyndall::truth::internal {
namespace {

bool fail(std::string* error, const std::string& text) {
    if (error) *error = text;
    return false;
}

// Directional: θ and E are constant along the ray, only the extinction varies.
struct DirectionalIntegrand {
    double coefficient[3]; // σs·p(θ)·E per channel
    const double* sigmaT;
    void operator()(double t, double out[3]) const {
        for (int c = 0; c < 3; ++c)
            out[c] = coefficient[c] * std::exp(-sigmaT[c] * t);
    }
};

struct LocalIntegrand {
    const PreparedLight* light;
    const MediumConstants* constants;
    const RayD* ray;

    double attenuation(double r) const {
        const double* a = light->attenuationFactors;
        switch (light->attenuation) {
        case AttenuationMode::None:
            return 1.0 / (r * r);
        case AttenuationMode::InvPolynomial: {
            const double denominator = a[0] + a[1] * r + a[2] * r * r;
            return denominator > 0.0 ? 1.0 / denominator : 0.0;
        }
        case AttenuationMode::Polynomial:
            return std::max(0.0, a[0] + a[1] * r + a[2] * r * r) / (r * r);
        }
        return 0.0;
    }

    double spotFactor(double cosAxis) const {
        if (light->type != LightType::Spot) return 1.0;
        const double x = (cosAxis - light->cosOuter) / (1.0 - light->cosOuter);
        if (x < 0.0) return 0.0;
        const double xc = std::min(x, 1.0);
        switch (light->falloff) {
        case SpotFalloffMode::None:
            return 1.0;
        case SpotFalloffMode::Fixed:
            return xc * xc * (3.0 - 2.0 * xc);
        case SpotFalloffMode::Variable:
            return std::pow(xc, light->falloffPower);
        }
        return 1.0;
    }

    void operator()(double t, double out[3]) const {
        const glm::dvec3 d = ray->at(t) - light->position;
        const double r = std::sqrt(glm::dot(d, d));
        if (!(r > 0.0)) {
            out[0] = out[1] = out[2] = 0.0;
            return;
        }
        const glm::dvec3 propagation = d / r;
        const Rgb phase =
            scatteringPhase(*constants->medium, -glm::dot(propagation, ray->direction));
        const double e = attenuation(r) * spotFactor(glm::dot(propagation, light->spotAxis));
        const double sp[3] = {phase.r, phase.g, phase.b};
        for (int c = 0; c < 3; ++c)
            out[c] = sp[c] * light->intensity[c] * e * std::exp(-constants->sigmaT[c] * (t + r));
    }
};

// How far an interval end found by a root or a bisection may be off through rounding alone: a
// few ulps of the largest coordinate involved, metres.
double endpointUncertainty(const RayD& ray, const glm::dvec3& light) {
    constexpr double eps = std::numeric_limits<double>::epsilon();
    const double extent = std::sqrt(glm::dot(ray.origin, ray.origin)) + ray.length +
                          std::sqrt(glm::dot(light, light));
    return 8.0 * eps * extent;
}

// Interval ends inside the ray are discontinuities (shadow, cone, range edges): their rounding
// moves the integral by the integrand there times the uncertainty, which the quadrature's own
// estimate does not see.
template <class F>
void addEndpointError(const F& f, const RayD& ray, const Interval& i, double delta,
                      double error[3]) {
    // The integrand is taken just inside the interval: exactly at the end a cone or range test
    // may round to outside and return the value across the edge.
    const double inset = 1e-7 * (i.end - i.begin);
    for (const double t : {i.begin, i.end}) {
        if (t <= 0.0 || t >= ray.length) continue;
        double v[3];
        f(t == i.begin ? t + inset : t - inset, v);
        for (int c = 0; c < 3; ++c)
            error[c] += std::abs(v[c]) * delta;
    }
}

} // namespace

MediumConstants mediumConstants(const MediumDesc& medium, const Options& options) {
    MediumConstants m;
    m.medium = &medium;
    const Rgb s = extinction(medium);
    m.sigmaT[0] = s.r;
    m.sigmaT[1] = s.g;
    m.sigmaT[2] = s.b;
    m.quadrature.relativeTolerance = options.relativeTolerance;
    m.quadrature.absoluteTolerance = options.absoluteTolerance;
    m.quadrature.maxSubdivisions = options.maxSubdivisions;
    m.analyticSamples = options.analyticSamples;
    return m;
}

bool validateOptions(const Options& options, std::string* error) {
    if (!(options.relativeTolerance >= 0.0) || !(options.absoluteTolerance >= 0.0) ||
        !std::isfinite(options.relativeTolerance) || !std::isfinite(options.absoluteTolerance) ||
        (options.relativeTolerance == 0.0 && options.absoluteTolerance == 0.0))
        return fail(error,
                    "Options::relativeTolerance, absoluteTolerance: finite, >= 0, not both 0");
    if (options.maxSubdivisions < 1 || options.maxSubdivisions > 1024)
        return fail(error, "Options::maxSubdivisions: outside [1, 1024]");
    if (options.analyticSamples < 2 || options.analyticSamples > 65536)
        return fail(error, "Options::analyticSamples: outside [2, 65536]");
    return true;
}

void contributingIntervals(const PreparedLight& light, const MediumConstants& constants,
                           const RayD& ray, Scratch* scratch, std::vector<Interval>* out) {
    out->clear();
    emissionMask(light, ray, &scratch->mask);
    switch (light.visibility) {
    case Visibility::None:
        *out = scratch->mask;
        return;
    case Visibility::ShadowMap:
        for (const Interval& m : scratch->mask)
            shadowMapLitIntervals(light, ray, m.begin, m.end, scratch, out);
        return;
    case Visibility::Analytic: {
        const double length = ray.length;
        double step = length / constants.analyticSamples;
        if (light.analyticFeature > 0.0) step = std::min(step, 0.25 * light.analyticFeature);
        step = std::max(step, length / 65536.0);
        for (const Interval& m : scratch->mask)
            analyticLitIntervals(light, ray, m.begin, m.end, step, 1e-9 * length, out);
        return;
    }
    }
}

bool passesThroughLight(const PreparedLight& light, const RayD& ray, double* distance) {
    if (!light.isLocal() || !(ray.length > 0.0)) return false;
    if (light.intensity[0] == 0.0 && light.intensity[1] == 0.0 && light.intensity[2] == 0.0)
        return false;
    const glm::dvec3 toLight = light.position - ray.origin;
    const double foot = std::clamp(glm::dot(toLight, ray.direction), 0.0, ray.length);
    const glm::dvec3 offset = ray.at(foot) - light.position;
    const double h = std::sqrt(glm::dot(offset, offset));
    if (distance) *distance = h;
    // The ray and the light come from single-precision inputs (the viewer's matrices, the light's
    // position): rounding those moves the ray by about 2⁻²⁴ of the coordinates' magnitude, so a
    // closest approach within 8 such ulps is "through the light" for any backend, and L ∝ 1/h
    // there would be set by that rounding.
    constexpr double kFloatUnitRoundoff = 0x1p-24;
    const double extent = std::sqrt(glm::dot(ray.origin, ray.origin)) + ray.length +
                          std::sqrt(glm::dot(light.position, light.position));
    if (!(h <= 8.0 * kFloatUnitRoundoff * extent)) return false;
    if (light.type != LightType::Spot) return true;
    // Through a spot's apex: the integral diverges on the side of the apex inside the cone.
    const double along = glm::dot(ray.direction, light.spotAxis);
    const bool ahead = foot < ray.length && along >= light.cosOuter;
    const bool behind = foot > 0.0 && -along >= light.cosOuter;
    return ahead || behind;
}

void integrateLight(const PreparedLight& light, const MediumConstants& constants, const RayD& ray,
                    Scratch* scratch, double value[3], double error[3]) {
    if (!(ray.length > 0.0)) return;
    if (light.intensity[0] == 0.0 && light.intensity[1] == 0.0 && light.intensity[2] == 0.0) return;
    contributingIntervals(light, constants, ray, scratch, &scratch->lit);
    if (scratch->lit.empty()) return;
    const QuadratureSettings& q = constants.quadrature;
    if (!light.isLocal()) {
        const Rgb phase =
            scatteringPhase(*constants.medium, -glm::dot(light.direction, ray.direction));
        DirectionalIntegrand f{{phase.r * light.intensity[0], phase.g * light.intensity[1],
                                phase.b * light.intensity[2]},
                               constants.sigmaT};
        if (f.coefficient[0] == 0.0 && f.coefficient[1] == 0.0 && f.coefficient[2] == 0.0) return;
        const double delta = endpointUncertainty(ray, glm::dvec3(0.0));
        for (const Interval& i : scratch->lit) {
            integrateAdaptive(f, i.begin, i.end, q, &scratch->quadrature, value, error);
            addEndpointError(f, ray, i, delta, error);
        }
        return;
    }
    // The integrand peaks where the ray passes closest to the light; splitting there gives each
    // piece a monotonic 1/r² profile, which the quadrature refines toward one end only.
    const double foot = glm::dot(light.position - ray.origin, ray.direction);
    LocalIntegrand f{&light, &constants, &ray};
    const double delta = endpointUncertainty(ray, light.position);
    for (const Interval& i : scratch->lit) {
        addEndpointError(f, ray, i, delta, error);
        if (foot > i.begin && foot < i.end) {
            integrateAdaptive(f, i.begin, foot, q, &scratch->quadrature, value, error);
            integrateAdaptive(f, foot, i.end, q, &scratch->quadrature, value, error);
        } else {
            integrateAdaptive(f, i.begin, i.end, q, &scratch->quadrature, value, error);
        }
    }
}

} // namespace tyndall::truth::internal
