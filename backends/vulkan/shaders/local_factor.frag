#version 450
#extension GL_GOOGLE_include_directive : require
// A local light's per-pixel ray data (backends/vulkan/src/lights/local.h), for the ray of
// accumulation pixel (x, y), the one sceneDistance uses:
//   target 0: x = b (the foot point's ray parameter), y = h (the closest distance to the light),
//             zw = the lit candidate interval [a, e] up to the pixel's scene distance
//             (local_light.glsl, litCandidate; a == e when the ray misses it);
//   target 1: rgb = the in-scattering over all of [a, e] by the light's solver (compiled with
//             TYNDALL_POINT_TABLE the point table, with TYNDALL_FALLOFF_TABLE too the Fixed
//             falloff's tables, without either the numerical rule).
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
#ifdef TYNDALL_FALLOFF_TABLE
TYNDALL_DECLARE_FALLOFF_TABLE
#endif
#include "scattering.glsl"
#include "scene_distance.glsl"
#include "local_light.glsl"

layout(location = 0) out vec4 outRay;
layout(location = 1) out vec4 outIntegral;

vec3 integral(vec3 v, vec2 bh, vec2 part) {
#if defined(TYNDALL_FALLOFF_TABLE)
    return falloffTableIntegral(v, bh, part.x, part.y);
#elif defined(TYNDALL_POINT_TABLE)
    return pointTableIntegral(bh, part.x, part.y);
#else
    return numericalIntegral(v, bh, part.x, part.y, true);
#endif
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 v = viewRayThrough(accumulationSamplePosition(pixel));
    vec2 bh = footAndClosest(v);
    vec2 lit = litCandidate(v, bh, texelFetch(sceneDepth, pixel, 0).r);
    outRay = vec4(bh, lit);
    if (light.localParams.z > 0.5 && light.localParams.z < 1.5) {
        // Dual paraboloid: the sum of the two hemispheres' parts (these constants are element
        // 0's, its half space; element 1's is the complement), each as the faces of its volume
        // integrate it (shadow_volume_mesh.frag), so that the faces beyond either part cancel
        // their share exactly: one rule over the whole interval would differ from the two by its
        // quadrature error, left over wherever the ray is shadowed.
        float alpha = light.elementPlane.w, beta = dot(light.elementPlane.xyz, v);
        vec2 part0 = clipLinear(lit, alpha, beta), part1 = clipLinear(lit, -alpha, -beta);
        part0.y = max(part0.x, part0.y);
        part1.y = max(part1.x, part1.y);
        outIntegral = vec4(integral(v, bh, part0) + integral(v, bh, part1), 0.0);
    } else {
        outIntegral = vec4(integral(v, bh, lit), 0.0);
    }
}
