#version 450
#extension GL_GOOGLE_include_directive : require
// The directional light's per-pixel factor (backends/vulkan/src/lights/directional.h):
// K = E Σ σs,i p_i(cos θ) for the ray of accumulation pixel (x, y), the ray sceneDistance uses,
// so F(t) = K (1 - e^{-σt t}) / σt along it, and in w the pixel's scene distance d, so the light's
// passes read both with one fetch per fragment. Written, not blended.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_SCENE_DEPTH // the accumulation distance
#include "scattering.glsl"
#include "scene_distance.glsl"

layout(location = 0) out vec4 outFactor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 rayDir = viewRayThrough(accumulationSamplePosition(pixel));
    PhaseAngle angle = phaseAngle(light.direction.xyz, -rayDir);
    outFactor = vec4(light.intensity.rgb * scatteringPhase(angle),
                     texelFetch(sceneDepth, pixel, 0).r);
}
