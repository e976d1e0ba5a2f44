#include "tyndall/suite/case_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "suite_support.h"
#include "tyndall/suite/bless.h"

namespace tyndall::suite {
namespace {

namespace fs = std::filesystem;

std::string sampleText(const image::Image& image, size_t i) {
    const size_t pixel = i / image.channels;
    char text[128];
    std::snprintf(text, sizeof text, "pixel (%zu, %zu) channel %zu = %.9g", pixel % image.width,
                  pixel / image.width, i % image.channels, double(image.data[i]));
    return text;
}

} // namespace

bool checkValues(const image::Image& image, const ValueRange& range, const std::string& path,
                 std::string* error) {
    for (size_t i = 0; i < image.data.size(); ++i) {
        const double v = image.data[i];
        if (!(v >= range.lo && v <= range.hi)) // NaN fails both
            return fail(error, path + ": " + sampleText(image, i) + ", must be " + range.meaning);
    }
    return true;
}

double compositeRounding(double colourTimesT, double inScatter) {
    return std::ldexp(1.0, -10) * (1.0 + std::ldexp(1.0, -10)) * (colourTimesT + inScatter) +
           std::ldexp(1.0, -23);
}

bool checkComposite(const image::Image& colour, const image::Image& transmittance,
                    const image::Image& inScatter, const image::Image& composite,
                    const std::string& path, std::string* error) {
    const size_t n = composite.data.size();
    if (colour.data.size() != n || transmittance.data.size() != n || inScatter.data.size() != n)
        return fail(error, path + ": not the size of the colour, transmittance and in-scatter");
    for (size_t i = 0; i < n; ++i) {
        const double cT = double(colour.data[i]) * transmittance.data[i];
        const double expected = cT + inScatter.data[i];
        const double off = std::fabs(double(composite.data[i]) - expected);
        if (!(off <= compositeRounding(cT, inScatter.data[i]))) {
            char text[160];
            std::snprintf(text, sizeof text,
                          ", but colour · T + L = %.9g there (off by %.3g, half rounding allows "
                          "%.3g)",
                          expected, off, compositeRounding(cT, inScatter.data[i]));
            return fail(error, path + ": " + sampleText(composite, i) + text);
        }
    }
    return true;
}

bool checkCaseData(const CaseData& c, std::string* error) {
    const fs::path inputs = fs::path(c.dir) / kInputsDir, refs = fs::path(c.dir) / kReferenceDir;
    if (!checkValues(c.depth, kDepthRange, (inputs / kDepthFile).string(), error) ||
        !checkValues(c.colour, kRadianceRange, (inputs / kColourFile).string(), error) ||
        !checkValues(c.inScatter, kRadianceRange, (refs / kInScatterFile).string(), error) ||
        !checkValues(c.transmittance, kTransmittanceRange, (refs / kTransmittanceFile).string(),
                     error) ||
        !checkValues(c.composite, kRadianceRange, (refs / kCompositeFile).string(), error))
        return false;
    for (size_t i = 0; i < c.shadowMaps.size(); ++i)
        if (!checkValues(c.shadowMaps[i], kShadowRange, (inputs / shadowFileName(i)).string(),
                         error))
            return false;
    if (!checkComposite(c.colour, c.transmittance, c.inScatter, c.composite,
                        (refs / kCompositeFile).string(), error))
        return false;
    const double rule = radianceFloor(c.inScatter);
    const double eps = c.manifest.eps;
    if (!(eps <= kEpsRuleFactor * rule && eps * kEpsRuleFactor >= rule)) {
        char text[200];
        std::snprintf(text, sizeof text,
                      ": metric: field 'eps' = %.9g is not within a factor %g of bless's rule "
                      "for the stored in-scatter (%.9g: 1/1000 of its mean)",
                      eps, kEpsRuleFactor, rule);
        return fail(error, (fs::path(c.dir) / kManifestFile).string() + text);
    }
    return true;
}

double compositeSmapeBound(const image::Image& colour, const image::Image& referenceComposite,
                           double eps, double inScatterSmapeBound, double transmittanceBound) {
    if (inScatterSmapeBound < 0.0) return -1.0;
    const double tau = transmittanceBound < 0.0 ? 1.0 : transmittanceBound;
    const size_t n = std::min(colour.data.size(), referenceComposite.data.size());
    double sum = 0.0;
    for (size_t i = 0; i < n; ++i) {
        const double c = colour.data[i], composite = referenceComposite.data[i];
        // The reference's own rounding is bounded by compositeRounding of its parts, which sum
        // to the composite within it; the composite stands in for them.
        const double r = std::ldexp(1.0, -10) * composite + compositeRounding(0.0, composite);
        sum += std::min(1.0, (c * tau + r) / (composite + eps));
    }
    return inScatterSmapeBound + (n > 0 ? sum / double(n) : 0.0);
}

} // namespace tyndall::suite
