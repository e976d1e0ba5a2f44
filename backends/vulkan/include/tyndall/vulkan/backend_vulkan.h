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
// Inputs and the layouts they must be in when the recorded commands execute (the backend reads
// Texture::layout and leaves every engine image in that layout):
// - scene depth: a depth format, `view` covering the depth aspect only, usage SAMPLED;
//   layout DEPTH_STENCIL_READ_ONLY_OPTIMAL, DEPTH_READ_ONLY_OPTIMAL, SHADER_READ_ONLY_OPTIMAL,
//   READ_ONLY_OPTIMAL or GENERAL. Framebuffer-sized (its pixel (x, y) is the scene target's pixel
//   (x, y)).
// - shadow map (ShadowMapLayout::Single or CascadedAtlas): a 2D depth texture, view of the depth
//   aspect, usage SAMPLED, same layouts as the scene depth.
// - scene target: a colour format with blending support, usage COLOR_ATTACHMENT; layout
//   COLOR_ATTACHMENT_OPTIMAL, ATTACHMENT_OPTIMAL or GENERAL. The first Composite onto a format
//   creates that format's pipeline (up to 8 formats per context).
//
// Implemented so far: directional lights, Single and CascadedAtlas shadow maps (an atlas element
// is read through GpuLightConstants::shadowRect; the core plans cascades in a later version and
// today sends Single only), accumulation at Full, Half and Quarter resolution with the sample
// counts the device renders R32G32B32A32_SFLOAT with (others are reported as Unsupported), the
// temporal filter. One backend serves one context at a time.
//
// Device memory per context, beyond the accumulation, distance, light-factor and history targets
// (accumulation-sized): the light volume's tile buffer, sized once for the largest grid the core
// plans (kMaxVolumeMeshCells² cells in kVolumeTileCells² tiles: 7.3 MB, 7.0 MiB), reused by every
// light of a frame. Each light records one compute dispatch (the tile classification, reading
// the shadow map) before its light-volume draws; the vertex stage reads that buffer as a storage
// buffer and the draws take their counts from it (vkCmdDrawIndirect).
//
// Synchronization. Before each pass the backend inserts, on every engine image the pass uses, an
// image barrier with oldLayout == newLayout == Texture::layout whose first scope is
// ALL_COMMANDS / MEMORY_WRITE: whatever wrote the image earlier in submission order on this queue
// is visible, with no layout change. After applyLighting the engine synchronizes its own later
// use of the scene target against COLOR_ATTACHMENT_OUTPUT writes (and of the depth textures
// against FRAGMENT_SHADER / VERTEX_SHADER reads), as after any of its own passes.
// All work of one context is recorded for one queue (InitInfo::queue's family); command buffers
// may be in flight concurrently on that queue. The context's constant buffer is updated with
// vkCmdUpdateBuffer before each pass, so recording needs no host-visible memory or fences.
//
// Threading: createBackend/destroyBackend and the recorded passes follow the context's rule (one
// thread at a time). createResources (called by createContext) submits one small command buffer
// to InitInfo::queue and waits for it (query-pool initialization), so the queue must not be used
// by another thread during createContext.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "tyndall/backend.h"
#include "tyndall/status.h"

namespace tyndall::vk {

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
    // Frames the engine keeps in flight, [1, 16]: the depth of the timestamp ring. With more
    // frames in flight than this, some frames' timings are skipped, never wrong.
    uint32_t framesInFlight = 3;
    // Optional: the VkPhysicalDeviceFeatures2 chain the engine passed to vkCreateDevice (with
    // VkPhysicalDeviceVulkan13Features in it). When set, the features are checked against what the
    // engine enabled; otherwise only against what the physical device supports. Read during
    // createBackend only.
    const VkPhysicalDeviceFeatures2* enabledFeatures = nullptr;
    // Optional: Vulkan allocation callbacks for every object the backend creates.
    const VkAllocationCallbacks* allocator = nullptr;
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
};

// Fills *out with the backend's function table (version, name, userData and all four entries).
// Returns Unsupported (naming the feature, extension or format) for a device that lacks a
// requirement, InvalidArgument for a bad InitInfo, OutOfMemory when the host allocation fails.
// On failure *out is left empty (userData null). The table's userData owns the backend: release
// it with destroyBackend after the context that used it was destroyed.
Status createBackend(const InitInfo& info, BackendInterface* out);
// Frees what createBackend allocated and clears *out. Null or an empty table is ignored.
void destroyBackend(BackendInterface* backend);

} // namespace tyndall::vk
