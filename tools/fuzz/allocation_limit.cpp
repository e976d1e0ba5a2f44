// Global operator new and delete for the EXR fuzz target: inside an AllocationLimit, a request
// above the limit throws std::bad_alloc, as it would on a machine without that much memory,
// instead of reserving it.
// OpenEXR sizes some buffers from header fields before reading the bytes they describe
// (docs/hardening.md, "Findings"); with this the reader's catch turns such an input into an
// error message, and the run goes on at full speed rather than stopping at an out-of-memory
// report. Everything else still goes through malloc and free, which AddressSanitizer checks.
#include <cstddef>
#include <algorithm>
#include <cstdlib>
#include <new>

#include "allocation_limit.h"

size_t tyndall::fuzz::activeAllocationLimit = 0;

namespace {
bool refused(size_t size) {
    return tyndall::fuzz::activeAllocationLimit != 0 && size > tyndall::fuzz::activeAllocationLimit;
}

void* allocate(size_t size) {
    if (refused(size)) throw std::bad_alloc();
    void* memory = std::malloc(size ? size : 1);
    if (!memory) throw std::bad_alloc();
    return memory;
}
void* allocateNoThrow(size_t size) noexcept {
    if (refused(size)) return nullptr;
    return std::malloc(size ? size : 1);
}
void* allocateAligned(size_t size, std::align_val_t alignment) {
    if (refused(size)) throw std::bad_alloc();
    void* memory = nullptr;
    if (posix_memalign(&memory, std::max(size_t(alignment), sizeof(void*)), size ? size : 1) != 0)
        throw std::bad_alloc();
    return memory;
}
} // namespace

void* operator new(size_t size) { return allocate(size); }
void* operator new[](size_t size) { return allocate(size); }
void* operator new(size_t size, const std::nothrow_t&) noexcept { return allocateNoThrow(size); }
void* operator new[](size_t size, const std::nothrow_t&) noexcept { return allocateNoThrow(size); }
void* operator new(size_t size, std::align_val_t a) { return allocateAligned(size, a); }
void* operator new[](size_t size, std::align_val_t a) { return allocateAligned(size, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t, std::align_val_t) noexcept { std::free(p); }
