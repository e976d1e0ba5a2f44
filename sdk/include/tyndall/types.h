// Plain value types shared by every Tyndall descriptor.
//
// Contract: matrices are column-major (element (row r, column c) at m[c * 4 + r]), they multiply
// column vectors (clip = M * world), and clip space follows Vulkan: x, y in [-1, 1], depth z/w in
// [0, 1], 0 or 1 at the near plane as ViewerDesc::depthConvention says. This matches GLSL and
// GLM, so engines on those conventions can copy matrices verbatim.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tyndall {

struct Float3 {
    float x = 0.0f, y = 0.0f, z = 0.0f;
};

struct Float4x4 {
    float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; // identity by default
};

// A rectangle in pixels of the render target, origin top-left.
struct Viewport {
    uint32_t x = 0, y = 0;
    uint32_t width = 0, height = 0; // pixels, > 0
};

// Host memory. allocate and free both null: the C runtime; otherwise both set. alignment is a
// power of two <= alignof(std::max_align_t) * 4. Called only while a context is created or
// destroyed, on that call's thread: no per-frame call allocates host memory.
struct AllocationCallbacks {
    void* userData = nullptr;
    void* (*allocate)(size_t size, size_t alignment, void* userData) = nullptr;
    void (*free)(void* memory, void* userData) = nullptr;
};

} // namespace tyndall
