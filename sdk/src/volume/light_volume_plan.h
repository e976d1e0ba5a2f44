// The light volume of one shadow element: how finely its grid samples the shadow map and how the
// grid is cut into the tiles the backend classifies on the GPU (backend.h,
// VolumeMesh::TiledHeightfield). Pure functions, testable on the CPU.
#pragma once

#include "tyndall/backend.h"
#include "tyndall/shadow_map.h"
#include "tyndall/volume.h"

namespace tyndall::detail {

// One axis of the grid over `texels` texels: its cells and the texel stride between interior lines.
struct GridAxis {
    uint32_t cells = 0;
    uint32_t strideNumerator = 1, strideDenominator = 1;
};

// The tessellation quality's stride (1/2, 1 or 2 texels), doubled until the grid fits
// min(maxMeshResolution, kMaxVolumeMeshCells) cells; the same stride on both axes so cells stay
// square in texels.
GridAxis planGridAxis(uint32_t texels, uint32_t strideNumerator, uint32_t strideDenominator);
MeshPlan planLightVolume(const ShadowMapElement& element, const VolumeDesc& volume);
// The plan of element `element` of `desc`: planLightVolume, except that a DualParaboloid element
// takes cells half as wide as its tessellation quality's (quarter texels at High, half texels at
// Medium): its mapping is not projective, so a bilinear patch of the canonical surface bends in
// world space, and two triangles per half texel left 0.094 % SMAPE, 2.4 % p99 on
// lamp_fence_paraboloid at Ultra (0.024 %, 0.56 % at quarter texels).
MeshPlan planElementVolume(const ShadowMapDesc& desc, uint32_t element, const VolumeDesc& volume);

// Texel-centre coordinate of interior grid line j (strideDenominator <= j < cells) as numerator /
// denominator (0 for the border lines before it): the lines of a whole stride are texel centres
// exactly, a half-texel grid's even ones.
void gridLinePosition(const MeshPlan& plan, uint32_t line, uint32_t texels, uint32_t* numerator,
                      uint32_t* denominator);

} // namespace tyndall::detail
