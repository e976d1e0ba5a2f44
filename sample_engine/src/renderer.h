// The engine's frame, Fallout-4 style: shadow maps, depth pre-pass, lit forward pass in linear
// HDR, then Tyndall (after the opaque lighting, before transparents and post), then eye
// adaptation and tone mapping into the display target (the swapchain image, or an offscreen
// image in headless mode).
#pragma once

#include <string>
#include <vector>

#include "device.h"
#include "scene_meshes.h"
#include "shadows.h"
#include "time_of_day.h"
#include "tyndall/presets.h"
#include "tyndall/scene/scene.h"
#include "tyndall/vulkan/backend_vulkan.h"

namespace engine {

constexpr uint32_t kFramesInFlight = 2;
constexpr uint32_t kLampCount = 2; // omni lamps (cube maps or dual paraboloids); plus one spot
constexpr VkFormat kHdrFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

enum class MediumKind : uint32_t { Clear, Dusty, Foggy };
const char* toString(MediumKind medium);
// The omni lamps' shadow layouts: every lamp Cube, every lamp DualParaboloid, or mixed (the first
// lamp Cube, the second DualParaboloid).
enum class LampLayout : uint32_t { Cube, Paraboloid, Mixed };
const char* toString(LampLayout layout);
tyndall::ShadowMapLayout lampShadowLayout(LampLayout layout, uint32_t lamp);

struct RendererSettings {
    uint32_t width = 320, height = 180;
    tyndall::Quality quality = tyndall::Quality::Medium;
    VkFormat displayFormat = VK_FORMAT_R8G8B8A8_SRGB;
    // The temporal filter of Tyndall's low-resolution buffer, fed with the engine's TAA jitter.
    bool temporalFilter = true;
    // The engine's TAA: a sub-pixel jitter sequence (Halton 2, 3) and its resolve after Tyndall.
    bool taa = true;
    bool separateOutputs = false; // Tyndall's in-scattering as a texture (the truth check)
    uint32_t sunShadowSize = 1024, lampShadowSize = 256, spotShadowSize = 512;
    // The sun's cascades: CascadedArray or CascadedAtlas.
    tyndall::ShadowMapLayout sunLayout = tyndall::ShadowMapLayout::CascadedArray;
    LampLayout lampLayout = LampLayout::Mixed;
};

// What changes from frame to frame.
struct FrameInput {
    float time = 0.0f;       // seconds along the camera path and the day
    float dt = 1.0f / 30.0f; // seconds since the previous frame (eye adaptation)
    bool lampsOn = true;
    MediumKind medium = MediumKind::Dusty;
    bool resetHistory = false; // a cut: Tyndall's temporal history and the exposure restart
};

// The display target of one frame: its image (UNDEFINED on entry, discarded) and the layout and
// stage the frame leaves it in (PRESENT_SRC_KHR for a swapchain, TRANSFER_SRC for a readback).
struct DisplayTarget {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkImageLayout finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
};

struct Renderer {
    Gpu* gpu = nullptr;
    tyndall::scene::Scene scene; // the town, with the engine's lamps added
    RendererSettings settings;
    SceneMeshes meshes;
    ShadowMap sun, lamps[kLampCount], spot;
    tyndall::scene::SceneLight sunLight, lampLights[kLampCount], spotLight;
    Image depth, hdr;
    Image history[2]; // TAA history, ping-pong: frame N writes history[N % 2]
    bool historyValid = false;
    Buffer constants; // kFramesInFlight slots of FrameConstants, host-visible
    Buffer exposure;  // the adapted exposure, kept on the GPU from frame to frame
    // Each frame's exposure state copied to the host, one slot per frame in flight: {exposure,
    // log-average luminance of the final HDR frame}, readable once the slot's fence signalled.
    Buffer exposureReadback;
    VkSampler sampler = VK_NULL_HANDLE;
    VkSampler linearSampler = VK_NULL_HANDLE;
    VkDescriptorSetLayout depthSet = VK_NULL_HANDLE, forwardSet = VK_NULL_HANDLE,
                          exposureSet = VK_NULL_HANDLE, tonemapSet = VK_NULL_HANDLE,
                          taaSet = VK_NULL_HANDLE;
    VkPipelineLayout depthLayout = VK_NULL_HANDLE, forwardLayout = VK_NULL_HANDLE,
                     exposureLayout = VK_NULL_HANDLE, tonemapLayout = VK_NULL_HANDLE,
                     taaLayout = VK_NULL_HANDLE;
    VkPipeline prepassPipeline = VK_NULL_HANDLE, shadowPipeline = VK_NULL_HANDLE,
               forwardPipeline = VK_NULL_HANDLE, skyPipeline = VK_NULL_HANDLE,
               exposurePipeline = VK_NULL_HANDLE, tonemapPipeline = VK_NULL_HANDLE,
               taaPipeline = VK_NULL_HANDLE, haloPipeline = VK_NULL_HANDLE,
               paraboloidPipeline = VK_NULL_HANDLE;
    // The engine's own GPU timestamps, kTimestamps per frame slot (see EngineTimings).
    VkQueryPool timestamps = VK_NULL_HANDLE;
    tyndall::BackendInterface backend;
    tyndall::Context* context = nullptr;
    uint64_t frameNumber = 0;
    bool havePrevious = false;
    tyndall::Float4x4 previousViewProjection; // unjittered
    bool exposureReset = true;
    // Shadow maps created since the last frame, never rendered: the next frame renders them even
    // with the lamps off, since the forward pass binds them.
    bool freshShadowMaps = true;

    // What the last recorded frame handed to Tyndall (the truth check reads it back).
    tyndall::ViewerDesc viewer;
    tyndall::MediumDesc medium;
    tyndall::LightDesc sunDesc, lampDescs[kLampCount], spotDesc;
    bool lampsOn = true;
    tyndall::Status lastStatus = tyndall::Status::Ok;
};

// `scene`: the parsed town (its first light must be directional: the sun).
bool createRenderer(Gpu& gpu, const tyndall::scene::Scene& scene, const RendererSettings& settings,
                    Renderer* renderer, std::string* error);
void destroyRenderer(Renderer* renderer);
// GPU time of the engine's own stages in the frame last recorded in `slot`, once its fence
// signalled (valid false before, or where the queue has no timestamps): the shadow maps, the
// scene (pre-pass, forward pass, sky), Tyndall's calls, and the post (TAA, exposure, tone map).
struct EngineTimings {
    bool valid = false;
    double shadowsMs = 0.0, sceneMs = 0.0, tyndallMs = 0.0, postMs = 0.0;
};
constexpr uint32_t kTimestamps = 5;
EngineTimings engineTimings(const Renderer& renderer, uint32_t slot);

// The average luminance (exp of the log-average) of the final HDR frame recorded in `slot`, after
// its fence: W·m⁻²·sr⁻¹, what the eye adaptation exposes for.
float frameLuminance(const Renderer& renderer, uint32_t slot);
// New render size: waits for the GPU, recreates the targets and the Tyndall context.
bool resizeRenderer(Renderer* renderer, uint32_t width, uint32_t height, std::string* error);
// New shadow layouts (settings.sunLayout, settings.lampLayout): waits for the GPU and recreates
// the maps whose layout changed (the Tyndall context stays: each renderVolume call states its
// map's layout).
bool setShadowLayouts(Renderer* renderer, tyndall::ShadowMapLayout sunLayout, LampLayout lampLayout,
                      std::string* error);
// New preset: waits for the GPU and recreates the Tyndall context (the backend stays).
bool setQuality(Renderer* renderer, tyndall::Quality quality, std::string* error);
// Begins `cmd` and records the whole frame into it (slot = frame % kFramesInFlight, whose
// previous use the caller has waited for); the caller may record readbacks, then ends and
// submits it. False when a Tyndall call failed (the message callback said why).
bool recordFrame(Renderer* renderer, VkCommandBuffer cmd, uint32_t slot, const FrameInput& input,
                 const DisplayTarget& display, std::string* error);

} // namespace engine
