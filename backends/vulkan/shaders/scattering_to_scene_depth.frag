#version 450
#extension GL_GOOGLE_include_directive : require
// ScatteringToSceneDepth: +F(d) per pixel, d = the scene distance. Additive (ONE, ONE).
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_SCENE_DEPTH
#include "scattering.glsl"
#include "scene_distance.glsl"

layout(location = 0) out vec4 outScattering;

void main() {
    vec3 rayDir;
    float d = sceneDistance(ivec2(gl_FragCoord.xy), rayDir);
    outScattering = vec4(directionalF(light.intensity.rgb, light.direction.xyz, rayDir, d), 0.0);
}
