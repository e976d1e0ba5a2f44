#version 450
#extension GL_GOOGLE_include_directive : require
// Froxel grid, pass 1 of 3: light injection (Wronski 2014; Unreal's and Frostbite's volumetric
// fog). One thread per cell of the frustum-aligned grid: the cell's sample point (its column's
// ray through the centre of its tile of pixels, at the middle of its exponential depth slice,
// moved by the frame's jitter when temporal) gets Σ_lights E · V · Σ σs,i p_i(θ) (local lights:
// also their emission and the light-to-cell transmittance), visibility from the same shadow maps,
// one sample per cell.
//
// Temporal reprojection (froxelJitter.w > 0): the cell's centre, not its jittered sample point,
// is carried into the history's froxel coordinates through the previous view-projection and the
// history read there trilinearly between cell centres; the cell keeps
// mix(sample, history, weight). Where the centre falls outside the history's grid (or behind its
// eye) nothing is known of it there: the cell keeps its own sample.
#include "peer_common.glsl"

layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;
layout(std430, set = 0, binding = 5) buffer Froxels { vec4 froxels[]; };
layout(std430, set = 0, binding = 6) readonly buffer History { vec4 history[]; };

ivec3 grid;

vec3 historyCell(ivec3 c) {
    return history[(uint(c.z) * uint(grid.y) + uint(c.y)) * uint(grid.x) + uint(c.x)].rgb;
}

// The history at camera-relative point p: false where p lies outside the history's grid.
bool reprojected(vec3 p, out vec3 value) {
    value = vec3(0.0);
    vec4 clip = peer.historyViewProjection * vec4(p, 1.0);
    if (!(clip.w > 0.0)) return false;
    // The inverse of viewRayThrough's framebuffer → NDC map, then cells; the grids match (a
    // history is kept per setting and frame size).
    vec2 framebuffer = (clip.xy / clip.w * 0.5 + 0.5) * view.viewport.zw + view.viewport.xy;
    float depth = dot(p + peer.historyOffset.xyz, peer.historyAxis.xyz);
    if (!(depth > 0.0)) return false;
    // Cell-centre coordinates: cell i's centre at i.
    vec3 g = vec3(framebuffer / peer.froxelGrid.w, depthSlice(depth)) - 0.5;
    if (any(lessThan(g, vec3(-0.5))) || any(greaterThan(g, vec3(grid) - 0.5))) return false;
    g = clamp(g, vec3(0.0), vec3(grid - 1));
    ivec3 i0 = min(ivec3(g), max(grid - 2, ivec3(0)));
    ivec3 i1 = min(i0 + 1, grid - 1);
    vec3 f = g - vec3(i0);
    vec3 x00 = mix(historyCell(i0), historyCell(ivec3(i1.x, i0.y, i0.z)), f.x);
    vec3 x10 = mix(historyCell(ivec3(i0.x, i1.y, i0.z)), historyCell(ivec3(i1.x, i1.y, i0.z)), f.x);
    vec3 x01 = mix(historyCell(ivec3(i0.x, i0.y, i1.z)), historyCell(ivec3(i1.x, i0.y, i1.z)), f.x);
    vec3 x11 = mix(historyCell(ivec3(i0.x, i1.y, i1.z)), historyCell(i1), f.x);
    value = mix(mix(x00, x10, f.y), mix(x01, x11, f.y), f.z);
    return true;
}

void main() {
    ivec3 cell = ivec3(gl_GlobalInvocationID);
    grid = ivec3(peer.froxelGrid.xyz + 0.5);
    if (cell.x >= grid.x || cell.y >= grid.y || cell.z >= grid.z) return;
    vec3 jitter = peer.froxelJitter.xyz;
    vec3 ray = viewRayThrough((vec2(cell.xy) + 0.5 + jitter.xy) * peer.froxelGrid.w);
    float axial = dot(ray, peer.viewAxis.xyz);
    float viewDepth = sliceDepth(float(cell.z) + 0.5 + jitter.z);
    vec3 p = ray * (viewDepth / axial);
    vec3 s = vec3(0.0);
    int lights = lightCount();
    for (int l = 0; l < lights; ++l)
        s += isLocal(l) ? localInScatter(l, p, ray)
                        : lightPhase(l, ray) * lightVisibility(l, p, viewDepth);
    float weight = peer.froxelJitter.w;
    if (weight > 0.0) {
        vec3 centreRay = viewRayThrough((vec2(cell.xy) + 0.5) * peer.froxelGrid.w);
        vec3 centre = centreRay * (sliceDepth(float(cell.z) + 0.5) /
                                   dot(centreRay, peer.viewAxis.xyz));
        vec3 past;
        if (reprojected(centre, past)) s = mix(s, past, weight);
    }
    froxels[(uint(cell.z) * uint(grid.y) + uint(cell.y)) * uint(grid.x) + uint(cell.x)] =
        vec4(s, 0.0);
}
