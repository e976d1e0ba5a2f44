// The geometry a ViewerDesc implies, and what a perspective clip matrix says about it: its eye.
// Used by validation (do the matrices agree with the descriptor?).
#pragma once

#include <glm/glm.hpp>

#include "tyndall/viewer.h"

namespace tyndall::detail {

// fp32's unit roundoff u = 2^-24.
constexpr double kFloatUnit = 1.0 / 16777216.0;

// Roundings a float clip matrix carries into the quantities below, in units of u times the
// magnitude of the terms that cancel in them. A projection's elements from its closed form
// (glm, DirectXMath: ≤ 4 operations per element, stored in float) and view · projection as float
// products ((R | −R·e): 3-term sums, then 2- to 4-term sums of products) add up to about 11
// roundings of terms at most √2 times those counted (a projection row has at most two non-zero
// entries in its linear part): 16, the next power of two above 11 · √2.
constexpr double kMatrixRoundings = 16.0;

// The world point where clip x, y and w of a perspective matrix vanish (its eye); false when
// those three rows are dependent (an orthographic matrix has w constant).
bool matrixEye(const glm::dmat4& clipFromWorld, glm::dvec3* eye);

} // namespace tyndall::detail
