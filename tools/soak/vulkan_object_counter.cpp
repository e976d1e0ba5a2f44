#include "vulkan_object_counter.h"

#include <cstring>

namespace tyndall::soak {
namespace {

VulkanObjectCounts counts;
PFN_vkGetInstanceProcAddr realGetInstanceProcAddr = nullptr;
PFN_vkGetDeviceProcAddr realGetDeviceProcAddr = nullptr;

void created(VulkanObject type, int64_t n = 1) {
    counts.live[uint32_t(type)] += n;
    counts.created[uint32_t(type)] += n;
}
void destroyed(VulkanObject type) {
    --counts.live[uint32_t(type)];
}

// vkCreate<Type> / vkDestroy<Type> pairs of one signature: count successful creations and the
// destruction of non-null handles (destroying VK_NULL_HANDLE is a valid no-op).
#define TYNDALL_COUNTED_PAIR(Type)                                                                 \
    PFN_vkCreate##Type realCreate##Type = nullptr;                                                 \
    PFN_vkDestroy##Type realDestroy##Type = nullptr;                                               \
    VKAPI_ATTR VkResult VKAPI_CALL countedCreate##Type(VkDevice device,                            \
                                                       const Vk##Type##CreateInfo* info,           \
                                                       const VkAllocationCallbacks* allocator,     \
                                                       Vk##Type* out) {                            \
        const VkResult r = realCreate##Type(device, info, allocator, out);                         \
        if (r == VK_SUCCESS) created(VulkanObject::Type);                                          \
        return r;                                                                                  \
    }                                                                                              \
    VKAPI_ATTR void VKAPI_CALL countedDestroy##Type(VkDevice device, Vk##Type object,              \
                                                    const VkAllocationCallbacks* allocator) {      \
        if (object != VK_NULL_HANDLE) destroyed(VulkanObject::Type);                               \
        realDestroy##Type(device, object, allocator);                                              \
    }

TYNDALL_COUNTED_PAIR(Image)
TYNDALL_COUNTED_PAIR(ImageView)
TYNDALL_COUNTED_PAIR(Buffer)
TYNDALL_COUNTED_PAIR(Sampler)
TYNDALL_COUNTED_PAIR(ShaderModule)
TYNDALL_COUNTED_PAIR(DescriptorSetLayout)
TYNDALL_COUNTED_PAIR(PipelineLayout)
TYNDALL_COUNTED_PAIR(QueryPool)
TYNDALL_COUNTED_PAIR(Fence)
TYNDALL_COUNTED_PAIR(CommandPool)
#undef TYNDALL_COUNTED_PAIR

PFN_vkAllocateMemory realAllocateMemory = nullptr;
PFN_vkFreeMemory realFreeMemory = nullptr;
VKAPI_ATTR VkResult VKAPI_CALL countedAllocateMemory(VkDevice device,
                                                     const VkMemoryAllocateInfo* info,
                                                     const VkAllocationCallbacks* allocator,
                                                     VkDeviceMemory* out) {
    const VkResult r = realAllocateMemory(device, info, allocator, out);
    if (r == VK_SUCCESS) created(VulkanObject::DeviceMemory);
    return r;
}
VKAPI_ATTR void VKAPI_CALL countedFreeMemory(VkDevice device, VkDeviceMemory memory,
                                             const VkAllocationCallbacks* allocator) {
    if (memory != VK_NULL_HANDLE) destroyed(VulkanObject::DeviceMemory);
    realFreeMemory(device, memory, allocator);
}

// Pipelines: count the non-null handles of the array (a failed creation may still return some).
int64_t nonNull(uint32_t count, const VkPipeline* pipelines) {
    int64_t n = 0;
    for (uint32_t i = 0; i < count; ++i) n += pipelines[i] != VK_NULL_HANDLE;
    return n;
}
PFN_vkCreateGraphicsPipelines realCreateGraphicsPipelines = nullptr;
PFN_vkCreateComputePipelines realCreateComputePipelines = nullptr;
PFN_vkDestroyPipeline realDestroyPipeline = nullptr;
VKAPI_ATTR VkResult VKAPI_CALL countedCreateGraphicsPipelines(
    VkDevice device, VkPipelineCache cache, uint32_t count,
    const VkGraphicsPipelineCreateInfo* infos, const VkAllocationCallbacks* allocator,
    VkPipeline* out) {
    const VkResult r = realCreateGraphicsPipelines(device, cache, count, infos, allocator, out);
    created(VulkanObject::Pipeline, nonNull(count, out));
    return r;
}
VKAPI_ATTR VkResult VKAPI_CALL countedCreateComputePipelines(
    VkDevice device, VkPipelineCache cache, uint32_t count,
    const VkComputePipelineCreateInfo* infos, const VkAllocationCallbacks* allocator,
    VkPipeline* out) {
    const VkResult r = realCreateComputePipelines(device, cache, count, infos, allocator, out);
    created(VulkanObject::Pipeline, nonNull(count, out));
    return r;
}
VKAPI_ATTR void VKAPI_CALL countedDestroyPipeline(VkDevice device, VkPipeline pipeline,
                                                  const VkAllocationCallbacks* allocator) {
    if (pipeline != VK_NULL_HANDLE) destroyed(VulkanObject::Pipeline);
    realDestroyPipeline(device, pipeline, allocator);
}

// The wrapped commands: name, where the real one is kept, the wrapper.
struct Wrapped {
    const char* name;
    PFN_vkVoidFunction* real;
    PFN_vkVoidFunction wrapper;
};
#define TYNDALL_WRAP(name, real, wrapper)                                                          \
    {name, reinterpret_cast<PFN_vkVoidFunction*>(&real),                                           \
     reinterpret_cast<PFN_vkVoidFunction>(&wrapper)}
#define TYNDALL_WRAP_PAIR(Type)                                                                    \
    TYNDALL_WRAP("vkCreate" #Type, realCreate##Type, countedCreate##Type),                         \
        TYNDALL_WRAP("vkDestroy" #Type, realDestroy##Type, countedDestroy##Type)
const Wrapped kWrapped[] = {
    TYNDALL_WRAP_PAIR(Image),
    TYNDALL_WRAP_PAIR(ImageView),
    TYNDALL_WRAP_PAIR(Buffer),
    TYNDALL_WRAP_PAIR(Sampler),
    TYNDALL_WRAP_PAIR(ShaderModule),
    TYNDALL_WRAP_PAIR(DescriptorSetLayout),
    TYNDALL_WRAP_PAIR(PipelineLayout),
    TYNDALL_WRAP_PAIR(QueryPool),
    TYNDALL_WRAP_PAIR(Fence),
    TYNDALL_WRAP_PAIR(CommandPool),
    TYNDALL_WRAP("vkAllocateMemory", realAllocateMemory, countedAllocateMemory),
    TYNDALL_WRAP("vkFreeMemory", realFreeMemory, countedFreeMemory),
    TYNDALL_WRAP("vkCreateGraphicsPipelines", realCreateGraphicsPipelines,
                 countedCreateGraphicsPipelines),
    TYNDALL_WRAP("vkCreateComputePipelines", realCreateComputePipelines,
                 countedCreateComputePipelines),
    TYNDALL_WRAP("vkDestroyPipeline", realDestroyPipeline, countedDestroyPipeline),
};
#undef TYNDALL_WRAP_PAIR
#undef TYNDALL_WRAP

// The wrapper for `name` with `real` as the command behind it, or `real` itself when the
// command is not counted (or not available).
PFN_vkVoidFunction wrap(const char* name, PFN_vkVoidFunction real) {
    if (!real) return nullptr;
    for (const Wrapped& w : kWrapped)
        if (std::strcmp(name, w.name) == 0) {
            *w.real = real;
            return w.wrapper;
        }
    return real;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL countingGetDeviceProcAddr(VkDevice device,
                                                                   const char* name) {
    return wrap(name, realGetDeviceProcAddr(device, name));
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL countingGetInstanceProcAddrImpl(VkInstance instance,
                                                                         const char* name) {
    const PFN_vkVoidFunction real = realGetInstanceProcAddr(instance, name);
    if (std::strcmp(name, "vkGetDeviceProcAddr") == 0) {
        realGetDeviceProcAddr = reinterpret_cast<PFN_vkGetDeviceProcAddr>(real);
        return real ? reinterpret_cast<PFN_vkVoidFunction>(&countingGetDeviceProcAddr) : nullptr;
    }
    return wrap(name, real);
}

} // namespace

const char* toString(VulkanObject type) {
    switch (type) {
    case VulkanObject::DeviceMemory: return "memory";
    case VulkanObject::Image: return "image";
    case VulkanObject::ImageView: return "view";
    case VulkanObject::Buffer: return "buffer";
    case VulkanObject::Sampler: return "sampler";
    case VulkanObject::ShaderModule: return "shader";
    case VulkanObject::DescriptorSetLayout: return "set layout";
    case VulkanObject::PipelineLayout: return "pipeline layout";
    case VulkanObject::Pipeline: return "pipeline";
    case VulkanObject::QueryPool: return "query pool";
    case VulkanObject::Fence: return "fence";
    case VulkanObject::CommandPool: return "command pool";
    case VulkanObject::Count: break;
    }
    return "?";
}

int64_t VulkanObjectCounts::totalLive() const {
    int64_t n = 0;
    for (int64_t v : live) n += v;
    return n;
}

int64_t VulkanObjectCounts::totalCreated() const {
    int64_t n = 0;
    for (int64_t v : created) n += v;
    return n;
}

PFN_vkGetInstanceProcAddr countingGetInstanceProcAddr(PFN_vkGetInstanceProcAddr real) {
    realGetInstanceProcAddr = real;
    return &countingGetInstanceProcAddrImpl;
}

VulkanObjectCounts vulkanObjectCounts() {
    return counts;
}

} // namespace tyndall::soak
