// The in-scattering of a spot or omni light for every AttenuationMode and SpotFalloffMode, by
// quadrature in the half angle β of point_light.h over the ray's lit interval (the cone-clipped
// part inside the light's range): the reference of the numerical solver (spots with Variable
// falloff, attenuation other than None), where the table does not apply because the falloff
// depends on the ray's orientation to the spot axis and the attenuation changes the r-dependence.
//
// In β the point source's 1/r² is absorbed by dt = 2h dβ / sin² 2β, r = h / sin 2β: the integrand
//   (2 I / h) · p(cos 2β) · e^{-σt (t + r)} · r² A(r) · S(cos α)
// is bounded (r² A(r) = 1 for None, <= 1/a2 for InvPolynomial, the polynomial for Polynomial,
// which the range zFar bounds), so a fixed rule in β converges where one in t meets the 1/r²
// peak. Unshadowed (V = 1); nothing beyond zFar is lit (ARCHITECTURE.md §2).
#pragma once

#include "lights/spot_cone.h"
#include "tyndall/light.h"
#include "tyndall/medium.h"
#include "tyndall/medium_model.h"

namespace tyndall::lights {

// The ray's interval inside the sphere of radius `radius` around `center`, intersected with
// [tMin, tMax]. `direction` unit.
RayInterval clipToSphere(const Float3& eye, const Float3& direction, const Float3& center,
                         double radius, double tMin, double tMax);

// The lit interval of a local light along [0, distance]: inside its range, and its cone for
// spots.
RayInterval litInterval(const LightDesc& light, const Float3& eye, const Float3& direction,
                        double distance);

// L over the lit interval of [0, distance], per channel, W·m⁻²·sr⁻¹, by composite Simpson in β
// with `panels` (even, >= 2) panels. `light.spot.direction` must be unit length for spots.
Rgb localLightInScatter(const MediumDesc& medium, const LightDesc& light, const Float3& eye,
                        const Float3& direction, double distance, uint32_t panels);

} // namespace tyndall::lights
