// Host memory: every allocation of the core and the Vulkan backend goes through the engine's
// callbacks, and a frame allocates nothing at all once the context exists.
//
// This executable replaces the global operator new and delete to count every C++ heap allocation
// made while a Tyndall call runs (a thread-local window around each call), and passes counting
// AllocationCallbacks (the context's) and VkAllocationCallbacks (the backend's). The Vulkan
// commands the backend calls are handed to it through InitInfo::getInstanceProcAddr wrapped, so
// that what the validation layer (C++) and the driver allocate inside a Vulkan call is not counted
// as Tyndall's: the window closes while a Vulkan command runs.
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "functions.h" // the backend's list of the Vulkan commands it calls
#include "test_support.h"
#include "tyndall/presets.h"

namespace {

thread_local bool counting = false;
thread_local int insideVulkan = 0; // > 0 while a Vulkan command runs
std::atomic<uint64_t> heapAllocations{0};

void count() {
    if (counting && insideVulkan == 0) ++heapAllocations;
}

void* countedAllocate(std::size_t size) {
    count();
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}

// ---- The backend's Vulkan commands, each wrapped to mark the time spent inside Vulkan ----------

struct InVulkan {
    InVulkan() { ++insideVulkan; }
    ~InVulkan() { --insideVulkan; }
};

#define TYNDALL_TEST_REAL(name) PFN_##name real_##name = nullptr;
TYNDALL_VK_INSTANCE_FUNCTIONS(TYNDALL_TEST_REAL)
TYNDALL_VK_DEVICE_FUNCTIONS(TYNDALL_TEST_REAL)
TYNDALL_VK_DEBUG_UTILS_FUNCTIONS(TYNDALL_TEST_REAL)
#undef TYNDALL_TEST_REAL

template <typename Fn, Fn* Real> struct Wrapper;
template <typename R, typename... A, R(VKAPI_PTR** Real)(A...)>
struct Wrapper<R(VKAPI_PTR*)(A...), Real> {
    static R VKAPI_PTR call(A... arguments) {
        const InVulkan inside;
        return (*Real)(arguments...);
    }
};

PFN_vkVoidFunction VKAPI_PTR wrappedDeviceProcAddr(VkDevice device, const char* name) {
#define TYNDALL_TEST_WRAP(fn)                                                                      \
    if (std::strcmp(name, #fn) == 0) {                                                             \
        real_##fn = reinterpret_cast<PFN_##fn>(real_vkGetDeviceProcAddr(device, name));            \
        return real_##fn ? reinterpret_cast<PFN_vkVoidFunction>(                                    \
                               &Wrapper<PFN_##fn, &real_##fn>::call)                                \
                         : nullptr;                                                                 \
    }
    TYNDALL_VK_DEVICE_FUNCTIONS(TYNDALL_TEST_WRAP)
#undef TYNDALL_TEST_WRAP
    return real_vkGetDeviceProcAddr(device, name);
}

PFN_vkVoidFunction VKAPI_PTR wrappedInstanceProcAddr(VkInstance instance, const char* name) {
    if (std::strcmp(name, "vkGetDeviceProcAddr") == 0) {
        real_vkGetDeviceProcAddr =
            reinterpret_cast<PFN_vkGetDeviceProcAddr>(vkGetInstanceProcAddr(instance, name));
        return reinterpret_cast<PFN_vkVoidFunction>(&wrappedDeviceProcAddr);
    }
#define TYNDALL_TEST_WRAP(fn)                                                                      \
    if (std::strcmp(name, #fn) == 0) {                                                             \
        real_##fn = reinterpret_cast<PFN_##fn>(vkGetInstanceProcAddr(instance, name));              \
        return real_##fn ? reinterpret_cast<PFN_vkVoidFunction>(                                    \
                               &Wrapper<PFN_##fn, &real_##fn>::call)                                \
                         : nullptr;                                                                 \
    }
    TYNDALL_VK_INSTANCE_FUNCTIONS(TYNDALL_TEST_WRAP)
    TYNDALL_VK_DEBUG_UTILS_FUNCTIONS(TYNDALL_TEST_WRAP)
#undef TYNDALL_TEST_WRAP
    return vkGetInstanceProcAddr(instance, name);
}

} // namespace

void* operator new(std::size_t size) { return countedAllocate(size); }
void* operator new[](std::size_t size) { return countedAllocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    count();
    return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
    count();
    return std::malloc(size ? size : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace tyndall;
namespace headless = tyndall::vk::headless;

namespace {

// Aligned blocks that remember their size (for the Vulkan reallocation callback): the raw
// pointer and the size sit just below the aligned address.
void* alignedAllocate(size_t size, size_t alignment) {
    if (alignment < alignof(std::max_align_t)) alignment = alignof(std::max_align_t);
    const size_t header = 2 * sizeof(void*);
    auto* raw = static_cast<unsigned char*>(std::malloc(size + alignment + header));
    if (!raw) return nullptr;
    const uintptr_t start = reinterpret_cast<uintptr_t>(raw) + header;
    const uintptr_t aligned = (start + alignment - 1) / alignment * alignment;
    void** slots = reinterpret_cast<void**>(aligned);
    slots[-1] = raw;
    slots[-2] = reinterpret_cast<void*>(size);
    return reinterpret_cast<void*>(aligned);
}
size_t blockSize(void* p) { return reinterpret_cast<size_t>(static_cast<void**>(p)[-2]); }
void alignedFree(void* p) {
    if (p) std::free(static_cast<void**>(p)[-1]);
}

// Counts the calls of Tyndall into the callbacks.
struct CountingCallbacks {
    std::atomic<int> allocations{0}, frees{0};
    AllocationCallbacks tyndall() {
        AllocationCallbacks a;
        a.userData = this;
        a.allocate = [](size_t size, size_t alignment, void* user) -> void* {
            ++static_cast<CountingCallbacks*>(user)->allocations;
            return alignedAllocate(size, alignment);
        };
        a.free = [](void* memory, void* user) {
            ++static_cast<CountingCallbacks*>(user)->frees;
            alignedFree(memory);
        };
        return a;
    }
};

// The host-side allocations of Vulkan objects and of the backend's own state.
struct CountingVulkanCallbacks {
    std::atomic<int> allocations{0}, frees{0};
    VkAllocationCallbacks callbacks{};
    CountingVulkanCallbacks() {
        callbacks.pUserData = this;
        callbacks.pfnAllocation = [](void* user, size_t size, size_t alignment,
                                     VkSystemAllocationScope) -> void* {
            ++static_cast<CountingVulkanCallbacks*>(user)->allocations;
            return alignedAllocate(size, alignment);
        };
        // A reallocation counts as one allocation and frees the original (when there is one).
        callbacks.pfnReallocation = [](void* user, void* original, size_t size, size_t alignment,
                                       VkSystemAllocationScope) -> void* {
            auto* self = static_cast<CountingVulkanCallbacks*>(user);
            if (size == 0) {
                if (original) ++self->frees, alignedFree(original);
                return nullptr;
            }
            void* p = alignedAllocate(size, alignment);
            if (!p) return nullptr;
            ++self->allocations;
            if (original) {
                const size_t kept = blockSize(original);
                std::memcpy(p, original, kept < size ? kept : size);
                ++self->frees;
                alignedFree(original);
            }
            return p;
        };
        callbacks.pfnFree = [](void* user, void* memory) {
            if (!memory) return;
            ++static_cast<CountingVulkanCallbacks*>(user)->frees;
            alignedFree(memory);
        };
    }
};

// A Tyndall call with C++ heap allocations counted.
template <typename F> Status counted(F&& call) {
    counting = true;
    const Status s = call();
    counting = false;
    return s;
}

} // namespace

TEST_CASE("a frame allocates no host memory, creation goes through the callbacks", "[memory]") {
    test::Gpu gpu; // with the validation layer, as every Vulkan test

    CountingCallbacks contextMemory;
    CountingVulkanCallbacks backendMemory;
    {
        // A sun with a shadow map and several unshadowed lights (local lights are planned but
        // not rendered yet: directional ones stand in for "several lights").
        const ViewerDesc viewer =
            test::makeViewer({0, 3, 12}, {0, 2, 0}, 60.0, 96, 54, 0.5, 300.0);
        const image::Image depth = test::planeDepth(viewer, {0, 1, 0}, 0.0);
        LightDesc sun = test::testSun();
        const auto& d = sun.directional.direction;
        const ShadowMapDesc shadowDesc =
            test::orthoShadow({d.x, d.y, d.z}, {0, 0, 0}, 40.0, 100.0, 64, false);
        std::vector<LightDesc> others;
        for (int i = 0; i < 5; ++i) {
            LightDesc l = test::testSun();
            l.directional.direction = {float(i) - 2.0f, -1.0f, 0.5f};
            l.intensity = {1.0f, 0.8f, 0.6f};
            others.push_back(l);
        }
        headless::DeviceImage depthImage, shadowImage, target, target2;
        std::string error;
        INFO(error);
        REQUIRE(headless::createDepthImage(gpu.device, depth,
                                           VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                                           &depthImage, &error));
        REQUIRE(headless::createDepthImage(gpu.device, image::Image(64, 64, 1, 0.5f),
                                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, &shadowImage,
                                           &error));
        REQUIRE(headless::createColorTarget(gpu.device, image::Image(96, 54, 3, 0.0f), &target,
                                            &error));
        REQUIRE(headless::createColorTarget(gpu.device, image::Image(96, 54, 3, 0.0f), &target2,
                                            &error));

        vk::InitInfo info = gpu.initInfo();
        info.allocator = &backendMemory.callbacks;
        info.getInstanceProcAddr = &wrappedInstanceProcAddr; // marks the time inside Vulkan
        BackendInterface backend;
        // Creation is not counted on the C++ heap: the driver compiles pipelines there (Mesa's
        // LLVM is C++). Tyndall's own objects go through the callbacks, counted below.
        REQUIRE(vk::createBackend(info, &backend) == Status::Ok);
        const int backendCallbacks = backendMemory.allocations;
        CHECK(backendCallbacks > 0); // the backend's state (and the driver's objects)

        // Two views: the full pipeline (temporal filter, separate outputs) and a quarter-size one.
        ContextDesc descA = presetContext(Quality::High, 96, 54);
        descA.temporalFilter = true;
        descA.separateOutputs = true;
        ContextDesc descB = presetContext(Quality::Low, 96, 54);
        Context* contexts[2] = {};
        for (int i = 0; i < 2; ++i) {
            ContextDesc desc = i == 0 ? descA : descB;
            desc.backend = backend;
            desc.allocator = contextMemory.tyndall();
            REQUIRE(createContext(desc, &contexts[i]) == Status::Ok);
        }
        // Each context: the core's state and the backend's, both through the context's callbacks.
        CHECK(contextMemory.allocations == 4);

        const MediumDesc medium = test::hazyMedium();
        const VolumeDesc volume = presetVolume(Quality::High);
        PostprocessDesc post = presetPostprocess(Quality::High);
        post.temporalFactor = 0.8f;
        const int callbacksBeforeFrames = contextMemory.allocations;
        const int vulkanCallbacksBeforeFrames = backendMemory.allocations;
        for (int frame = 0; frame < 4; ++frame) {
            if (frame == 1) heapAllocations = 0; // frames after the first
            ViewerDesc v = viewer;
            v.previousViewProjection = viewer.viewProjection;
            v.viewport = {0, 0, 96u - uint32_t(frame) * 8u, 54}; // dynamic resolution too
            Status status = Status::Ok;
            REQUIRE(gpu.device.submitAndWait(
                [&](VkCommandBuffer cmd) {
                    for (int i = 0; i < 2 && status == Status::Ok; ++i) {
                        Context* c = contexts[i];
                        const vk::Texture* t = i == 0 ? &target.texture : &target2.texture;
                        status = counted([&] {
                            Status s = beginAccumulation(c, cmd, &depthImage.texture, v, medium);
                            if (s == Status::Ok)
                                s = renderVolume(c, cmd, &shadowImage.texture, shadowDesc, sun,
                                                 volume);
                            for (const LightDesc& l : others)
                                if (s == Status::Ok)
                                    s = renderVolume(c, cmd, nullptr, shadowDesc, l, volume);
                            if (s == Status::Ok) s = endAccumulation(c, cmd);
                            if (s == Status::Ok)
                                s = applyLighting(c, cmd, t, &depthImage.texture, post);
                            FrameTimings timings;
                            if (s == Status::Ok) (void)getFrameTimings(c, &timings);
                            OutputTextures outputs;
                            if (s == Status::Ok && i == 0) s = getOutputTextures(c, &outputs);
                            return s;
                        });
                    }
                },
                &error));
            REQUIRE(status == Status::Ok);
        }
        CHECK(heapAllocations == 0);
        CHECK(contextMemory.allocations == callbacksBeforeFrames);
        CHECK(backendMemory.allocations == vulkanCallbacksBeforeFrames);

        for (Context* c : contexts) destroyContext(c);
        vk::destroyBackend(&backend);
        CHECK(contextMemory.frees == contextMemory.allocations);
        for (headless::DeviceImage* i : {&target2, &target, &shadowImage, &depthImage})
            headless::destroyImage(gpu.device, i);
    }
    gpu.finish();
    CHECK(backendMemory.frees == backendMemory.allocations);
}
