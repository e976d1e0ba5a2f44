// InitInfo::debugUtils: label regions around the passes and names on every object the backend
// creates. The backend is handed a getInstanceProcAddr that records what it asks of
// VK_EXT_debug_utils and what it creates, and forwards every call to the real commands (so the
// validation layer sees them too).
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "test_support.h"

using namespace tyndall;

namespace {

template <class T> uint64_t bits(T* handle) {
    return uint64_t(reinterpret_cast<uintptr_t>(handle));
}
[[maybe_unused]] uint64_t bits(uint64_t handle) { return handle; }

struct Created {
    VkObjectType type;
    uint64_t handle;
    std::string name; // empty until named
};

// What the backend did through the wrapped commands (plain function pointers carry no user
// data, hence one global record).
struct Record {
    std::vector<std::string> labels; // each region as "parent > name" ("name" at the top level)
    std::vector<std::string> open;   // the regions open now, outermost first
    std::vector<VkDebugUtilsLabelEXT> colours; // per label, in order (their names not kept)
    bool unbalanced = false; // an end without a begin, or a region across command buffers
    VkCommandBuffer labelled = VK_NULL_HANDLE; // the command buffer of the open regions
    std::vector<Created> created;
    uint32_t unmatchedNames = 0;  // names set on objects the backend did not create
    uint32_t debugLookups = 0;    // the debug-utils commands asked for
    uint32_t debugCalls = 0;      // and called
    const char* hidden = nullptr; // a command the instance pretends not to have
};
Record g;

PFN_vkGetInstanceProcAddr realGetInstanceProcAddr = nullptr;
PFN_vkGetDeviceProcAddr realGetDeviceProcAddr = nullptr;
PFN_vkCmdBeginDebugUtilsLabelEXT realBeginLabel = nullptr;
PFN_vkCmdEndDebugUtilsLabelEXT realEndLabel = nullptr;
PFN_vkSetDebugUtilsObjectNameEXT realSetName = nullptr;

VKAPI_ATTR void VKAPI_CALL beginLabel(VkCommandBuffer cmd, const VkDebugUtilsLabelEXT* label) {
    ++g.debugCalls;
    if (g.open.empty()) g.labelled = cmd;
    g.unbalanced = g.unbalanced || cmd != g.labelled;
    const std::string name = label->pLabelName;
    g.labels.push_back(g.open.empty() ? name : g.open.back() + " > " + name);
    g.colours.push_back(*label);
    g.open.push_back(name);
    realBeginLabel(cmd, label);
}

VKAPI_ATTR void VKAPI_CALL endLabel(VkCommandBuffer cmd) {
    ++g.debugCalls;
    if (g.open.empty() || cmd != g.labelled) {
        g.unbalanced = true;
        return; // not forwarded: the layer would report it, the checks below say it more clearly
    }
    g.open.pop_back();
    realEndLabel(cmd);
}

VKAPI_ATTR VkResult VKAPI_CALL setName(VkDevice device, const VkDebugUtilsObjectNameInfoEXT* info) {
    ++g.debugCalls;
    bool matched = false;
    for (auto c = g.created.rbegin(); c != g.created.rend() && !matched; ++c)
        if (c->type == info->objectType && c->handle == info->objectHandle) {
            c->name = info->pObjectName;
            matched = true;
        }
    g.unmatchedNames += matched ? 0 : 1;
    return realSetName(device, info);
}

// The creation commands: every object the backend makes is recorded.
#define TYNDALL_TRACK_CREATE(command, Info, Handle, objectType)                                    \
    PFN_##command real_##command = nullptr;                                                        \
    VKAPI_ATTR VkResult VKAPI_CALL track_##command(VkDevice device, const Info* info,             \
                                                   const VkAllocationCallbacks* allocator,        \
                                                   Handle* out) {                                 \
        const VkResult r = real_##command(device, info, allocator, out);                          \
        if (r == VK_SUCCESS) g.created.push_back({objectType, bits(*out), {}});                   \
        return r;                                                                                  \
    }
TYNDALL_TRACK_CREATE(vkCreateImage, VkImageCreateInfo, VkImage, VK_OBJECT_TYPE_IMAGE)
TYNDALL_TRACK_CREATE(vkCreateImageView, VkImageViewCreateInfo, VkImageView,
                     VK_OBJECT_TYPE_IMAGE_VIEW)
TYNDALL_TRACK_CREATE(vkCreateBuffer, VkBufferCreateInfo, VkBuffer, VK_OBJECT_TYPE_BUFFER)
TYNDALL_TRACK_CREATE(vkAllocateMemory, VkMemoryAllocateInfo, VkDeviceMemory,
                     VK_OBJECT_TYPE_DEVICE_MEMORY)
TYNDALL_TRACK_CREATE(vkCreateSampler, VkSamplerCreateInfo, VkSampler, VK_OBJECT_TYPE_SAMPLER)
TYNDALL_TRACK_CREATE(vkCreateShaderModule, VkShaderModuleCreateInfo, VkShaderModule,
                     VK_OBJECT_TYPE_SHADER_MODULE)
TYNDALL_TRACK_CREATE(vkCreateDescriptorSetLayout, VkDescriptorSetLayoutCreateInfo,
                     VkDescriptorSetLayout, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT)
TYNDALL_TRACK_CREATE(vkCreatePipelineLayout, VkPipelineLayoutCreateInfo, VkPipelineLayout,
                     VK_OBJECT_TYPE_PIPELINE_LAYOUT)
TYNDALL_TRACK_CREATE(vkCreateQueryPool, VkQueryPoolCreateInfo, VkQueryPool,
                     VK_OBJECT_TYPE_QUERY_POOL)
TYNDALL_TRACK_CREATE(vkCreateCommandPool, VkCommandPoolCreateInfo, VkCommandPool,
                     VK_OBJECT_TYPE_COMMAND_POOL)
TYNDALL_TRACK_CREATE(vkCreateFence, VkFenceCreateInfo, VkFence, VK_OBJECT_TYPE_FENCE)
#undef TYNDALL_TRACK_CREATE

PFN_vkAllocateCommandBuffers real_vkAllocateCommandBuffers = nullptr;
VKAPI_ATTR VkResult VKAPI_CALL track_vkAllocateCommandBuffers(
    VkDevice device, const VkCommandBufferAllocateInfo* info, VkCommandBuffer* out) {
    const VkResult r = real_vkAllocateCommandBuffers(device, info, out);
    if (r == VK_SUCCESS)
        for (uint32_t i = 0; i < info->commandBufferCount; ++i)
            g.created.push_back({VK_OBJECT_TYPE_COMMAND_BUFFER, bits(out[i]), {}});
    return r;
}

#define TYNDALL_TRACK_PIPELINES(command, Info)                                                     \
    PFN_##command real_##command = nullptr;                                                        \
    VKAPI_ATTR VkResult VKAPI_CALL track_##command(                                               \
        VkDevice device, VkPipelineCache cache, uint32_t count, const Info* infos,                \
        const VkAllocationCallbacks* allocator, VkPipeline* out) {                                \
        const VkResult r = real_##command(device, cache, count, infos, allocator, out);           \
        if (r == VK_SUCCESS)                                                                       \
            for (uint32_t i = 0; i < count; ++i)                                                   \
                g.created.push_back({VK_OBJECT_TYPE_PIPELINE, bits(out[i]), {}});                 \
        return r;                                                                                  \
    }
TYNDALL_TRACK_PIPELINES(vkCreateGraphicsPipelines, VkGraphicsPipelineCreateInfo)
TYNDALL_TRACK_PIPELINES(vkCreateComputePipelines, VkComputePipelineCreateInfo)
#undef TYNDALL_TRACK_PIPELINES

struct Hook {
    const char* name;
    PFN_vkVoidFunction* real;
    PFN_vkVoidFunction wrapper;
};

template <class F> PFN_vkVoidFunction* slot(F* real) {
    return reinterpret_cast<PFN_vkVoidFunction*>(real);
}
template <class F> PFN_vkVoidFunction fn(F wrapper) {
    return reinterpret_cast<PFN_vkVoidFunction>(wrapper);
}

#define TYNDALL_HOOK(command) {#command, slot(&real_##command), fn(&track_##command)}
const Hook kCreationHooks[] = {
    TYNDALL_HOOK(vkCreateImage),
    TYNDALL_HOOK(vkCreateImageView),
    TYNDALL_HOOK(vkCreateBuffer),
    TYNDALL_HOOK(vkAllocateMemory),
    TYNDALL_HOOK(vkCreateSampler),
    TYNDALL_HOOK(vkCreateShaderModule),
    TYNDALL_HOOK(vkCreateDescriptorSetLayout),
    TYNDALL_HOOK(vkCreatePipelineLayout),
    TYNDALL_HOOK(vkCreateQueryPool),
    TYNDALL_HOOK(vkCreateCommandPool),
    TYNDALL_HOOK(vkCreateFence),
    TYNDALL_HOOK(vkAllocateCommandBuffers),
    TYNDALL_HOOK(vkCreateGraphicsPipelines),
    TYNDALL_HOOK(vkCreateComputePipelines),
};
#undef TYNDALL_HOOK
const Hook kDebugHooks[] = {
    {"vkCmdBeginDebugUtilsLabelEXT", slot(&realBeginLabel), fn(&beginLabel)},
    {"vkCmdEndDebugUtilsLabelEXT", slot(&realEndLabel), fn(&endLabel)},
    {"vkSetDebugUtilsObjectNameEXT", slot(&realSetName), fn(&setName)},
};

// The wrapper for `name` when it is hooked (keeping `real` to forward to), else `real`.
PFN_vkVoidFunction hook(const char* name, PFN_vkVoidFunction real) {
    for (const Hook& h : kDebugHooks)
        if (std::strcmp(h.name, name) == 0) {
            ++g.debugLookups;
            if (g.hidden && std::strcmp(g.hidden, name) == 0) return nullptr;
            *h.real = real;
            return real ? h.wrapper : nullptr;
        }
    for (const Hook& h : kCreationHooks)
        if (std::strcmp(h.name, name) == 0) {
            *h.real = real;
            return real ? h.wrapper : nullptr;
        }
    return real;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL trackedGetDeviceProcAddr(VkDevice device,
                                                                  const char* name) {
    return hook(name, realGetDeviceProcAddr(device, name));
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL trackedGetInstanceProcAddr(VkInstance instance,
                                                                    const char* name) {
    if (std::strcmp(name, "vkGetDeviceProcAddr") == 0) {
        realGetDeviceProcAddr =
            reinterpret_cast<PFN_vkGetDeviceProcAddr>(realGetInstanceProcAddr(instance, name));
        return realGetDeviceProcAddr ? fn(&trackedGetDeviceProcAddr) : nullptr;
    }
    return hook(name, realGetInstanceProcAddr(instance, name));
}

constexpr uint32_t kWidth = 32, kHeight = 18;

// The accumulation's supported sample counts: 4 where the device renders it (lavapipe does),
// else 1.
uint32_t multisampling(test::Gpu& gpu) {
    VkImageFormatProperties properties{};
    if (vkGetPhysicalDeviceImageFormatProperties(
            gpu.device.physicalDevice, VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_TYPE_2D,
            VK_IMAGE_TILING_OPTIMAL, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0,
            &properties) != VK_SUCCESS)
        return 1;
    const VkSampleCountFlags counts =
        properties.sampleCounts & gpu.device.properties.limits.framebufferColorSampleCounts;
    return counts & VK_SAMPLE_COUNT_4_BIT ? 4 : 1;
}

// One backend and its contexts on the headless device, through the recording getInstanceProcAddr.
struct Scene {
    test::Gpu& gpu;
    test::MessageLog log;
    BackendInterface backend;
    Context* context = nullptr; // half resolution, MSAA where supported, temporal filter
    Context* other = nullptr;   // defaults: its objects must be told apart from the first's
    vk::headless::DeviceImage depth, target, shadows[2];
    ViewerDesc viewer;
    MediumDesc medium = test::hazyMedium();
    ShadowMapDesc shadowDesc[2];
    LightDesc lights[2];

    Scene(test::Gpu& g_, bool debugUtils, uint32_t samples) : gpu(g_) {
        g = Record{};
        realGetInstanceProcAddr = gpu.initInfo().getInstanceProcAddr;
        vk::InitInfo info = gpu.initInfo();
        info.getInstanceProcAddr = trackedGetInstanceProcAddr;
        info.debugUtils = debugUtils;
        info.messageCallback = test::MessageLog::callback;
        info.messageUserData = &log;
        REQUIRE(vk::createBackend(info, &backend) == Status::Ok);

        ContextDesc desc;
        desc.framebufferWidth = kWidth;
        desc.framebufferHeight = kHeight;
        desc.downsample = DownsampleMode::Half;
        desc.msaaSamples = samples;
        desc.temporalFilter = true;
        desc.maxLightsPerFrame = 2;
        desc.backend = backend;
        desc.messageCallback = test::MessageLog::callback;
        desc.messageUserData = &log;
        REQUIRE(createContext(desc, &context) == Status::Ok);
        ContextDesc plain;
        plain.framebufferWidth = kWidth;
        plain.framebufferHeight = kHeight;
        plain.backend = backend;
        plain.messageCallback = test::MessageLog::callback;
        plain.messageUserData = &log;
        REQUIRE(createContext(plain, &other) == Status::Ok);

        viewer = test::makeViewer({0, 0, 0}, {0, 0, -1}, 60.0, kWidth, kHeight, 1.0, 100.0);
        std::string error;
        bool ok = vk::headless::createDepthImage(gpu.device,
                                                 test::planeDepth(viewer, {0, 0, 1}, -20.0),
                                                 VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                                                 &depth, &error) &&
                  vk::headless::createColorTarget(
                      gpu.device, image::Image(kWidth, kHeight, 3, 0.5f), &target, &error);
        const glm::dvec3 directions[2] = {{0.3, -1.0, 0.2}, {-0.4, -1.0, -0.1}};
        for (int i = 0; i < 2; ++i) {
            lights[i] = test::testSun();
            lights[i].directional.direction = {float(directions[i].x), float(directions[i].y),
                                               float(directions[i].z)};
            shadowDesc[i] = test::orthoShadow(directions[i], {0, -1, 0}, 60.0, 100.0, 8, false);
            ok = ok && vk::headless::createDepthImage(gpu.device, image::Image(8, 8, 1, 0.5f),
                                                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                                      &shadows[i], &error);
        }
        INFO(error);
        REQUIRE(ok);
    }

    ~Scene() {
        for (auto* image : {&depth, &target, &shadows[0], &shadows[1]})
            vk::headless::destroyImage(gpu.device, image);
        destroyContext(other);
        destroyContext(context);
        vk::destroyBackend(&backend);
    }

    // One frame of `lightCount` shadowed lights composited onto `sceneTarget`; returns
    // applyLighting's status (the other calls must succeed).
    Status frame(uint32_t lightCount, const vk::Texture& sceneTarget) {
        Status composite = Status::Ok;
        std::string error;
        const bool submitted = gpu.device.submitAndWait(
            [&](VkCommandBuffer cmd) {
                REQUIRE(beginAccumulation(context, cmd, &depth.texture, viewer, medium) ==
                        Status::Ok);
                for (uint32_t i = 0; i < lightCount; ++i)
                    REQUIRE(renderVolume(context, cmd, &shadows[i].texture, shadowDesc[i],
                                         lights[i], VolumeDesc{}) == Status::Ok);
                REQUIRE(endAccumulation(context, cmd) == Status::Ok);
                composite = applyLighting(context, cmd, &sceneTarget, &depth.texture,
                                          PostprocessDesc{});
            },
            &error);
        INFO(error);
        REQUIRE(submitted);
        return composite;
    }
};

bool named(VkObjectType type, const std::string& name) {
    for (const Created& c : g.created)
        if (c.type == type && c.name == name) return true;
    return false;
}

} // namespace

TEST_CASE("with debugUtils every pass sits in a named, balanced label region", "[debug]") {
    test::Gpu gpu;
    REQUIRE(gpu.initInfo().debugUtils); // the headless device enables the extension
    const uint32_t samples = multisampling(gpu);
    {
        Scene scene(gpu, true, samples);
        g.labels.clear();
        g.colours.clear();
        REQUIRE(scene.frame(2, scene.target.texture) == Status::Ok);
        CHECK_FALSE(g.unbalanced);
        CHECK(g.open.empty());
        std::vector<std::string> expected = {"Tyndall: begin accumulation",
                                             "Tyndall: begin accumulation > Tyndall: depth copy"};
        for (const char* light : {"Tyndall: light 0", "Tyndall: light 1"}) {
            const std::string scattering = std::string(light) + " scattering";
            const std::string volume = std::string(light) + " volume";
            expected.push_back(scattering);
            expected.push_back(scattering + " > Tyndall: light factor");
            expected.push_back(volume);
            expected.push_back(volume + " > Tyndall: tile classification");
        }
        expected.push_back("Tyndall: end accumulation");
        if (samples > 1) expected.push_back("Tyndall: end accumulation > Tyndall: MSAA resolve");
        expected.push_back("Tyndall: temporal filter");
        expected.push_back("Tyndall: composite");
        CHECK(g.labels == expected);
        // A colour per kind: the light's two passes are told apart at a glance.
        REQUIRE(g.colours.size() == expected.size());
        for (const VkDebugUtilsLabelEXT& label : g.colours)
            CHECK(label.color[3] > 0.0f);
        CHECK(std::memcmp(g.colours[2].color, g.colours[4].color, sizeof(float) * 4) != 0);

        // A pass that fails its checks opens no region (the composite onto a format the backend
        // was not created for); the passes before it closed theirs.
        g.labels.clear();
        vk::Texture unlisted = scene.target.texture;
        unlisted.format = VK_FORMAT_R16G16B16A16_SFLOAT;
        CHECK(scene.frame(1, unlisted) == Status::InvalidArgument);
        CHECK(scene.log.mentions("sceneTarget.format"));
        CHECK_FALSE(g.unbalanced);
        CHECK(g.open.empty());
        REQUIRE_FALSE(g.labels.empty());
        CHECK(g.labels.back() == "Tyndall: temporal filter");
        for (const std::string& label : g.labels)
            CHECK(label.find("composite") == std::string::npos);
    }
    gpu.finish();
}

TEST_CASE("with debugUtils every object the backend creates is named", "[debug]") {
    test::Gpu gpu;
    const uint32_t samples = multisampling(gpu);
    {
        Scene scene(gpu, true, samples);
        REQUIRE(scene.frame(2, scene.target.texture) == Status::Ok);
        CHECK(scene.log.errors.empty());
        CHECK(g.unmatchedNames == 0);
        REQUIRE(g.created.size() > 30);
        size_t namedCount = 0;
        for (const Created& c : g.created) {
            INFO("object type " << int(c.type) << ", name '" << c.name << "'");
            CHECK(c.name.rfind("Tyndall: ", 0) == 0);
            namedCount += c.name.empty() ? 0 : 1;
        }
        CHECK(namedCount == g.created.size());
        // Key objects, and the two contexts' told apart.
        CHECK(named(VK_OBJECT_TYPE_IMAGE, "Tyndall: accumulation (context 1)"));
        CHECK(named(VK_OBJECT_TYPE_IMAGE, "Tyndall: accumulation (context 2)"));
        CHECK(named(VK_OBJECT_TYPE_IMAGE_VIEW, "Tyndall: accumulation view (context 1)"));
        CHECK(named(VK_OBJECT_TYPE_DEVICE_MEMORY, "Tyndall: targets memory (context 1)"));
        CHECK(named(VK_OBJECT_TYPE_IMAGE, "Tyndall: temporal history 1 (context 1)"));
        CHECK(named(VK_OBJECT_TYPE_BUFFER, "Tyndall: light-volume tiles (context 1)"));
        CHECK(named(VK_OBJECT_TYPE_BUFFER, "Tyndall: constant ring (context 2)"));
        CHECK(named(VK_OBJECT_TYPE_PIPELINE,
                        "Tyndall: composite pipeline (R32G32B32A32_SFLOAT, factor 2, bilateral)"));
        CHECK(named(VK_OBJECT_TYPE_PIPELINE, "Tyndall: tile classification pipeline"));
        CHECK(named(VK_OBJECT_TYPE_SHADER_MODULE, "Tyndall: shadow_volume_mesh.vert"));
        CHECK(named(VK_OBJECT_TYPE_SAMPLER, "Tyndall: point sampler"));
        CHECK(named(VK_OBJECT_TYPE_PIPELINE_LAYOUT, "Tyndall: pipeline layout"));
        if (samples > 1)
            CHECK(named(VK_OBJECT_TYPE_IMAGE,
                            "Tyndall: multisampled accumulation (context 1)"));
        bool queryPool = false;
        for (const Created& c : g.created)
            queryPool = queryPool || c.type == VK_OBJECT_TYPE_QUERY_POOL;
        if (queryPool)
            CHECK(named(VK_OBJECT_TYPE_QUERY_POOL, "Tyndall: timestamps (context 1)"));
    }
    gpu.finish();
}

TEST_CASE("without debugUtils the backend never touches VK_EXT_debug_utils", "[debug]") {
    test::Gpu gpu;
    {
        Scene scene(gpu, false, 1);
        REQUIRE(scene.frame(2, scene.target.texture) == Status::Ok);
        CHECK(scene.log.errors.empty());
        CHECK(g.debugLookups == 0);
        CHECK(g.debugCalls == 0);
        CHECK(g.labels.empty());
        REQUIRE_FALSE(g.created.empty()); // the wrapper did see the backend's creations
        for (const Created& c : g.created)
            CHECK(c.name.empty());
    }
    gpu.finish();
}

TEST_CASE("createBackend with debugUtils names a missing debug-utils command", "[debug]") {
    test::Gpu gpu;
    g = Record{};
    g.hidden = "vkSetDebugUtilsObjectNameEXT";
    realGetInstanceProcAddr = gpu.initInfo().getInstanceProcAddr;
    test::MessageLog log;
    vk::InitInfo info = gpu.initInfo();
    info.getInstanceProcAddr = trackedGetInstanceProcAddr;
    info.debugUtils = true;
    info.messageCallback = test::MessageLog::callback;
    info.messageUserData = &log;
    BackendInterface table;
    CHECK(vk::createBackend(info, &table) == Status::Unsupported);
    CHECK(table.userData == nullptr);
    CHECK(log.mentions("vkSetDebugUtilsObjectNameEXT"));
    CHECK(g.debugCalls == 0);
    g = Record{};
    gpu.finish();
}
