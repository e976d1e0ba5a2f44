#version 450
#extension GL_GOOGLE_include_directive : require
// BeginAccumulation's depth copy at accumulation resolution (factor f > 1), the one pass that
// reads the engine's depth: the scene distance of accumulation pixel (i, j) is the distance of the
// NEAREST texel of its f x f block (clamped to the view): the smallest depth, or the largest with
// reversed depth, un-projected once (depth grows with distance along every ray and the block's
// rays are a pixel apart, so that is the block's nearest surface; one un-projection instead of
// f², the bulk of the pass's work on a CPU rasterizer). One invocation per
// accumulation pixel, so the frame's fixed cost at 1/2 or 1/4 resolution is a fraction of a
// full-screen pass; the composite un-projects its own pixel's depth.
// Why the minimum: a block straddling a silhouette then takes the foreground, so no low-resolution
// sample integrates the long ray behind a thin or near occluder into pixels of that occluder
// (which would glow). Background pixels next to the silhouette lose their block but find
// neighbours at their own distance, which the bilateral upsampling picks; foreground pixels always
// find their own. (An average would invent a distance belonging to neither surface.)
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
layout(set = 0, binding = TYNDALL_BINDING_SCENE_DEPTH) uniform sampler2D engineDepth;
#include "low_resolution.glsl"

layout(location = 0) out float outDistance;

void main() {
    int f = int(view.accumulation.x + 0.5);
    ivec2 first = ivec2(gl_FragCoord.xy) * f;
    ivec2 lo = ivec2(view.viewport.xy);
    ivec2 hi = ivec2(view.viewport.xy + view.viewport.zw) - 1;
    bool reversed = view.depthParams.z > 0.5;
    ivec2 nearest = clamp(first, lo, hi);
    float nearestDepth = texelFetch(engineDepth, nearest, 0).r;
    for (int y = 0; y < f; ++y)
        for (int x = 0; x < f; ++x) {
            ivec2 texel = clamp(first + ivec2(x, y), lo, hi);
            float depth = texelFetch(engineDepth, texel, 0).r;
            if (reversed ? depth > nearestDepth : depth < nearestDepth)
                nearestDepth = depth, nearest = texel;
        }
    outDistance = engineDepthDistance(nearest, nearestDepth);
}
