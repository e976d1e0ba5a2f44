// How much light of one LightDesc reaches a surface point, before visibility: the scene colour's
// lighting term.
#pragma once

#include <glm/glm.hpp>

#include "tyndall/light.h"

namespace tyndall::scene {

struct Incidence {
    glm::dvec3 irradiance{0.0};  // on a plane facing the light, W·m⁻² per channel
    glm::dvec3 propagation{0.0}; // unit direction the light travels at the point
    // The shadow ray point + t·towardLight, t in (0, shadowTMax), reaches the light.
    glm::dvec3 towardLight{0.0};
    double shadowTMax = 0.0;
};

Incidence incidence(const LightDesc& light, const glm::dvec3& point);

} // namespace tyndall::scene
