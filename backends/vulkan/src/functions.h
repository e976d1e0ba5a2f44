// The Vulkan commands the backend calls, loaded from the engine's vkGetInstanceProcAddr. Keeping
// them in a table (rather than the loader's global symbols) lets an engine hand in its own
// dispatch (a layer, a volk-style loader, a driver loaded by hand) and skips the loader's
// trampolines on every device call.
#pragma once

#include <vulkan/vulkan.h>

namespace tyndall::vk::detail {

#define TYNDALL_VK_INSTANCE_FUNCTIONS(X)                                                           \
    X(vkGetDeviceProcAddr)                                                                         \
    X(vkGetPhysicalDeviceProperties)                                                               \
    X(vkGetPhysicalDeviceProperties2)                                                              \
    X(vkGetPhysicalDeviceFeatures2)                                                                \
    X(vkGetPhysicalDeviceMemoryProperties)                                                         \
    X(vkGetPhysicalDeviceFormatProperties)                                                         \
    X(vkGetPhysicalDeviceImageFormatProperties)                                                    \
    X(vkGetPhysicalDeviceQueueFamilyProperties)                                                    \
    X(vkEnumerateDeviceExtensionProperties)

#define TYNDALL_VK_DEVICE_FUNCTIONS(X)                                                             \
    X(vkAllocateMemory)                                                                            \
    X(vkFreeMemory)                                                                                \
    X(vkCreateImage)                                                                               \
    X(vkDestroyImage)                                                                              \
    X(vkGetImageMemoryRequirements)                                                                \
    X(vkBindImageMemory)                                                                           \
    X(vkCreateImageView)                                                                           \
    X(vkDestroyImageView)                                                                          \
    X(vkCreateBuffer)                                                                              \
    X(vkDestroyBuffer)                                                                             \
    X(vkGetBufferMemoryRequirements)                                                               \
    X(vkBindBufferMemory)                                                                          \
    X(vkMapMemory)                                                                                 \
    X(vkUnmapMemory)                                                                               \
    X(vkCreateSampler)                                                                             \
    X(vkDestroySampler)                                                                            \
    X(vkCreateShaderModule)                                                                        \
    X(vkDestroyShaderModule)                                                                       \
    X(vkCreateDescriptorSetLayout)                                                                 \
    X(vkDestroyDescriptorSetLayout)                                                                \
    X(vkCreatePipelineLayout)                                                                      \
    X(vkDestroyPipelineLayout)                                                                     \
    X(vkCreateGraphicsPipelines)                                                                   \
    X(vkCreateComputePipelines)                                                                    \
    X(vkDestroyPipeline)                                                                           \
    X(vkCreateQueryPool)                                                                           \
    X(vkDestroyQueryPool)                                                                          \
    X(vkGetQueryPoolResults)                                                                       \
    X(vkCreateCommandPool)                                                                         \
    X(vkDestroyCommandPool)                                                                        \
    X(vkAllocateCommandBuffers)                                                                    \
    X(vkBeginCommandBuffer)                                                                        \
    X(vkEndCommandBuffer)                                                                          \
    X(vkCreateFence)                                                                               \
    X(vkDestroyFence)                                                                              \
    X(vkWaitForFences)                                                                             \
    X(vkQueueSubmit)                                                                               \
    X(vkCmdPipelineBarrier2)                                                                       \
    X(vkCmdBeginRendering)                                                                         \
    X(vkCmdEndRendering)                                                                           \
    X(vkCmdBindPipeline)                                                                           \
    X(vkCmdSetViewport)                                                                            \
    X(vkCmdSetScissor)                                                                             \
    X(vkCmdDraw)                                                                                   \
    X(vkCmdDrawIndirect)                                                                           \
    X(vkCmdDispatch)                                                                               \
    X(vkCmdPushConstants)                                                                          \
    X(vkCmdUpdateBuffer)                                                                           \
    X(vkCmdResetQueryPool)                                                                         \
    X(vkCmdWriteTimestamp2)                                                                        \
    X(vkCmdPushDescriptorSetKHR)

// VK_EXT_debug_utils, an instance extension: loaded (through getInstanceProcAddr) only with
// InitInfo::debugUtils, null otherwise, and then never called (debug_labels.h checks).
#define TYNDALL_VK_DEBUG_UTILS_FUNCTIONS(X)                                                        \
    X(vkCmdBeginDebugUtilsLabelEXT)                                                                \
    X(vkCmdEndDebugUtilsLabelEXT)                                                                  \
    X(vkSetDebugUtilsObjectNameEXT)

struct Functions {
#define TYNDALL_VK_DECLARE(name) PFN_##name name = nullptr;
    TYNDALL_VK_INSTANCE_FUNCTIONS(TYNDALL_VK_DECLARE)
    TYNDALL_VK_DEVICE_FUNCTIONS(TYNDALL_VK_DECLARE)
    TYNDALL_VK_DEBUG_UTILS_FUNCTIONS(TYNDALL_VK_DECLARE)
#undef TYNDALL_VK_DECLARE
};

// Load the instance-level entries, then the device-level ones (through vkGetDeviceProcAddr). Each
// returns the name of the first entry that is missing (e.g. a core 1.3 command on an instance
// created with a lower apiVersion, or vkCmdPushDescriptorSetKHR when the extension was not
// enabled on the device), or null when all loaded.
const char* loadInstanceFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr,
                                  VkInstance instance, Functions* out);
const char* loadDeviceFunctions(VkDevice device, Functions* out);
// The debug-utils entries, all or none: on a missing one the others are cleared too.
const char* loadDebugUtilsFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr,
                                    VkInstance instance, Functions* out);

} // namespace tyndall::vk::detail
