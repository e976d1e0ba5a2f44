#version 450
// The engine's TAA resolve (after Tyndall's composite, so the shafts are resolved with the
// scene): this frame's jittered HDR pixel blended with the history reprojected through the
// depth (camera motion; the town is static), the history clamped to the 3 x 3 neighbourhood of
// the current frame so that disocclusions and moving shafts do not ghost.
layout(set = 0, binding = 0) uniform sampler2D current;
layout(set = 0, binding = 1) uniform sampler2D depth;
layout(set = 0, binding = 2) uniform sampler2D history; // linear filtering
layout(push_constant) uniform Push {
    mat4 reprojection; // this frame's clip -> the previous frame's clip, both unjittered
    vec4 params;       // x: history weight, y: 1 when the history is valid
} push;
layout(location = 0) out vec4 outColor;

// Catmull-Rom history sampling in 9 bilinear taps: a bilinear fetch alone blurs the history a
// little more every frame the camera moves.
vec3 catmullRom(vec2 uv) {
    vec2 size = vec2(textureSize(history, 0));
    vec2 p = uv * size;
    vec2 t1 = floor(p - 0.5) + 0.5;
    vec2 f = p - t1;
    vec2 w0 = f * (-0.5 + f * (1.0 - 0.5 * f));
    vec2 w1 = 1.0 + f * f * (-2.5 + 1.5 * f);
    vec2 w2 = f * (0.5 + f * (2.0 - 1.5 * f));
    vec2 w3 = f * f * (-0.5 + 0.5 * f);
    vec2 w12 = w1 + w2;
    vec2 t0 = (t1 - 1.0) / size, t3 = (t1 + 2.0) / size, t12 = (t1 + w2 / w12) / size;
    vec3 r = texture(history, vec2(t0.x, t0.y)).rgb * w0.x * w0.y
           + texture(history, vec2(t12.x, t0.y)).rgb * w12.x * w0.y
           + texture(history, vec2(t3.x, t0.y)).rgb * w3.x * w0.y
           + texture(history, vec2(t0.x, t12.y)).rgb * w0.x * w12.y
           + texture(history, vec2(t12.x, t12.y)).rgb * w12.x * w12.y
           + texture(history, vec2(t3.x, t12.y)).rgb * w3.x * w12.y
           + texture(history, vec2(t0.x, t3.y)).rgb * w0.x * w3.y
           + texture(history, vec2(t12.x, t3.y)).rgb * w12.x * w3.y
           + texture(history, vec2(t3.x, t3.y)).rgb * w3.x * w3.y;
    return max(r, vec3(0.0));
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(current, 0);
    vec3 c = texelFetch(current, p, 0).rgb;
    vec3 lo = c, hi = c;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
            vec3 n = texelFetch(current, clamp(p + ivec2(x, y), ivec2(0), size - 1), 0).rgb;
            lo = min(lo, n);
            hi = max(hi, n);
        }
    if (push.params.y == 0.0) {
        outColor = vec4(c, 1.0);
        return;
    }
    vec2 ndc = (vec2(p) + 0.5) / vec2(size) * 2.0 - 1.0;
    vec4 previous = push.reprojection * vec4(ndc, texelFetch(depth, p, 0).r, 1.0);
    vec2 uv = (previous.xy / previous.w) * 0.5 + 0.5;
    if (previous.w <= 0.0 || any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) {
        outColor = vec4(c, 1.0);
        return;
    }
    vec3 h = clamp(catmullRom(uv), lo, hi);
    outColor = vec4(mix(c, h, push.params.x), 1.0);
}
