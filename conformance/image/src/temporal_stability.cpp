#include "tyndall/image/temporal_stability.h"

#include <cmath>
#include <utility>

#include "image_text.h"
#include "tyndall/image/metrics.h"

namespace tyndall::image {

bool computeTemporalStability(const std::vector<Image>& frames,
                              const std::vector<Image>& backgrounds, float exposure,
                              TemporalStability* stability, std::string* error) {
    auto fail = [error](const std::string& what) {
        if (error) *error = "computeTemporalStability: " + what;
        return false;
    };
    if (!stability) return fail("no output given");
    if (!(exposure > 0.0f) || !std::isfinite(exposure))
        return fail("exposure must be finite and > 0");
    if (frames.size() < 2)
        return fail("needs at least 2 frames, got " + std::to_string(frames.size()));
    if (!backgrounds.empty() && backgrounds.size() != frames.size())
        return fail(std::to_string(backgrounds.size()) + " backgrounds for " +
                    std::to_string(frames.size()) + " frames");
    const Image& first = frames.front();
    const size_t count = size_t(first.width) * first.height * first.channels;
    auto check = [&](const Image& image, const std::string& what) {
        if (image.width != first.width || image.height != first.height ||
            image.channels != first.channels)
            return fail(what + " is " + sizeText(image) + " but frame 0 is " + sizeText(first));
        if (image.data.size() != count)
            return fail(what + ": pixel data size does not match width × height × channels");
        return true;
    };
    for (size_t k = 0; k < frames.size(); ++k) {
        if (!check(frames[k], "frame " + std::to_string(k))) return false;
        if (!backgrounds.empty() && !check(backgrounds[k], "background " + std::to_string(k)))
            return false;
    }

    TemporalStability result;
    std::vector<double> changes;
    changes.reserve(count * (frames.size() - 1));
    double sum = 0.0;
    auto shown = [&](size_t k, size_t i) {
        const float under = backgrounds.empty() ? 0.0f : backgrounds[k].data[i];
        return double(displayValue(under + frames[k].data[i], exposure));
    };
    for (size_t k = 0; k + 1 < frames.size(); ++k) {
        for (size_t i = 0; i < count; ++i) {
            if (!std::isfinite(frames[k].data[i]) || !std::isfinite(frames[k + 1].data[i])) {
                ++result.nonFiniteCount;
                continue;
            }
            const double change = std::fabs(shown(k + 1, i) - shown(k, i));
            sum += change;
            changes.push_back(change);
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
