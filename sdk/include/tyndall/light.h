// The light whose volume is rendered. One LightDesc per renderVolume call.
#pragma once

#include "tyndall/types.h"

namespace tyndall {

enum class LightType : uint32_t {
    Directional, // parallel light of constant irradiance ("constant direction, constant power")
    Spot,        // point source limited to a cone, shadowed by a single perspective shadow map
    Omni,        // point source shadowed by a cube map or a dual paraboloid
};

// Distance attenuation of local lights, d = distance to the light in metres, a = factors.
enum class AttenuationMode : uint32_t {
    None,          // 1: only the physical 1/d² of a point source
    InvPolynomial, // 1 / (a0 + a1·d + a2·d²), replaces the physical 1/d²
    Polynomial,    // max(0, a0 + a1·d + a2·d²), multiplies the physical 1/d²
};

// Angular falloff of spot lights, cosθ between the spot axis and the direction to the point.
enum class SpotFalloffMode : uint32_t {
    None,     // 1 inside the cone
    Fixed,    // smoothstep x²(3 − 2x), x = (cos θ − cosOuter) / (1 − cosOuter) (its table solver)
    Variable, // ((cos θ - cosOuter) / (1 - cosOuter))^power (numerical solver)
};

// How a light's in-scattering along a view ray is integrated (ARCHITECTURE.md §1, the talk's
// solvers; docs/accuracy.md "Local lights" for the bounds). The core picks one per light and
// frame: the cheapest that meets VolumeDesc::solverErrorBudget.
enum class LightSolver : uint32_t {
    Analytic,   // directional lights: F(d) = K (1 - e^{-σt d}) / σt, exact
    PointTable, // omni lights and spots without falloff, AttenuationMode::None: the 2D table of
                // G(β, τ), two bilinear look-ups per channel
    Numerical,  // any local light: composite Simpson in the half angle over the lit interval,
                // VolumeDesc::integrationPanels panels
    FalloffTable, // spots with SpotFalloffMode::Fixed, AttenuationMode::None: the point table and
                  // six tables of the falloff's moments, fourteen bilinear look-ups per channel
                  // (seven per grey medium); wide cones only (its bound grows like
                  // (1 − cosOuter)^-3)
};

struct DirectionalLight {
    // Propagation direction of the light (from the light into the scene), world space, non-zero;
    // normalized by the core.
    Float3 direction = {0.0f, -1.0f, 0.0f};
};

struct LocalLight {
    Float3 position;      // world, metres
    float zNear = 0.05f;  // metres, > 0: the shadow map's near plane
    float zFar = 100.0f;  // metres, > zNear: nothing beyond is lit (ARCHITECTURE.md §2)
    AttenuationMode attenuation = AttenuationMode::None;
    float attenuationFactors[3] = {1.0f, 0.0f, 0.0f}; // a0, a1, a2: finite, see AttenuationMode
};

struct SpotLight {
    Float3 direction = {0.0f, -1.0f, 0.0f}; // cone axis, world space, non-zero
    float cosOuter = 0.7071f;               // cosine of the cone's half-angle, (0, 1)
    SpotFalloffMode falloff = SpotFalloffMode::None;
    float falloffPower = 1.0f; // Variable falloff exponent, > 0
};

struct LightDesc {
    LightType type = LightType::Directional;
    // Directional: irradiance on a plane facing the light, W·m⁻² per channel.
    // Spot and omni: radiant intensity, W·sr⁻¹ per channel. Each >= 0 and finite.
    Float3 intensity = {1.0f, 1.0f, 1.0f};
    DirectionalLight directional; // used when type == Directional
    LocalLight local;             // used when type == Spot or Omni
    SpotLight spot;               // used when type == Spot
};

} // namespace tyndall
