#include "view_geometry.h"

#include <cmath>

namespace tyndall::detail {
namespace {

glm::dvec4 row(const glm::dmat4& m, int i) { return {m[0][i], m[1][i], m[2][i], m[3][i]}; }

} // namespace

bool matrixEye(const glm::dmat4& m, glm::dvec3* eye) {
    const glm::dvec4 rx = row(m, 0), ry = row(m, 1), rw = row(m, 3);
    glm::dmat3 system; // rows rx, ry, rw (glm is column-major: system[column][row])
    for (int j = 0; j < 3; ++j)
        system[j][0] = rx[j], system[j][1] = ry[j], system[j][2] = rw[j];
    const double scale = glm::length(glm::dvec3(rx)) * glm::length(glm::dvec3(ry)) *
                         glm::length(glm::dvec3(rw));
    const double det = glm::determinant(system);
    if (!(scale > 0.0) || !(std::abs(det) > 1e-12 * scale)) return false;
    *eye = glm::inverse(system) * -glm::dvec3(rx.w, ry.w, rw.w);
    return true;
}

} // namespace tyndall::detail
