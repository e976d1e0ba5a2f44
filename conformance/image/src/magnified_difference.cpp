#include "tyndall/image/magnified_difference.h"

#include <algorithm>
#include <cmath>

namespace tyndall::image {

Image magnifiedDifference(const Image& test, const Image& ref, double scale, double eps) {
    const size_t pixels = size_t(ref.width) * ref.height;
    const size_t count = pixels * ref.channels;
    if (test.width != ref.width || test.height != ref.height || test.channels != ref.channels ||
        ref.channels == 0 || test.data.size() != count || ref.data.size() != count)
        return Image();
    if (!(scale > 0.0) || !std::isfinite(scale) || !(eps > 0.0) || !std::isfinite(eps))
        return Image();

    Image out(ref.width, ref.height, 3);
    for (size_t p = 0; p < pixels; ++p) {
        double worst = 0.0;
        bool finite = true;
        for (size_t c = 0; c < ref.channels; ++c) {
            const double x = test.data[p * ref.channels + c];
            const double y = ref.data[p * ref.channels + c];
            if (!std::isfinite(x) || !std::isfinite(y)) {
                finite = false;
                break;
            }
            worst = std::max(worst, std::fabs(x - y) / (std::fabs(y) + eps));
        }
        float* rgb = &out.data[p * 3];
        if (!finite) {
            rgb[0] = 1.0f;
            rgb[1] = 0.0f;
            rgb[2] = 1.0f;
            continue;
        }
        // Three equal thirds of the ramp, one channel rising in each: brightness grows
        // monotonically with the error, so the image also reads in grey.
        const double t = std::min(worst * scale, 1.0);
        rgb[0] = float(std::clamp(3.0 * t, 0.0, 1.0));
        rgb[1] = float(std::clamp(3.0 * t - 1.0, 0.0, 1.0));
        rgb[2] = float(std::clamp(3.0 * t - 2.0, 0.0, 1.0));
    }
    return out;
}

} // namespace tyndall::image
