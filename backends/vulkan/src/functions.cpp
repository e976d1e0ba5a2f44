#include "functions.h"

namespace tyndall::vk::detail {

const char* loadInstanceFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr,
                                  VkInstance instance, Functions* out) {
#define TYNDALL_VK_LOAD(name)                                                                      \
    out->name = reinterpret_cast<PFN_##name>(getInstanceProcAddr(instance, #name));                \
    if (!out->name) return #name;
    TYNDALL_VK_INSTANCE_FUNCTIONS(TYNDALL_VK_LOAD)
#undef TYNDALL_VK_LOAD
    return nullptr;
}

const char* loadDeviceFunctions(VkDevice device, Functions* out) {
#define TYNDALL_VK_LOAD(name)                                                                      \
    out->name = reinterpret_cast<PFN_##name>(out->vkGetDeviceProcAddr(device, #name));             \
    if (!out->name) return #name;
    TYNDALL_VK_DEVICE_FUNCTIONS(TYNDALL_VK_LOAD)
#undef TYNDALL_VK_LOAD
    return nullptr;
}

} // namespace tyndall::vk::detail
