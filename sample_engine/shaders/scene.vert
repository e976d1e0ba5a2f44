#version 450
// Every pass that draws the town's meshes uses this one vertex shader (depth pre-pass, forward
// pass, shadow maps), so the pre-pass and the forward pass compute bit-identical depths and the
// forward pass can test them with EQUAL (one module, the same inputs and state: the same
// depths).
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inAlbedo;
layout(location = 3) in vec2 inUv;
layout(location = 4) in float inMaterial; // -1 opaque, -2 emissive, k >= 0 alpha layer k
layout(push_constant) uniform Push { mat4 viewProjection; } push;
layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec3 outAlbedo;
layout(location = 3) out vec2 outUv;
layout(location = 4) flat out float outMaterial;
void main() {
    outWorld = inPosition;
    outNormal = inNormal;
    outAlbedo = inAlbedo;
    outUv = inUv;
    outMaterial = inMaterial;
    gl_Position = push.viewProjection * vec4(inPosition, 1.0);
}
