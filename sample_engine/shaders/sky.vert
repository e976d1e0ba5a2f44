#version 450
// A full-screen triangle on the far plane (depth exactly 1): drawn with depth test EQUAL after
// the scene, it covers only the pixels no surface wrote.
layout(location = 0) out vec2 outNdc;
void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2) * 2.0 - 1.0;
    outNdc = p;
    gl_Position = vec4(p, 1.0, 1.0);
}
