#version 450
#extension GL_GOOGLE_include_directive : require
// A local light's per-pixel ray data (backends/vulkan/src/lights/local.h), for the ray of
// accumulation pixel (x, y), the one sceneDistance uses:
//   target 0: x = b (the foot point's ray parameter), y = h (the closest distance to the light),
//             zw = the lit candidate interval [a, e] up to the pixel's scene distance
//             (local_light.glsl, litCandidate; a == e when the ray misses it);
//   target 1: rgb = the in-scattering over all of [a, e] by the light's solver (compiled with
//             TYNDALL_POINT_TABLE the point table, without it the numerical rule).
// Every pass of the light reads them: ScatteringToSceneDepth adds target 1, and each face of the
// light volume beyond e takes target 1 instead of integrating again, so those faces and the
// scattering cancel exactly, and only faces inside [a, e] integrate. Written, not blended.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_SCENE_DEPTH // the accumulation distance
#ifdef TYNDALL_POINT_TABLE
TYNDALL_DECLARE_POINT_TABLE
#endif
#include "scattering.glsl"
#include "scene_distance.glsl"
#include "local_light.glsl"

layout(location = 0) out vec4 outRay;
layout(location = 1) out vec4 outIntegral;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 v = viewRayThrough(accumulationSamplePosition(pixel));
    vec2 bh = footAndClosest(v);
    vec2 lit = litCandidate(v, bh, texelFetch(sceneDepth, pixel, 0).r);
    outRay = vec4(bh, lit);
#ifdef TYNDALL_POINT_TABLE
    outIntegral = vec4(pointTableIntegral(bh, lit.x, lit.y), 0.0);
#else
    outIntegral = vec4(numericalIntegral(v, bh, lit.x, lit.y, true), 0.0);
#endif
}
