// The backend interface: the contract a renderer implements to execute Tyndall's work.
//
// The core (API-agnostic) validates descriptors and turns each per-frame call into a list of
// passes: what to draw or dispatch, with which constants, reading and writing which textures. A
// backend records each pass into the engine's command list. Tyndall ships a Vulkan backend
// (backends/vulkan); docs/backend-contract.md says what another one must do, pass by pass.
//
// Lifetime: every pointer inside a PassDesc is valid only during the recordPass call; a backend
// copies what it keeps. Handles (CommandList, TextureHandle) are the backend's own types, passed
// through the core untouched.
#pragma once

#include <cstdint>

#include "tyndall/gpu_constants.h"
#include "tyndall/shadow_map.h"
#include "tyndall/status.h"
#include "tyndall/version.h"

namespace tyndall {

// The engine's command list, as the backend defines it (VkCommandBuffer for Vulkan).
using CommandList = void*;
// An engine texture, as the backend defines it (a tyndall::vk::Texture* for Vulkan).
using TextureHandle = const void*;

// 2: MeshPlan draws instanced strips. 3: the low-resolution pipeline (BeginAccumulation writes the
// distance targets, EndAccumulation resolves MSAA, TemporalFilter, Composite upsamples; the
// accumulation* / engineJitter view fields and the upsample / reprojection composite fields) and
// the tiled, GPU-classified light volume (VolumeMesh::TiledHeightfield, meshLod).
// 4: one backend serves several contexts (createResources returns the context's resources, every
// other entry takes them), PassDesc::lightIndex and BackendResourceDesc::maxLightsPerFrame (each
// constant block is uploaded once per frame), abandonFrame; separate outputs
// (BackendResourceDesc::separateOutputs, PassKind::WriteOutputs, getOutputs); the depth
// conventions (GpuViewConstants::depthParams carries the sky depth every scene depth is clamped
// to).
// 5: cascades (CascadedAtlas, CascadedArray): one ShadowVolumeMesh pass per element
// (PassDesc::shadowElement), each counting only the ray's part inside its split range
// (GpuLightConstants::shadowSplit, viewAxis).
// 6: local lights (spot and omni; Cube and DualParaboloid layouts; GpuLightConstants::localParams,
// spotParams, attenuation, elementPlane), PassKind::PointLightTable, PassDesc::bounds.
// 7: the Fixed spot falloff's table (LightSolver::FalloffTable, localParams.w = 3),
// PassKind::FalloffTable, BackendInterface::numericalNodeCost.
// 8: the half-texel grid's doubled border line and its midpoints only where the twist is seen,
// within a fill budget (GpuLightConstants::meshRefine, VolumeDesc::twistTolerance,
// twistFillBudget, kUnlimitedFillBudget); kMaxVolumeMeshCells 8193.
// 9: the fill fallback (BackendResourceDesc::fillFallbackFactor, GpuLightConstants::meshRefine.z
// and w, VolumeDesc::fillBudget).
constexpr uint32_t kBackendInterfaceVersion = 9;

// ---- GPU constant blocks ------------------------------------------------------------------------
// GpuViewConstants (per frame: viewer and medium), GpuLightConstants (per light) and
// GpuCompositeConstants (filter and composite) are defined, and every field documented (units,
// ranges, the camera-relative frame), in tyndall/gpu_constants.h: std140, vec4 and mat4 members
// only, uploaded verbatim. Shaders include that same file, so C++ and GLSL share one definition.

// ---- Passes -------------------------------------------------------------------------------------

enum class PassKind : uint32_t {
    // Start of a frame: read the engine's scene depth once and write the scene distance targets
    // (the talk's depth copy): the distance from the eye of each framebuffer pixel's depth sample,
    // metres, at full resolution (for the composite) and at accumulation resolution (for the
    // accumulation passes; per accumulation pixel the minimum over its f x f block, so that
    // foreground silhouettes are kept), then clear the accumulation target (rgb = in-scattered
    // radiance, same unit as the output). Reads: sceneDepth. Uses view constants. A backend that
    // keeps per-frame state (timestamp rings) advances it here.
    BeginAccumulation,
    // Full-screen over the accumulation (its resolution, MSAA samples and the scaled, jittered
    // viewport of GpuViewConstants::accumulation): add +F(d) per accumulation pixel, d = its
    // scene distance (the accumulation-resolution distance target; the far plane for sky pixels).
    // Reads: the distance target (sceneDepth is not read). Writes: accumulation (additive). Uses
    // view + light constants. Local lights (localParams.w > 0): F(d) is the in-scattering over
    // the ray's lit candidate interval [a, b] = [0, d] ∩ the range sphere (radius zFar) ∩ the
    // spot's cone, by the solver localParams.w names (docs/backend-contract.md, "Local lights").
    ScatteringToSceneDepth,
    // Rasterize the closed mesh of a light's shadowed region; each fragment adds +F(min(t, d))
    // where the ray enters the region and -F(min(t, d)) where it leaves (whether the outward
    // normal faces the eye; see docs/backend-contract.md for deciding it from the winding).
    // Reads: the accumulation-resolution distance target, shadowMap (texelFetch at texel
    // centres). Writes: accumulation (additive), rasterized like ScatteringToSceneDepth. Uses
    // view + light constants and mesh. Local lights: F(t) is the in-scattering over
    // [a, clamp(t, a, b)], [a, b] the candidate interval of ScatteringToSceneDepth cut to the
    // element's half space (elementPlane), and the vertices that close the grid's columns (walls'
    // far ends, far quads and fans) lie 2 zFar from the light along their ray from it (beyond the
    // range, so the mesh's chords never cut into it); surface vertices stay on the canonical
    // surface, an empty texel's on the far plane (within 2 zFar: ShadowMapDesc validation).
    ShadowVolumeMesh,
    // End of the accumulation: resolve the MSAA samples (average) when msaaSamples > 1 and make
    // the accumulation readable by the filter and composite passes. Draws nothing. Counted in
    // FilterComposite (timestamp 2 is written before it).
    EndAccumulation,
    // Full-screen over the scene target: out = scene · T + L with dual-source blending, T =
    // e^{-σt d}, L upsampled from the accumulation (or the temporal filter's output) per
    // GpuCompositeConstants::upsample, d the pixel's own distance (its sceneDepth un-projected).
    // Reads: sceneDepth, accumulation, the accumulation distance. Writes: sceneTarget. Uses view
    // + composite constants. Recorded only when applyLighting is given a scene target.
    Composite,
    // Only with BackendResourceDesc::temporalHistory, between EndAccumulation and Composite:
    // blends the accumulation with the history reprojected by previousViewProjection (rejected
    // where its distance differs by more than filterThreshold relative, clamped to the 3 x 3
    // neighbourhood of the accumulation), weight temporalFactor, into the next history, which
    // Composite then reads instead of the accumulation. Uses view + composite constants.
    TemporalFilter,
    // Only with BackendResourceDesc::separateOutputs, after TemporalFilter (if any) and before
    // Composite (if any): the composite's two factors written to the context's output textures
    // (getOutputs) instead of being blended, over the viewport rectangle (the rest of each texture
    // is undefined), with the composite's own formula, so that scene · transmittance + inScatter
    // is what Composite writes:
    //   inScatter     rgb = blend · (L + fog),        a = 0
    //   transmittance rgb = (1 − blend) + blend · T,  a = 1
    // Reads: sceneDepth, accumulation (or this frame's history), the accumulation distance.
    // Writes: the two output textures. Uses view + composite constants.
    WriteOutputs,
    // Fill the point-light table (sdk/src/lights/point_light.h, docs/accuracy.md "Point lights")
    // from the view constants' phase terms: texel (i, j) of a 128 x 64 RGBA float texture holds
    // G_k(β_i, τ_j) of phase term k in channel k (0 for unused terms), β_i = (π/2) i / 127,
    // √τ_j / (1 + √τ_j) = j / 63. Recorded once per frame, after BeginAccumulation and before the
    // first local light whose GpuLightConstants::localParams.w is 1 (point table) or 3 (falloff
    // table); that light's passes and the later ones sample it bilinearly. Uses view constants.
    PointLightTable,
    // Compute: fill the Fixed spot falloff's six moment tables (sdk/src/lights/falloff_table.h),
    // G_k(β, τ) = ∫_0^β 2 p_i(cos 2β') m_k(β') e^{-τ tan β'} dβ' with m_1..m_6 = C, S, C², C S, C³,
    // C² S (C = sin 2β, S = −cos 2β), each on the point table's nodes. Recorded once per frame,
    // after this frame's PointLightTable and before the first local light whose localParams.w is
    // 3; that light's passes and the later ones sample it with the point table. Uses view
    // constants.
    FalloffTable,
};

// Which column of FrameTimings a pass is counted in.
enum class TimingStage : uint32_t { Begin, RenderVolume, FilterComposite };

// The light-volume mesh a ShadowVolumeMesh pass draws. The backend generates it (from the vertex
// index) and classifies its tiles on the GPU (it alone sees the shadow map), but its shape and the
// classification rules are fixed here so every backend draws the same surface.
enum class VolumeMesh : uint32_t {
    None,
    // The grid. A (cellsU + 1) × (cellsV + 1) vertex grid over the shadow element in its clip
    // space. Lines j < strideDenominator and cellsU lie on the element's border (u = 0, 1);
    // interior line j (strideDenominator <= j < cellsU) lies at texel-centre coordinate
    // s = min((j - strideDenominator) · stride, texels - 1), stride = strideNumerator /
    // strideDenominator texels (1/4, 1/2, 1, 2, 4 ...), so with a whole stride every interior line
    // is a texel centre, and with 1/2 every even one (line 1 doubles line 0, a column of zero
    // width, so that the levels >= 1 below keep to the centres; likewise for v). Each vertex sits
    // at the canonical (bilinear, edge-clamped) stored depth at its position plus the depth bias,
    // clamped to the far plane; with a whole stride N >= 2 and meshLod.z = 1, at the
    // tent-filtered depth instead: the separable weights (N - |k|) / N² over the texels i0 + k,
    // |k| < N, edge-clamped, around its centre i0 (a partition of unity over the lines, so the
    // mean depth is kept).
    //
    // Tiles. The grid is cut into tiles of kVolumeTileCells × kVolumeTileCells cells (the last
    // row and column of tiles may be narrower), tilesU × tilesV of them. A per-light compute pass
    // gives each tile a level l in [0, kVolumeTileLevels): the tile is drawn with cells of
    // 2^l × 2^l grid cells (its last cell shorter where the tile is), 2 triangles per cell split
    // along the diagonal from (i + 1, k) to (i, k + 1); or culls it:
    //  - culled when the shadowed column under the tile is empty (every vertex on the far plane)
    //    or lies wholly outside one side plane of the view (the volume between the eye and the
    //    near plane is kept: depth clamping draws it; so is a column beyond the sky plane, whose
    //    faces pair with its neighbours');
    //  - the coarsest level when the texels the tile interpolates lie on one plane within
    //    flatTolerance (then one quad is exact); a tile on the element's border only when they
    //    are constant (its border band is edge-clamped, not planar);
    //  - otherwise the coarsest level whose cells still measure at most targetRayResolution
    //    pixels on screen (the bounding box of the tile's surface projected; level 0 when part of
    //    it is behind the eye or targetRayResolution is 0);
    //  - with light.meshRefine.x > 0 (VolumeDesc::twistTolerance; a half-texel grid), a tile
    //    that would be drawn at level 0 is drawn at level 1 (its texel centres alone) unless
    //    min(T / 4, S / (4 sin a)) > meshRefine.x · max(N, 0): T its largest cell twist
    //    |r00 + r11 − r01 − r10| over the texel cells it interpolates, r a texel's depth as the
    //    distance from the point at depth 0 on the tile's centre column (its clip rectangle's
    //    centre) to the point at the texel's depth on it; S the larger distance from the centre
    //    column's point to the points one texel along u and along v, at depths lo and hi (the
    //    tile's least and greatest texel depth); N the least view depth dot(p − eye, viewAxis)
    //    over the corners p of the tile's surface box (clip rectangle × [lo, hi]); a the least
    //    angle between the light (the centre column, lo to hi) and the directions from the eye
    //    to those corners and to the column's midpoint. A tile with T = 0 or lo = hi goes to
    //    level 1, and so does every tile when meshRefine.x >= 0.99. With meshRefine.y <
    //    kUnlimitedFillBudget (VolumeDesc::twistFillBudget), the tiles that rule keeps at level 0
    //    stay there only when the light's estimated fill is at most meshRefine.y views, else they
    //    go to level 1: the fill is the sum over the tiles drawn of the projected area, in views
    //    (NDC area / 4), of each tile's texel cells, each cell as the two triangles on its four
    //    texel centres at their depths (a flat tile: the two triangles on its corner texels),
    //    each clipped to clip w >= 1e-6 (the part ahead of the eye) and its vertices then clamped
    //    to the view's rectangle; it is summed in units of 1/1024 view, rounded to nearest per
    //    tile, at most 2^20 units a tile, and a sum that overflows 32 bits counts as over any
    //    budget. (The Vulkan backend decides it in a second dispatch, once every tile's share
    //    is summed.)
    //  - with light.meshRefine.z < kUnlimitedFillBudget (VolumeDesc::fillBudget, directional
    //    lights with a Single map, of a context with a fill fallback; the core sets it for no
    //    cascade, whose scene term belongs to all its elements), the same fill decides where the
    //    element's faces go: over meshRefine.z views (or wrapped), into the fill fallback, a target of
    //    ceil(accumulation size / k) pixels, k = meshRefine.w = fillFallbackFactor, accumulated
    //    as a context at 1/k of the accumulation's resolution accumulates: pixel (a, b) is the ray
    //    through the centre of its k × k block of accumulation pixels, up to the block's nearest
    //    (a + b even) or farthest (odd) scene distance, with the K of the block's centre pixel
    //    (k a + k / 2); within it, into the accumulation. Over it, the element's scene term moves
    //    to the fallback too: +F(d) at the fallback's rays there, −F(d) in the accumulation to
    //    cancel its ScatteringToSceneDepth term, so each fallback pixel holds its ray's lit part.
    //    A light over the bound compares its fill with meshRefine.y · k² for its midpoints (the
    //    budget counts the fragments of the target it is drawn into). The composite adds the
    //    fallback back in a frame where any element went there, upsampled as a downsampled
    //    accumulation is (bilateral, f k framebuffer pixels a sample), L then kept ≥ 0.
    // Where a tile meets a coarser (not culled) neighbour, its vertices on the shared edge snap
    // to the neighbour's vertices along it (rounding toward the tile's first line), so the
    // surface has no T-junctions and no cracks. The far plane is one quad per drawn tile (a fan
    // over the border vertices for tiles on the element's border) and the four side walls run
    // from the heightfield's border edges down to the far plane: every drawn tile closes the
    // shadowed column under it, and the surface is closed around the shadowed part of the visible
    // volume. Un-projected with shadowInverseViewProjection.
    TiledHeightfield,
};

constexpr uint32_t kVolumeTileCells = 16; // grid cells per tile side at level 0
constexpr uint32_t kVolumeTileLevels = 5; // levels 0..4: cells of 1, 2, 4, 8, 16 grid cells
// Grid cells per side at most (VolumeDesc cap): a 4096² map's half-texel grid, 2 · 4095 + 3.
constexpr uint32_t kMaxVolumeMeshCells = 8193;
// GpuLightConstants::meshRefine.y without a fill budget (VolumeDesc::twistFillBudget 0).
constexpr float kUnlimitedFillBudget = 3.0e38f;

struct MeshPlan {
    VolumeMesh mesh = VolumeMesh::None;
    uint32_t cellsU = 0, cellsV = 0; // grid cells along u and v, [3, kMaxVolumeMeshCells]
    // Texels between neighbouring interior grid lines: strideNumerator / strideDenominator
    // (1/2, 1, or a power of two).
    uint32_t strideNumerator = 1, strideDenominator = 1;
    uint32_t tilesU = 0, tilesV = 0; // ceil(cells / kVolumeTileCells)
};

constexpr uint32_t kNoTimestamp = ~0u;
// Timestamp slots written during a frame: frame start, after Begin, after RenderVolume, after
// FilterComposite.
constexpr uint32_t kTimestampSlots = 4;

struct PassDesc {
    PassKind kind = PassKind::BeginAccumulation;
    TimingStage stage = TimingStage::Begin;
    // Write a timestamp into this slot before / after recording the pass, or kNoTimestamp.
    uint32_t timestampBefore = kNoTimestamp;
    uint32_t timestampAfter = kNoTimestamp;

    const GpuViewConstants* view = nullptr;           // all passes but BeginAccumulation
    const GpuLightConstants* light = nullptr;         // ScatteringToSceneDepth, ShadowVolumeMesh
    const GpuCompositeConstants* composite = nullptr; // TemporalFilter, Composite, WriteOutputs
    MeshPlan mesh;                                    // ShadowVolumeMesh

    // ScatteringToSceneDepth, ShadowVolumeMesh (passed, not read), Composite, WriteOutputs
    TextureHandle sceneDepth = nullptr;
    TextureHandle shadowMap = nullptr;   // ShadowVolumeMesh
    ShadowMapLayout shadowLayout = ShadowMapLayout::Single;
    uint32_t shadowArrayLayer = 0;
    TextureHandle sceneTarget = nullptr; // Composite
    // ScatteringToSceneDepth, ShadowVolumeMesh: the light's index in this frame, counting from 0
    // in renderVolume order, < BackendResourceDesc::maxLightsPerFrame. Every pass of one light
    // carries the same index, and every pass of one (lightIndex, shadowElement) the same light
    // constants; every pass of a frame the same view constants, and TemporalFilter and Composite
    // the same composite constants, so a backend may upload each block once per frame (the Vulkan
    // backend does).
    uint32_t lightIndex = 0;
    // ShadowVolumeMesh: the element of the light's shadow map this pass renders, an index into
    // ShadowMapDesc::elements (< kMaxShadowElements); ScatteringToSceneDepth: 0. A light records
    // one ScatteringToSceneDepth pass, then one ShadowVolumeMesh pass per element in increasing
    // order (cascades: each with its own light constants, which differ in the shadow matrices,
    // rectangle, mesh parameters and split range).
    uint32_t shadowElement = 0;
    // ScatteringToSceneDepth, ShadowVolumeMesh: the framebuffer rectangle (pixels of the scene
    // target, inside the view's viewport) outside which this light adds nothing, so a backend may
    // restrict the light's passes to it (the Vulkan backend scissors its accumulation pixels whose
    // blocks meet it, one pixel wider for the jitter). Conservative: the projection of a convex
    // hull around the light's range (its sphere, and its cone for spots). width = 0: the whole
    // viewport (directional lights, a range around the eye).
    Viewport bounds;
};

// What the backend must allocate for a context: the accumulation target (accumulationWidth ×
// accumulationHeight, msaaSamples samples, plus a single-sample resolve target when > 1), the
// scene distance targets (framebuffer and accumulation size), with temporalHistory two history
// targets at accumulation size, and with separateOutputs the two output textures.
struct BackendResourceDesc {
    uint32_t framebufferWidth = 0, framebufferHeight = 0;
    uint32_t accumulationWidth = 0, accumulationHeight = 0;
    uint32_t msaaSamples = 1;
    bool temporalHistory = false;
    // The fill fallback's factor k (ContextDesc::fillFallback): 1 (none), 2 or 4, the fallback
    // being ceil(accumulationWidth / k) × ceil(accumulationHeight / k); > 1 only with
    // msaaSamples 1.
    uint32_t fillFallbackFactor = 1;
    // The output textures WriteOutputs writes (ContextDesc::separateOutputs): in-scattering and
    // transmittance, framebufferWidth × framebufferHeight, RGBA, at least 16-bit float, readable
    // by the engine's shaders; handed out by getOutputs.
    bool separateOutputs = false;
    // The most lights (renderVolume calls that record passes) one frame of this context has.
    uint32_t maxLightsPerFrame = 1;
    // The context's host allocator (ContextDesc::allocator): the backend allocates the context's
    // host-side state through it, and nothing on the host per frame.
    AllocationCallbacks allocator;
    // Where the backend reports details of a failure (the context's callback).
    MessageCallback messageCallback = nullptr;
    void* messageUserData = nullptr;
};

struct FrameTimings; // context.h

// A function table, filled by the backend's factory (e.g. tyndall::vk::createBackend). Context
// creation rejects a table with another version or a missing required entry.
//
// One backend (userData: its device-level state, e.g. pipelines) serves any number of contexts
// (views: split screen, stereo, a reflection capture), each with its own resources (targets,
// constants, timestamps), created by createResources and passed back to every other entry.
struct BackendInterface {
    uint32_t version = 0; // kBackendInterfaceVersion
    const char* name = nullptr;
    void* userData = nullptr;
    // Required. Called once by createContext; on success *outResources is the context's
    // resources (non-null), on failure the backend has released whatever it created.
    Status (*createResources)(void* userData, const BackendResourceDesc& desc,
                              void** outResources) = nullptr;
    // Required. Called once by destroyContext.
    void (*destroyResources)(void* userData, void* resources) = nullptr;
    // Required. Records one pass into cmd.
    Status (*recordPass)(void* userData, void* resources, CommandList cmd,
                         const PassDesc& pass) = nullptr;
    // Optional: the GPU times of the newest completed frame (from the timestamp slots).
    Status (*readTimings)(void* userData, void* resources, FrameTimings* outTimings) = nullptr;
    // Optional: a call of the frame failed after some of its passes were recorded; the frame is
    // abandoned (its output undefined) and the next pass is a BeginAccumulation. A backend that
    // tracks per-frame state resets it here.
    void (*abandonFrame)(void* userData, void* resources) = nullptr;
    // Required for a context with BackendResourceDesc::separateOutputs (createContext refuses
    // such a context without it), called once by createContext: the two output textures, as the
    // backend's TextureHandle, valid until destroyResources.
    Status (*getOutputs)(void* userData, void* resources, TextureHandle* inScatter,
                         TextureHandle* transmittance) = nullptr;
    // The solver choice's cost model (LightSolver; sdk/src/lights/solver_choice.h): what one node
    // of the numerical rule costs a fragment (every phase term, three channels: a phase
    // evaluation and three exponentials) in units of one bilinear look-up of a solver table (four
    // phase terms per texel), on this backend's device. Finite, > 0. A table is taken only where
    // its bound meets the budget and its look-ups cost no more than the numerical rule's nodes.
    float numericalNodeCost = 4.0f;
};

} // namespace tyndall
