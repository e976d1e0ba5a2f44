// What an engine does with contexts beyond one frame after another: several views on one backend
// recorded into one command buffer, a render size that changes every frame inside the context's
// maximum size (dynamic resolution), and a frame after a pass failed in the middle of a light.
//
// Each is compared with the same frame rendered the plain way (a context of its own, exactly the
// frame's size, in its own submission). The commands, pipelines and inputs are the same, so
// Vulkan's invariance rules make every value the same but for one thing: the tile classification
// appends tiles to its draw lists with atomics, so the light volume's faces may be drawn in
// another order and their ±F(t) blended in another order. Reordering the fp32 sum of a pixel's
// n terms, each at most F(d) in magnitude, moves it by at most 2 n ε F(d) (ε = 2^-24); a ray
// crosses at most a few hundred faces here (light_volume_tests.cpp), so n = 512 bounds it. State
// leaking between views, sizes or frames shows as a whole missing or doubled F(t): a thousand
// times that bound or more.
#include <algorithm>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "baked_frame.h"
#include "test_support.h"
#include "tyndall/presets.h"
#include "tyndall/scene/baker.h"
#include "tyndall/scene/scene.h"

using namespace tyndall;
namespace headless = tyndall::vk::headless;

namespace {

// The default town at w x h.
test::Frame townFrame(uint32_t width, uint32_t height) {
    scene::Scene s;
    std::string error;
    INFO(error);
    REQUIRE(scene::loadScene(TYNDALL_SCENES_DIR "/default.scene", &s, &error));
    s.camera.width = width;
    s.camera.height = height;
    return test::bakedFrame(s, scene::bake(s));
}

// `image` in the top-left corner of a canvas of the given size, `fill` elsewhere.
image::Image onCanvas(const image::Image& image, uint32_t width, uint32_t height, float fill) {
    image::Image canvas(width, height, image.channels, fill);
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x)
            for (uint32_t c = 0; c < image.channels; ++c) canvas.at(x, y, c) = image.at(x, y, c);
    return canvas;
}

image::Image crop(const image::Image& image, uint32_t width, uint32_t height) {
    image::Image out(width, height, image.channels);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x)
            for (uint32_t c = 0; c < image.channels; ++c) out.at(x, y, c) = image.at(x, y, c);
    return out;
}

// The largest difference, relative to the frame's largest unshadowed in-scattering F(d) (the
// bound above, with the frame-wide largest F standing for each pixel's: upsampling mixes
// neighbouring pixels' sums).
double largestDifference(const image::Image& a, const image::Image& b, const test::Frame& frame) {
    REQUIRE(a.data.size() == b.data.size());
    double largestF = 0.0;
    for (uint32_t y = 0; y < frame.depth.height; ++y)
        for (uint32_t x = 0; x < frame.depth.width; ++x) {
            const test::Ray ray = test::pixelRay(frame.viewer, frame.depth, x, y);
            const glm::dvec3 F =
                test::directionalF(frame.medium, frame.light, ray.direction, ray.distance);
            largestF = std::max({largestF, F.x, F.y, F.z});
        }
    double worst = 0.0;
    for (size_t i = 0; i < a.data.size(); ++i)
        worst = std::max(worst, double(std::abs(a.data[i] - b.data[i])));
    return worst / largestF;
}

constexpr double kReorderBound = 2.0 * 512.0 / 16777216.0; // 2 n ε

// One view's engine images, uploaded from a frame (depth and target on canvases of the
// context's maximum size).
struct ViewImages {
    headless::Device& device;
    headless::DeviceImage depth, shadow, target;
    ViewImages(headless::Device& d, const test::Frame& frame, uint32_t width, uint32_t height)
        : device(d) {
        std::string error;
        INFO(error);
        REQUIRE(headless::createDepthImage(d, onCanvas(frame.depth, width, height, 1.0f),
                                           VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, &depth,
                                           &error));
        REQUIRE(headless::createDepthImage(d, frame.shadowMap,
                                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, &shadow,
                                           &error));
        REQUIRE(headless::createColorTarget(d, image::Image(width, height, 3, 0.0f), &target,
                                            &error));
    }
    ~ViewImages() {
        headless::destroyImage(device, &target);
        headless::destroyImage(device, &shadow);
        headless::destroyImage(device, &depth);
    }
    image::Image read() {
        image::Image out;
        std::string error;
        INFO(error);
        REQUIRE(headless::readback(device, target, 3, &out, &error));
        return out;
    }
};

// The four calls of one frame; the first failing status.
Status recordFrame(Context* context, VkCommandBuffer cmd, const test::Frame& frame,
                   ViewImages& images, const VolumeDesc& volume, const PostprocessDesc& post) {
    Status s = beginAccumulation(context, cmd, &images.depth.texture, frame.viewer, frame.medium);
    if (s == Status::Ok)
        s = renderVolume(context, cmd, &images.shadow.texture, frame.shadowDesc, frame.light,
                         volume);
    if (s == Status::Ok) s = endAccumulation(context, cmd);
    if (s == Status::Ok)
        s = applyLighting(context, cmd, &images.target.texture, &images.depth.texture, post);
    return s;
}

// One frame of `context` at a preset, in its own submission; the composite read back.
image::Image submitFrame(test::Gpu& gpu, Context* context, const test::Frame& frame,
                         ViewImages& images, Quality quality) {
    Status status = Status::Ok;
    std::string error;
    INFO(error);
    REQUIRE(gpu.device.submitAndWait(
        [&](VkCommandBuffer cmd) {
            status = recordFrame(context, cmd, frame, images, presetVolume(quality),
                                 presetPostprocess(quality));
        },
        &error));
    REQUIRE(status == Status::Ok);
    return images.read();
}

// A backend and contexts on it, messages collected.
struct Views {
    test::MessageLog log;
    BackendInterface backend{};
    std::vector<Context*> contexts;
    explicit Views(test::Gpu& gpu) {
        vk::InitInfo info = gpu.initInfo();
        info.messageCallback = &test::MessageLog::callback;
        info.messageUserData = &log;
        REQUIRE(vk::createBackend(info, &backend) == Status::Ok);
    }
    Context* add(ContextDesc desc) {
        desc.backend = backend;
        desc.messageCallback = &test::MessageLog::callback;
        desc.messageUserData = &log;
        Context* context = nullptr;
        INFO((log.errors.empty() ? std::string() : log.errors.back()));
        REQUIRE(createContext(desc, &context) == Status::Ok);
        contexts.push_back(context);
        return context;
    }
    ~Views() {
        for (Context* c : contexts) destroyContext(c);
        vk::destroyBackend(&backend);
    }
};

// The frame rendered the plain way: its own context of exactly its size.
image::Image plainFrame(test::Gpu& gpu, Quality quality, const test::Frame& frame) {
    Views views(gpu);
    Context* context =
        views.add(presetContext(quality, frame.viewer.viewport.width, frame.viewer.viewport.height));
    ViewImages images(gpu.device, frame, frame.viewer.viewport.width, frame.viewer.viewport.height);
    return submitFrame(gpu, context, frame, images, quality);
}

} // namespace

TEST_CASE("two views of different sizes share one backend and one command buffer", "[views]") {
    test::Gpu gpu;
    const test::Frame a = townFrame(96, 54), b = townFrame(64, 36);
    // Different sizes and pipelines: Full resolution and Half with its own composite factor.
    const image::Image plainA = plainFrame(gpu, Quality::High, a);
    const image::Image plainB = plainFrame(gpu, Quality::Medium, b);
    {
        Views views(gpu);
        Context* contextA = views.add(presetContext(Quality::High, 96, 54));
        Context* contextB = views.add(presetContext(Quality::Medium, 64, 36));
        ViewImages imagesA(gpu.device, a, 96, 54), imagesB(gpu.device, b, 64, 36);
        Status statusA = Status::Ok, statusB = Status::Ok;
        std::string error;
        INFO(error);
        for (int frame = 0; frame < 2; ++frame) { // the second frame reuses both rings
            REQUIRE(headless::upload(gpu.device, imagesA.target, image::Image(96, 54, 3, 0.0f),
                                     &error));
            REQUIRE(headless::upload(gpu.device, imagesB.target, image::Image(64, 36, 3, 0.0f),
                                     &error));
            REQUIRE(gpu.device.submitAndWait(
                [&](VkCommandBuffer cmd) {
                    statusA = recordFrame(contextA, cmd, a, imagesA, presetVolume(Quality::High),
                                          presetPostprocess(Quality::High));
                    statusB = recordFrame(contextB, cmd, b, imagesB,
                                          presetVolume(Quality::Medium),
                                          presetPostprocess(Quality::Medium));
                },
                &error));
            REQUIRE(statusA == Status::Ok);
            REQUIRE(statusB == Status::Ok);
            CHECK(largestDifference(imagesA.read(), plainA, a) <= kReorderBound);
            CHECK(largestDifference(imagesB.read(), plainB, b) <= kReorderBound);
        }
        CHECK(views.log.errors.empty());
    }
    gpu.finish();
}

TEST_CASE("the render size changes every frame inside the context's maximum size", "[views]") {
    test::Gpu gpu;
    constexpr uint32_t kMaxWidth = 96, kMaxHeight = 54;
    const struct {
        uint32_t width, height;
    } sizes[] = {{96, 54}, {72, 40}, {50, 30}, {96, 54}, {33, 21}, {81, 47}};
    for (Quality quality : {Quality::High, Quality::Medium, Quality::Low}) {
        INFO("preset " << int(quality));
        Views views(gpu);
        Context* context = views.add(presetContext(quality, kMaxWidth, kMaxHeight));
        for (const auto& size : sizes) {
            INFO("render size " << size.width << " x " << size.height);
            const test::Frame frame = townFrame(size.width, size.height);
            REQUIRE(frame.viewer.viewport.width == size.width);
            ViewImages images(gpu.device, frame, kMaxWidth, kMaxHeight);
            const image::Image result = submitFrame(gpu, context, frame, images, quality);
            CHECK(largestDifference(crop(result, size.width, size.height),
                                    plainFrame(gpu, quality, frame), frame) <= kReorderBound);
            // Nothing outside the render area is touched.
            double outside = 0.0;
            for (uint32_t y = 0; y < kMaxHeight; ++y)
                for (uint32_t x = 0; x < kMaxWidth; ++x)
                    if (x >= size.width || y >= size.height)
                        for (uint32_t c = 0; c < 3; ++c)
                            outside = std::max(outside, double(std::abs(result.at(x, y, c))));
            CHECK(outside == 0.0);
        }
        CHECK(views.log.errors.empty());
    }
    gpu.finish();
}

namespace {

// Forwards to the Vulkan backend, but fails the next ShadowVolumeMesh pass when armed.
struct FailingBackend {
    BackendInterface inner;
    bool armed = false;
    BackendInterface table() {
        BackendInterface t = inner;
        t.userData = this;
        t.createResources = [](void* u, const BackendResourceDesc& d, void** out) {
            const BackendInterface& b = static_cast<FailingBackend*>(u)->inner;
            return b.createResources(b.userData, d, out);
        };
        t.destroyResources = [](void* u, void* r) {
            const BackendInterface& b = static_cast<FailingBackend*>(u)->inner;
            b.destroyResources(b.userData, r);
        };
        t.recordPass = [](void* u, void* r, CommandList cmd, const PassDesc& pass) {
            auto* self = static_cast<FailingBackend*>(u);
            if (self->armed && pass.kind == PassKind::ShadowVolumeMesh) {
                self->armed = false;
                return Status::BackendError;
            }
            return self->inner.recordPass(self->inner.userData, r, cmd, pass);
        };
        t.readTimings = [](void* u, void* r, FrameTimings* out) {
            const BackendInterface& b = static_cast<FailingBackend*>(u)->inner;
            return b.readTimings(b.userData, r, out);
        };
        t.abandonFrame = [](void* u, void* r) {
            const BackendInterface& b = static_cast<FailingBackend*>(u)->inner;
            b.abandonFrame(b.userData, r);
        };
        return t;
    }
};

} // namespace

TEST_CASE("a pass failing in the middle of a light leaves the context usable", "[views]") {
    test::Gpu gpu;
    const test::Frame frame = townFrame(96, 54);
    const image::Image plain = plainFrame(gpu, Quality::High, frame);
    {
        test::MessageLog log;
        vk::InitInfo info = gpu.initInfo();
        BackendInterface vulkan{};
        REQUIRE(vk::createBackend(info, &vulkan) == Status::Ok);
        FailingBackend failing{vulkan};
        ContextDesc desc = presetContext(Quality::High, 96, 54);
        desc.backend = failing.table();
        desc.messageCallback = &test::MessageLog::callback;
        desc.messageUserData = &log;
        Context* context = nullptr;
        REQUIRE(createContext(desc, &context) == Status::Ok);
        ViewImages images(gpu.device, frame, 96, 54);
        std::string error;
        INFO(error);
        // The light's scattering pass is recorded, its volume fails; the engine submits what it
        // recorded anyway (and the validation layer must find nothing wrong with it).
        failing.armed = true;
        Status failed = Status::Ok, after = Status::Ok;
        REQUIRE(gpu.device.submitAndWait(
            [&](VkCommandBuffer cmd) {
                failed = recordFrame(context, cmd, frame, images, presetVolume(Quality::High),
                                     presetPostprocess(Quality::High));
                // What follows in the abandoned frame is refused.
                after = endAccumulation(context, cmd);
            },
            &error));
        CHECK(failed == Status::BackendError);
        CHECK(after == Status::InvalidState);
        CHECK(log.mentions("abandoned"));
        // The next frame is clean: the plain frame.
        REQUIRE(headless::upload(gpu.device, images.target, image::Image(96, 54, 3, 0.0f),
                                 &error));
        CHECK(largestDifference(submitFrame(gpu, context, frame, images, Quality::High), plain,
                                frame) <= kReorderBound);
        destroyContext(context);
        vk::destroyBackend(&vulkan);
    }
    gpu.finish();
}
