#version 450
#extension GL_GOOGLE_include_directive : require
// Froxel grid, pass 2 of 3: front-to-back integration per column, energy conserving (Hillaire
// 2015): slice k of length Δ along the column's ray adds T · S · (1 - e^{-σt Δ}) / σt and
// multiplies T by e^{-σt Δ}. Each cell is overwritten with the in-scatter from the eye to its
// slice's far boundary.
#include "peer_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, set = 0, binding = 5) buffer Froxels { vec4 froxels[]; };

void main() {
    ivec2 column = ivec2(gl_GlobalInvocationID.xy);
    ivec3 grid = ivec3(peer.froxelGrid.xyz + 0.5);
    if (column.x >= grid.x || column.y >= grid.y) return;
    vec3 ray = viewRayThrough((vec2(column) + 0.5) * peer.froxelGrid.w);
    float axial = dot(ray, peer.viewAxis.xyz);
    vec3 sigmaT = view.extinction.rgb;
    vec3 transmittance = vec3(1.0), inScatter = vec3(0.0);
    float near = 0.0;
    uint sliceStride = uint(grid.x) * uint(grid.y);
    uint index = uint(column.y) * uint(grid.x) + uint(column.x);
    for (int k = 0; k < grid.z; ++k, index += sliceStride) {
        float far = sliceDepth(float(k + 1));
        float sliceLength = (far - near) / axial;
        inScatter +=
            transmittance * froxels[index].rgb * transmittanceIntegral(sigmaT, sliceLength);
        transmittance *= exp(-sigmaT * sliceLength);
        froxels[index] = vec4(inScatter, 0.0);
        near = far;
    }
}
