#include "debug_labels.h"

#include <cstdarg>
#include <cstdio>

#include "backend_state.h"

namespace tyndall::vk::detail {

namespace {

constexpr size_t kNameBytes = 128; // longer names are cut, never allocated

} // namespace

void nameObject(const Common& c, VkObjectType type, uint64_t handle, const char* format, ...) {
    if (!c.vk.vkSetDebugUtilsObjectNameEXT || handle == 0) return;
    char name[kNameBytes];
    int length = std::snprintf(name, sizeof name, "Tyndall: ");
    va_list args;
    va_start(args, format);
    length += std::vsnprintf(name + length, sizeof name - size_t(length), format, args);
    va_end(args);
    if (c.contextNumber != 0 && length > 0 && size_t(length) < sizeof name)
        std::snprintf(name + length, sizeof name - size_t(length), " (context %u)",
                      c.contextNumber);
    VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
    info.objectType = type;
    info.objectHandle = handle;
    info.pObjectName = name;
    // A name is a debugging aid: its failure (out of host memory) must not fail a creation.
    (void)c.vk.vkSetDebugUtilsObjectNameEXT(c.info.device, &info);
}

LabelRegion::LabelRegion(const Functions& vk, VkCommandBuffer cmd, const LabelColour& colour,
                         const char* format, ...)
    : vk_(vk) {
    if (!vk.vkCmdBeginDebugUtilsLabelEXT || !vk.vkCmdEndDebugUtilsLabelEXT) return;
    char name[kNameBytes];
    va_list args;
    va_start(args, format);
    std::vsnprintf(name, sizeof name, format, args);
    va_end(args);
    VkDebugUtilsLabelEXT label{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
    label.pLabelName = name;
    for (int i = 0; i < 4; ++i)
        label.color[i] = colour.rgba[i];
    vk.vkCmdBeginDebugUtilsLabelEXT(cmd, &label);
    cmd_ = cmd;
}

LabelRegion::~LabelRegion() {
    if (cmd_) vk_.vkCmdEndDebugUtilsLabelEXT(cmd_);
}

} // namespace tyndall::vk::detail
