// Small vector helpers the core's tests share.
#pragma once

#include <cmath>

#include "tyndall/types.h"

namespace tyndall::testing {

// (x, y, z) normalized, as the single-precision Float3 the API takes.
inline Float3 unit(double x, double y, double z) {
    const double l = std::sqrt(x * x + y * y + z * z);
    return {float(x / l), float(y / l), float(z / l)};
}

} // namespace tyndall::testing
