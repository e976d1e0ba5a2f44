// Counts the Vulkan objects the backend creates and destroys: a vkGetInstanceProcAddr to hand to
// the backend (InitInfo::getInstanceProcAddr), which loads every command through it, that answers
// the object-creating and -destroying commands with counting wrappers around the real ones. Only
// what is loaded through it is counted: the backend's objects, not the engine's (the headless
// device's own images, command buffers and fences).
//
// One device per process (the wrappers keep the real commands in globals); not thread-safe.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

namespace tyndall::soak {

enum class VulkanObject : uint32_t {
    DeviceMemory,
    Image,
    ImageView,
    Buffer,
    Sampler,
    ShaderModule,
    DescriptorSetLayout,
    PipelineLayout,
    Pipeline,
    QueryPool,
    Fence,
    CommandPool,
    Count
};
const char* toString(VulkanObject type);

struct VulkanObjectCounts {
    int64_t live[uint32_t(VulkanObject::Count)] = {};    // created minus destroyed
    int64_t created[uint32_t(VulkanObject::Count)] = {}; // since the process started
    int64_t totalLive() const;
    int64_t totalCreated() const;
};

// The counting vkGetInstanceProcAddr in front of `real` (the loader's, say).
PFN_vkGetInstanceProcAddr countingGetInstanceProcAddr(PFN_vkGetInstanceProcAddr real);
VulkanObjectCounts vulkanObjectCounts();

} // namespace tyndall::soak
