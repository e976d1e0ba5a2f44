#version 450
#extension GL_GOOGLE_include_directive : require
// Froxel grid, pass 1 of 3: light injection (Wronski 2014; Unreal's and Frostbite's volumetric
// fog). One thread per cell of the frustum-aligned grid: the cell's centre (its column's ray
// through the centre of its tile of pixels, at the middle of its exponential depth slice) gets
// Σ_lights E · V · Σ σs,i p_i(θ) (local lights: also their emission and the light-to-cell
// transmittance), visibility from the same shadow maps, one sample per cell.
#include "peer_common.glsl"

layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;
layout(std430, set = 0, binding = 5) buffer Froxels { vec4 froxels[]; };

void main() {
    ivec3 cell = ivec3(gl_GlobalInvocationID);
    ivec3 grid = ivec3(peer.froxelGrid.xyz + 0.5);
    if (cell.x >= grid.x || cell.y >= grid.y || cell.z >= grid.z) return;
    vec3 ray = viewRayThrough((vec2(cell.xy) + 0.5) * peer.froxelGrid.w);
    float axial = dot(ray, peer.viewAxis.xyz);
    float viewDepth = sliceDepth(float(cell.z) + 0.5);
    vec3 p = ray * (viewDepth / axial);
    vec3 s = vec3(0.0);
    int lights = lightCount();
    for (int l = 0; l < lights; ++l)
        s += isLocal(l) ? localInScatter(l, p, ray)
                        : lightPhase(l, ray) * lightVisibility(l, p, viewDepth);
    froxels[(uint(cell.z) * uint(grid.y) + uint(cell.y)) * uint(grid.x) + uint(cell.x)] =
        vec4(s, 0.0);
}
