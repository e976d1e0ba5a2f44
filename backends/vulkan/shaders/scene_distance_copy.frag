#version 450
#extension GL_GOOGLE_include_directive : require
// BeginAccumulation's depth copy at full accumulation resolution (factor 1): the engine's depth
// (binding 3) read once and turned into the distance eye -> scene point (metres, R32F), which
// every accumulation pass reads instead of un-projecting a depth again (distance_downsample.frag
// does the same for factors 2 and 4).
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
layout(set = 0, binding = TYNDALL_BINDING_SCENE_DEPTH) uniform sampler2D engineDepth;

#include "low_resolution.glsl"

layout(location = 0) out float outDistance;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    outDistance = engineDepthDistance(pixel, texelFetch(engineDepth, pixel, 0).r);
}
