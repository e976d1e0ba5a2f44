// How finely a light's volume is built and rendered.
#pragma once

#include <cstdint>

namespace tyndall {

// How finely the light-volume mesh samples the shadow map where the view needs its detail. The
// mesh draws each bilinear patch of the canonical visibility surface as triangles; its error
// shrinks with the square of the cell size, its cost grows with the cells drawn.
enum class TessellationQuality : uint32_t {
    Low,    // a grid line on every other texel centre: occluders thinner than 2 texels can vanish
    Medium, // a grid line on every texel centre, each patch drawn as 2 triangles
    High,   // lines on the texel centres and midway between them: about a quarter of Medium's
            // error, 4 × its cells
};

// The light volume's cost follows the pixels it covers, not the shadow map's texels: the grid is
// cut into tiles and each tile is drawn only as finely as the view resolves it (backend.h,
// VolumeMesh::TiledHeightfield).
struct VolumeDesc {
    // Target screen length of a light-volume cell, pixels of the scene target, [0, 64]: tiles whose
    // cells would look smaller are drawn with coarser cells (never coarser than one quad per tile),
    // moving shadow boundaries by up to about that many pixels. 0 (the default: exact) keeps every
    // tile that is not flat at the density of tessellationQuality; the presets set it.
    float targetRayResolution = 0.0f;
    // Upper bound on the grid's cells per side, [1, 8193] (at least 3 are drawn). When the
    // tessellationQuality's grid would exceed it, the texel stride between grid lines doubles until
    // it fits, so the lines stay on texel centres.
    uint32_t maxMeshResolution = 8193;
    // Added to the stored shadow depth before comparing, shadow-map depth units, [0, 1).
    float depthBias = 0.0f;
    // A tile whose texels lie on one plane within this many shadow-depth units is drawn as one
    // quad, [0, 0.01]. The error it admits is a sliver of that thickness over the tile; 0 merges
    // only exactly planar tiles.
    float flatTolerance = 1e-6f;
    // TessellationQuality::High's midpoints only where they are seen, [0, 1]; 0 (the default):
    // everywhere; 0.99 or more: nowhere (every tile on its texel centres). A cell drawn on its
    // four texel centres alone departs from the canonical bilinear surface by up to a quarter of
    // its twist (d00 + d11 - d01 - d10 along the light:
    // an occluder's corner or a silhouette crossing the cell, which a low sun stretches across the
    // map); across such a steep face that moves it sideways by about a quarter texel, a sliver a
    // view ray nearly parallel to the light runs inside for a long way. A tile keeps its
    // midpoints when that run, min(twist / 4, texel / (4 sin angle to the light)), exceeds
    // twistTolerance times the tile's nearest view depth (backend.h); every other tile is drawn
    // on its texel centres, as TessellationQuality::Medium draws it. With a half-texel grid only
    // (TessellationQuality::High, not capped); a dual-paraboloid element, whose tiles the rule
    // cannot judge, is then drawn with TessellationQuality::Medium's grid.
    float twistTolerance = 0.0f;
    // With twistTolerance > 0: the light volume's estimated fill, in views (the area its surface
    // covers on screen, summed over its layers: fragments per pixel), up to which the tiles that
    // twistTolerance selects keep their midpoints; above it none of that light's do, [0, 1e6],
    // 0 (the default): no limit. Refining every seen twist of a scene that is already mostly
    // silhouettes (foliage at a low sun) adds fill where the frame can least afford it; a budget
    // keeps the midpoints for the scenes whose volume is cheap (docs/benchmark.md). The switch is
    // per light and per frame: a view whose fill crosses the budget changes those tiles at once.
    float twistFillBudget = 0.0f;
    // The fill bound, in millions of fragments, [0, 1e6], 0 (the default): none. A directional
    // light whose light volume's estimated fill (twistFillBudget's estimate, in views) times the
    // pixels of the viewport at the accumulation's resolution is over it draws its volume at the
    // resolution of ContextDesc::fillFallback instead. The exact method pays for every layer a
    // view ray crosses, and a light behind dense foliage at a low sun is nearly all layers (about
    // 15 covered layers a pixel against 1 to 2 elsewhere, docs/benchmark.md): the bound caps what
    // such a light costs by giving up resolution where nothing else would help. In fragments,
    // not views: a small frame's fill is cheap whatever its layers, and there the coarser rays
    // would cost accuracy for nothing. Decided on the GPU per light and per frame, with no
    // read-back; a light over the bound compares its twistFillBudget with its fill
    // at the fallback's resolution (fill / k², k the fallback's factor). Ignored by a context
    // whose fillFallback is Full, by local lights, and by cascaded shadow maps (the bound is
    // decided per shadow element, and the scene term it moves is the whole light's). Over the
    // bound, that light is accumulated
    // as a context at the fallback's resolution accumulates it (its scene term moves with its
    // volume), so it gets that resolution's accuracy: measured at 1080p, High's quarter fallback
    // forced onto sunset_town reads 0.29 % / 9.0 % (SMAPE / p99), as Low does
    // (docs/benchmark.md, "The fill fallback"). With the temporal filter on, the fallback's part
    // is not filtered. High and Ultra set 32 million fragments.
    float fillBudget = 0.0f;
    TessellationQuality tessellationQuality = TessellationQuality::Medium;
    // Where the grid's stride is 2 texels or more (TessellationQuality::Low, or a cap), place each
    // vertex at the tent-filtered stored depth over its stride (the talk's shadow-map pre-filter)
    // instead of point-sampling every stride-th texel: occluders smaller than a cell (texel-sized
    // leaves at a low sun) then shade the medium by their coverage, the mean shadowed length along
    // the light being kept, instead of aliasing in and out with the view and the sun. No effect
    // at a stride of one texel or less. Off by default and in the presets: measured at Low on
    // 320 × 180 it lowers sunset_woods' p99 error from 2745 % to 100 % and its relMSE from 16.9 to
    // 6.4, but the mean depth it puts across a building's edge shades a ramp behind it, and the
    // default town scene's SMAPE rises from 6.4 % to 25 % (docs/accuracy.md).
    bool prefilterShadowMap = false;
    // Local lights: the solver's error budget, relative to the light's unattenuated in-scattering
    // along a whole ray ((0, 1]). The core takes the cheapest solver whose derived bound meets it
    // ("model no more than the scene needs", docs/accuracy.md "Local lights"): the point table
    // (two look-ups per channel) for omni lights and spots without falloff, the falloff table
    // (fourteen) for spots with Fixed falloff, when the table's bound is within the budget and
    // its look-ups cost no more than the numerical rule's nodes (BackendInterface::
    // numericalNodeCost); numerical integration otherwise. The choice is reported at
    // Severity::Debug and by getLightReports.
    float solverErrorBudget = 1e-2f;
    // The numerical solver's composite Simpson panels over a ray's lit interval, in the half
    // angle of the scattering (its 1/r² peak absorbed), even, [2, 64]. Its cost per fragment is
    // panels + 1 evaluations of the phase terms.
    uint32_t integrationPanels = 12;
};

} // namespace tyndall
