// The Vulkan backend's state: what createBackend learns about the device, and the resources one
// context owns (createResources → destroyResources).
#pragma once

#include <string>

#include <vulkan/vulkan.h>

#include "functions.h"
#include "pipeline/low_resolution.h"
#include "tyndall/backend.h"
#include "tyndall/context.h"
#include "tyndall/vulkan/backend_vulkan.h"

namespace tyndall::vk::detail {

// Offsets of the three blocks in the constant buffer: multiples of 256, the largest
// minUniformBufferOffsetAlignment the specification allows.
constexpr VkDeviceSize kViewOffset = 0;
constexpr VkDeviceSize kLightOffset = 512;
constexpr VkDeviceSize kCompositeOffset = 1024;
constexpr VkDeviceSize kConstantBufferSize = 1280;
static_assert(kViewOffset + sizeof(GpuViewConstants) <= kLightOffset &&
                  kLightOffset + sizeof(GpuLightConstants) <= kCompositeOffset &&
                  kCompositeOffset + sizeof(GpuCompositeConstants) <= kConstantBufferSize,
              "each constant block fits its slot of the constant buffer");

constexpr VkFormat kAccumulationFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr uint32_t kMaxFramesInFlight = 16;
constexpr uint32_t kMaxCompositeFormats = 8; // scene-target formats with a composite pipeline

enum class AccumulationState { Undefined, Accumulating, Readable };

struct TimestampFrame {
    uint64_t serial = 0;       // 0: never used
    uint32_t writtenSlots = 0; // bit i: slot i was recorded this frame
};

struct CompositePipeline {
    VkFormat format = VK_FORMAT_UNDEFINED;
    UpsampleQuality quality = UpsampleQuality::Point;
    VkPipeline pipeline = VK_NULL_HANDLE;
};

struct Backend {
    InitInfo info;
    Functions vk;
    VkPhysicalDeviceMemoryProperties memoryProperties{};
    bool timestampsSupported = false;
    uint64_t timestampMask = 0;     // the valid bits of a timestamp
    double timestampPeriodNs = 1.0; // nanoseconds per tick

    // ---- per context (createResources) ----
    bool resourcesCreated = false;
    MessageCallback messageCallback = nullptr;
    void* messageUserData = nullptr;
    uint32_t framebufferWidth = 0, framebufferHeight = 0;

    VkImage accumulation = VK_NULL_HANDLE;
    VkDeviceMemory accumulationMemory = VK_NULL_HANDLE;
    VkImageView accumulationView = VK_NULL_HANDLE;
    AccumulationState accumulationState = AccumulationState::Undefined;

    VkBuffer constants = VK_NULL_HANDLE;
    VkDeviceMemory constantsMemory = VK_NULL_HANDLE;

    VkSampler pointSampler = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
    VkShaderModule fullscreenVert = VK_NULL_HANDLE;
    VkShaderModule scatteringFrag = VK_NULL_HANDLE;
    VkShaderModule volumeVert = VK_NULL_HANDLE;
    VkShaderModule volumeFrag = VK_NULL_HANDLE;
    VkShaderModule compositeFrag = VK_NULL_HANDLE;
    VkPipeline scatteringPipeline = VK_NULL_HANDLE;
    VkPipeline volumePipeline = VK_NULL_HANDLE;     // strips: tile rows, walls, far quads
    VkPipeline volumeFanPipeline = VK_NULL_HANDLE;  // triangle lists: the border tiles' far fans
    // The light volume's tile classification (volume/light_volume.h).
    VkShaderModule classifyComp = VK_NULL_HANDLE;
    VkPipeline classifyPipeline = VK_NULL_HANDLE;
    VkBuffer volumeTiles = VK_NULL_HANDLE;
    // The directional solver's per-pixel factor (lights/directional.h).
    Target lightFactor;
    VkShaderModule lightFactorFrag = VK_NULL_HANDLE;
    VkPipeline lightFactorPipeline = VK_NULL_HANDLE;
    VkDeviceMemory volumeTilesMemory = VK_NULL_HANDLE;
    CompositePipeline compositePipelines[kMaxCompositeFormats * 3]; // × UpsampleQuality
    uint32_t compositePipelineCount = 0;

    LowResolution low; // pipeline/low_resolution.h

    VkQueryPool queryPool = VK_NULL_HANDLE;
    TimestampFrame frames[kMaxFramesInFlight];
    uint32_t frameIndex = 0;
    uint64_t frameSerial = 0;

    void report(Severity severity, const std::string& text) const {
        if (messageCallback) messageCallback(severity, text.c_str(), messageUserData);
    }
    // Reports `what` with the VkResult and returns BackendError (OutOfMemory for memory results).
    Status fail(const char* what, VkResult result) const;
};

// The table entries (resources.cpp, passes.cpp, timings.cpp).
Status createResources(void* userData, const BackendResourceDesc& desc);
void destroyResources(void* userData);
Status recordPass(void* userData, CommandList cmd, const PassDesc& pass);
Status readTimings(void* userData, FrameTimings* outTimings);

// A device-local buffer bound to its own memory; `what` names it in failure messages.
Status createDeviceBuffer(Backend& b, VkDeviceSize size, VkBufferUsageFlags usage, const char* what,
                          VkBuffer* buffer, VkDeviceMemory* memory);
Status createShaderModule(Backend& b, const uint32_t* code, size_t bytes, VkShaderModule* out);

// Pushes the descriptors of the bindings in constants.glsl that are given (null / false: unused).
void pushDescriptors(const Backend& b, VkCommandBuffer cmd, VkPipelineBindPoint bindPoint,
                     const PassDesc& pass, const Texture* sceneDepth, const Texture* shadowMap,
                     bool accumulation, bool volumeTiles, bool lightFactor);

// Creates (once per format and upsampling quality) the composite pipeline for a scene target of
// this format: the accumulation factor and the quality are specialization constants, so a CPU
// rasterizer that shades every branch under a mask runs only the chosen upsampling.
Status compositePipeline(Backend& b, VkFormat format, UpsampleQuality quality, VkPipeline* out);

// Shared by resources.cpp and pipeline/ (defined in resources.cpp).
enum class Blend { Additive, Composite, None };
struct PipelineDesc {
    VkShaderModule vertex, fragment;
    VkFormat format;
    Blend blend;
    bool depthClamp;
    VkPrimitiveTopology topology;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    const VkSpecializationInfo* fragmentSpecialization = nullptr;
};
Status createPipeline(Backend& b, const PipelineDesc& d, VkPipeline* out);
Status allocateDeviceMemory(Backend& b, const VkMemoryRequirements& req, VkDeviceMemory* out);

} // namespace tyndall::vk::detail
