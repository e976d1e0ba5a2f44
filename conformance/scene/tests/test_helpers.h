// Small helpers shared by the baker's tests.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "tyndall/types.h"

namespace scene_test {

// NDC of texel or pixel centre `index` of `size` (docs/conventions.md).
inline double ndc(uint32_t index, uint32_t size) { return (index + 0.5) / size * 2.0 - 1.0; }

inline glm::dmat4 toGlm(const tyndall::Float4x4& m) {
    glm::dmat4 result;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) result[c][r] = m.m[c * 4 + r];
    return result;
}

} // namespace scene_test
