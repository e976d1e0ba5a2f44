// A valid ViewerDesc for the core's tests: a perspective camera as an engine makes it (matrices in
// double, rounded to float once), in any depth convention.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "tyndall/viewer.h"

namespace tyndall::testing {

inline Float4x4 toFloat4x4(const glm::dmat4& m) {
    Float4x4 out;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out.m[c * 4 + r] = float(m[c][r]);
    return out;
}

// The projection of `convention` (viewer.h's formulas), Vulkan clip space (y down).
inline glm::dmat4 projectionOf(DepthConvention convention, double fovYDegrees, double aspect,
                               double zNear, double zFar) {
    const bool reversed =
        convention == DepthConvention::Reversed || convention == DepthConvention::ReversedInfinite;
    glm::dmat4 p = glm::perspectiveRH_ZO(glm::radians(fovYDegrees), aspect,
                                         reversed ? zFar : zNear, reversed ? zNear : zFar);
    if (convention == DepthConvention::ReversedInfinite) p[2][2] = 0.0, p[3][2] = zNear;
    if (convention == DepthConvention::StandardInfinite) p[2][2] = -1.0, p[3][2] = -zNear;
    p[1][1] = -p[1][1];
    return p;
}

// A camera at `eye` looking along -z (up +y), 60° vertical field of view, over the whole
// width x height viewport.
inline ViewerDesc perspectiveViewer(glm::dvec3 eye, uint32_t width, uint32_t height,
                                    DepthConvention convention = DepthConvention::Standard,
                                    double zNear = 0.1, double zFar = 1000.0) {
    const glm::dmat4 projection =
        projectionOf(convention, 60.0, double(width) / double(height), zNear, zFar);
    const glm::dmat4 view = glm::lookAtRH(eye, eye + glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0));
    ViewerDesc v;
    v.projection = toFloat4x4(projection);
    v.viewProjection = toFloat4x4(projection * view);
    v.previousViewProjection = v.viewProjection;
    v.eyePosition = {float(eye.x), float(eye.y), float(eye.z)};
    v.viewport = {0, 0, width, height};
    v.zNear = float(zNear);
    v.zFar = float(zFar);
    v.depthConvention = convention;
    return v;
}

} // namespace tyndall::testing
