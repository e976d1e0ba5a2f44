// Closed form 2 (ARCHITECTURE.md §4) and its relatives: an isotropic point light seen along a ray
// at perpendicular distance h, foot point at s = 0, ray from s = a to s = b. Without extinction
//   L = σs I/(4π h)·(atan(b/h) − atan(a/h)).
// A medium must scatter to show anything, so extinction is σs itself; with σs = 1e-12 m⁻¹ it
// changes L by at most σs·(t + r), and the checks bracket the closed form by that factor
// (e^{−σs·max(t + r)}·L0 <= L <= L0) instead of ignoring it.
#include <algorithm>
#include <iomanip>
#include <string>

#include "test_support.h"

using namespace truth_test;

namespace {

constexpr float kSigmaS = 1e-12f;

struct PointRay {
    Vec3 light{1.0, 2.0, -3.0};
    Vec3 along{0.6, 0.0, 0.8};  // unit ray direction
    Vec3 across{0.0, 1.0, 0.0}; // unit, perpendicular: foot point = light + h·across
    double h = 1.0, a = -10.0, b = 10.0;

    Vec3 at(double s) const {
        return {light.x + h * across.x + s * along.x, light.y + h * across.y + s * along.y,
                light.z + h * across.z + s * along.z};
    }
    Ray ray() const { return makeRay(at(a), along, b - a); }
    // Longest optical path t + r on the ray, for the extinction bracket.
    double maxPath() const { return (b - a) + std::sqrt(h * h + std::max(a * a, b * b)); }
};

truth::LightInput pointLight(const PointRay& g, LightType type, Float3 intensity) {
    truth::LightInput in;
    in.light.type = type;
    in.light.intensity = intensity;
    in.light.local.position = {float(g.light.x), float(g.light.y), float(g.light.z)};
    in.light.local.zFar = 1e4f;
    return in;
}

// Checks every channel of the integrated ray against expected·I_c with the extinction bracket.
// `termScale` is the magnitude of the terms the closed form was summed from (per unit intensity):
// their rounding, not the integrator's, limits how well a small difference is known.
void checkBracketed(const truth::LightInput& light, const PointRay& g, double expectedPerIntensity,
                    double termScale, const std::string& what) {
    const MediumDesc medium = isotropicMedium({kSigmaS, kSigmaS, kSigmaS}, {0, 0, 0});
    RayResult got;
    std::string error;
    REQUIRE(truth::detail::integrateRay(medium, &light, 1, tightOptions(), g.ray(), &got, &error));
    const double lowFactor = std::exp(-double(kSigmaS) * g.maxPath());
    for (int c = 0; c < 3; ++c) {
        const double high = expectedPerIntensity * channel(light.light.intensity, c);
        const double low = high * lowFactor;
        const double slack =
            got.errorBound[c] + 16.0 * kEps * termScale * channel(light.light.intensity, c);
        INFO(std::setprecision(17)
             << what << " h " << g.h << " [" << g.a << ", " << g.b << "] channel " << c << ": got "
             << got.inScatter[c] << ", closed form " << high << ", bound " << got.errorBound[c]);
        CHECK(got.inScatter[c] >= low - slack);
        CHECK(got.inScatter[c] <= high + slack);
        CHECK(got.errorBound[c] <= 1e-9 * high + 1e-12 * termScale);
    }
}

PointRay geometry(double h, double a, double b) {
    PointRay g;
    g.h = h;
    g.a = a;
    g.b = b;
    return g;
}

const PointRay kRays[] = {geometry(1.0, -10.0, 10.0), geometry(0.01, -5.0, 5.0),
                          geometry(2.0, 1.0, 50.0),   geometry(0.5, -30.0, -0.5),
                          geometry(3.0, -0.2, 0.1),   geometry(0.001, -0.5, 20.0)};

// ∫ cos^k φ dφ over [p0, p1], k <= 3.
double cosPowerIntegral(int k, double p0, double p1) {
    auto F = [k](double p) {
        switch (k) {
        case 0:
            return p;
        case 1:
            return std::sin(p);
        case 2:
            return 0.5 * p + 0.25 * std::sin(2.0 * p);
        default:
            return std::sin(p) - std::pow(std::sin(p), 3.0) / 3.0;
        }
    };
    return F(p1) - F(p0);
}

} // namespace

TEST_CASE("isotropic point light without extinction matches the closed form", "[closed-form]") {
    for (const PointRay& g : kRays) {
        const double expected =
            double(kSigmaS) / (4.0 * kPi * g.h) * (std::atan(g.b / g.h) - std::atan(g.a / g.h));
        const double scale = double(kSigmaS) / (4.0 * kPi * g.h) * kPi;
        checkBracketed(pointLight(g, LightType::Omni, {100.0f, 50.0f, 7.0f}), g, expected, scale,
                       "omni");
        // A spot whose cone contains the whole ray adds nothing.
        truth::LightInput spot = pointLight(g, LightType::Spot, {100.0f, 50.0f, 7.0f});
        spot.light.spot.direction = {float(g.across.x), float(g.across.y), float(g.across.z)};
        spot.light.spot.cosOuter = 1e-6f;
        if (std::abs(g.a) < 1e5 * g.h && std::abs(g.b) < 1e5 * g.h) // cone edge beyond both ends
            checkBracketed(spot, g, expected, scale, "wide spot");
    }
}

TEST_CASE("point-light attenuation modes match their closed forms", "[closed-form]") {
    for (const PointRay& g : kRays) {
        const double sa = g.a, sb = g.b, h = g.h;
        const double k = double(kSigmaS) / (4.0 * kPi);
        // Polynomial (1, 0.1, 0.01): E = I (1 + 0.1 r + 0.01 r²)/r², ∫ ds/r = asinh(s/h).
        truth::LightInput poly = pointLight(g, LightType::Omni, {10.0f, 10.0f, 10.0f});
        poly.light.local.attenuation = AttenuationMode::Polynomial;
        poly.light.local.attenuationFactors[0] = 1.0f;
        poly.light.local.attenuationFactors[1] = 0.1f;
        poly.light.local.attenuationFactors[2] = 0.01f;
        const double a1 = double(0.1f), a2 = double(0.01f);
        const double polyExpected =
            k * ((std::atan(sb / h) - std::atan(sa / h)) / h +
                 a1 * (std::asinh(sb / h) - std::asinh(sa / h)) + a2 * (sb - sa));
        const double polyScale =
            k * (kPi / h + a1 * (std::abs(std::asinh(sb / h)) + std::abs(std::asinh(sa / h))) +
                 a2 * (std::abs(sb) + std::abs(sa)));
        checkBracketed(poly, g, polyExpected, polyScale, "polynomial");
        // InvPolynomial (a0, 0, a2): E = I/(a0 + a2 r²), ∫ = atan(s/q)/(a2 q), q² = a0/a2 + h².
        truth::LightInput inv = pointLight(g, LightType::Omni, {10.0f, 10.0f, 10.0f});
        inv.light.local.attenuation = AttenuationMode::InvPolynomial;
        inv.light.local.attenuationFactors[0] = 0.5f;
        inv.light.local.attenuationFactors[1] = 0.0f;
        inv.light.local.attenuationFactors[2] = 2.0f;
        const double b0 = 0.5, b2 = 2.0, q = std::sqrt(b0 / b2 + h * h);
        checkBracketed(inv, g, k * (std::atan(sb / q) - std::atan(sa / q)) / (b2 * q),
                       k * kPi / (b2 * q), "inverse polynomial");
    }
}

TEST_CASE("range and spot cones clip the point-light integral exactly", "[closed-form]") {
    const double k = double(kSigmaS) / (4.0 * kPi);
    for (const PointRay& g : kRays) {
        // zFar: lit where r <= R, i.e. |s| <= sqrt(R² − h²).
        truth::LightInput ranged = pointLight(g, LightType::Omni, {1.0f, 2.0f, 3.0f});
        const double R = std::sqrt(g.h * g.h + 4.0);
        ranged.light.local.zFar = float(R);
        const double half =
            std::sqrt(double(ranged.light.local.zFar) * ranged.light.local.zFar - g.h * g.h);
        const double lo = std::max(g.a, -half), hi = std::min(g.b, half);
        const double rangedExpected =
            hi > lo ? k / g.h * (std::atan(hi / g.h) - std::atan(lo / g.h)) : 0.0;
        checkBracketed(ranged, g, rangedExpected, k / g.h * kPi, "zFar");

        // A spot aimed at the foot point with a ~45° half-angle lights |φ| <= acos(cosOuter), φ
        // the angle at the light from the foot point (s = h tan φ). Then E ds = I/h · S(cos φ) dφ,
        // and each falloff is a polynomial in cos φ: S = Σ c_k cos^k φ.
        const double c0 = double(0.70710678f);
        const double edge = std::acos(c0);
        const double p0 = std::max(std::atan(g.a / g.h), -edge);
        const double p1 = std::min(std::atan(g.b / g.h), edge);
        const double u = 1.0 / (1.0 - c0), v = -c0 / (1.0 - c0); // x = v + u cos φ
        struct Falloff {
            SpotFalloffMode mode;
            float power;
            double coefficients[4];
        };
        const Falloff falloffs[] = {
            {SpotFalloffMode::None, 1.0f, {1, 0, 0, 0}},
            {SpotFalloffMode::Variable, 1.0f, {v, u, 0, 0}},
            {SpotFalloffMode::Variable, 2.0f, {v * v, 2 * u * v, u * u, 0}},
            // smoothstep: 3x² − 2x³
            {SpotFalloffMode::Fixed,
             1.0f,
             {3 * v * v - 2 * v * v * v, 6 * u * v - 6 * u * v * v, 3 * u * u - 6 * u * u * v,
              -2 * u * u * u}},
        };
        for (const Falloff& f : falloffs) {
            truth::LightInput spot = pointLight(g, LightType::Spot, {5.0f, 5.0f, 5.0f});
            spot.light.spot.direction = {float(g.across.x), float(g.across.y), float(g.across.z)};
            spot.light.spot.cosOuter = 0.70710678f;
            spot.light.spot.falloff = f.mode;
            spot.light.spot.falloffPower = f.power;
            double expected = 0.0, terms = 0.0;
            if (p1 > p0)
                for (int j = 0; j < 4; ++j) {
                    expected += f.coefficients[j] * cosPowerIntegral(j, p0, p1);
                    terms += std::abs(f.coefficients[j]) *
                             (std::abs(cosPowerIntegral(j, 0.0, p0)) +
                              std::abs(cosPowerIntegral(j, 0.0, p1)) + 1.0);
                }
            checkBracketed(spot, g, k / g.h * expected, k / g.h * terms,
                           "spot falloff " + std::to_string(int(f.mode)) + " power " +
                               std::to_string(f.power));
        }
    }
}

TEST_CASE("a ray through a local light is refused; one passing beside it is integrated",
          "[closed-form]") {
    const MediumDesc medium = isotropicMedium({kSigmaS, kSigmaS, kSigmaS}, {0, 0, 0});
    RayResult got;
    std::string error;
    // 1/r² is not integrable across r = 0: the ray through the light has no finite L_S, and a
    // value would only say how the direction was rounded.
    for (const PointRay& g : {geometry(0.0, -5.0, 5.0), geometry(0.0, 0.0, 5.0),
                              geometry(0.0, -5.0, 0.0)}) {
        const truth::LightInput omni = pointLight(g, LightType::Omni, {1.0f, 1.0f, 1.0f});
        INFO("[" << g.a << ", " << g.b << "]");
        CHECK_FALSE(truth::detail::integrateRay(medium, &omni, 1, tightOptions(), g.ray(), &got,
                                                &error));
        CHECK(error.find("passes through lights[0]") != std::string::npos);
    }
    // A spot diverges only where the ray runs through its apex inside the cone.
    const PointRay through = geometry(0.0, -5.0, 5.0);
    truth::LightInput spot = pointLight(through, LightType::Spot, {1.0f, 1.0f, 1.0f});
    spot.light.spot.direction = {float(through.along.x), float(through.along.y),
                                 float(through.along.z)};
    spot.light.spot.cosOuter = 0.9f;
    CHECK_FALSE(truth::detail::integrateRay(medium, &spot, 1, tightOptions(), through.ray(), &got,
                                            &error));
    CHECK(error.find("passes through lights[0]") != std::string::npos);
    spot.light.spot.direction = {float(through.across.x), float(through.across.y),
                                 float(through.across.z)};
    REQUIRE(truth::detail::integrateRay(medium, &spot, 1, tightOptions(), through.ray(), &got,
                                        &error));
    CHECK(got.inScatter[0] == 0.0); // across the axis, outside a 26° cone everywhere
    // Past the light by 0.1 mm (above the inputs' rounding, ~7e-6 m here) the integral is
    // finite and follows the closed form.
    const PointRay beside = geometry(1e-4, -2.0, 3.0);
    const double expected = double(kSigmaS) / (4.0 * kPi * beside.h) *
                            (std::atan(beside.b / beside.h) - std::atan(beside.a / beside.h));
    checkBracketed(pointLight(beside, LightType::Omni, {3.0f, 2.0f, 1.0f}), beside, expected,
                   double(kSigmaS) / (4.0 * kPi * beside.h) * kPi, "beside");
}
