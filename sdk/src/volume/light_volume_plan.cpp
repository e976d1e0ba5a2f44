#include "light_volume_plan.h"

#include <algorithm>

namespace tyndall::detail {

GridAxis planGridAxis(uint32_t texels, uint32_t strideNumerator, uint32_t strideDenominator) {
    // Interior lines run from the first texel centre to the last (texels - 1 intervals), the last
    // one clamped onto the last centre; the border bands add one cell each side, and a half-texel
    // grid one more of zero width (its line 1 on the border too, backend.h), which puts its even
    // lines on the texel centres. Three cells is the least that still reproduces a flat, tilted
    // surface.
    const uint32_t intervals = std::max<uint32_t>(texels, 2) - 1;
    GridAxis axis;
    axis.strideNumerator = strideNumerator;
    axis.strideDenominator = strideDenominator;
    const uint32_t interior =
        (intervals * strideDenominator + strideNumerator - 1) / strideNumerator;
    axis.cells = std::max<uint32_t>(interior + 1 + strideDenominator, 3);
    return axis;
}

namespace {

MeshPlan plan(const ShadowMapElement& element, const VolumeDesc& volume, uint32_t refine) {
    uint32_t numerator = 1, denominator = 1;
    if (volume.tessellationQuality == TessellationQuality::High) denominator = 2;
    if (volume.tessellationQuality == TessellationQuality::Low) numerator = 2;
    // `refine` times finer (a power of two): the stride numerator / denominator divided by it.
    if (numerator % refine == 0) numerator /= refine;
    else denominator *= refine;
    const uint32_t cap =
        std::max<uint32_t>(std::min(volume.maxMeshResolution, kMaxVolumeMeshCells), 3);
    GridAxis u = planGridAxis(element.width, numerator, denominator);
    GridAxis v = planGridAxis(element.height, numerator, denominator);
    // Doubling the stride keeps every interior line on a texel centre (or midpoint, from 1/2).
    while ((u.cells > cap || v.cells > cap) && (u.cells > 3 || v.cells > 3)) {
        if (denominator > 1) denominator /= 2;
        else numerator *= 2;
        u = planGridAxis(element.width, numerator, denominator);
        v = planGridAxis(element.height, numerator, denominator);
    }
    MeshPlan p;
    p.mesh = VolumeMesh::TiledHeightfield;
    p.cellsU = u.cells;
    p.cellsV = v.cells;
    p.strideNumerator = numerator;
    p.strideDenominator = denominator;
    p.tilesU = (p.cellsU + kVolumeTileCells - 1) / kVolumeTileCells;
    p.tilesV = (p.cellsV + kVolumeTileCells - 1) / kVolumeTileCells;
    return p;
}

} // namespace

MeshPlan planLightVolume(const ShadowMapElement& element, const VolumeDesc& volume) {
    return plan(element, volume, 1);
}

MeshPlan planElementVolume(const ShadowMapDesc& desc, uint32_t element, const VolumeDesc& volume) {
    const bool paraboloid = desc.layout == ShadowMapLayout::DualParaboloid;
    // The twist rule cannot judge a paraboloid's tiles (its mapping is not projective, and its
    // grid is already twice as fine), so where the rule is asked for, such an element gets the
    // grid the rule leaves wherever no twist is seen: TessellationQuality::Medium's.
    if (paraboloid && volume.twistTolerance > 0.0f &&
        volume.tessellationQuality == TessellationQuality::High) {
        VolumeDesc centres = volume;
        centres.tessellationQuality = TessellationQuality::Medium;
        return plan(desc.elements[element], centres, 2);
    }
    return plan(desc.elements[element], volume, paraboloid ? 2 : 1);
}

void gridLinePosition(const MeshPlan& plan, uint32_t line, uint32_t texels, uint32_t* numerator,
                      uint32_t* denominator) {
    // Lines before the first interior one lie on the border, at the first centre's coordinate.
    const uint64_t n =
        uint64_t(line > plan.strideDenominator ? line - plan.strideDenominator : 0) *
        plan.strideNumerator;
    const uint64_t last = uint64_t(texels - 1) * plan.strideDenominator;
    *numerator = uint32_t(std::min(n, last));
    *denominator = plan.strideDenominator;
}

} // namespace tyndall::detail
