#version 450
// The DualParaboloid shadow pass's vertex shader: the paraboloid mapping is not a projective
// transform, so it is applied here per vertex (to a finely tessellated copy of the casters,
// SceneMeshes::paraboloid) with clip w = 1. A view-space point v of the hemisphere looking down
// +z maps to (x, y) = v.xy / (|v| + v.z), depth (|v| - zNear) / (zFar - zNear)
// (docs/conventions.md); depth clamping is off, so what lies nearer than zNear or beyond zFar is
// clipped. The other hemisphere is clipped at v.z = -|v|/2: the texels outside the unit disc hold
// the directions beyond the rim (the square's corners reach v.z = -|v|/3), as the conformance
// baker stores them, so filtering at the rim reads real depths, and the mapping's singularity
// (v.z = -|v|) stays far outside the clipped region.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inAlbedo;
layout(location = 3) in vec2 inUv;
layout(location = 4) in float inMaterial; // -1 opaque, -2 emissive, k >= 0 alpha layer k
layout(push_constant) uniform Push {
    mat4 view;   // world -> the hemisphere's view space
    vec4 planes; // x zNear, y zFar of the light
} push;
layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec3 outAlbedo;
layout(location = 3) out vec2 outUv;
layout(location = 4) flat out float outMaterial;
out gl_PerVertex {
    vec4 gl_Position;
    float gl_ClipDistance[1];
};
void main() {
    outWorld = inPosition;
    outNormal = inNormal;
    outAlbedo = inAlbedo;
    outUv = inUv;
    outMaterial = inMaterial;
    vec3 v = (push.view * vec4(inPosition, 1.0)).xyz;
    float r = length(v);
    gl_ClipDistance[0] = v.z + 0.5 * r;
    // Clipped vertices keep a finite position (the clipper interpolates it).
    vec2 xy = v.xy / max(r + v.z, 1e-4 * max(r, 1e-6));
    gl_Position = vec4(xy, (r - push.planes.x) / (push.planes.y - push.planes.x), 1.0);
}
