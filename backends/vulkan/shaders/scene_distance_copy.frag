#version 450
#extension GL_GOOGLE_include_directive : require
// BeginAccumulation's depth copy, at framebuffer resolution: the engine's depth (binding 3) read
// once and turned into the distance eye -> scene point (metres, R32F), which the composite (and,
// down-sampled, every accumulation pass) reads instead of un-projecting a depth again. The depth
// texel (x, y) was rendered with the engine's jitter, so it is un-projected at its pixel centre
// minus that jitter with the unjittered matrices.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
layout(set = 0, binding = TYNDALL_BINDING_SCENE_DEPTH) uniform sampler2D engineDepth;

layout(location = 0) out float outDistance;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(engineDepth, pixel, 0).r;
    vec2 position = vec2(pixel) + 0.5 - view.engineJitter.xy;
    vec2 ndc = (position - view.viewport.xy) / view.viewport.zw * 2.0 - 1.0;
    vec4 p = view.inverseViewProjection * vec4(ndc, depth, 1.0);
    outDistance = length(p.xyz / p.w - view.eyePosition.xyz);
}
