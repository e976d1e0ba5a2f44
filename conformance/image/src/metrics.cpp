#include "tyndall/image/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "image_text.h"

namespace tyndall::image {

bool computeMetrics(const Image& test, const Image& ref, double eps, Metrics* metrics,
                    std::string* error) {
    auto fail = [error](const std::string& what) {
        if (error) *error = "computeMetrics: " + what;
        return false;
    };
    if (!metrics) return fail("no output given");
    if (!(eps > 0.0) || !std::isfinite(eps)) return fail("eps must be finite and > 0");
    if (test.width != ref.width || test.height != ref.height || test.channels != ref.channels)
        return fail("test image is " + sizeText(test) + " but the reference is " + sizeText(ref));
    const size_t count = size_t(ref.width) * ref.height * ref.channels;
    if (test.data.size() != count || ref.data.size() != count)
        return fail("pixel data size does not match width × height × channels");

    Metrics result;
    std::vector<double> relativeErrors;
    relativeErrors.reserve(count);
    // Sums in double over at most a few million samples: the rounding error stays far below
    // any tolerance a case would set.
    double smapeSum = 0.0, relMseSum = 0.0;
    uint64_t offCount = 0;
    for (size_t i = 0; i < count; ++i) {
        const double y = ref.data[i];
        if (!std::isfinite(y))
            return fail("reference sample " + std::to_string(i) + " is not finite");
        const double x = test.data[i];
        if (!std::isfinite(x)) {
            ++result.nonFiniteCount;
            continue;
        }
        const double difference = std::fabs(x - y);
        smapeSum += difference / (std::fabs(x) + std::fabs(y) + eps);
        relMseSum += difference * difference / (y * y + eps);
        const double relative = difference / (std::fabs(y) + eps);
        relativeErrors.push_back(relative);
        offCount += relative > kOffRelativeError;
        result.maxAbsError = std::max(result.maxAbsError, difference);
    }
    result.sampleCount = relativeErrors.size();
    if (result.sampleCount > 0) {
        result.smape = smapeSum / double(result.sampleCount);
        result.relMse = relMseSum / double(result.sampleCount);
        result.fractionOff = double(offCount) / double(result.sampleCount);
        result.relErrorP50 = percentile(relativeErrors, 50.0);
        result.relErrorP99 = percentile(std::move(relativeErrors), kRelErrorPercentile);
    }
    *metrics = result;
    return true;
}

double percentile(std::vector<double> values, double p) {
    if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
    const double clamped = std::isnan(p) ? 0.0 : std::clamp(p, 0.0, 100.0);
    const double rank = clamped / 100.0 * double(values.size() - 1);
    const size_t lower = size_t(std::floor(rank));
    const size_t upper = std::min(lower + 1, values.size() - 1);
    // Only the two ranks that matter are put in place: O(n) instead of a full sort.
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(lower), values.end());
    const double low = values[lower];
    double high = low;
    if (upper != lower)
        high = *std::min_element(values.begin() + std::ptrdiff_t(lower + 1), values.end());
    return low + (high - low) * (rank - double(lower));
}

} // namespace tyndall::image
