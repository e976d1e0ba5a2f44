// Conversions between the SDK's plain value types and GLM's double-precision types. GLM stays
// inside the module: no public header mentions it.
#pragma once

#include <glm/glm.hpp>

#include "tyndall/types.h"

namespace tyndall::scene {

inline glm::dvec3 toDouble(const Float3& v) {
    return {v.x, v.y, v.z};
}
inline Float3 toFloat(const glm::dvec3& v) {
    return {float(v.x), float(v.y), float(v.z)};
}

// Float4x4 and GLM share the column-major layout m[c * 4 + r].
inline Float4x4 toFloat(const glm::dmat4& m) {
    Float4x4 result;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            result.m[c * 4 + r] = float(m[c][r]);
    return result;
}

} // namespace tyndall::scene
