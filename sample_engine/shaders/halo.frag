#version 450
layout(location = 0) in vec2 inUv;
layout(location = 1) flat in vec3 inColour;
layout(location = 0) out vec4 outColor;
void main() {
    float r2 = dot(inUv, inUv);
    if (r2 >= 1.0) discard;
    outColor = vec4(inColour * (exp(-6.0 * r2) - exp(-6.0)), 0.0);
}
