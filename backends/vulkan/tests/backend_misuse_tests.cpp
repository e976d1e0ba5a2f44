// The Vulkan backend's own checks, one row per misuse: what the core cannot see (formats, texture
// sizes, device limits) is refused by the backend with a status and a message naming the field,
// before anything invalid reaches the driver (the validation layer stays silent throughout).
#include <functional>
#include <string>

#include <catch2/catch.hpp>

#include "test_support.h"
#include "tyndall/presets.h"

using namespace tyndall;
namespace headless = tyndall::vk::headless;

TEST_CASE("createBackend refuses scene-target formats it cannot composite onto, by name",
          "[misuse]") {
    test::Gpu gpu;
    const struct {
        const char* name;
        std::vector<VkFormat> formats;
        Status expected;
        const char* message;
    } rows[] = {
        {"no format", {}, Status::InvalidArgument, "InitInfo::sceneTargetFormats"},
        {"more than the most", std::vector<VkFormat>(9, VK_FORMAT_R16G16B16A16_SFLOAT),
         Status::InvalidArgument, "InitInfo::sceneTargetFormats"},
        // Integer formats cannot blend.
        {"a format without blending", {VK_FORMAT_R32G32B32A32_UINT}, Status::Unsupported,
         "InitInfo::sceneTargetFormats[0]"},
    };
    for (const auto& row : rows) {
        INFO(row.name);
        test::MessageLog log;
        vk::InitInfo info = gpu.initInfo();
        info.messageCallback = test::MessageLog::callback;
        info.messageUserData = &log;
        info.sceneTargetFormats = row.formats.data();
        info.sceneTargetFormatCount = uint32_t(row.formats.size());
        BackendInterface table;
        CHECK(vk::createBackend(info, &table) == row.expected);
        CHECK(log.mentions(row.message));
        CHECK(table.userData == nullptr);
    }
    gpu.finish();
}

TEST_CASE("a context larger than the device can allocate fails before any invalid allocation",
          "[misuse]") {
    test::Gpu gpu;
    test::MessageLog log;
    BackendInterface table;
    REQUIRE(vk::createBackend(gpu.initInfo(), &table) == Status::Ok);
    // 16384² is the core's limit; its RGBA32F accumulation alone is 4 GiB.
    ContextDesc desc = presetContext(Quality::Ultra, 16384, 16384);
    desc.backend = table;
    desc.messageCallback = test::MessageLog::callback;
    desc.messageUserData = &log;
    Context* context = nullptr;
    const Status status = createContext(desc, &context);
    if (status == Status::Ok) {
        // A device that can hold it (a large GPU): nothing to refuse.
        WARN("the device allocates a 16384 x 16384 context");
        destroyContext(context);
    } else {
        CHECK((status == Status::OutOfMemory || status == Status::Unsupported));
        CHECK(context == nullptr);
        CHECK((log.mentions("maxResourceSize") || log.mentions("maxMemoryAllocationSize") ||
               log.mentions("maxImageDimension2D")));
        CHECK(log.mentions("ContextDesc.framebufferWidth"));
    }
    vk::destroyBackend(&table);
    gpu.finish(); // the validation layer saw no invalid request
}

namespace {

// A valid frame's inputs on the device; each row spoils one thing.
struct Inputs {
    headless::Device& device;
    headless::DeviceImage depth, shadow, colourShadow, target;
    ViewerDesc viewer;
    MediumDesc medium = test::hazyMedium();
    LightDesc light = test::testSun();
    ShadowMapDesc shadowDesc;

    explicit Inputs(headless::Device& d) : device(d) {
        viewer = test::makeViewer({0, 2, 10}, {0, 2, 0}, 60.0, 64, 36, 0.5, 200.0);
        const auto& dir = light.directional.direction;
        shadowDesc = test::orthoShadow({dir.x, dir.y, dir.z}, {0, 0, 0}, 40.0, 100.0, 32, false);
        std::string error;
        INFO(error);
        REQUIRE(headless::createDepthImage(d, test::planeDepth(viewer, {0, 1, 0}, 0.0),
                                           VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, &depth,
                                           &error));
        REQUIRE(headless::createDepthImage(d, image::Image(32, 32, 1, 0.5f),
                                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, &shadow,
                                           &error));
        // A colour texture of the shadow map's size: not a depth format.
        REQUIRE(headless::createColorTarget(d, image::Image(32, 32, 3, 0.5f), &colourShadow,
                                            &error));
        colourShadow.texture.layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        REQUIRE(headless::createColorTarget(d, image::Image(64, 36, 3, 0.0f), &target, &error));
    }
    ~Inputs() {
        for (headless::DeviceImage* i : {&target, &colourShadow, &shadow, &depth})
            headless::destroyImage(device, i);
    }
};

} // namespace

TEST_CASE("the backend refuses textures that do not fit the frame, naming the field",
          "[misuse]") {
    test::Gpu gpu;
    {
        Inputs in(gpu.device);
        test::MessageLog log;
        BackendInterface table;
        REQUIRE(vk::createBackend(gpu.initInfo(), &table) == Status::Ok);
        ContextDesc desc = presetContext(Quality::High, 64, 36);
        desc.backend = table;
        desc.messageCallback = test::MessageLog::callback;
        desc.messageUserData = &log;
        Context* context = nullptr;
        REQUIRE(createContext(desc, &context) == Status::Ok);

        struct Row {
            const char* name;
            const char* message; // the field the message must name
            // Records the frame up to the spoiled call; returns that call's status.
            std::function<Status(VkCommandBuffer)> record;
        };
        const vk::Texture* depth = &in.depth.texture;
        const auto begin = [&](VkCommandBuffer cmd) {
            return beginAccumulation(context, cmd, depth, in.viewer, in.medium);
        };
        const VolumeDesc volume = presetVolume(Quality::High);
        const Row rows[] = {
            {"a colour texture as the shadow map", "shadowMap.format",
             [&](VkCommandBuffer cmd) {
                 REQUIRE(begin(cmd) == Status::Ok);
                 return renderVolume(context, cmd, &in.colourShadow.texture, in.shadowDesc, in.light,
                                     volume);
             }},
            {"a ShadowMapDesc smaller than its Single texture", "whole Single shadow map",
             [&](VkCommandBuffer cmd) {
                 REQUIRE(begin(cmd) == Status::Ok);
                 ShadowMapDesc smaller = in.shadowDesc;
                 smaller.width = smaller.height = 16;
                 smaller.elements[0].width = smaller.elements[0].height = 16;
                 return renderVolume(context, cmd, &in.shadow.texture, smaller, in.light, volume);
             }},
            {"a depth texture with an unreadable layout", "sceneDepth.layout",
             [&](VkCommandBuffer cmd) {
                 vk::Texture wrong = in.depth.texture;
                 wrong.layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
                 return beginAccumulation(context, cmd, &wrong, in.viewer, in.medium);
             }},
            {"a depth texture smaller than the viewport", "sceneDepth",
             [&](VkCommandBuffer cmd) {
                 vk::Texture small = in.depth.texture;
                 small.width = 32;
                 return beginAccumulation(context, cmd, &small, in.viewer, in.medium);
             }},
            {"a scene target of a format not listed", "InitInfo::sceneTargetFormats",
             [&](VkCommandBuffer cmd) {
                 REQUIRE(begin(cmd) == Status::Ok);
                 REQUIRE(endAccumulation(context, cmd) == Status::Ok);
                 vk::Texture other = in.target.texture;
                 other.format = VK_FORMAT_R16G16B16A16_SFLOAT;
                 return applyLighting(context, cmd, &other, depth, PostprocessDesc{});
             }},
            {"a scene target smaller than the viewport", "sceneTarget",
             [&](VkCommandBuffer cmd) {
                 REQUIRE(begin(cmd) == Status::Ok);
                 REQUIRE(endAccumulation(context, cmd) == Status::Ok);
                 vk::Texture small = in.target.texture;
                 small.height = 20;
                 return applyLighting(context, cmd, &small, depth, PostprocessDesc{});
             }},
        };
        for (const Row& row : rows) {
            INFO(row.name);
            log.errors.clear(), log.messages.clear();
            Status status = Status::Ok;
            std::string error;
            INFO(error);
            REQUIRE(gpu.device.submitAndWait([&](VkCommandBuffer cmd) { status = row.record(cmd); },
                                             &error));
            CHECK(status == Status::InvalidArgument);
            CHECK(log.mentions(row.message));
        }
        // Refused calls record nothing, so the context renders the next frame as if they never were.
        std::string error;
        INFO(error);
        Status status = Status::Ok;
        REQUIRE(gpu.device.submitAndWait(
            [&](VkCommandBuffer cmd) {
                status = begin(cmd);
                if (status == Status::Ok)
                    status = renderVolume(context, cmd, &in.shadow.texture, in.shadowDesc, in.light,
                                          volume);
                if (status == Status::Ok) status = endAccumulation(context, cmd);
                if (status == Status::Ok)
                    status = applyLighting(context, cmd, &in.target.texture, depth, PostprocessDesc{});
            },
            &error));
        CHECK(status == Status::Ok);
        destroyContext(context);
        vk::destroyBackend(&table);
    }
    gpu.finish();
}
