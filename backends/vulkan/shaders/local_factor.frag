#version 450
#extension GL_GOOGLE_include_directive : require
// A local light's per-pixel ray data (backends/vulkan/src/lights/local.h): for the ray of
// accumulation pixel (x, y), the one sceneDistance uses, x = b (the foot point's ray parameter),
// y = h (the closest distance to the light), zw = the lit candidate interval [a, e] up to the
// pixel's scene distance (local_light.glsl, litCandidate; a == e when the ray misses it). Every
// pass of the light reads it: one fetch per fragment, and the same interval in all of them, so
// terms beyond it cancel exactly. Written, not blended.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_SCENE_DEPTH // the accumulation distance
#include "scattering.glsl"
#include "scene_distance.glsl"
#include "local_light.glsl"

layout(location = 0) out vec4 outFactor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 v = viewRayThrough(accumulationSamplePosition(pixel));
    vec2 bh = footAndClosest(v);
    outFactor = vec4(bh, litCandidate(v, bh, texelFetch(sceneDepth, pixel, 0).r));
}
