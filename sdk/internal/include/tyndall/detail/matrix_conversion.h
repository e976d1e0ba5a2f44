// Conversions between the API's column-major float matrices (types.h), the GPU blocks' float[16]
// and GLM's double matrices the core plans in (double so large translations cancel before
// anything is rounded to float). Internal: GLM never appears in a public header, and this one is
// not installed; in this tree the core, the peer methods and the backend's tests share it
// (tyndall::glm_conversion).
#pragma once

#include <glm/glm.hpp>

#include "tyndall/types.h"

namespace tyndall::detail {

inline glm::dmat4 toGlm(const Float4x4& m) {
    glm::dmat4 out;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out[c][r] = m.m[c * 4 + r];
    return out;
}

inline Float4x4 fromGlm(const glm::dmat4& m) {
    Float4x4 out;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out.m[c * 4 + r] = float(m[c][r]);
    return out;
}

inline void copy(float (&dst)[16], const glm::dmat4& src) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) dst[c * 4 + r] = float(src[c][r]);
}

} // namespace tyndall::detail
