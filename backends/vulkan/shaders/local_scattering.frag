#version 450
#extension GL_GOOGLE_include_directive : require
// ScatteringToSceneDepth of a local light: the in-scattering over the whole lit candidate
// interval of the pixel's ray, which the light's factor pass integrated (local_factor.frag,
// target 1). Additive (ONE, ONE).
#include "constants.glsl"
TYNDALL_DECLARE_LIGHT_INTEGRAL

layout(location = 0) out vec4 outScattering;

void main() {
    outScattering = vec4(texelFetch(lightIntegral, ivec2(gl_FragCoord.xy), 0).rgb, 0.0);
}
