#version 450
// Depth pre-pass and shadow passes: alpha-tested foliage discards where its leaf pattern is
// empty, the same texture and threshold in both, so shafts through the crown match its image.
layout(set = 0, binding = 0) uniform sampler2DArray leaves;
// Declared so that the interface matches the shared vertex shader's outputs.
layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inAlbedo;
layout(location = 3) in vec2 inUv;
layout(location = 4) flat in float inMaterial;
void main() {
    if (inMaterial >= 0.0 && texture(leaves, vec3(inUv, inMaterial)).r < 0.5) discard;
}
