#version 450
#extension GL_GOOGLE_include_directive : require
// ScatteringToSceneDepth of a local light: the in-scattering over the whole lit candidate
// interval [a, e] of the pixel's ray (local_factor.frag), by the light's solver: compiled with
// TYNDALL_POINT_TABLE the point table, without it the numerical rule (two modules, so that a
// pipeline reads the table only where it needs it). Additive (ONE, ONE).
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_LIGHT_FACTOR
#ifdef TYNDALL_POINT_TABLE
TYNDALL_DECLARE_POINT_TABLE
#endif
#include "scattering.glsl"
#include "scene_distance.glsl"
#include "local_light.glsl"

layout(location = 0) out vec4 outScattering;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 factor = texelFetch(lightFactor, pixel, 0); // b, h, a, e
#ifdef TYNDALL_POINT_TABLE
    vec3 value = pointTableIntegral(factor.xy, factor.z, factor.w);
#else
    vec3 value = numericalIntegral(viewRayThrough(accumulationSamplePosition(pixel)), factor.xy,
                                   factor.z, factor.w);
#endif
    outScattering = vec4(value, 0.0);
}
