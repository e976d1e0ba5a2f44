#version 450
#extension GL_GOOGLE_include_directive : require
// Froxel grid, pass 3 of 3: each pixel reads the integrated grid at its scene point, bilinear
// between the columns' centres and linear in the slice coordinate between slice boundaries (0 at
// the eye). The transmittance is the homogeneous medium's e^{-σt d}.
#include "peer_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, set = 0, binding = 4) writeonly buffer Result { vec4 result[]; };
layout(std430, set = 0, binding = 5) readonly buffer Froxels { vec4 froxels[]; };

ivec3 grid;

// The integrated in-scatter up to slice boundary b (0: the eye) of column c.
vec3 boundary(ivec2 c, int b) {
    if (b <= 0) return vec3(0.0);
    return froxels[(uint(b - 1) * uint(grid.y) + uint(c.y)) * uint(grid.x) + uint(c.x)].rgb;
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = ivec2(peer.frame.xy + 0.5);
    if (pixel.x >= size.x || pixel.y >= size.y) return;
    grid = ivec3(peer.froxelGrid.xyz + 0.5);
    float d = pixelDistance(pixel);
    vec3 ray = viewRayThrough(vec2(pixel) + 0.5);
    float s = clamp(depthSlice(d * dot(ray, peer.viewAxis.xyz)), 0.0, float(grid.z));
    int b0 = min(int(s), grid.z - 1);
    float fs = s - float(b0);
    vec2 c = clamp((vec2(pixel) + 0.5) / peer.froxelGrid.w - 0.5, vec2(0.0), vec2(grid.xy - 1));
    ivec2 c0 = min(ivec2(c), max(grid.xy - 2, ivec2(0)));
    ivec2 c1 = min(c0 + 1, grid.xy - 1);
    vec2 f = c - vec2(c0);
    vec3 v00 = mix(boundary(c0, b0), boundary(c0, b0 + 1), fs);
    vec3 v10 = mix(boundary(ivec2(c1.x, c0.y), b0), boundary(ivec2(c1.x, c0.y), b0 + 1), fs);
    vec3 v01 = mix(boundary(ivec2(c0.x, c1.y), b0), boundary(ivec2(c0.x, c1.y), b0 + 1), fs);
    vec3 v11 = mix(boundary(c1, b0), boundary(c1, b0 + 1), fs);
    vec3 inScatter = mix(mix(v00, v10, f.x), mix(v01, v11, f.x), f.y);
    uint index = uint(pixel.y * size.x + pixel.x);
    result[2u * index] = vec4(inScatter, 0.0);
    result[2u * index + 1u] = vec4(exp(-view.extinction.rgb * d), 0.0);
}
