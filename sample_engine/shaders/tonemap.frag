#version 450
// Exposure (the adapted value) and the ACES filmic fit (Narkowicz 2015) into the display target;
// an sRGB target encodes on store.
layout(set = 0, binding = 0) uniform sampler2D hdr;
layout(std430, set = 0, binding = 1) readonly buffer State { float exposure; float logAverage; } state;
layout(location = 0) out vec4 outColor;
void main() {
    vec3 x = texelFetch(hdr, ivec2(gl_FragCoord.xy), 0).rgb * state.exposure;
    vec3 mapped = clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
    outColor = vec4(mapped, 1.0);
}
