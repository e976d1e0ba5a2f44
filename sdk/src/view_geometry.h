// The geometry a ViewerDesc implies: its depth convention's planes and sky depth, and what a
// perspective clip matrix says about them and about its eye. Used by validation (do the matrices
// agree with the descriptor?) and by the frame plan (the sky depth shaders clamp to).
#pragma once

#include <glm/glm.hpp>

#include "tyndall/viewer.h"

namespace tyndall::detail {

// fp32's unit roundoff u = 2^-24.
constexpr double kFloatUnit = 1.0 / 16777216.0;

// Roundings a float clip matrix carries into the quantities below, in units of u times the
// magnitude of the terms that cancel in them. A projection's depth row from its closed form
// (glm, DirectXMath: ≤ 4 operations per element, stored in float) and view · projection as float
// products ((R | −R·e): 3-term sums, then 2- to 4-term sums of products) add up to about 11
// roundings of terms at most √2 times those counted (a projection row has at most two non-zero
// entries in its linear part): 16, the next power of two above 11 · √2.
constexpr double kMatrixRoundings = 16.0;

// Standard and StandardInfinite: the largest zFar / zNear, 2^17. Their fp32 depth near 1 steps by
// 2^-24, i.e. by 2^-24 · zFar / zNear of the view depth at the far (sky) plane: 2^-7 at the limit.
// It also keeps the far plane's s = zNear / zFar >= 4 times the agreement check's tolerance
// (about 2 · 16 u), so a finite Standard far plane is never mistaken for an infinite one, whose
// un-projection at depth 1 has w = 0.
constexpr double kMaxStandardDepthRatio = 131072.0;
// The largest zFar (or sky distance), metres: every distance along a view ray and its square stay
// finite in fp32 ((1e12 / cos θ)² < 3.4e38 for any ray within 89.99999° of the axis).
constexpr double kMaxViewDistance = 1e12;

bool isReversed(DepthConvention convention);
bool isInfinite(DepthConvention convention);
const char* toString(DepthConvention convention);
// Depth z/w at the near plane (1 reversed, 0 otherwise) and at the far plane or infinity.
double nearPlaneDepth(DepthConvention convention);
double farPlaneDepth(DepthConvention convention);
// The depth of view depth zFar under the declared convention: what shaders clamp the scene depth
// to (sky pixels and anything beyond integrate to that plane). The far plane's depth (1 or 0) for
// the finite conventions, zNear / zFar for ReversedInfinite, 1 - zNear / zFar for
// StandardInfinite.
double skyDepth(const ViewerDesc& viewer);

// Where the view axis of a perspective clip matrix whose eye is the origin (camera-relative)
// reaches clip depth z0, as s = zNear / D (D: view depth there; s = 0 at infinity), and the bound
// on |s − exact| that float rounding of the matrix allows (kMatrixRoundings · u times the
// magnitudes of its terms). `rowScale[i]` is the magnitude of the terms of row i's w element
// before rebasing (|row i|·|eye| + |w|, or |w| when the matrix was never translated): rebasing a
// world-space matrix cancels those, and their rounding stays.
struct AxisPlane {
    bool found = false; // false: the axis never reaches z0 (a degenerate depth row)
    double s = 0.0, tolerance = 0.0;
};
AxisPlane axisPlane(const glm::dmat4& clipFromEye, const double (&rowScale)[4], double zNear,
                    double z0);

// A world → clip matrix rebased to take camera-relative positions, M · translate(eye), in double
// so the large translations cancel before anything is rounded to float: what every shader input
// matrix is (frame_plan.cpp, pipeline/low_resolution.cpp) and what validation checks fits float.
glm::dmat4 cameraRelative(const Float4x4& worldToClip, const Float3& eye);

// The world point where clip x, y and w of a perspective matrix vanish (its eye); false when
// those three rows are dependent (an orthographic matrix has w constant).
bool matrixEye(const glm::dmat4& clipFromWorld, glm::dvec3* eye);

} // namespace tyndall::detail
