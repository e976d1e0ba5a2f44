// What each preset trades (the measured front: docs/benchmark.md). Two things cost: the pixels
// the light volume covers, times its overdraw, and the triangles it is drawn with. The
// accumulation resolution divides the first (the talk: the library runs at 1/2 to 1/4
// resolution, bilateral upsampling keeping silhouettes); the tiled mesh's view-dependent levels
// (targetRayResolution) and flat tiles cut the second, the grid density (tessellationQuality) sets
// the detail it can keep, and High's twist rule keeps the finer grid only where it is seen and
// the frame can afford it. Ultra is the reference the others trade against: full resolution, a grid
// line on every texel centre and midway, nothing coarsened up to a bound on one light's fill.
// The full-resolution presets bound what one light's volume may cost (VolumeDesc::fillBudget,
// 32 million fragments). At 1080p the foliage at a low sun is about 74; every other case of the
// suite is at most about 5.4 at 1080p and 22 at 2160p, and the default town with its tree is 16
// to 24 at 1080p. A light over it is accumulated at a quarter of the resolution at High and at
// half at Ultra (ContextDesc::fillFallback): on the foliage at 1080p that halves High's time at
// 64 % of its SMAPE, and Ultra's at 1.9 % against 1.1 % (within its bound of 2 %)
// (docs/benchmark.md, "The fill fallback"). The temporal filter stays off in the
// presets: it needs the engine's previous view-projection every frame (ViewerDesc), so turning
// it on is the engine's decision; presetPostprocess sets the factor it then uses.
#include "tyndall/presets.h"

namespace tyndall {

const char* toString(Quality quality) {
    switch (quality) {
    case Quality::Low: return "Low";
    case Quality::Medium: return "Medium";
    case Quality::High: return "High";
    case Quality::Ultra: return "Ultra";
    }
    return "Unknown";
}

ContextDesc presetContext(Quality quality, uint32_t framebufferWidth, uint32_t framebufferHeight) {
    ContextDesc desc;
    desc.framebufferWidth = framebufferWidth;
    desc.framebufferHeight = framebufferHeight;
    switch (quality) {
    case Quality::Low: desc.downsample = DownsampleMode::Quarter; break;
    case Quality::Medium: desc.downsample = DownsampleMode::Half; break;
    case Quality::High:
        desc.downsample = DownsampleMode::Full;
        desc.fillFallback = DownsampleMode::Quarter;
        break;
    case Quality::Ultra:
        desc.downsample = DownsampleMode::Full;
        desc.fillFallback = DownsampleMode::Half;
        break;
    }
    desc.msaaSamples = 1;
    desc.temporalFilter = false;
    return desc;
}

VolumeDesc presetVolume(Quality quality) {
    // The grid density sets what the volume can represent (a line on every other texel centre,
    // TessellationQuality::Low, loses occluders thinner than two texels; on a 1080p view that
    // cost Low up to 5x the error of Medium's grid for 15 % of its time, docs/benchmark.md); targetRayResolution sets how far the view may coarsen it where cells look small;
    // flatTolerance how far from a plane a tile may be and still be drawn as one quad. Ultra never
    // coarsens a tile that is not flat: it is the preset that keeps the method exact. High draws
    // Ultra's half-texel grid but keeps the midpoints only in the tiles whose cells' twist a view
    // ray sees (twistTolerance: a sliver run above 0.1 of the tile's view depth), and only while
    // the light volume's estimated fill is within 8 views (twistFillBudget): on the conformance
    // cases at their stored size the estimate is 0.4 to 2.6 views everywhere but the foliage
    // (35 on sunset_woods, 84 on cascaded_woods), so High refines the box and building
    // silhouettes a low sun stretches across the map (sun_at_horizon's p99 at 1080p 4.6 % ->
    // 0.88 %) and leaves the foliage, where refining every leaf cost what Ultra does, on the
    // texel centres (docs/benchmark.md, "High: midpoints where the twist is seen, within a fill
    // budget"). Local
    // lights: the solver budget picks the point table where its derived bound allows (isotropic
    // 6.2e-3, Rayleigh 8.6e-3, Henyey-Greenstein g = 0.5 2.1e-2 of a whole ray: worst cases at
    // the table's corners), the panels set the numerical rule's cost elsewhere. Measured on the
    // local-light cases, the table at High (2.5e-2: every term up to HG 0.5) is as accurate as
    // 12 Simpson panels or better and up to 2.4 times faster; at Ultra 24 panels are more accurate
    // on a spot through a window (p99 0.26 % against 0.8 %), so Ultra keeps the numerical rule
    // (docs/accuracy.md "Local lights on the GPU"). Low's 6 panels: with 4, the rule's own error on
    // the lights the table cannot take (attenuation, Variable and narrow Fixed spots) was Low's
    // largest on night_lamps (1080p: p99 23.5 %, against 10.2 % with 6 and 5.8 % with 8).
    VolumeDesc desc;
    desc.maxMeshResolution = kMaxVolumeMeshCells;
    switch (quality) {
    case Quality::Low:
        desc.solverErrorBudget = 5e-2f;
        desc.integrationPanels = 6;
        desc.tessellationQuality = TessellationQuality::Medium;
        desc.targetRayResolution = 8.0f;
        desc.flatTolerance = 1e-5f;
        break;
    case Quality::Medium:
        desc.solverErrorBudget = 5e-2f;
        desc.integrationPanels = 8;
        desc.tessellationQuality = TessellationQuality::Medium;
        desc.targetRayResolution = 4.0f;
        desc.flatTolerance = 4e-6f;
        break;
    case Quality::High:
        desc.solverErrorBudget = 2.5e-2f;
        desc.integrationPanels = 12;
        desc.tessellationQuality = TessellationQuality::High;
        desc.targetRayResolution = 1.0f;
        desc.flatTolerance = 1e-6f;
        desc.twistTolerance = 0.1f;
        desc.twistFillBudget = 8.0f;
        desc.fillBudget = 32.0f;
        break;
    case Quality::Ultra:
        desc.solverErrorBudget = 2e-3f;
        desc.integrationPanels = 24;
        desc.tessellationQuality = TessellationQuality::High;
        desc.targetRayResolution = 0.0f;
        desc.flatTolerance = 1e-6f;
        desc.fillBudget = 32.0f;
        break;
    }
    return desc;
}

PostprocessDesc presetPostprocess(Quality quality) {
    // The history weight used where the engine turns the temporal filter on: the coarser the
    // accumulation, the more a sub-pixel jitter moves its samples, the longer the history it
    // needs to average them (the talk: a 1-pixel flicker becomes 4 x 4 at quarter resolution).
    PostprocessDesc desc;
    switch (quality) {
    case Quality::Low: desc.temporalFactor = 0.9f; break;
    case Quality::Medium: desc.temporalFactor = 0.85f; break;
    case Quality::High: desc.temporalFactor = 0.8f; break;
    case Quality::Ultra: desc.temporalFactor = 0.0f; break; // full resolution: no jitter to hide
    }
    desc.upsampleQuality = UpsampleQuality::Bilateral;
    desc.blendFactor = 1.0f;
    return desc;
}

} // namespace tyndall
