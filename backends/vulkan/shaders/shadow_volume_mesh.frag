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
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_LIGHT_FACTOR
#include "scattering.glsl"

layout(location = 0) centroid in vec3 inWorld; // centroid: see shadow_volume_mesh.vert
layout(location = 1) flat in float inFrontSign;
layout(location = 0) out vec4 outScattering;

void main() {
    // K and the scene distance d in one fetch; the same K, d and transmittance integral as
    // ScatteringToSceneDepth's, so a face beyond the scene (tau = d) cancels its term exactly.
    vec4 factor = texelFetch(lightFactor, ivec2(gl_FragCoord.xy), 0);
    vec3 toFace = inWorld - view.eyePosition.xyz;
    float tau = min(length(toFace), factor.w);
    float sign = gl_FrontFacing == (inFrontSign > 0.0) ? 1.0 : -1.0;
    outScattering = vec4(sign * factor.rgb * transmittanceIntegral(view.extinction.rgb, tau), 0.0);
}
