// The procedural alpha of AlphaQuad, in double precision for the ray caster.
#pragma once

#include "tyndall/scene/scene.h"

namespace tyndall::scene {

// Radius, in cell widths, of a disc whose area inside its unit cell is `coverage` (0, 1].
double leafRadius(double coverage);

bool leavesOpaque(const AlphaQuad& quad, double a, double b);

} // namespace tyndall::scene
