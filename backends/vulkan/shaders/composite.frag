#version 450
#extension GL_GOOGLE_include_directive : require
// Composite with dual-source blending, colour blend (ONE, SRC1_COLOR):
//   result = out0 + scene * out1 = blend (L + fog) + scene ((1 - blend) + blend T),
// T = e^{-sigma_t d}, fog = fogLight sigma_s (1 - e^{-sigma_t d}) / sigma_t (isotropic ambient).
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_COMPOSITE
TYNDALL_DECLARE_SCENE_DEPTH
TYNDALL_DECLARE_ACCUMULATION
#include "scattering.glsl"
#include "scene_distance.glsl"

layout(location = 0, index = 0) out vec4 outRadiance;
layout(location = 0, index = 1) out vec4 outTransmittance;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 rayDir;
    float d = sceneDistance(pixel, rayDir);
    vec3 sigmaT = view.extinction.rgb;
    vec3 T = exp(-sigmaT * d);
    vec3 fog = composite.fogLight.rgb * totalScattering() * transmittanceIntegral(sigmaT, d);
    // Full-resolution accumulation: its pixel (x, y) is the scene target's pixel (x, y).
    vec3 L = texelFetch(accumulation, pixel, 0).rgb;
    float blend = composite.blend.x;
    outRadiance = vec4(blend * (L + fog), 0.0);
    outTransmittance = vec4(vec3(1.0 - blend) + blend * T, 1.0);
}
