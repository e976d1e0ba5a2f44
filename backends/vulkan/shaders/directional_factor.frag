#version 450
#extension GL_GOOGLE_include_directive : require
// The directional light's per-pixel factor (backends/vulkan/src/lights/directional.h):
// K = E Σ σs,i p_i(cos θ) for the ray of accumulation pixel (x, y), the ray sceneDistance uses,
// so F(t) = K (1 - e^{-σt t}) / σt along it. Written, not blended.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_SCENE_DEPTH // declared for scene_distance.glsl; not read here
#include "scattering.glsl"
#include "scene_distance.glsl"

layout(location = 0) out vec4 outFactor;

void main() {
    vec3 rayDir = viewRayThrough(accumulationSamplePosition(ivec2(gl_FragCoord.xy)));
    float cosTheta = clamp(dot(light.direction.xyz, -rayDir), -1.0, 1.0);
    outFactor = vec4(light.intensity.rgb * scatteringPhase(cosTheta), 0.0);
}
