// The backend's host memory: every host allocation it makes goes through the engine's callbacks
// (InitInfo::allocator for the backend's device-level state, the context's AllocationCallbacks for
// a context's), or the C runtime when none are given. Nothing is allocated per frame.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

#include <vulkan/vulkan.h>

#include "tyndall/types.h"

namespace tyndall::vk::detail {

struct HostMemory {
    const VkAllocationCallbacks* vulkan = nullptr; // used when set
    AllocationCallbacks tyndall;                   // otherwise these, when set
    VkSystemAllocationScope scope = VK_SYSTEM_ALLOCATION_SCOPE_OBJECT;

    void* allocate(size_t size, size_t alignment) const {
        if (vulkan && vulkan->pfnAllocation)
            return vulkan->pfnAllocation(vulkan->pUserData, size, alignment, scope);
        if (tyndall.allocate) return tyndall.allocate(size, alignment, tyndall.userData);
        // The backend's types need no more than the C runtime's alignment.
        return alignment <= alignof(std::max_align_t) ? std::malloc(size) : nullptr;
    }
    void free(void* memory) const {
        if (!memory) return;
        if (vulkan && vulkan->pfnFree) return vulkan->pfnFree(vulkan->pUserData, memory);
        if (tyndall.free) return tyndall.free(memory, tyndall.userData);
        std::free(memory);
    }

    // An object constructed in memory from allocate; null when the allocation fails.
    template <typename T> T* create() const {
        void* memory = allocate(sizeof(T), alignof(T));
        return memory ? new (memory) T : nullptr;
    }
    template <typename T> void destroy(T* object) const {
        if (!object) return;
        object->~T();
        free(object);
    }
    // `count` default-constructed trivially destructible elements (release with free).
    template <typename T> T* array(size_t count) const {
        void* memory = allocate(sizeof(T) * (count ? count : 1), alignof(T));
        if (!memory) return nullptr;
        T* elements = static_cast<T*>(memory);
        for (size_t i = 0; i < count; ++i) new (elements + i) T();
        return elements;
    }
};

} // namespace tyndall::vk::detail
