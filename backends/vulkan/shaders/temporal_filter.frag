#version 450
#extension GL_GOOGLE_include_directive : require
// TemporalFilter, at accumulation resolution: history' = mix(current, history, temporalFactor).
// The output is in unjittered terms: pixel i stands for the ray through f (i + 0.5) (the current
// jittered sample is its estimate), so the previous output is reprojected from that ray's scene
// point P = dir * d (camera-relative: the eye is the origin) with the previous frame's UNJITTERED
// world -> clip. Rejection: a history tap whose stored distance (alpha) differs from |P -
// previous eye| by more than filterThreshold relative saw another surface (disocclusion) and is
// dropped; the rest is bilinear. The surviving history is clamped to the current 3 x 3
// neighbourhood's range, which bounds any ghost to what the current frame could show.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_COMPOSITE
TYNDALL_DECLARE_ACCUMULATION
TYNDALL_DECLARE_ACCUMULATION_DISTANCE
TYNDALL_DECLARE_HISTORY
#include "scattering.glsl"
#include "low_resolution.glsl"

layout(location = 0) out vec4 outHistory;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 lo, hi;
    accumulationTapRange(lo, hi);
    ivec2 texel = clamp(pixel, lo, hi);
    vec3 current = texelFetch(accumulation, texel, 0).rgb;
    float d = texelFetch(accumulationDistance, texel, 0).r;
    float factor = composite.blend.y;
    vec3 result = current;
    if (composite.history.w > 0.5 && factor > 0.0) {
        float f = view.accumulation.x;
        vec3 P = viewRayThrough((vec2(pixel) + 0.5) * f) * d;
        vec4 clip = composite.previousViewProjection * vec4(P, 1.0);
        if (clip.w > 0.0) {
            // The history's pixels: the previous frame's viewport (dynamic resolution may have
            // changed it), and only its taps hold the previous frame.
            vec4 previous = composite.previousViewport;
            ivec2 previousLo, previousHi;
            tapRange(previous, previousLo, previousHi);
            vec2 position = previous.xy + (clip.xy / clip.w * 0.5 + 0.5) * previous.zw;
            vec2 u = position * view.accumulation.y - 0.5;
            ivec2 base = ivec2(floor(u));
            vec2 w = u - vec2(base);
            float expected = length(P - composite.history.xyz);
            vec3 sum = vec3(0.0);
            float weights = 0.0;
            for (int y = 0; y <= 1; ++y)
                for (int x = 0; x <= 1; ++x) {
                    ivec2 tap = base + ivec2(x, y);
                    if (any(lessThan(tap, previousLo)) || any(greaterThan(tap, previousHi)))
                        continue;
                    vec4 h = texelFetch(history, tap, 0);
                    if (abs(h.a - expected) > composite.blend.z * expected) continue;
                    float tw = (x == 1 ? w.x : 1.0 - w.x) * (y == 1 ? w.y : 1.0 - w.y);
                    sum += tw * h.rgb;
                    weights += tw;
                }
            if (weights > 1e-3) {
                vec3 minimum = current, maximum = current;
                for (int y = -1; y <= 1; ++y)
                    for (int x = -1; x <= 1; ++x) {
                        vec3 c = texelFetch(accumulation, clamp(pixel + ivec2(x, y), lo, hi), 0).rgb;
                        minimum = min(minimum, c);
                        maximum = max(maximum, c);
                    }
                result = mix(current, clamp(sum / weights, minimum, maximum), factor);
            }
        }
    }
    outHistory = vec4(result, d);
}
