// The Vulkan backend's state, in two rooms:
// - Device (the table's userData): what createBackend learns about the engine's device and the
//   objects every context shares: sampler, layouts, shader modules and the pipelines, created at
//   backend creation or, for those a context's configuration selects (sample count, accumulation
//   factor, separate outputs), at the creation of the first context that needs them.
// - View (one per context, createResources → destroyResources): its targets (the output
//   textures too), its constant ring, its tile buffer and timestamps, and copies of the shared
//   handles it records with.
#pragma once

#include <cstddef>

#include <vulkan/vulkan.h>

#include "functions.h"
#include "host_memory.h"
#include "pipeline/low_resolution.h"
#include "tyndall/backend.h"
#include "tyndall/context.h"
#include "tyndall/vulkan/backend_vulkan.h"

#if defined(__GNUC__) || defined(__clang__)
#define TYNDALL_PRINTF(formatIndex, firstArgument)                                                 \
    __attribute__((format(printf, formatIndex, firstArgument)))
#else
#define TYNDALL_PRINTF(formatIndex, firstArgument)
#endif

namespace tyndall::vk::detail {

constexpr size_t kMessageChars = 1024;

// A frame's slot of the constant ring: the view block, the composite block, then one block per
// (light, shadow element) (PassDesc::shadowElement: a cascaded light's passes differ in them). Offsets are multiples of 256, the largest minUniformBufferOffsetAlignment the
// specification allows.
constexpr VkDeviceSize kViewBlockBytes = 512;
constexpr VkDeviceSize kCompositeBlockBytes = 256;
constexpr VkDeviceSize kLightBlockBytes = 512;
static_assert(sizeof(GpuViewConstants) <= kViewBlockBytes &&
                  sizeof(GpuCompositeConstants) <= kCompositeBlockBytes &&
                  sizeof(GpuLightConstants) <= kLightBlockBytes,
              "each block fits its slot");

constexpr VkFormat kAccumulationFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
// The separate output textures (ContextDesc::separateOutputs): every Vulkan device renders to and
// samples it (a format with mandatory support), no feature needed.
constexpr VkFormat kOutputFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr uint32_t kMaxFramesInFlight = 16;
constexpr uint32_t kUpsampleQualities = 3; // UpsampleQuality: Point, Bilinear, Bilateral
constexpr uint32_t kSampleCountSlots = 4;  // 1, 2, 4, 8 samples
constexpr uint32_t kFactorSlots = 3;       // accumulation factor 1, 2, 4
constexpr uint32_t kFallbackSlots = 3;     // fill fallback factor 1 (none), 2, 4

enum class AccumulationState { Undefined, Accumulating, Readable };

struct TimestampFrame {
    uint64_t serial = 0;       // 0: never used
    uint32_t writtenSlots = 0; // bit i: slot i was recorded this frame
};

// What Device and View both need to create objects and report failures.
struct Common {
    InitInfo info;
    Functions vk;
    VkPhysicalDeviceMemoryProperties memoryProperties{};
    VkDeviceSize maxMemoryAllocationSize = 0; // the device's limit on one allocation
    HostMemory host; // where this object and its host-side arrays come from
    MessageCallback messageCallback = nullptr;
    void* messageUserData = nullptr;
    // Object names (debug_labels.h): 0 for the device-level objects, else the context's number.
    uint32_t contextNumber = 0;

    // printf-style, formatted into a buffer on the stack: reporting allocates nothing (a message
    // longer than kMessageChars - 1 characters is cut).
    void report(Severity severity, const char* format, ...) const TYNDALL_PRINTF(3, 4);
    // Reports `what` with the VkResult and returns BackendError (OutOfMemory for memory results).
    Status fail(const char* what, VkResult result) const;
    // The same for `call` on the object `object` ("vkCreateImage (accumulation)").
    Status fail(const char* call, const char* object, VkResult result) const;
};

// The pipelines that draw into the accumulation, one set per sample count.
struct AccumulationPipelines {
    VkPipeline scattering = VK_NULL_HANDLE;
    // The light volume, per VolumeVariant: strips (tile rows, walls, far quads) and triangle
    // lists (the border tiles' far fans).
    VkPipeline volume[3] = {};
    VkPipeline volumeFan[3] = {};
    // Their twins for the fill fallback (kFallback: the fallback's own distance), single-sampled
    // only; created for contexts with a fallback.
    VkPipeline volumeFallback[3] = {};
    VkPipeline volumeFanFallback[3] = {};
    // A light's scene term moved to the fallback: minus it in the accumulation, and at the
    // fallback's rays in the fallback (scattering_to_scene_depth.frag's variants).
    VkPipeline scatteringNegate = VK_NULL_HANDLE, scatteringFallback = VK_NULL_HANDLE;
    // Local lights (lights/local.h): ScatteringToSceneDepth, and per LocalSolverSlot the light
    // volume per LocalVolumeSlot (strips and fans, as above).
    VkPipeline localScattering = VK_NULL_HANDLE;
    VkPipeline localVolume[3][2] = {};
    VkPipeline localVolumeFan[3][2] = {};
};

// A local light's solver (GpuLightConstants::localParams.w) picks the shaders: the point table's
// read the table, the Fixed falloff's also its moment tables, the numerical rule's neither
// (three modules, no branch: a CPU rasterizer would run every side under a mask).
enum class LocalSolverSlot : uint32_t { PointTable, Numerical, FalloffTable };
constexpr uint32_t kLocalSolverSlots = 3;
// A local light's shadow map is read as a 2D texture (spot: Single; DualParaboloid's two
// rectangles) or a 2D array (Cube: the six faces as layers of a 2D-array view).
enum class LocalVolumeSlot : uint32_t { Texture2D, Array };
inline LocalVolumeSlot localVolumeSlot(ShadowMapLayout layout) {
    return layout == ShadowMapLayout::Cube ? LocalVolumeSlot::Array : LocalVolumeSlot::Texture2D;
}

// The light-volume pipelines of a shadow layout: the mesh fragment shader confines faces to a
// cascade's slab only where there are cascades (a specialization constant, so a CPU rasterizer
// that runs both sides of a branch under a mask pays for the slab only there), and a
// CascadedArray map is read through a 2D-array view.
enum class VolumeVariant : uint32_t { Single, CascadedAtlas, CascadedArray };
inline VolumeVariant volumeVariant(ShadowMapLayout layout) {
    return layout == ShadowMapLayout::CascadedArray   ? VolumeVariant::CascadedArray
           : layout == ShadowMapLayout::CascadedAtlas ? VolumeVariant::CascadedAtlas
                                                      : VolumeVariant::Single;
}

// The composite pipelines of one scene-target format (InitInfo::sceneTargetFormats), or the
// WriteOutputs pipelines (two kOutputFormat attachments), of one accumulation factor, one per
// UpsampleQuality.
struct CompositePipelines {
    VkPipeline byQuality[kUpsampleQualities] = {};
};

struct Device : Common {
    bool timestampsSupported = false;
    uint64_t timestampMask = 0;     // the valid bits of a timestamp
    double timestampPeriodNs = 1.0; // nanoseconds per tick
    uint32_t maxImageDimension2D = 0;
    VkPhysicalDeviceType deviceType = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    VkSampleCountFlags accumulationSampleCounts = 0; // what the accumulation format renders with
    VkFormat sceneTargetFormats[kMaxSceneTargetFormats] = {};
    uint32_t sceneTargetFormatCount = 0;
    uint32_t viewCount = 0;    // contexts whose resources exist
    uint32_t viewsCreated = 0; // numbers the contexts in object names

    VkSampler pointSampler = VK_NULL_HANDLE;
    VkSampler linearSampler = VK_NULL_HANDLE; // the point-light table's (bilinear lookups)
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
    VkShaderModule fullscreenVert = VK_NULL_HANDLE, scatteringFrag = VK_NULL_HANDLE,
                   volumeVert = VK_NULL_HANDLE, volumeFrag = VK_NULL_HANDLE,
                   compositeFrag = VK_NULL_HANDLE, compositeOutputsFrag = VK_NULL_HANDLE,
                   classifyComp = VK_NULL_HANDLE, volumeArrayVert = VK_NULL_HANDLE,
                   classifyArrayComp = VK_NULL_HANDLE, refineComp = VK_NULL_HANDLE,
                   gateComp = VK_NULL_HANDLE, scatteringNegateFrag = VK_NULL_HANDLE,
                   scatteringFallbackFrag = VK_NULL_HANDLE,
                   lightFactorFrag = VK_NULL_HANDLE, depthCopyFrag = VK_NULL_HANDLE,
                   distanceDownsampleFrag = VK_NULL_HANDLE, temporalFrag = VK_NULL_HANDLE,
                   localScatteringFrag = VK_NULL_HANDLE, pointTableComp = VK_NULL_HANDLE;
    // Local lights, per LocalSolverSlot.
    VkShaderModule localFactorFrag[kLocalSolverSlots] = {}, localVolumeFrag[kLocalSolverSlots] = {};
    VkShaderModule falloffTableComp = VK_NULL_HANDLE;
    // Created with the backend: they depend on no context's configuration.
    // volume/light_volume.h: [1] with the fill rules (GpuLightConstants::meshRefine: the twist
    // rule, its fill budget, the fill bound) compiled in.
    VkPipeline classifyPipelines[2] = {};
    VkPipeline classifyArrayPipelines[2] = {}; // the same, CascadedArray and Cube
    VkPipeline refinePipeline = VK_NULL_HANDLE; // its refine pass (every layout)
    VkPipeline gatePipeline = VK_NULL_HANDLE;   // its gate pass (every layout)
    VkPipeline lightFactorPipeline = VK_NULL_HANDLE; // lights/directional.h
    VkPipeline localFactorPipelines[kLocalSolverSlots] = {}; // lights/local.h, per LocalSolverSlot
    VkPipeline temporalPipeline = VK_NULL_HANDLE;    // pipeline/temporal.cpp
    VkPipeline pointTablePipeline = VK_NULL_HANDLE;  // lights/point_table.h
    VkPipeline falloffTablePipeline = VK_NULL_HANDLE; // the same, the Fixed falloff's moments
    // Created by the first context that needs them, kept until destroyBackend.
    VkPipeline depthCopyPipelines[2] = {};           // [0] the plain copy, [1] the block minimum
    // The fill fallback's distances: the block copy at f k = 2, 4, 8, 16 framebuffer pixels.
    VkPipeline fallbackDistancePipelines[4] = {};
    AccumulationPipelines accumulation[kSampleCountSlots];
    // [format][accumulation factor][fill fallback factor]: slot 0 has no fallback code, the others
    // add the fallback of that factor back (composite.glsl, kFallbackFactor).
    CompositePipelines composite[kMaxSceneTargetFormats][kFactorSlots][kFallbackSlots];
    CompositePipelines outputs[kFactorSlots][kFallbackSlots]; // for contexts with separate outputs
};

// The handles a view records with, copied from its Device at createResources.
struct ViewPipelines {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    AccumulationPipelines accumulation;
    VkPipeline classify[2] = {}, classifyArray[2] = {}, refine = VK_NULL_HANDLE,
               gate = VK_NULL_HANDLE,
               lightFactor = VK_NULL_HANDLE, localFactor[kLocalSolverSlots] = {},
               depthCopy = VK_NULL_HANDLE, fallbackDistance = VK_NULL_HANDLE,
               temporal = VK_NULL_HANDLE,
               pointTable = VK_NULL_HANDLE, falloffTable = VK_NULL_HANDLE;
    // [InitInfo format index], this view's factor; the fallback's twins (null without a fill
    // fallback) are drawn instead in a frame whose gate pass chose them (volume/light_volume.h).
    const CompositePipelines* composite[kMaxSceneTargetFormats] = {};
    const CompositePipelines* compositeFallback[kMaxSceneTargetFormats] = {};
    const CompositePipelines* outputs = nullptr; // this view's factor; null without outputs
    const CompositePipelines* outputsFallback = nullptr;
};

// The constant ring: framesInFlight slots of one host-visible, coherent buffer, each written by
// the host while recording its frame (the frame that used it framesInFlight frames earlier has
// completed: InitInfo::framesInFlight).
struct ConstantRing {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    unsigned char* mapped = nullptr;
    VkDeviceSize frameBytes = 0;
    uint32_t maxLights = 0;
    // This frame's slot and what of it is written.
    VkDeviceSize frameOffset = 0;
    bool compositeWritten = false;
    // Light blocks [0, lightsWritten) are written; block lightIndex * kMaxShadowElements +
    // shadowElement holds that pass's constants (the passes come in increasing block order).
    uint32_t lightsWritten = 0;
    uint32_t currentLight = 0; // the block the current pass binds

    VkDeviceSize viewOffset() const { return frameOffset; }
    VkDeviceSize compositeOffset() const { return frameOffset + kViewBlockBytes; }
    static uint32_t lightBlock(uint32_t light, uint32_t element) {
        return light * kMaxShadowElements + element;
    }
    VkDeviceSize lightOffset(uint32_t block) const {
        return frameOffset + kViewBlockBytes + kCompositeBlockBytes + block * kLightBlockBytes;
    }
};

// accumulation, light factor and integral, 2 distances, MSAA, 2 histories, 2 outputs, point table,
// falloff table, fill fallback and its distance
constexpr uint32_t kMaxViewTargets = 15;

struct View : Common {
    Device* device = nullptr;
    // Every target of the context, in one device allocation (pipeline/targets.cpp).
    Target* targets[kMaxViewTargets] = {};
    uint32_t targetCount = 0;
    VkDeviceMemory targetMemory = VK_NULL_HANDLE;
    ViewPipelines pipelines;
    uint32_t framebufferWidth = 0, framebufferHeight = 0; // the context's maximum size
    uint32_t compositeFormatCount = 0;                    // of device->sceneTargetFormats

    Target accumulationTarget; // single-sample accumulation (the resolve target with MSAA)
    VkImage accumulation = VK_NULL_HANDLE;
    VkImageView accumulationView = VK_NULL_HANDLE;
    AccumulationState accumulationState = AccumulationState::Undefined;

    ConstantRing constants;
    VkBuffer volumeTiles = VK_NULL_HANDLE; // volume/light_volume.h
    VkDeviceMemory volumeTilesMemory = VK_NULL_HANDLE;
    Target lightFactor;   // lights/directional.h, lights/local.h
    Target lightIntegral; // lights/local.h
    Target pointTable;  // lights/point_table.h
    uint64_t pointTableFrame = 0; // frameSerial of the frame whose PointLightTable filled it
    Target falloffTable; // lights/point_table.h, the Fixed falloff's moment tables
    uint64_t falloffTableFrame = 0; // the same, of its FalloffTable pass
    LowResolution low;  // pipeline/low_resolution.h
    // BackendResourceDesc::separateOutputs (pipeline/composite.cpp): framebuffer-sized
    // kOutputFormat targets written by WriteOutputs, handed to the engine as these Textures (in
    // SHADER_READ_ONLY_OPTIMAL between frames).
    Target inScatter, transmittance;
    Texture inScatterTexture, transmittanceTexture;

    VkQueryPool queryPool = VK_NULL_HANDLE;
    TimestampFrame frames[kMaxFramesInFlight];
    uint32_t frameIndex = 0;
    uint64_t frameSerial = 0;
};

// The table entries (resources.cpp, passes.cpp, timings.cpp).
Status createResources(void* userData, const BackendResourceDesc& desc, void** outResources);
void destroyResources(void* userData, void* resources);
Status recordPass(void* userData, void* resources, CommandList cmd, const PassDesc& pass);
Status readTimings(void* userData, void* resources, FrameTimings* outTimings);
void abandonFrame(void* userData, void* resources);
Status getOutputs(void* userData, void* resources, TextureHandle* inScatter,
                  TextureHandle* transmittance);

// Device-level objects (resources.cpp): created by createBackend, released by destroyBackend.
Status createDeviceObjects(Device& d);
void destroyDeviceObjects(Device& d);

// The creation helpers name what they create after `what` (failure messages and, with
// InitInfo::debugUtils, the object names of debug_labels.h).
// A device-local buffer bound to its own memory.
Status createDeviceBuffer(const Common& c, VkDeviceSize size, VkBufferUsageFlags usage,
                          const char* what, VkBuffer* buffer, VkDeviceMemory* memory);
Status createShaderModule(const Common& c, const uint32_t* code, size_t bytes, const char* what,
                          VkShaderModule* out);
// Memory of a type with `required` (and, where one exists, `preferred` too).
Status allocateMemory(const Common& c, const VkMemoryRequirements& req,
                      VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred,
                      VkDeviceMemory* out);

// Pushes the descriptors of the bindings in constants.glsl that are given (null / false: unused).
void pushDescriptors(const View& v, VkCommandBuffer cmd, VkPipelineBindPoint bindPoint,
                     const PassDesc& pass, const Texture* sceneDepth, const Texture* shadowMap,
                     bool accumulation, bool volumeTiles, bool lightFactor,
                     bool pointTable = false, bool lightIntegral = false,
                     bool falloffTable = false);

// Shared by resources.cpp and the rooms that own pipelines.
enum class Blend { Additive, Composite, None };
constexpr uint32_t kMaxPipelineAttachments = 2;
struct PipelineDesc {
    VkShaderModule vertex, fragment;
    VkFormat format;
    Blend blend;
    bool depthClamp;
    VkPrimitiveTopology topology;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    const VkSpecializationInfo* fragmentSpecialization = nullptr;
    // Colour attachments, [1, kMaxPipelineAttachments], each of `format`, blended alike.
    uint32_t attachmentCount = 1;
};
Status createPipeline(const Device& d, const PipelineDesc& desc, const char* what,
                      VkPipeline* out);

} // namespace tyndall::vk::detail
