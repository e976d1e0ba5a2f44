#version 450
#extension GL_GOOGLE_include_directive : require
// ShadowVolumeMesh, fragment stage: +F(min(t, d)) where the view ray enters the shadowed region,
// -F(min(t, d)) where it leaves. Entering is gl_FrontFacing == (frontSign > 0), frontSign the
// strip's sign from the vertex stage (its comment derives it from the mesh's orientation and the
// backend's per-pass eyeFacingIsFront). The rasterizer's facing is the winding of the same snapped
// triangle whose coverage it produces, so the +F and -F of one closed surface always pair up.
// t comes from the world position (the pipeline clamps depth instead of clipping at the near
// plane), d is the scene distance of the pixel; F = K (1 - e^{-σt t}) / σt with the light's
// per-pixel factor K (directional_factor.frag: the pixel's ray, the same as in
// ScatteringToSceneDepth), so terms beyond the scene cancel exactly.
//
// Cascades: each element's volume counts only the ray's part inside its slab, the view depths
// [splitNear, splitFar) (light.shadowSplit), i.e. t in [a, b], a = splitNear / c, b = splitFar / c,
// c = dot(ray direction, view axis). A face adds ±(F(min(t, d, b)) - F(min(t, d, a))): summed over
// a closed surface, F(min(t, x)) gives the shadowed part of [0, x] (a ray starting inside the
// volume has its missing entry at t = 0, F(0) = 0, whatever x), so the difference is the shadowed
// part of [a, b] ∩ [0, d]. The slabs partition the ray, so every interval counts in exactly one
// cascade. Single maps have a = 0, b = 3e38: F(min(t, d)) as before, and their pipelines skip the
// slab (kSlab false: on a CPU rasterizer a uniform branch still runs both sides under a mask).
//
// The fill fallback (VolumeDesc::fillBudget): a light over its bound is drawn into a target at
// 1/k of the accumulation's resolution (the viewport scaled, volume/light_volume.cpp), whose
// pixel (a, b) is the ray through the centre of its k x k block of accumulation pixels; its
// fragments read K at the block's centre pixel (k a + k / 2; K is the light's factor along the
// ray's direction, smooth over the block) and the fallback's own distance (kFallback: the
// block's nearest or farthest scene distance, as the downsampled depth copy picks them, so that
// a thin occluder keeps rays of its own). k comes with the facing sign: |inFrontSign| (the
// vertex stage's copy of the light's control word, constants.glsl), 1 for a light drawn into the
// accumulation.
//
// Local lights (compiled with TYNDALL_LOCAL_LIGHT, and TYNDALL_POINT_TABLE for the table solver,
// TYNDALL_FALLOFF_TABLE too for the Fixed falloff's):
// F(t) is the in-scattering over [a, clamp(t, a, e)], [a, e] the pixel's lit candidate interval
// (local_factor.frag) cut to the element's half space (light.elementPlane: a paraboloid
// hemisphere; all of space otherwise), by the light's solver (local_light.glsl). Summed over the
// element's closed surface it is minus the shadowed part of that interval, as above; the ray
// and the interval are the pixel's, as in ScatteringToSceneDepth, so faces beyond e cancel.
#include "constants.glsl"
// Cascades (the CascadedAtlas and CascadedArray pipelines, resources.cpp): confine to the slab.
layout(constant_id = 0) const bool kSlab = false;
// The fallback's pipelines (directional lights): d from the fallback's distance.
layout(constant_id = 1) const bool kFallback = false;
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_LIGHT_FACTOR
#ifndef TYNDALL_LOCAL_LIGHT
TYNDALL_DECLARE_FILL_FALLBACK_DISTANCE
#endif
#ifdef TYNDALL_POINT_TABLE
TYNDALL_DECLARE_POINT_TABLE
#endif
#ifdef TYNDALL_FALLOFF_TABLE
TYNDALL_DECLARE_FALLOFF_TABLE
#endif
#ifdef TYNDALL_LOCAL_LIGHT
TYNDALL_DECLARE_LIGHT_INTEGRAL
#endif
#include "scattering.glsl"
#ifdef TYNDALL_LOCAL_LIGHT
#include "scene_distance.glsl"
#include "local_light.glsl"
#endif

layout(location = 0) centroid in vec3 inWorld; // centroid: see shadow_volume_mesh.vert
layout(location = 1) flat in float inFrontSign; // ± the fallback factor (1 or k)
layout(location = 0) out vec4 outScattering;

void main() {
    int scale = int(abs(inFrontSign) + 0.5);
    ivec2 pixel = ivec2(gl_FragCoord.xy) * scale + scale / 2;
#ifdef TYNDALL_LOCAL_LIGHT
    vec4 factor = texelFetch(lightFactor, pixel, 0); // b, h, a, e
    vec3 v = viewRayThrough(accumulationSamplePosition(pixel));
    vec2 part = clipLinear(factor.zw, light.elementPlane.w, dot(light.elementPlane.xyz, v));
    part.y = max(part.x, part.y);
    float t = clamp(length(inWorld - view.eyePosition.xyz), part.x, part.y);
    float sign = gl_FrontFacing == (inFrontSign > 0.0) ? 1.0 : -1.0;
    // A face at or beyond the end of the whole interval takes the factor pass's integral over
    // it (the same value ScatteringToSceneDepth added); one before its start adds 0; only faces
    // inside integrate. A paraboloid hemisphere's part may end before e: it always integrates.
    bool whole = part == factor.zw;
    bool stored = whole && t >= factor.w;
    bool inside = t > part.x && !stored;
#if defined(TYNDALL_FALLOFF_TABLE)
    vec3 integral = inside ? falloffTableIntegral(v, factor.xy, part.x, t) : vec3(0.0);
#elif defined(TYNDALL_POINT_TABLE)
    vec3 integral = inside ? pointTableIntegral(factor.xy, part.x, t) : vec3(0.0);
#else
    vec3 integral = numericalIntegral(v, factor.xy, part.x, t, inside);
#endif
    if (stored) integral = texelFetch(lightIntegral, pixel, 0).rgb;
    outScattering = vec4(sign * integral, 0.0);
#else
    // K and the scene distance d in one fetch; the same K, d and transmittance integral as
    // ScatteringToSceneDepth's, so a face beyond the scene (tau = d) cancels its term exactly.
    vec4 factor = texelFetch(lightFactor, pixel, 0);
    vec3 toFace = inWorld - view.eyePosition.xyz;
    float t = length(toFace);
    float d = kFallback ? texelFetch(fillFallbackDistance, ivec2(gl_FragCoord.xy), 0).r : factor.w;
    float sign = gl_FrontFacing == (inFrontSign > 0.0) ? 1.0 : -1.0;
    vec3 sigmaT = view.extinction.rgb;
    vec3 integral;
    if (!kSlab) {
        integral = transmittanceIntegral(sigmaT, min(t, d));
    } else {
        // c from the face's own direction: the ray through this fragment (t > 0 for any face the
        // rasterizer keeps ahead of the eye).
        float c = dot(toFace, light.viewAxis.xyz) / t;
        float a = min(light.shadowSplit.x / c, d), b = min(light.shadowSplit.y / c, d);
        integral = transmittanceIntegral(sigmaT, clamp(t, a, b)) - transmittanceIntegral(sigmaT, a);
    }
    outScattering = vec4(sign * factor.rgb * integral, 0.0);
#endif
}
