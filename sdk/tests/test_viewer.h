// A valid ViewerDesc for the core's tests: a perspective camera as an engine makes it (matrices in
// double, rounded to float once).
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

// A camera at `eye` looking along -z (up +y), 60° vertical field of view, over the whole
// width x height viewport.
inline ViewerDesc perspectiveViewer(glm::dvec3 eye, uint32_t width, uint32_t height,
                                    double zNear = 0.1, double zFar = 1000.0) {
    glm::dmat4 projection = glm::perspectiveRH_ZO(glm::radians(60.0),
                                                  double(width) / double(height), zNear, zFar);
    projection[1][1] = -projection[1][1]; // Vulkan: y down
    const glm::dmat4 view = glm::lookAtRH(eye, eye + glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0));
    ViewerDesc v;
    v.projection = toFloat4x4(projection);
    v.viewProjection = toFloat4x4(projection * view);
    v.previousViewProjection = v.viewProjection;
    v.eyePosition = {float(eye.x), float(eye.y), float(eye.z)};
    v.viewport = {0, 0, width, height};
    v.zNear = float(zNear);
    v.zFar = float(zFar);
    return v;
}

} // namespace tyndall::testing
