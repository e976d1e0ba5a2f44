#version 450
#extension GL_GOOGLE_include_directive : require
// BeginAccumulation's depth copy at accumulation resolution (factor f > 1), the one pass that
// reads the engine's depth: the scene distance of accumulation pixel (i, j) is the distance of one
// texel of its f x f block (clamped to the view), un-projected once (one un-projection instead of
// f², the bulk of the pass's work on a CPU rasterizer): the NEAREST texel (smallest depth, or the
// largest with reversed depth) where i + j is even, the FARTHEST where it is odd, a checkerboard.
// Depth grows with distance along every ray and the block's rays are a pixel apart, so these are
// the block's nearest and farthest surfaces. One invocation per accumulation pixel, so the frame's
// fixed cost at 1/2 or 1/4 resolution is a fraction of a full-screen pass; the composite
// un-projects its own pixel's depth.
// Why both: at a silhouette every full-resolution pixel, foreground or background, then finds a
// sample of its own surface in the 2 x 2 footprint of the bilateral upsampling or one block away:
// the nearest blocks hold the occluder (so a thin or near occluder keeps samples of its own and
// does not glow with the long ray behind it), the farthest blocks the background next to it
// (which with nearest-only blocks had to reach up to two blocks away, across the shafts the
// silhouette casts). A sample of the other surface drops out of the bilateral weights. (An
// average would invent a distance belonging to neither surface.)
// The fill fallback's distances (volume/light_volume.h) are the same pass at the fallback's
// resolution: kFactor, its framebuffer pixels per fallback pixel (f k), replaces f.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
layout(set = 0, binding = TYNDALL_BINDING_SCENE_DEPTH) uniform sampler2D engineDepth;
#include "low_resolution.glsl"

layout(location = 0) out float outDistance;
layout(constant_id = 0) const int kFactor = 0; // 0: the accumulation's, view.accumulation.x

void main() {
    int f = kFactor > 0 ? kFactor : int(view.accumulation.x + 0.5);
    ivec2 first = ivec2(gl_FragCoord.xy) * f;
    ivec2 lo = ivec2(view.viewport.xy);
    ivec2 hi = ivec2(view.viewport.xy + view.viewport.zw) - 1;
    bool reversed = view.depthParams.z > 0.5;
    // Farthest blocks compare the other way round.
    bool farthest = ((int(gl_FragCoord.x) + int(gl_FragCoord.y)) & 1) != 0;
    bool larger = reversed != farthest;
    ivec2 chosen = clamp(first, lo, hi);
    float chosenDepth = texelFetch(engineDepth, chosen, 0).r;
    for (int y = 0; y < f; ++y)
        for (int x = 0; x < f; ++x) {
            ivec2 texel = clamp(first + ivec2(x, y), lo, hi);
            float depth = texelFetch(engineDepth, texel, 0).r;
            if (larger ? depth > chosenDepth : depth < chosenDepth)
                chosenDepth = depth, chosen = texel;
        }
    outDistance = engineDepthDistance(chosen, chosenDepth);
}
