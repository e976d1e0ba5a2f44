#include "tyndall/image/temporal_stability.h"

#include <cmath>
#include <utility>

#include "image_text.h"
#include "tyndall/image/metrics.h"

namespace tyndall::image {

bool computeTemporalStability(const std::vector<Image>& frames, double eps,
                              TemporalStability* stability, std::string* error) {
    auto fail = [error](const std::string& what) {
        if (error) *error = "computeTemporalStability: " + what;
        return false;
    };
    if (!stability) return fail("no output given");
    if (!(eps > 0.0) || !std::isfinite(eps)) return fail("eps must be finite and > 0");
    if (frames.size() < 2)
        return fail("needs at least 2 frames, got " + std::to_string(frames.size()));
    const Image& first = frames.front();
    const size_t count = size_t(first.width) * first.height * first.channels;
    for (size_t k = 0; k < frames.size(); ++k) {
        const Image& frame = frames[k];
        if (frame.width != first.width || frame.height != first.height ||
            frame.channels != first.channels)
            return fail("frame " + std::to_string(k) + " is " + sizeText(frame) +
                        " but frame 0 is " + sizeText(first));
        if (frame.data.size() != count)
            return fail("frame " + std::to_string(k) +
                        ": pixel data size does not match width × height × channels");
    }

    TemporalStability result;
    std::vector<double> changes;
    changes.reserve(count * (frames.size() - 1));
    double sum = 0.0;
    for (size_t k = 0; k + 1 < frames.size(); ++k) {
        const std::vector<float>& before = frames[k].data;
        const std::vector<float>& after = frames[k + 1].data;
        for (size_t i = 0; i < count; ++i) {
            const double a = before[i], b = after[i];
            if (!std::isfinite(a) || !std::isfinite(b)) {
                ++result.nonFiniteCount;
                continue;
            }
            const double relative = std::fabs(b - a) / (std::fabs(a) + eps);
            sum += relative;
            changes.push_back(relative);
        }
    }
    result.sampleCount = changes.size();
    if (result.sampleCount > 0) {
        result.meanChange = sum / double(result.sampleCount);
        result.p99Change = percentile(std::move(changes), kTemporalChangePercentile);
    }
    *stability = result;
    return true;
}

} // namespace tyndall::image
