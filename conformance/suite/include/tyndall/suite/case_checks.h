// What every image of a case must be before the suite trusts it (docs/conformance.md, "What is
// checked on load"): each stored input and reference has a stated range of finite values, the
// reference composite is colour · T + L of the stored images, and the manifest's radiance floor
// follows bless's rule on the stored in-scatter. A case is data anyone can edit; a reference of
// NaN, 0 or 1e30 where the suite never looked would pass any backend. Each check is callable on
// its own (a fuzzer's entry), names the file, and never throws.
#pragma once

#include <string>

#include "tyndall/image/image.h"
#include "tyndall/suite/case_data.h"

namespace tyndall::suite {

// The closed range [lo, hi] every sample of one stored image must lie in (NaN and ±Inf never do).
struct ValueRange {
    double lo, hi;
    const char* meaning; // for messages, e.g. "clip depth, [0, 1]"
};
constexpr ValueRange kDepthRange = {0.0, 1.0, "clip depth, in [0, 1]"};
constexpr ValueRange kShadowRange = {0.0, 1.0, "stored shadow depth, in [0, 1]"};
// Radiance: finite and >= 0; half storage makes 65504 the largest finite value.
constexpr ValueRange kRadianceRange = {0.0, 65504.0, "radiance, finite and >= 0 (<= 65504)"};
constexpr ValueRange kTransmittanceRange = {0.0, 1.0, "transmittance, in [0, 1]"};

// The first sample outside `range`: "<path>: pixel (x, y) channel c = v, must be <meaning>".
bool checkValues(const image::Image& image, const ValueRange& range, const std::string& path,
                 std::string* error);

// |composite - (colour · T + L)| per sample within what storing T, L and the composite in half
// allows: 2^-10 · (1 + 2^-10) · (colour · T + L) + 2^-23 (each of three roundings is at most
// 2^-11 relative, or 2^-25 absolute below half's normal range). `path` names the composite.
double compositeRounding(double colourTimesT, double inScatter);
bool checkComposite(const image::Image& colour, const image::Image& transmittance,
                    const image::Image& inScatter, const image::Image& composite,
                    const std::string& path, std::string* error);

// Every check above on a loaded case, plus the manifest's eps within kEpsRuleFactor of
// radianceFloor(c.inScatter). loadCase calls it.
bool checkCaseData(const CaseData& c, std::string* error);

// The bound the backend's composite is held to (docs/conformance.md, "The composite"): its SMAPE
// against the reference composite is at most the in-scatter's SMAPE bound plus
// mean_i min(1, (colour_i · transmittanceBound + r_i) / (C_i + eps)), C the reference composite,
// r_i = 2^-10 · C_i + compositeRounding (the reference's half rounding and a backend composite
// stored with at least half precision). transmittanceBound < 0 (not checked) counts as 1, the
// most two values in [0, 1] differ by; inScatterSmapeBound < 0 returns -1 (not checked).
double compositeSmapeBound(const image::Image& colour, const image::Image& referenceComposite,
                           double eps, double inScatterSmapeBound, double transmittanceBound);

} // namespace tyndall::suite
