// Mirrors the GPU constant blocks of sdk/include/tyndall/backend.h member for member (std140:
// vec4 and mat4 only, so the C++ structs are uploaded verbatim; backend_state.h static_asserts
// their sizes: 368, 240 and 144 bytes) and the descriptor bindings every pipeline shares (one push
// descriptor set, bindings fixed here and in resources.cpp).

struct ViewConstants {
    mat4 viewProjection;        // world -> clip
    mat4 inverseViewProjection; // clip -> world
    vec4 eyePosition;           // xyz metres
    vec4 viewport;              // x, y, width, height in pixels of the scene target
    vec4 depthParams;           // zNear, zFar, reversed (0 or 1), sky depth (the depth of zFar)
    vec4 extinction;            // sigma_t per channel, 1/m
    vec4 phaseScattering[4];    // sigma_s rgb, w = PhaseFunction
    vec4 phaseParams[4];        // x = g (Henyey-Greenstein)
    vec4 mediumParams;          // x = phase term count
    vec4 accumulation;          // x = downsample factor f, y = 1 / f, zw = jitter (accumulation px)
    vec4 engineJitter;          // xy = the engine's jitter (framebuffer px), removed from the matrices
};

struct LightConstants {
    vec4 intensity;                   // rgb, w = LightType
    vec4 direction;                   // propagation direction, normalized
    vec4 position;                    // local lights: xyz, w = zFar
    mat4 shadowViewProjection;        // world -> element clip
    mat4 shadowInverseViewProjection; // element clip -> world
    vec4 shadowParams;                // x = depth bias, y = orientation (+-1), z = reversed depth
    vec4 shadowRect;                  // texel offset x, y, width, height of the element
    vec4 meshParams;                  // cells along u, v; texel stride numerator, denominator
    vec4 meshLod;                     // x = target cell length (px, 0 = off), y = flat tolerance
};

struct CompositeConstants {
    vec4 fogLight;     // rgb ambient radiance of the fog (0: off)
    vec4 blend;        // x = blendFactor, y = temporalFactor, z = filterThreshold
    vec4 accumulation; // width, height, 1/width, 1/height
    vec4 upsample;     // x = UpsampleQuality (0 point, 1 bilinear, 2 bilateral), y = f, z = bilateral scale
    mat4 previousViewProjection; // previous unjittered clip of this frame's camera-relative positions
    vec4 history;      // xyz = previous eye (camera-relative), w = 1 when the history is valid
};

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

// The light volume's tile buffer (backends/vulkan/src/volume/light_volume.h): the indirect draws
// (VkDrawIndirectCommand) of the tiles of each level and of the far quads, then `data`: the level
// of every tile, then one list of tile indices per draw.
struct DrawIndirect {
    uint vertexCount;
    uint instanceCount;
    uint firstVertex;
    uint firstInstance;
};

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
#define TYNDALL_DECLARE_SHADOW_MAP                                                                 \
    layout(set = 0, binding = TYNDALL_BINDING_SHADOW_MAP) uniform sampler2D shadowMap;
#define TYNDALL_DECLARE_VOLUME_TILES                                                               \
    layout(std430, set = 0, binding = TYNDALL_BINDING_VOLUME_TILES) buffer VolumeTiles {          \
        DrawIndirect draws[8];                                                                     \
        uint data[];                                                                               \
    } tiles;
#define TYNDALL_DECLARE_VOLUME_TILES_READONLY                                                      \
    layout(std430, set = 0, binding = TYNDALL_BINDING_VOLUME_TILES) readonly buffer VolumeTiles { \
        DrawIndirect draws[8];                                                                     \
        uint data[];                                                                               \
    } tiles;
// The directional light's per-pixel factor K (backends/vulkan/src/lights/directional.h).
#define TYNDALL_DECLARE_LIGHT_FACTOR                                                               \
    layout(set = 0, binding = TYNDALL_BINDING_LIGHT_FACTOR) uniform sampler2D lightFactor;
#define TYNDALL_DECLARE_ACCUMULATION                                                               \
    layout(set = 0, binding = TYNDALL_BINDING_ACCUMULATION) uniform sampler2D accumulation;
// The scene distance at accumulation resolution, for the temporal filter and the composite.
// The directional light's per-pixel factor K (backends/vulkan/src/lights/directional.h).
#define TYNDALL_DECLARE_LIGHT_FACTOR                                                               \
    layout(set = 0, binding = TYNDALL_BINDING_LIGHT_FACTOR) uniform sampler2D lightFactor;
#define TYNDALL_DECLARE_ACCUMULATION_DISTANCE                                                      \
    layout(set = 0, binding = TYNDALL_BINDING_ACCUMULATION_DISTANCE) uniform sampler2D accumulationDistance;
// The previous frame's temporal filter output: rgb = in-scattering, a = its scene distance.
#define TYNDALL_DECLARE_HISTORY                                                                    \
    layout(set = 0, binding = TYNDALL_BINDING_HISTORY) uniform sampler2D history;
