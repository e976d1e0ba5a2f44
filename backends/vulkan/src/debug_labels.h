// What a capture tool (RenderDoc, Nsight) shows of Tyndall when the engine's instance has
// VK_EXT_debug_utils (InitInfo::debugUtils): every object the backend creates carries a name
// "Tyndall: <what>", every pass sits in a label region. Without the extension the commands are
// null and both helpers do nothing.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "functions.h"

#if defined(__GNUC__)
#define TYNDALL_PRINTF_FORMAT(formatIndex, firstArgument)                                         \
    __attribute__((format(printf, formatIndex, firstArgument)))
#else
#define TYNDALL_PRINTF_FORMAT(formatIndex, firstArgument)
#endif

namespace tyndall::vk::detail {

struct Common;

// Non-dispatchable handles are pointers on 64-bit platforms and uint64_t elsewhere.
template <class T> uint64_t handleBits(T* handle) {
    return uint64_t(reinterpret_cast<uintptr_t>(handle));
}
inline uint64_t handleBits(uint64_t handle) { return handle; }

// Names `handle` "Tyndall: " + the formatted text (+ " (context N)" for a context's objects,
// Common::contextNumber). A null handle is skipped, and so is a failure: naming never fails a
// creation.
void nameObject(const Common& c, VkObjectType type, uint64_t handle, const char* format, ...)
    TYNDALL_PRINTF_FORMAT(4, 5);

// Label colours, one per kind of work (RGBA, [0, 1]).
struct LabelColour {
    float rgba[4];
};
constexpr LabelColour kLabelAccumulation{{0.45f, 0.55f, 0.70f, 1.0f}}; // begin, end, depth copy
constexpr LabelColour kLabelScattering{{0.95f, 0.65f, 0.25f, 1.0f}};   // light factor, scattering
constexpr LabelColour kLabelVolume{{0.65f, 0.40f, 0.85f, 1.0f}};       // classification, mesh
constexpr LabelColour kLabelTemporal{{0.40f, 0.80f, 0.45f, 1.0f}};
constexpr LabelColour kLabelComposite{{0.30f, 0.60f, 0.95f, 1.0f}};

// One label region of a command buffer, from construction to destruction (so every return path
// closes it). The name is formatted into a fixed buffer: no heap allocation per frame.
class LabelRegion {
  public:
    LabelRegion(const Functions& vk, VkCommandBuffer cmd, const LabelColour& colour,
                const char* format, ...) TYNDALL_PRINTF_FORMAT(5, 6);
    ~LabelRegion();
    LabelRegion(const LabelRegion&) = delete;
    LabelRegion& operator=(const LabelRegion&) = delete;

  private:
    const Functions& vk_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE; // null: no region was opened
};

} // namespace tyndall::vk::detail
