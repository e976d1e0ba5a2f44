#version 450
// The reference pass (docs/benchmark.md): one read of the scene depth per pixel, one RGBA16F
// write. The output depends on the depth so the read cannot be optimized away.
layout(set = 0, binding = 0) uniform sampler2D sceneDepth;
layout(location = 0) out vec4 outColour;
void main() {
    const float d = texelFetch(sceneDepth, ivec2(gl_FragCoord.xy), 0).r;
    outColour = vec4(d, 1.0 - d, d * d, 1.0);
}
