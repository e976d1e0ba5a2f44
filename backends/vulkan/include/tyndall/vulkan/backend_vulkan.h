// The Vulkan backend: executes Tyndall's passes in the engine's own command buffers, on the
// engine's own instance, device and queue. It never creates a device, a window or a swapchain.
//
//     tyndall::vk::InitInfo info;            // the engine's objects
//     tyndall::BackendInterface backend;
//     tyndall::vk::createBackend(info, &backend);
//     contextDesc.backend = backend;         // then tyndall::createContext(contextDesc, &ctx)
//     ...                                    // frames: pass VkCommandBuffer as CommandList and
//                                            // const tyndall::vk::Texture* as TextureHandle
//     tyndall::destroyContext(ctx);
//     tyndall::vk::destroyBackend(&backend);
//
// Device requirements (createBackend checks them and names the first one missing):
// - Vulkan 1.3 (the physical device, and the instance's apiVersion so that core 1.3 commands load)
//   with the features dynamicRendering and synchronization2 enabled;
// - the features dualSrcBlend (composite: scene · T + L in one blend) and depthClamp (light-volume
//   faces between the eye and the near plane must not be clipped) enabled;
// - the device extension VK_KHR_push_descriptor enabled;
// - R32G32B32A32_SFLOAT usable as a blendable colour attachment and as a sampled image.
// Timestamps are used when the queue family has timestampValidBits > 0; otherwise readTimings
// reports Unsupported.
//
// Inputs: the layouts they must be in when the recorded commands execute (the backend reads
// Texture::layout and leaves every engine image in that layout, never transitioning one), and the
// stages that read them. At each call's boundary the engine has made its writes to these images
// available and visible to those stages (as it would before a pass of its own reading them), and it
// synchronizes its later use of them against the same stages:
// - scene depth: a depth format, `view` covering the depth aspect only, usage SAMPLED;
//   layout DEPTH_STENCIL_READ_ONLY_OPTIMAL, DEPTH_READ_ONLY_OPTIMAL, SHADER_READ_ONLY_OPTIMAL,
//   READ_ONLY_OPTIMAL or GENERAL; at least the context's maximum size (its pixel (x, y) is the
//   scene target's pixel (x, y)). Read by FRAGMENT_SHADER (beginAccumulation, applyLighting).
// - shadow map (ShadowMapLayout::Single, CascadedAtlas or DualParaboloid): a 2D depth texture,
//   view of the depth aspect, usage SAMPLED, same layouts as the scene depth. CascadedArray and
//   Cube: the engine's 2D-array (or cube-compatible) depth texture with `view` of type
//   VK_IMAGE_VIEW_TYPE_2D_ARRAY over the layers it uses (depth aspect; Texture::layers its layer
//   count; every layer the engine's elements are in, in the layout given; a cube map's six faces
//   as layers 0-5, not a CUBE view: each face is read on its own, clamped at its edges), each
//   element a whole layer (ShadowMapElement::arrayLayer, the view's layer index). Read by
//   COMPUTE_SHADER and VERTEX_SHADER (renderVolume).
// - scene target: a colour format listed in InitInfo::sceneTargetFormats, usage
//   COLOR_ATTACHMENT; layout COLOR_ATTACHMENT_OPTIMAL, ATTACHMENT_OPTIMAL or GENERAL. Read and
//   written (blended) by COLOR_ATTACHMENT_OUTPUT (applyLighting).
//
// Output textures (ContextDesc::separateOutputs; tyndall::getOutputTextures hands them out as
// `const Texture*`): two R16G16B16A16_SFLOAT images of the context's maximum size, owned by the
// context, usage COLOR_ATTACHMENT | SAMPLED | TRANSFER_SRC (so that the engine may also copy
// them). applyLighting's WriteOutputs pass discards them (UNDEFINED -> COLOR_ATTACHMENT_OPTIMAL,
// after the FRAGMENT_SHADER and COMPUTE_SHADER work recorded before it), draws the viewport's
// rectangle (the rest of each image is undefined) and leaves them in SHADER_READ_ONLY_OPTIMAL
// (Texture::layout), its writes made visible to SHADER_SAMPLED_READ in FRAGMENT_SHADER and
// COMPUTE_SHADER by its own barrier. So the engine samples them in any command after
// applyLighting on the queue (later submissions too) with no barrier of its own, and records its
// reads of a frame before the context's next applyLighting. Any other use (a copy, another
// layout) is the engine's to synchronize: its own barriers, the last of them returning the image
// to SHADER_READ_ONLY_OPTIMAL with FRAGMENT_SHADER in its second scope, so that Tyndall's next
// discard is ordered after them. Before the first applyLighting they must not be read.
//
// Implemented so far: directional lights, Single and CascadedAtlas shadow maps (cascades: one 2D
// depth texture holding every cascade's element as a rectangle, ShadowMapElement::offsetX/Y,
// width/height, read through GpuLightConstants::shadowRect; each cascade is one ShadowVolumeMesh
// pass clamped to its split range, docs/backend-contract.md) and CascadedArray (the engine's
// 2D-array view of its cascades, as it has it: the light volume's shaders have a sampler2DArray
// variant, chosen per pass, and read layer ShadowMapElement::arrayLayer). Accumulation at Full, Half and Quarter resolution with the sample
// counts the device renders R32G32B32A32_SFLOAT with (others are reported as Unsupported), the
// temporal filter, separate outputs.
//
// Views. One backend serves any number of contexts (split screen, stereo, reflection captures).
// The shader modules, layouts and the pipelines that depend on no context's configuration are
// created by createBackend; those a context's sample count, accumulation factor, scene-target
// formats and separate outputs select by the first context that needs them, and shared by every
// later one. Nothing is created while recording. Several contexts' frames may be recorded into one
// command buffer.
//
// Device memory per context: the accumulation, distance and light-factor targets (and the MSAA
// and history targets when used), accumulation-sized, allocated for the context's maximum size;
// with separate outputs the two output textures, 16 bytes per pixel of the maximum size;
// the light volume's tile buffer, sized for the largest grid the core plans
// (kMaxVolumeMeshCells² cells in kVolumeTileCells² tiles: 7.3 MB, 7.0 MiB), reused by every
// light of a frame; the constant ring (host-visible and coherent, preferably device-local too):
// framesInFlight × (768 + 3072 × maxLightsPerFrame) bytes (a 512-byte block per light and shadow
// element, up to kMaxShadowElements). Each light records one compute dispatch
// (the tile classification, reading the shadow map) before its light-volume draws; the vertex
// stage reads the tile buffer as a storage buffer and the draws take their counts from it
// (vkCmdDrawIndirect).
//
// Synchronization. The backend's barriers cover only its own targets and buffers, with the
// stages and accesses that use them (no ALL_COMMANDS, no full memory barrier). Each constant block
// is written once per frame by the host, into the frame's slot of the context's constant ring, so
// the GPU never waits on a constant upload: a context must not have more than
// InitInfo::framesInFlight frames in flight (the engine waits for frame N's command buffer before
// recording frame N + framesInFlight of the same context, as it does for its own per-frame
// buffers). All work of one context is recorded for one queue (InitInfo::queue's family).
//
// Debugging. With InitInfo::debugUtils (the engine's instance has VK_EXT_debug_utils), captures
// (RenderDoc, Nsight) and the validation layer's messages show Tyndall's work by name:
// - every pass the backend records sits in one label region (vkCmdBeginDebugUtilsLabelEXT ...
//   vkCmdEndDebugUtilsLabelEXT, balanced within the recordPass call that opened it; a pass that
//   fails its checks records none): "Tyndall: begin accumulation", "Tyndall: light N scattering"
//   and "Tyndall: light N volume" (N = the light's index in the frame, the order of its
//   renderVolume call from 0), "Tyndall: end accumulation", "Tyndall: temporal filter",
//   "Tyndall: composite"; inside them, nested regions for the internal steps ("Tyndall: depth
//   copy", "Tyndall: light factor", "Tyndall: tile classification", "Tyndall: MSAA resolve");
// - every Vulkan object the backend creates (sampler, layouts, shader modules, pipelines, images,
//   image views, buffers, device memory, query pool and the one-time command pool, command buffer
//   and fence of the query pool's reset) is named "Tyndall: <what>" with
//   vkSetDebugUtilsObjectNameEXT, a context's objects ending in " (context N)", N = 1, 2, ... in
//   the order the backend's contexts were created. Names are set at creation; a failure to set one
//   is ignored.
// Labels are formatted into fixed buffers: recording allocates nothing for them. Without
// debugUtils none of the three commands is loaded or called.
//
// Threading: createBackend/destroyBackend follow the context's rule (one thread at a time);
// different contexts of one backend may record on different threads, but their creation and
// destruction (which touch the backend's shared pipelines) must not overlap with any other call of
// the backend. createResources (called by createContext) submits one small command buffer to
// InitInfo::queue and waits for it (query-pool initialization) when the device has timestamps, so
// the queue must not be used by another thread during createContext.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "tyndall/backend.h"
#include "tyndall/status.h"

namespace tyndall::vk {

// The most scene-target formats a backend composites onto (InitInfo::sceneTargetFormats).
constexpr uint32_t kMaxSceneTargetFormats = 8;

struct InitInfo {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE; // the queue the engine submits Tyndall's command buffers to
    uint32_t queueFamily = 0;       // its family (graphics)
    // Optional; null: the Vulkan loader's vkGetInstanceProcAddr. Every instance and device
    // function the backend calls is loaded through it (then vkGetDeviceProcAddr), never through
    // the loader's global symbols.
    PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
    // Frames of one context the engine keeps in flight, [1, 16]: the depth of each context's
    // constant ring and timestamp ring. The engine must not record a context's frame N +
    // framesInFlight before its frame N has completed on the GPU.
    uint32_t framesInFlight = 3;
    // Optional: the VkPhysicalDeviceFeatures2 chain the engine passed to vkCreateDevice (with
    // VkPhysicalDeviceVulkan13Features in it). When set, the features are checked against what the
    // engine enabled; otherwise only against what the physical device supports. Read during
    // createBackend only.
    const VkPhysicalDeviceFeatures2* enabledFeatures = nullptr;
    // Optional: Vulkan allocation callbacks for every object the backend creates.
    const VkAllocationCallbacks* allocator = nullptr;
    // The formats of the scene targets applyLighting composites onto, [1, kMaxSceneTargetFormats]
    // of them, each with blended colour-attachment support. Their composite pipelines are created
    // with the contexts; a scene target of another format is refused. Read during createBackend
    // only.
    const VkFormat* sceneTargetFormats = nullptr;
    uint32_t sceneTargetFormatCount = 0;
    // The instance was created with VK_EXT_debug_utils: passes get label regions, objects names
    // (see Debugging above). createBackend then loads vkCmdBeginDebugUtilsLabelEXT,
    // vkCmdEndDebugUtilsLabelEXT and vkSetDebugUtilsObjectNameEXT through getInstanceProcAddr and
    // fails with Unsupported, naming the command, when one is missing. false: none is called.
    bool debugUtils = false;
    // Optional: where createBackend says what is missing or wrong (createResources and recordPass
    // report through the context's callback instead).
    MessageCallback messageCallback = nullptr;
    void* messageUserData = nullptr;
};

// An engine image as the backend sees it; engines pass `const Texture*` as tyndall::TextureHandle.
// The Texture must stay valid during the Tyndall call it is passed to; the image and view until
// the recorded commands have executed.
struct Texture {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE; // depth textures: a view of the depth aspect only
    VkFormat format = VK_FORMAT_UNDEFINED;
    // The layout the engine keeps the image in while Tyndall's commands run; the backend leaves it
    // there (see the list of accepted layouts above).
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    uint32_t width = 0, height = 0; // pixels (one layer)
    // Layers of `view`: 1 for a 2D view; a CascadedArray or Cube shadow map's 2D-array view, its
    // layer count (each ShadowMapElement::arrayLayer must be below it).
    uint32_t layers = 1;
};

// Fills *out with the backend's function table (version, name, userData and every entry).
// Returns Unsupported (naming the feature, extension or format) for a device that lacks a
// requirement, InvalidArgument for a bad InitInfo, OutOfMemory when the host allocation fails.
// On failure *out is left empty (userData null). The table's userData owns the backend: release
// it with destroyBackend after the context that used it was destroyed.
Status createBackend(const InitInfo& info, BackendInterface* out);
// Frees what createBackend allocated and clears *out. Null or an empty table is ignored.
void destroyBackend(BackendInterface* backend);

} // namespace tyndall::vk
