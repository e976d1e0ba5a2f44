#include <algorithm>
#include <cmath>

#include "tyndall/image/image.h"

namespace tyndall::image {

float displayValue(float value, float exposure) {
    const float exposed = value * exposure;
    if (std::isnan(exposed)) return 0.0f;
    if (std::isinf(exposed)) return exposed > 0.0f ? 1.0f : 0.0f;
    const float positive = std::max(exposed, 0.0f);
    const float toned = positive / (1.0f + positive);
    return toned <= 0.0031308f ? 12.92f * toned : 1.055f * std::pow(toned, 1.0f / 2.4f) - 0.055f;
}

float autoExposure(const Image& image) {
    if (image.channels == 0) return 1.0f;
    // The log average (geometric mean) keeps a few very bright pixels (the sun's halo in HDR
    // fog) from darkening the whole preview the way an arithmetic mean would.
    constexpr double kFloor = 1e-6;
    double logSum = 0.0;
    size_t count = 0;
    bool anyAboveFloor = false;
    for (size_t i = 0; i + image.channels <= image.data.size(); i += image.channels) {
        double y = image.data[i];
        if (image.channels >= 3)
            y = 0.2126 * image.data[i] + 0.7152 * image.data[i + 1] + 0.0722 * image.data[i + 2];
        if (!std::isfinite(y)) continue;
        anyAboveFloor = anyAboveFloor || y > kFloor;
        logSum += std::log(std::max(y, kFloor));
        ++count;
    }
    if (!anyAboveFloor) return 1.0f;
    return float(0.5 / std::exp(logSum / double(count)));
}

} // namespace tyndall::image
