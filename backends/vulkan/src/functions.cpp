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

const char* loadDebugUtilsFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr,
                                    VkInstance instance, Functions* out) {
    const char* missing = nullptr;
#define TYNDALL_VK_LOAD(name)                                                                      \
    out->name = reinterpret_cast<PFN_##name>(getInstanceProcAddr(instance, #name));                \
    if (!out->name && !missing) missing = #name;
    TYNDALL_VK_DEBUG_UTILS_FUNCTIONS(TYNDALL_VK_LOAD)
#undef TYNDALL_VK_LOAD
    if (missing) {
#define TYNDALL_VK_CLEAR(name) out->name = nullptr;
        TYNDALL_VK_DEBUG_UTILS_FUNCTIONS(TYNDALL_VK_CLEAR)
#undef TYNDALL_VK_CLEAR
    }
    return missing;
}

} // namespace tyndall::vk::detail
