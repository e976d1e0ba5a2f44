#include "view_geometry.h"

#include <cmath>

#include "tyndall/detail/matrix_conversion.h"

namespace tyndall::detail {
namespace {

glm::dvec4 row(const glm::dmat4& m, int i) { return {m[0][i], m[1][i], m[2][i], m[3][i]}; }

} // namespace

bool isReversed(DepthConvention c) {
    return c == DepthConvention::Reversed || c == DepthConvention::ReversedInfinite;
}

bool isInfinite(DepthConvention c) {
    return c == DepthConvention::ReversedInfinite || c == DepthConvention::StandardInfinite;
}

const char* toString(DepthConvention c) {
    switch (c) {
    case DepthConvention::Standard: return "DepthConvention::Standard";
    case DepthConvention::Reversed: return "DepthConvention::Reversed";
    case DepthConvention::ReversedInfinite: return "DepthConvention::ReversedInfinite";
    case DepthConvention::StandardInfinite: return "DepthConvention::StandardInfinite";
    }
    return "an unknown DepthConvention";
}

double nearPlaneDepth(DepthConvention c) { return isReversed(c) ? 1.0 : 0.0; }
double farPlaneDepth(DepthConvention c) { return isReversed(c) ? 0.0 : 1.0; }

double skyDepth(const ViewerDesc& viewer) {
    const double ratio = double(viewer.zNear) / double(viewer.zFar);
    switch (viewer.depthConvention) {
    case DepthConvention::ReversedInfinite: return ratio;
    case DepthConvention::StandardInfinite: return 1.0 - ratio;
    default: return farPlaneDepth(viewer.depthConvention);
    }
}

AxisPlane axisPlane(const glm::dmat4& m, const double (&rowScale)[4], double zNear, double z0) {
    AxisPlane plane;
    const glm::dvec4 depthRow = row(m, 2), wRow = row(m, 3);
    const double a = glm::length(glm::dvec3(wRow));
    if (!(a > 0.0)) return plane;
    // The axis is where w grows fastest: w = a·D + w0 at the point D·n of the axis, so D is the
    // view depth (w itself for the usual unit w row). Clip depth there is (c·D + b) / (a·D + w0);
    // it equals z0 at D = (z0·w0 − b) / (c − z0·a).
    const glm::dvec3 axis = glm::dvec3(wRow) / a;
    const double c = glm::dot(glm::dvec3(depthRow), axis), b = depthRow.w, w0 = wRow.w;
    const double numerator = zNear * (c - z0 * a), denominator = z0 * w0 - b;
    if (!(std::abs(denominator) > 0.0)) return plane;
    plane.found = true;
    plane.s = numerator / denominator;
    // Each element carries its roundings relative to its own magnitude, the rebased w elements
    // relative to the terms that cancelled in them.
    const double numeratorTerms = zNear * (glm::length(glm::dvec3(depthRow)) + std::abs(z0) * a);
    const double denominatorTerms = std::abs(z0) * rowScale[3] + rowScale[2];
    plane.tolerance = kMatrixRoundings * kFloatUnit *
                      (numeratorTerms + std::abs(plane.s) * denominatorTerms) /
                      std::abs(denominator);
    return plane;
}

glm::dmat4 cameraRelative(const Float4x4& worldToClip, const Float3& eye) {
    glm::dmat4 translate(1.0);
    translate[3] = glm::dvec4(double(eye.x), double(eye.y), double(eye.z), 1.0);
    return toGlm(worldToClip) * translate;
}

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
