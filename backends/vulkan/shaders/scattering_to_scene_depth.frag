#version 450
#extension GL_GOOGLE_include_directive : require
// ScatteringToSceneDepth: +F(d) per pixel, d = the scene distance, F = K (1 - e^{-σt d}) / σt with
// the light's per-pixel factor K (directional_factor.frag). Additive (ONE, ONE).
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_LIGHT_FACTOR
#include "scattering.glsl"

layout(location = 0) out vec4 outScattering;

void main() {
    vec4 factor = texelFetch(lightFactor, ivec2(gl_FragCoord.xy), 0); // K, scene distance
    outScattering = vec4(factor.rgb * transmittanceIntegral(view.extinction.rgb, factor.w), 0.0);
}
