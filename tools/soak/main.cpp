// tyndall-soak: many frames through the Vulkan backend on a headless device, as an engine renders
// them for hours, with the context re-created and the render size changed every K frames; prints
// the resident memory, Tyndall's live host allocations and the backend's live Vulkan objects at
// each change, and fails on growth beyond the bounds below (docs/hardening.md, "Soak").
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "resident_memory.h"
#include "tyndall/scene/baker.h"
#include "tyndall/scene/scene.h"
#include "tyndall/tyndall.h"
#include "tyndall/vulkan/backend_vulkan.h"
#include "tyndall/vulkan/headless.h"
#include "vulkan_object_counter.h"

namespace {

using namespace tyndall;

const char* kUsage = R"(usage: tyndall-soak [options]
  --scene PATH          scene file (default conformance/scenes/lamp_fence.scene)
  --size WxH            the context's framebuffer, the largest render size (default 160x90)
  --frames N            frames to render (default 10000)
  --interval K          frames between context re-creations and render-size changes (default 100)
  --rss-bound-mib B     allowed growth of the resident memory after the warm-up (default 8)
  --no-validation       without VK_LAYER_KHRONOS_validation (faster; the default fails on any
                        validation message)
  --sync-validation     also the layer's synchronization validation (off by default: its own
                        state grows ~7 KiB a frame in the layer Debian 12 ships, which a long
                        soak would read as a leak; docs/hardening.md, "Soak")
Every K frames the context is destroyed and created again with the next quality preset (low,
medium, high, ultra: each its own targets, MSAA and temporal history) and the frames render the
next size of the cycle full, 3/4, 1/2, 1/4 of the framebuffer (dynamic resolution: the
viewport changes, nothing else). The first 4 K frames are the warm-up: each preset once, while
the backend may still fill its caches (pipelines it keeps for a configuration). The next 4 K
frames give the references: the backend's live Vulkan objects after each preset's creation, and
with no context at all. Fails (exit 1) when, at any later change:
  - the backend's live Vulkan objects differ from the reference (any difference is a leak or a
    double destruction: the counts are exact, so the bound is zero);
  - Tyndall's live host allocations (through ContextDesc::allocator) differ likewise, or are not
    all freed by destroyContext, or a frame allocated host memory at all (types.h: only context
    creation and destruction allocate);
  - the resident memory exceeds its value at the end of the warm-up by more than B MiB;
and at the end when anything of the backend is still alive after destroyBackend, or a call
failed, or the validation layer or Tyndall reported a warning or an error.
)";

struct Options {
    std::string scene = "conformance/scenes/lamp_fence.scene";
    uint32_t width = 160, height = 90;
    uint64_t frames = 10000;
    uint64_t interval = 100;
    double rssBoundMiB = 8.0;
    bool validation = true;
    bool synchronizationValidation = false;
};

int usageError(const std::string& text) {
    std::fprintf(stderr, "tyndall-soak: %s\n%s", text.c_str(), kUsage);
    return 2;
}

// 0: run; -1: --help; > 0: exit code.
int parseArgs(int argc, char** argv, Options* o) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&](std::string* out) {
            if (i + 1 >= argc) return false;
            *out = argv[++i];
            return true;
        };
        std::string v;
        if (arg == "--help" || arg == "-h") {
            std::printf("%s", kUsage);
            return -1;
        } else if (arg == "--scene") {
            if (!value(&o->scene)) return usageError("--scene needs a path");
        } else if (arg == "--size") {
            unsigned w = 0, h = 0;
            char tail = 0;
            if (!value(&v) || std::sscanf(v.c_str(), "%ux%u%c", &w, &h, &tail) != 2 || w < 4 ||
                h < 4 || w > 4096 || h > 4096)
                return usageError("--size takes WxH, each in [4, 4096], e.g. 160x90");
            o->width = w, o->height = h;
        } else if (arg == "--frames") {
            char* end = nullptr;
            if (!value(&v) || (o->frames = std::strtoull(v.c_str(), &end, 10)) == 0 || *end)
                return usageError("--frames takes a positive integer");
        } else if (arg == "--interval") {
            char* end = nullptr;
            if (!value(&v) || (o->interval = std::strtoull(v.c_str(), &end, 10)) == 0 || *end)
                return usageError("--interval takes a positive integer");
        } else if (arg == "--rss-bound-mib") {
            char* end = nullptr;
            if (!value(&v) || (o->rssBoundMiB = std::strtod(v.c_str(), &end)) < 0.0 || *end)
                return usageError("--rss-bound-mib takes a number >= 0");
        } else if (arg == "--no-validation") {
            o->validation = false;
        } else if (arg == "--sync-validation") {
            o->synchronizationValidation = true;
        } else {
            return usageError("unknown option '" + arg + "'");
        }
    }
    return 0;
}

int fail(const std::string& text) {
    std::fprintf(stderr, "tyndall-soak: FAILED: %s\n", text.c_str());
    return 1;
}

// Tyndall's host allocations through ContextDesc::allocator.
struct HostAllocations {
    int64_t live = 0;
    uint64_t calls = 0; // allocate calls since the start
    static void* allocate(size_t size, size_t alignment, void* user) {
        auto* self = static_cast<HostAllocations*>(user);
        void* memory = nullptr;
        if (posix_memalign(&memory, alignment < sizeof(void*) ? sizeof(void*) : alignment,
                           size ? size : 1) != 0)
            return nullptr;
        ++self->live, ++self->calls;
        return memory;
    }
    static void release(void* memory, void* user) {
        if (!memory) return;
        --static_cast<HostAllocations*>(user)->live;
        std::free(memory);
    }
};

struct Messages {
    std::vector<std::string> problems; // warnings and errors of Tyndall and the backend
    static void callback(Severity severity, const char* text, void* user) {
        if (severity == Severity::Warning || severity == Severity::Error)
            static_cast<Messages*>(user)->problems.emplace_back(text);
    }
};

// The engine's images for the frames: created once, at the framebuffer's size (the render size
// is the viewport's).
struct EngineImages {
    vk::headless::Device& device;
    vk::headless::DeviceImage depth, target;
    std::vector<vk::headless::DeviceImage> shadows;
    explicit EngineImages(vk::headless::Device& d) : device(d) {}
    ~EngineImages() {
        vk::headless::destroyImage(device, &depth);
        vk::headless::destroyImage(device, &target);
        for (vk::headless::DeviceImage& s : shadows) vk::headless::destroyImage(device, &s);
    }
};

struct Snapshot {
    soak::VulkanObjectCounts objects;
    int64_t hostLive = 0;
};

std::string describe(const soak::VulkanObjectCounts& counts) {
    std::string text;
    for (uint32_t t = 0; t < uint32_t(soak::VulkanObject::Count); ++t) {
        if (counts.live[t] == 0) continue;
        if (!text.empty()) text += ", ";
        text += std::to_string(counts.live[t]) + " " + soak::toString(soak::VulkanObject(t));
    }
    return text.empty() ? "none" : text;
}

// Where `now` differs from `then`, per object type; empty when they agree.
std::string difference(const soak::VulkanObjectCounts& then, const soak::VulkanObjectCounts& now) {
    std::string text;
    for (uint32_t t = 0; t < uint32_t(soak::VulkanObject::Count); ++t) {
        if (then.live[t] == now.live[t]) continue;
        if (!text.empty()) text += ", ";
        text += std::string(soak::toString(soak::VulkanObject(t))) + " " +
                std::to_string(then.live[t]) + " -> " + std::to_string(now.live[t]);
    }
    return text;
}

double mib(uint64_t bytes) {
    return double(bytes) / (1024.0 * 1024.0);
}

} // namespace

int main(int argc, char** argv) {
    Options o;
    if (int code = parseArgs(argc, argv, &o); code != 0) return code < 0 ? 0 : code;

    scene::Scene scene;
    std::string error;
    if (!scene::loadScene(o.scene, &scene, &error)) return fail(error);
    scene.camera.width = o.width, scene.camera.height = o.height;
    const scene::BakedScene baked = scene::bake(scene);

    vk::headless::Device device;
    vk::headless::DeviceOptions deviceOptions;
    deviceOptions.validation = o.validation;
    deviceOptions.synchronizationValidation = o.synchronizationValidation;
    if (!device.create(deviceOptions, &error)) return fail("Vulkan: " + error);

    EngineImages images(device);
    if (!vk::headless::createDepthImage(device, baked.depth,
                                        VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                                        &images.depth, &error) ||
        !vk::headless::createColorTarget(device, baked.colour, &images.target, &error))
        return fail(error);
    std::vector<const vk::Texture*> shadowTextures;
    images.shadows.resize(baked.lights.size());
    for (size_t i = 0; i < baked.lights.size(); ++i) {
        const scene::BakedLight& light = baked.lights[i];
        shadowTextures.push_back(nullptr);
        if (light.shadowDesc.elementCount == 0) continue;
        const bool layered = light.shadowDesc.layout == ShadowMapLayout::CascadedArray ||
                             light.shadowDesc.layout == ShadowMapLayout::Cube;
        const uint32_t layers = layered ? light.shadowMap.height / light.shadowDesc.height : 0;
        if (!vk::headless::createDepthImage(device, light.shadowMap,
                                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                            &images.shadows[i], &error, layers))
            return fail(error);
        shadowTextures.back() = &images.shadows[i].texture;
    }

    Messages messages;
    vk::InitInfo info = device.initInfo();
    info.getInstanceProcAddr = soak::countingGetInstanceProcAddr(info.getInstanceProcAddr);
    info.framesInFlight = 1; // every frame is waited for
    info.messageCallback = &Messages::callback;
    info.messageUserData = &messages;
    BackendInterface backend;
    if (Status s = vk::createBackend(info, &backend); s != Status::Ok)
        return fail(std::string("createBackend: ") + toString(s) +
                    (messages.problems.empty() ? "" : ": " + messages.problems.back()));
    const soak::VulkanObjectCounts backendAlone = soak::vulkanObjectCounts();
    soak::VulkanObjectCounts withoutContext; // the reference with no context (frame 4 K)

    const Quality presets[] = {Quality::Low, Quality::Medium, Quality::High, Quality::Ultra};
    // Render sizes: full, 3/4, 1/2, 1/4 of the framebuffer, each side at least 1 pixel.
    const uint32_t fractions[][2] = {{1, 1}, {3, 4}, {1, 2}, {1, 4}};
    HostAllocations host;
    Snapshot afterCreation[4]; // each preset's reference: its creation in cycles 4 to 7
    uint64_t warmupRss = 0;
    std::vector<std::string> failures;
    auto failAt = [&](uint64_t frame, const std::string& what) {
        failures.push_back("frame " + std::to_string(frame) + ": " + what);
        std::fprintf(stderr, "tyndall-soak: frame %" PRIu64 ": %s\n", frame, what.c_str());
    };

    std::printf("soak: '%s', framebuffer %ux%u, %" PRIu64 " frames, re-creation and size change "
                "every %" PRIu64 ", validation %s\n",
                scene.name.c_str(), o.width, o.height, o.frames, o.interval,
                !o.validation                  ? "off"
                : o.synchronizationValidation ? "on (with synchronization validation)"
                                               : "on");
    std::printf("%8s %7s %9s %9s %11s  %s\n", "frame", "preset", "render", "rss MiB",
                "host allocs", "backend Vulkan objects");

    Context* context = nullptr;
    uint64_t callsAtCycleStart = 0;
    const uint64_t warmupFrames = 4 * o.interval;
    ViewerDesc viewer;
    for (uint64_t frame = 0; frame < o.frames && failures.empty(); ++frame) {
        const uint64_t cycle = frame / o.interval;
        if (frame % o.interval == 0) {
            // The cycle's end: a frame that allocated, then the counts with no context.
            if (context) {
                if (host.calls != callsAtCycleStart)
                    failAt(frame, std::to_string(host.calls - callsAtCycleStart) +
                                      " host allocation(s) during frames");
                destroyContext(context);
                context = nullptr;
                const soak::VulkanObjectCounts counts = soak::vulkanObjectCounts();
                if (frame == warmupFrames) {
                    withoutContext = counts;
                    std::printf("%8" PRIu64 " %7s %9s %9s %11s  %" PRId64 ": %s (with no context; "
                                "the backend alone had %" PRId64 ")\n",
                                frame, "-", "-", "", "0", counts.totalLive(),
                                describe(counts).c_str(), backendAlone.totalLive());
                } else if (frame > warmupFrames) {
                    if (const std::string d = difference(withoutContext, counts); !d.empty())
                        failAt(frame, "with no context the backend's objects differ from the "
                                      "reference: " + d);
                }
                if (host.live != 0)
                    failAt(frame, std::to_string(host.live) +
                                      " host allocation(s) alive after destroyContext");
            }
            const uint32_t p = uint32_t(cycle % 4);
            ContextDesc desc = presetContext(presets[p], o.width, o.height);
            desc.backend = backend;
            desc.messageCallback = &Messages::callback;
            desc.messageUserData = &messages;
            desc.allocator.userData = &host;
            desc.allocator.allocate = &HostAllocations::allocate;
            desc.allocator.free = &HostAllocations::release;
            if (Status s = createContext(desc, &context); s != Status::Ok) {
                failAt(frame, std::string("createContext: ") + toString(s));
                break;
            }
            callsAtCycleStart = host.calls;
            const Snapshot now{soak::vulkanObjectCounts(), host.live};
            if (cycle < 4) {
            } else if (cycle < 8) {
                afterCreation[p] = now;
            } else {
                if (const std::string d = difference(afterCreation[p].objects, now.objects);
                    !d.empty())
                    failAt(frame, std::string(toString(presets[p])) +
                                      " context: the backend's objects differ from the "
                                      "reference: " + d);
                if (now.hostLive != afterCreation[p].hostLive)
                    failAt(frame, std::string(toString(presets[p])) + " context: " +
                                      std::to_string(now.hostLive) + " host allocations, " +
                                      std::to_string(afterCreation[p].hostLive) + " in the reference");
            }
            // The render size of this cycle (cycling out of step with the presets, so each preset
            // meets every size).
            const uint32_t* f = fractions[(cycle + cycle / 4) % 4];
            scene::Camera camera = scene.camera;
            camera.width = std::max(1u, o.width * f[0] / f[1]);
            camera.height = std::max(1u, o.height * f[0] / f[1]);
            viewer = scene::viewerDesc(camera);
            viewer.resetHistory = true;

            const uint64_t rss = soak::residentBytes();
            if (frame == warmupFrames) warmupRss = rss;
            std::printf("%8" PRIu64 " %7s %4ux%-4u %9.1f %11" PRId64 "  %" PRId64 ": %s\n", frame,
                        toString(presets[p]), camera.width, camera.height, mib(rss), host.live,
                        now.objects.totalLive(), describe(now.objects).c_str());
            std::fflush(stdout);
            if (frame > warmupFrames && warmupRss > 0 &&
                mib(rss - std::min(rss, warmupRss)) > o.rssBoundMiB)
                failAt(frame, "resident memory grew by " + std::to_string(mib(rss - warmupRss)) +
                                  " MiB since the warm-up (bound " +
                                  std::to_string(o.rssBoundMiB) + " MiB)");
        }

        const VolumeDesc volume = presetVolume(presets[cycle % 4]);
        const PostprocessDesc post = presetPostprocess(presets[cycle % 4]);
        Status status = Status::Ok;
        const char* failedCall = "";
        auto check = [&](Status s, const char* call) {
            if (status == Status::Ok && s != Status::Ok) status = s, failedCall = call;
        };
        const bool submitted = device.submitAndWait(
            [&](VkCommandBuffer cmd) {
                check(beginAccumulation(context, cmd, &images.depth.texture, viewer, scene.medium),
                      "beginAccumulation");
                for (size_t i = 0; i < scene.lights.size(); ++i)
                    check(renderVolume(context, cmd, shadowTextures[i], baked.lights[i].shadowDesc,
                                       scene.lights[i].light, volume),
                          "renderVolume");
                check(endAccumulation(context, cmd), "endAccumulation");
                check(applyLighting(context, cmd, &images.target.texture, &images.depth.texture,
                                    post),
                      "applyLighting");
            },
            &error);
        viewer.resetHistory = false;
        if (!submitted) failAt(frame, "submit: " + error);
        if (status != Status::Ok) failAt(frame, std::string(failedCall) + ": " + toString(status));
        if (!messages.problems.empty()) failAt(frame, "message: " + messages.problems.front());
        if (device.validationMessages > 0) failAt(frame, "the validation layer reported");
    }
    destroyContext(context);
    vk::destroyBackend(&backend);
    const soak::VulkanObjectCounts end = soak::vulkanObjectCounts();
    if (end.totalLive() != 0)
        failures.push_back("after destroyBackend still alive: " + describe(end));
    if (host.live != 0)
        failures.push_back(std::to_string(host.live) + " host allocation(s) never freed");
    const uint64_t rss = soak::residentBytes();
    std::printf("soak: %" PRIu64 " Vulkan objects created by the backend in all, %" PRIu64
                " host allocations; resident %.1f MiB at the end, %.1f MiB after the warm-up\n",
                uint64_t(end.totalCreated()), host.calls, mib(rss), mib(warmupRss));
    if (!failures.empty()) return fail(failures.front());
    std::printf("soak: OK\n");
    return 0;
}
