#include "tyndall/medium_model.h"

#include <algorithm>
#include <cmath>

namespace tyndall {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInv4Pi = 1.0 / (4.0 * kPi);

Rgb operator*(const Rgb& a, double s) { return {a.r * s, a.g * s, a.b * s}; }
Rgb operator+(const Rgb& a, const Rgb& b) { return {a.r + b.r, a.g + b.g, a.b + b.b}; }
Rgb toRgb(const Float3& f) { return {f.x, f.y, f.z}; }

} // namespace

double evaluatePhase(PhaseFunction function, double cosTheta, double g) {
    const double c = std::clamp(cosTheta, -1.0, 1.0);
    switch (function) {
    case PhaseFunction::Isotropic: return kInv4Pi;
    case PhaseFunction::Rayleigh: return 3.0 / (16.0 * kPi) * (1.0 + c * c);
    case PhaseFunction::HenyeyGreenstein: {
        const double denom = 1.0 + g * g - 2.0 * g * c;
        return (1.0 - g * g) * kInv4Pi / (denom * std::sqrt(denom));
    }
    case PhaseFunction::MieHazy: return kInv4Pi * (0.5 + 4.5 * std::pow(0.5 * (1.0 + c), 8.0));
    case PhaseFunction::MieMurky: return kInv4Pi * (0.5 + 16.5 * std::pow(0.5 * (1.0 + c), 32.0));
    }
    return 0.0;
}

Rgb totalScattering(const MediumDesc& medium) {
    Rgb sum;
    for (uint32_t i = 0; i < std::min(medium.phaseTermCount, kMaxPhaseTerms); ++i)
        sum = sum + toRgb(medium.phaseTerms[i].density);
    return sum;
}

Rgb extinction(const MediumDesc& medium) { return toRgb(medium.absorption) + totalScattering(medium); }

Rgb scatteringPhase(const MediumDesc& medium, double cosTheta) {
    Rgb sum;
    for (uint32_t i = 0; i < std::min(medium.phaseTermCount, kMaxPhaseTerms); ++i) {
        const PhaseTerm& term = medium.phaseTerms[i];
        sum = sum + toRgb(term.density) * evaluatePhase(term.function, cosTheta, term.eccentricity);
    }
    return sum;
}

double transmittanceIntegral(double sigma, double distance) {
    const double x = sigma * distance;
    // -expm1 keeps full relative precision for small x, where 1 - exp(-x) would cancel.
    if (x < 1e-300) return distance;
    return -std::expm1(-x) / sigma;
}

PhaseLut buildPhaseLut(const MediumDesc& medium, uint32_t size) {
    PhaseLut lut;
    lut.size = std::max<uint32_t>(size, 2);
    lut.rgb.resize(size_t(lut.size) * 3);
    const double step = kPi / double(lut.size - 1);
    for (uint32_t k = 0; k < lut.size; ++k) {
        const Rgb v = scatteringPhase(medium, std::cos(step * k));
        lut.rgb[k * 3 + 0] = float(v.r);
        lut.rgb[k * 3 + 1] = float(v.g);
        lut.rgb[k * 3 + 2] = float(v.b);
    }
    // The interpolation error of a smooth function peaks near the midpoints; checking them gives
    // the bound a caller can compare with its error budget before choosing the table size.
    double worst = 0.0;
    for (uint32_t k = 0; k + 1 < lut.size; ++k) {
        const double cosMid = std::cos(step * (k + 0.5));
        const Rgb exact = scatteringPhase(medium, cosMid);
        const Rgb approx = samplePhaseLut(lut, cosMid);
        const double e[3][2] = {{exact.r, approx.r}, {exact.g, approx.g}, {exact.b, approx.b}};
        for (const auto& pair : e)
            if (pair[0] > 0.0) worst = std::max(worst, std::abs(pair[1] - pair[0]) / pair[0]);
    }
    lut.maxRelativeInterpolationError = worst;
    return lut;
}

Rgb samplePhaseLut(const PhaseLut& lut, double cosTheta) {
    if (lut.size < 2 || lut.rgb.size() < size_t(lut.size) * 3) return {};
    const double theta = std::acos(std::clamp(cosTheta, -1.0, 1.0));
    const double position = theta / kPi * double(lut.size - 1);
    const uint32_t k = std::min(uint32_t(position), lut.size - 2);
    const double f = position - double(k);
    auto lerp = [&](uint32_t channel) {
        return double(lut.rgb[k * 3 + channel]) * (1.0 - f) +
               double(lut.rgb[(k + 1) * 3 + channel]) * f;
    };
    return {lerp(0), lerp(1), lerp(2)};
}

} // namespace tyndall
