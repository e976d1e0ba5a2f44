#version 450
// The lit forward pass in linear HDR (W m^-2 sr^-1): grey-diffuse surfaces under the sun (4
// cascades, array or atlas), two omni lamps (cube maps or dual paraboloids) and a spot, all shadowed by the engine's own maps, plus
// ambient. Depth test EQUAL against the pre-pass, so foliage needs no discard here.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(set = 0, binding = 1) uniform sampler2DArray sunShadow;
layout(set = 0, binding = 2) uniform sampler2DArray lampShadow0;
layout(set = 0, binding = 3) uniform sampler2DArray lampShadow1;
layout(set = 0, binding = 4) uniform sampler2D spotShadow;
layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inAlbedo;
layout(location = 3) in vec2 inUv;
layout(location = 4) flat in float inMaterial;
layout(location = 0) out vec4 outColor;

const float PI = 3.14159265;

// 2 x 2 percentage-closer filter of a standard-depth element at clip position `clip`: the element
// is the texel rectangle `rect` (offset xy, size zw) of layer `layer`, clamped to its edge texels.
float pcfArray(sampler2DArray map, vec3 clip, float layer, vec4 rect, float bias) {
    vec2 size = rect.zw;
    vec2 st = (clip.xy * 0.5 + 0.5) * size - 0.5;
    vec2 base = floor(st), f = st - base;
    float lit[4];
    for (int i = 0; i < 4; ++i) {
        vec2 t = clamp(base + vec2(i & 1, i >> 1), vec2(0), size - 1.0) + rect.xy;
        float d = texelFetch(map, ivec3(t, layer), 0).r;
        lit[i] = clip.z - bias <= d ? 1.0 : 0.0;
    }
    return mix(mix(lit[0], lit[1], f.x), mix(lit[2], lit[3], f.x), f.y);
}
float pcf2D(sampler2D map, vec3 clip, float bias) {
    vec2 size = vec2(textureSize(map, 0));
    vec2 st = (clip.xy * 0.5 + 0.5) * size - 0.5;
    vec2 base = floor(st), f = st - base;
    float lit[4];
    for (int i = 0; i < 4; ++i) {
        vec2 t = clamp(base + vec2(i & 1, i >> 1), vec2(0), size - 1.0);
        float d = texelFetch(map, ivec2(t), 0).r;
        lit[i] = clip.z - bias <= d ? 1.0 : 0.0;
    }
    return mix(mix(lit[0], lit[1], f.x), mix(lit[2], lit[3], f.x), f.y);
}

// Receivers are pushed off their surface by about a texel of the map along the normal (normal
// offset), so a surface lit at a grazing angle does not shadow itself (the low sun's acne).
float sunVisibility(vec3 p, vec3 n) {
    float viewDepth = dot(p - frame.eye.xyz, frame.viewAxis.xyz);
    int k = 0;
    while (k < 3 && viewDepth >= frame.cascadeSplits[k]) ++k;
    mat4 m = frame.cascades[k];
    vec4 rect = frame.cascadeRects[k];
    float texel = 2.0 / (length(vec3(m[0][0], m[1][0], m[2][0])) * rect.z);
    vec4 c = m * vec4(p + n * 1.5 * texel, 1.0);
    vec3 clip = c.xyz / c.w;
    if (any(greaterThan(abs(clip.xy), vec2(1.0))) || clip.z > 1.0) return 1.0;
    return pcfArray(sunShadow, clip, frame.cascadeLayers[k], rect, 1e-5);
}

int cubeFace(vec3 d) {
    vec3 a = abs(d);
    if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0 ? 0 : 1;
    if (a.y >= a.z) return d.y >= 0.0 ? 2 : 3;
    return d.z >= 0.0 ? 4 : 5;
}

vec3 lampLight(int i, vec3 p, vec3 n) {
    Lamp lamp = frame.lamps[i];
    if (lamp.intensity.a == 0.0) return vec3(0.0);
    vec3 d = p - lamp.positionRange.xyz;
    float r2 = dot(d, d), r = sqrt(r2);
    if (r > lamp.positionRange.w) return vec3(0.0);
    float res = lamp.shadow.w;
    float texel = 2.0 * r / res;
    vec3 q = p + n * 1.5 * texel;
    vec3 clip;
    float layer = 0.0;
    vec4 rect = vec4(0.0, 0.0, res, res);
    if (lamp.shadow.x == 1.0) { // DualParaboloid: the hemisphere z >= 0 of element 0, else 1
        vec3 v = (lamp.faces[0] * vec4(q, 1.0)).xyz;
        if (v.z < 0.0) {
            v = (lamp.faces[1] * vec4(q, 1.0)).xyz;
            rect.x = res;
        }
        float len = length(v);
        clip = vec3(v.xy / (len + v.z), (len - lamp.shadow.y) / (lamp.shadow.z - lamp.shadow.y));
    } else {
        int face = cubeFace(q - lamp.positionRange.xyz);
        vec4 c = lamp.faces[face] * vec4(q, 1.0);
        clip = c.xyz / c.w;
        layer = float(face);
    }
    float v = i == 0 ? pcfArray(lampShadow0, clip, layer, rect, 1e-4)
                     : pcfArray(lampShadow1, clip, layer, rect, 1e-4);
    float cosine = max(dot(n, -d / r), 0.0);
    return lamp.intensity.rgb / max(r2, 1e-2) * cosine * v;
}

vec3 spotLight(vec3 p, vec3 n) {
    if (frame.spotIntensity.a == 0.0) return vec3(0.0);
    vec3 d = p - frame.spotPositionRange.xyz;
    float r2 = dot(d, d), r = sqrt(r2);
    if (r > frame.spotPositionRange.w) return vec3(0.0);
    float cosAxis = dot(d / r, frame.spotDirectionCos.xyz);
    float cosOuter = frame.spotDirectionCos.w;
    if (cosAxis < cosOuter) return vec3(0.0);
    float x = (cosAxis - cosOuter) / (1.0 - cosOuter);
    float falloff = x * x * (3.0 - 2.0 * x); // SpotFalloffMode::Fixed
    vec4 c = frame.spotMatrix * vec4(p + n * 3.0 * r / float(textureSize(spotShadow, 0).x), 1.0);
    vec3 clip = c.xyz / c.w;
    float v = pcf2D(spotShadow, clip, 1e-4);
    float cosine = max(dot(n, -d / r), 0.0);
    return frame.spotIntensity.rgb / max(r2, 1e-2) * falloff * cosine * v;
}

void main() {
    if (inMaterial == -2.0) { // a lamp's glowing head: its albedo is its radiance
        outColor = vec4(inAlbedo, 1.0);
        return;
    }
    vec3 n = normalize(inNormal);
    if (dot(n, frame.eye.xyz - inWorld) < 0.0) n = -n; // two-sided surfaces
    vec3 l = -normalize(frame.sunDirection.xyz);
    vec3 irradiance = frame.sunIrradiance.rgb * max(dot(n, l), 0.0) * sunVisibility(inWorld, n);
    for (int i = 0; i < MAX_LAMPS; ++i) irradiance += lampLight(i, inWorld, n);
    irradiance += spotLight(inWorld, n);
    outColor = vec4(inAlbedo * (irradiance / PI + frame.ambient.rgb), 1.0);
}
