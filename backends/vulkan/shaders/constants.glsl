// The GPU constant blocks and the descriptor bindings every pipeline shares (one push descriptor
// set, bindings fixed here and in resources.cpp).
//
// ViewConstants, LightConstants and CompositeConstants are the core's GpuViewConstants,
// GpuLightConstants and GpuCompositeConstants: one definition, with every member's unit and
// range, in sdk/include/tyndall/gpu_constants.h, which C++ includes too (the shaders are compiled
// with sdk/include on the include path).
#include "tyndall/gpu_constants.h"

#define TYNDALL_BINDING_VIEW 0
#define TYNDALL_BINDING_LIGHT 1
#define TYNDALL_BINDING_COMPOSITE 2
#define TYNDALL_BINDING_SCENE_DEPTH 3
#define TYNDALL_BINDING_SHADOW_MAP 4
#define TYNDALL_BINDING_ACCUMULATION 5
#define TYNDALL_BINDING_ACCUMULATION_DISTANCE 6
#define TYNDALL_BINDING_HISTORY 7
#define TYNDALL_BINDING_VOLUME_TILES 8
#define TYNDALL_BINDING_LIGHT_FACTOR 9
#define TYNDALL_BINDING_POINT_TABLE 10
#define TYNDALL_BINDING_LIGHT_INTEGRAL 11
#define TYNDALL_BINDING_POINT_TABLE_STORE 12
#define TYNDALL_BINDING_FALLOFF_TABLE 13
#define TYNDALL_BINDING_FILL_FALLBACK 14
#define TYNDALL_BINDING_FILL_FALLBACK_DISTANCE 15

// The light volume's tile buffer (backends/vulkan/src/volume/light_volume.h): a header of
// TYNDALL_TILE_HEADER_SLOTS indirect draws (VkDrawIndirectCommand), then `data`: the level of
// every tile, then one list of tile indices per level and for the far quads. The header:
//   0 .. 7  the mesh's draws into the accumulation: the tile rows of levels 0 .. 4, the far
//           quads, the border walls, the border fans (TYNDALL_MESH_DRAWS of them);
//   8 .. 15 the same draws into the fill fallback (VolumeDesc::fillBudget): all instance counts
//           0 unless the light's fill is over its bound, when the gate pass moves them here;
//   16      the light's control word: vertexCount = its estimated fill (1/1024 view units),
//           instanceCount = 1 where that sum wrapped, firstVertex = the factor its volume's
//           fragments multiply their pixel by to read the light factor (1, or the fallback's k);
//   17, 18  the light's scene term moved to the fallback (full-screen triangles, instance count
//           0 unless over the bound): 17 minus its ScatteringToSceneDepth term in the
//           accumulation, 18 the same term at the fallback's rays, into the fallback;
//   19, 20  the frame's composite draws: 19 the composite without the fallback, 20 the one that
//           adds it back; the gate pass of a light over its bound swaps their instance counts
//           (1, 0) to (0, 1).
// The backend resets 0 .. 18 before each light's classification and 19, 20 at
// BeginAccumulation.
struct DrawIndirect {
    uint vertexCount;
    uint instanceCount;
    uint firstVertex;
    uint firstInstance;
};
#define TYNDALL_MESH_DRAWS 8
#define TYNDALL_FALLBACK_DRAWS 8
#define TYNDALL_CONTROL_SLOT 16
#define TYNDALL_NEGATE_SCENE_SLOT 17
#define TYNDALL_FALLBACK_SCENE_SLOT 18
#define TYNDALL_COMPOSITE_SLOT 19
#define TYNDALL_FALLBACK_COMPOSITE_SLOT 20
#define TYNDALL_TILE_HEADER_SLOTS 21

// Each shader declares only the bindings it reads (the backend pushes exactly those).
#define TYNDALL_DECLARE_VIEW                                                                       \
    layout(std140, set = 0, binding = TYNDALL_BINDING_VIEW) uniform ViewBlock { ViewConstants view; };
#define TYNDALL_DECLARE_LIGHT                                                                      \
    layout(std140, set = 0, binding = TYNDALL_BINDING_LIGHT) uniform LightBlock { LightConstants light; };
#define TYNDALL_DECLARE_COMPOSITE                                                                  \
    layout(std140, set = 0, binding = TYNDALL_BINDING_COMPOSITE) uniform CompositeBlock {         \
        CompositeConstants composite;                                                              \
    };
// Binding 3 holds, by pass: the engine's depth (BeginAccumulation's depth copy), the scene
// distance at accumulation resolution (R32F, metres; the accumulation passes: read it through
// sceneDistance in scene_distance.glsl), at framebuffer resolution (the composite and the
// distance downsample).
#define TYNDALL_DECLARE_SCENE_DEPTH                                                                \
    layout(set = 0, binding = TYNDALL_BINDING_SCENE_DEPTH) uniform sampler2D sceneDepth;
// TYNDALL_SHADOW_ARRAY (the CascadedArray variants of the light-volume shaders): the engine's
// 2D-array view, the element's layer in light.shadowSplit.z.
#ifdef TYNDALL_SHADOW_ARRAY
#define TYNDALL_DECLARE_SHADOW_MAP                                                                 \
    layout(set = 0, binding = TYNDALL_BINDING_SHADOW_MAP) uniform sampler2DArray shadowMap;
#else
#define TYNDALL_DECLARE_SHADOW_MAP                                                                 \
    layout(set = 0, binding = TYNDALL_BINDING_SHADOW_MAP) uniform sampler2D shadowMap;
#endif
#define TYNDALL_DECLARE_VOLUME_TILES                                                               \
    layout(std430, set = 0, binding = TYNDALL_BINDING_VOLUME_TILES) buffer VolumeTiles {          \
        DrawIndirect draws[TYNDALL_TILE_HEADER_SLOTS];                                             \
        uint data[];                                                                               \
    } tiles;
#define TYNDALL_DECLARE_VOLUME_TILES_READONLY                                                      \
    layout(std430, set = 0, binding = TYNDALL_BINDING_VOLUME_TILES) readonly buffer VolumeTiles { \
        DrawIndirect draws[TYNDALL_TILE_HEADER_SLOTS];                                             \
        uint data[];                                                                               \
    } tiles;
// The light's per-pixel factor: directional K and d (backends/vulkan/src/lights/directional.h),
// local (b, h, a, e) (lights/local.h).
#define TYNDALL_DECLARE_LIGHT_FACTOR                                                               \
    layout(set = 0, binding = TYNDALL_BINDING_LIGHT_FACTOR) uniform sampler2D lightFactor;
// A local light's in-scattering over each pixel's whole lit candidate interval (lights/local.h).
#define TYNDALL_DECLARE_LIGHT_INTEGRAL                                                             \
    layout(set = 0, binding = TYNDALL_BINDING_LIGHT_INTEGRAL) uniform sampler2D lightIntegral;
// The point-light table (backends/vulkan/src/lights/point_table.h): texel (i, j) = G of the
// medium's phase terms at direction node i, distance node j, sampled bilinearly (its own linear,
// clamp-to-edge sampler) at texel centres ((i + 0.5) / 128, (j + 0.5) / 64). The store binding
// is its compute pass's view of the same image.
#define TYNDALL_DECLARE_POINT_TABLE                                                                \
    layout(set = 0, binding = TYNDALL_BINDING_POINT_TABLE) uniform sampler2D pointTable;
#define TYNDALL_DECLARE_POINT_TABLE_STORE                                                          \
    layout(set = 0, binding = TYNDALL_BINDING_POINT_TABLE_STORE, rgba32f) uniform writeonly       \
        image2D pointTableStore;
// The Fixed falloff's moment tables (backends/vulkan/src/lights/point_table.h): moment k = 1..6
// (sdk/src/lights/falloff_table.h) in rows 64 (k − 1) ... 64 (k − 1) + 63, each laid out as the
// point table; the same linear sampler, and the same store binding for its compute pass.
#define TYNDALL_DECLARE_FALLOFF_TABLE                                                              \
    layout(set = 0, binding = TYNDALL_BINDING_FALLOFF_TABLE) uniform sampler2D falloffTable;
#define TYNDALL_DECLARE_ACCUMULATION                                                               \
    layout(set = 0, binding = TYNDALL_BINDING_ACCUMULATION) uniform sampler2D accumulation;
// The scene distance at accumulation resolution, for the temporal filter and the composite.
#define TYNDALL_DECLARE_ACCUMULATION_DISTANCE                                                      \
    layout(set = 0, binding = TYNDALL_BINDING_ACCUMULATION_DISTANCE) uniform sampler2D accumulationDistance;
// The fill fallback (VolumeDesc::fillBudget): the lights over their bound (volume and scene term:
// each pixel's lit part), at 1/k of the accumulation's resolution, pixel (a, b) on the ray through
// the centre of its k x k block up to its distance, the block's nearest or farthest scene
// distance (R32F, metres: the depth copy's checkerboard at the fallback's resolution).
#define TYNDALL_DECLARE_FILL_FALLBACK                                                              \
    layout(set = 0, binding = TYNDALL_BINDING_FILL_FALLBACK) uniform sampler2D fillFallback;
#define TYNDALL_DECLARE_FILL_FALLBACK_DISTANCE                                                     \
    layout(set = 0, binding = TYNDALL_BINDING_FILL_FALLBACK_DISTANCE) uniform sampler2D          \
        fillFallbackDistance;
// The previous frame's temporal filter output: rgb = in-scattering, a = its scene distance.
#define TYNDALL_DECLARE_HISTORY                                                                    \
    layout(set = 0, binding = TYNDALL_BINDING_HISTORY) uniform sampler2D history;
