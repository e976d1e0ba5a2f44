#version 450
#extension GL_GOOGLE_include_directive : require
// ShadowVolumeMesh, fragment stage: +F(min(t, d)) where the view ray enters the shadowed region,
// -F(min(t, d)) where it leaves. Entering is gl_FrontFacing == (frontSign > 0), frontSign the
// strip's sign from the vertex stage (its comment derives it from the mesh's orientation and the
// backend's per-pass eyeFacingIsFront). The rasterizer's facing is the winding of the same snapped
// triangle whose coverage it produces, so the +F and -F of one closed surface always pair up.
// t comes from the world position (the pipeline clamps depth instead of clipping at the near
// plane), d is the scene distance of the pixel; the ray direction is the pixel's, the same as in
// ScatteringToSceneDepth, so terms beyond the scene cancel exactly.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_SCENE_DEPTH
#include "scattering.glsl"
#include "scene_distance.glsl"

layout(location = 0) centroid in vec3 inWorld; // centroid: see shadow_volume_mesh.vert
layout(location = 1) flat in float inFrontSign;
layout(location = 0) out vec4 outScattering;

void main() {
    vec3 rayDir;
    float d = sceneDistance(ivec2(gl_FragCoord.xy), rayDir);
    vec3 toFace = inWorld - view.eyePosition.xyz;
    float tau = min(length(toFace), d);
    float sign = gl_FrontFacing == (inFrontSign > 0.0) ? 1.0 : -1.0;
    outScattering =
        vec4(sign * directionalF(light.intensity.rgb, light.direction.xyz, rayDir, tau), 0.0);
}
