#version 450
#extension GL_GOOGLE_include_directive : require
// BeginAccumulation, accumulation resolution (factor f > 1): the scene distance of accumulation
// pixel (i, j) is the MINIMUM over its f x f block of framebuffer distances (clamped to the view).
// Why the minimum: a block straddling a silhouette then takes the foreground, so no low-resolution
// sample integrates the long ray behind a thin or near occluder into pixels of that occluder
// (which would glow). Background pixels next to the silhouette lose their block but find
// neighbours at their own distance, which the bilateral upsampling picks; foreground pixels always
// find their own. (An average would invent a distance belonging to neither surface.)
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_SCENE_DEPTH // the framebuffer-resolution distance

layout(location = 0) out float outDistance;

void main() {
    int f = int(view.accumulation.x + 0.5);
    ivec2 first = ivec2(gl_FragCoord.xy) * f;
    ivec2 lo = ivec2(view.viewport.xy);
    ivec2 hi = ivec2(view.viewport.xy + view.viewport.zw) - 1;
    float d = 3.4e38;
    for (int y = 0; y < f; ++y)
        for (int x = 0; x < f; ++x)
            d = min(d, texelFetch(sceneDepth, clamp(first + ivec2(x, y), lo, hi), 0).r);
    outDistance = d;
}
