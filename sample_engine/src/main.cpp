// tyndall-sample-engine: a small engine integrating Tyndall as an engine team would (public
// headers and Tyndall::vulkan only). Windowed (GLFW + swapchain) or headless (offscreen, EXR and
// PNG per frame), with the validation layer on request and a ground-truth check of one frame.
//
//   tyndall-sample-engine [--headless] [--frames N] [--out DIR] [--size WxH]
//                         [--quality low|medium|high|ultra] [--validation]
//                         [--check-truth FRAME] [--scene FILE] [--time SECONDS]
//                         [--script resize,presets,layouts] [--min-mean V]
//                         [--truth-bound SMAPE] [--truth-bound-p99 P] [--min-shadowed F]
//                         [--sun-shadow N] [--no-lamps] [--no-taa] [--min-luminance L]
//                         [--medium clear|dusty|foggy] [--sun-layout array|atlas]
//                         [--lamp-layout cube|paraboloid|mixed]
//
// Exit status: 0 when every frame rendered, no validation message was reported and each
// requested check passed; 1 otherwise; 2 for bad arguments.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "camera_path.h"
#include "device.h"
#include "offscreen.h"
#include "renderer.h"
#include "swapchain.h"
#include "truth_check.h"
#include "tyndall/image/image.h"
#include "tyndall/scene/scene.h"

#ifndef TYNDALL_SAMPLE_SCENE
#define TYNDALL_SAMPLE_SCENE "default.scene"
#endif

namespace {

using namespace engine;

struct Args {
    bool headless = false;
    int frames = -1; // -1: until the window closes (headless: 240)
    std::string out;
    // --size; unset: 960 x 540 windowed, 480 x 270 headless (a CPU rasterizer renders the
    // headless command's 240 frames in minutes, not tens of minutes).
    uint32_t width = 0, height = 0;
    tyndall::Quality quality = tyndall::Quality::Medium;
    bool validation = false;
    int checkTruth = -1;
    std::string scene = TYNDALL_SAMPLE_SCENE;
    float time = 0.0f;
    bool scriptResize = false, scriptPresets = false, scriptLayouts = false;
    double minMean = -1.0;
    double truthBound = -1.0;      // SMAPE
    double truthBoundP99 = -1.0;   // 99th percentile of the relative error
    double minShadowed = -1.0;     // least share of pixels in shadow shafts
    uint32_t sunShadowSize = 1024; // texels per side of each sun cascade
    bool lampsOn = true;
    double minLuminance = -1.0; // least average luminance of the last frame's final HDR
    bool taa = true;
    MediumKind medium = MediumKind::Dusty;
    tyndall::ShadowMapLayout sunLayout = tyndall::ShadowMapLayout::CascadedArray;
    LampLayout lampLayout = LampLayout::Mixed;
};

bool parseQuality(const char* s, tyndall::Quality* q) {
    const struct {
        const char* name;
        tyndall::Quality q;
    } table[] = {{"low", tyndall::Quality::Low},
                 {"medium", tyndall::Quality::Medium},
                 {"high", tyndall::Quality::High},
                 {"ultra", tyndall::Quality::Ultra}};
    for (const auto& t : table)
        if (std::strcmp(s, t.name) == 0) {
            *q = t.q;
            return true;
        }
    return false;
}

bool parseArgs(int argc, char** argv, Args* a) {
    for (int i = 1; i < argc; ++i) {
        const std::string k = argv[i];
        const bool more = i + 1 < argc;
        if (k == "--headless")
            a->headless = true;
        else if (k == "--validation")
            a->validation = true;
        else if (k == "--frames" && more)
            a->frames = std::atoi(argv[++i]);
        else if (k == "--out" && more)
            a->out = argv[++i];
        else if (k == "--scene" && more)
            a->scene = argv[++i];
        else if (k == "--time" && more)
            a->time = float(std::atof(argv[++i]));
        else if (k == "--check-truth" && more)
            a->checkTruth = std::atoi(argv[++i]);
        else if (k == "--min-mean" && more)
            a->minMean = std::atof(argv[++i]);
        else if (k == "--truth-bound" && more)
            a->truthBound = std::atof(argv[++i]);
        else if (k == "--truth-bound-p99" && more)
            a->truthBoundP99 = std::atof(argv[++i]);
        else if (k == "--min-shadowed" && more)
            a->minShadowed = std::atof(argv[++i]);
        else if (k == "--sun-shadow" && more)
            a->sunShadowSize = uint32_t(std::atoi(argv[++i]));
        else if (k == "--no-lamps")
            a->lampsOn = false;
        else if (k == "--no-taa")
            a->taa = false;
        else if (k == "--medium" && more) {
            const std::string m = argv[++i];
            if (m == "clear")
                a->medium = MediumKind::Clear;
            else if (m == "dusty")
                a->medium = MediumKind::Dusty;
            else if (m == "foggy")
                a->medium = MediumKind::Foggy;
            else
                return false;
        } else if (k == "--sun-layout" && more) {
            const std::string m = argv[++i];
            if (m == "array")
                a->sunLayout = tyndall::ShadowMapLayout::CascadedArray;
            else if (m == "atlas")
                a->sunLayout = tyndall::ShadowMapLayout::CascadedAtlas;
            else
                return false;
        } else if (k == "--lamp-layout" && more) {
            const std::string m = argv[++i];
            if (m == "cube")
                a->lampLayout = LampLayout::Cube;
            else if (m == "paraboloid")
                a->lampLayout = LampLayout::Paraboloid;
            else if (m == "mixed")
                a->lampLayout = LampLayout::Mixed;
            else
                return false;
        } else if (k == "--min-luminance" && more)
            a->minLuminance = std::atof(argv[++i]);
        else if (k == "--size" && more) {
            unsigned w = 0, h = 0;
            if (std::sscanf(argv[++i], "%ux%u", &w, &h) != 2 || !w || !h) return false;
            a->width = w;
            a->height = h;
        } else if (k == "--quality" && more) {
            if (!parseQuality(argv[++i], &a->quality)) return false;
        } else if (k == "--script" && more) {
            const std::string s = argv[++i];
            a->scriptResize = s.find("resize") != std::string::npos;
            a->scriptPresets = s.find("presets") != std::string::npos;
            a->scriptLayouts = s.find("layouts") != std::string::npos;
        } else {
            return false;
        }
    }
    return true;
}

// Mean of the displayed (tone-mapped, sRGB-encoded) values: "not black".
double meanDisplay(const tyndall::image::Image& image) {
    double sum = 0.0;
    for (float v : image.data)
        sum += v;
    return image.data.empty() ? 0.0 : sum / double(image.data.size());
}

struct Pacing {
    std::vector<VkCommandBuffer> commands;
    std::vector<VkFence> fences;
    std::vector<VkSemaphore> acquired;
    VkCommandPool pool = VK_NULL_HANDLE;
};

bool createPacing(Gpu& gpu, Pacing* p) {
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = gpu.queueFamily;
    if (vkCreateCommandPool(gpu.device, &poolInfo, nullptr, &p->pool) != VK_SUCCESS) return false;
    p->commands.resize(kFramesInFlight);
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = p->pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = kFramesInFlight;
    if (vkAllocateCommandBuffers(gpu.device, &alloc, p->commands.data()) != VK_SUCCESS)
        return false;
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fence.flags = VK_FENCE_CREATE_SIGNALED_BIT;
        VkFence f = VK_NULL_HANDLE;
        vkCreateFence(gpu.device, &fence, nullptr, &f);
        p->fences.push_back(f);
        p->acquired.push_back(createSemaphore(gpu));
    }
    return true;
}

void destroyPacing(Gpu& gpu, Pacing* p) {
    vkDeviceWaitIdle(gpu.device);
    for (VkFence f : p->fences)
        vkDestroyFence(gpu.device, f, nullptr);
    for (VkSemaphore s : p->acquired)
        vkDestroySemaphore(gpu.device, s, nullptr);
    if (p->pool) vkDestroyCommandPool(gpu.device, p->pool, nullptr);
}

// Per-stage GPU times: the engine's own (its timestamps) and Tyndall's (getFrameTimings), of
// the newest frame whose results are in.
std::string timingText(Renderer& r, const EngineTimings& e) {
    std::string text;
    char part[200];
    if (e.valid) {
        std::snprintf(part, sizeof part,
                      "shadows %.1f ms, scene %.1f ms, Tyndall %.1f ms, post %.1f ms", e.shadowsMs,
                      e.sceneMs, e.tyndallMs, e.postMs);
        text = part;
    }
    tyndall::FrameTimings t;
    if (tyndall::getFrameTimings(r.context, &t) == tyndall::Status::Ok && t.valid) {
        std::snprintf(part, sizeof part,
                      "%s[Tyndall: begin %.2f ms, volumes %.2f ms, "
                      "filter+composite %.2f ms, total %.2f ms]",
                      text.empty() ? "" : " ", t.beginMs, t.renderVolumeMs, t.filterCompositeMs,
                      t.totalMs);
        text += part;
    }
    return text;
}

// "Not black": the last frame's average HDR luminance against --min-luminance.
bool checkLuminance(const Args& args, float luminance) {
    std::printf("average luminance of the last frame %.4f W/(m^2 sr)\n", double(luminance));
    if (args.minLuminance >= 0.0 && !(double(luminance) >= args.minLuminance)) {
        std::fprintf(stderr, "error: the frame is too dark (%.4f < %.4f)\n", double(luminance),
                     args.minLuminance);
        return false;
    }
    return true;
}

// ---------------------------------------------------------------------------------------------
int runHeadless(const Args& args, const tyndall::scene::Scene& scene) {
    Gpu gpu;
    GpuOptions options;
    options.validation = args.validation;
    std::string error;
    if (!createGpu(options, &gpu, &error)) {
        std::fprintf(stderr, "error: %s\n", error.c_str());
        return 1;
    }
    const bool check = args.checkTruth >= 0;
    RendererSettings settings;
    settings.width = args.width;
    settings.height = args.height;
    settings.quality = check ? tyndall::Quality::Ultra : args.quality;
    settings.sunShadowSize = args.sunShadowSize;
    settings.sunLayout = args.sunLayout;
    settings.lampLayout = args.lampLayout;
    settings.displayFormat = VK_FORMAT_R8G8B8A8_SRGB;
    // The truth is integrated at pixel centres for one frame: no jitter, no temporal history.
    settings.temporalFilter = !check;
    settings.taa = args.taa && !check;
    settings.separateOutputs = check;
    Renderer renderer;
    Image display;
    Pacing pacing;
    Readback ldr, hdr;
    TruthReadbacks truth;
    int status = 0;
    const int frames = args.frames >= 0 ? args.frames : 240;
    double lastMean = 0.0;
    bool truthRan = false;
    if (!createRenderer(gpu, scene, settings, &renderer, &error) ||
        !createImage(gpu, args.width, args.height, 1, settings.displayFormat,
                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                     &display, &error) ||
        !createPacing(gpu, &pacing)) {
        std::fprintf(stderr, "error: %s\n", error.c_str());
        status = 1;
    }
    for (int f = 0; status == 0 && f < frames; ++f) {
        const uint32_t slot = uint32_t(f) % kFramesInFlight;
        VkCommandBuffer cmd = pacing.commands[slot];
        vkWaitForFences(gpu.device, 1, &pacing.fences[slot], VK_TRUE, UINT64_MAX);
        vkResetFences(gpu.device, 1, &pacing.fences[slot]);
        FrameInput input;
        input.dt = 1.0f / 30.0f; // fixed: headless frames are deterministic
        input.time = args.time + float(f) * input.dt;
        input.lampsOn = args.lampsOn;
        input.medium = args.medium;
        DisplayTarget target{display.image, display.view, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
        const bool ok = recordFrame(&renderer, cmd, slot, input, target, &error);
        const bool write = !args.out.empty();
        const bool checkNow = check && f == args.checkTruth;
        const bool readDisplay = write || f == frames - 1;
        if (readDisplay) {
            recordReadback(gpu, cmd, display.image, VK_IMAGE_ASPECT_COLOR_BIT, display.format,
                           args.width, args.height, 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, 0, 0,
                           0, 0, &ldr, &error);
            recordReadback(gpu, cmd, renderer.hdr.image, VK_IMAGE_ASPECT_COLOR_BIT, kHdrFormat,
                           args.width, args.height, 1, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                               VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                           0, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                           VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, &hdr, &error);
        }
        if (checkNow && !recordTruthReadbacks(renderer, cmd, &truth, &error)) status = 1;
        vkEndCommandBuffer(cmd);
        if (!ok) {
            std::fprintf(stderr, "error: frame %d: %s\n", f, error.c_str());
            status = 1;
            break;
        }
        VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &cmd;
        if (vkQueueSubmit(gpu.queue, 1, &submit, pacing.fences[slot]) != VK_SUCCESS) {
            status = 1;
            break;
        }
        if (readDisplay || checkNow)
            vkWaitForFences(gpu.device, 1, &pacing.fences[slot], VK_TRUE, UINT64_MAX);
        if (readDisplay) {
            const tyndall::image::Image png = toImage(ldr);
            lastMean = meanDisplay(png);
            if (write) {
                char name[64];
                std::snprintf(name, sizeof name, "/frame_%04d", f);
                if (!tyndall::image::writePng8(args.out + name + ".png", png, &error) ||
                    !tyndall::image::writeExr(args.out + name + ".exr", toImage(hdr),
                                              tyndall::image::ExrPixel::Half, &error)) {
                    std::fprintf(stderr, "error: %s\n", error.c_str());
                    status = 1;
                }
            }
        }
        if (checkNow && status == 0) {
            TruthResult result;
            if (!runTruthCheck(renderer, truth, args.out, &result, &error)) {
                std::fprintf(stderr, "error: truth check: %s\n", error.c_str());
                status = 1;
            } else {
                truthRan = true;
                std::printf("truth check, frame %d at %ux%u, Ultra: SMAPE %.4f %%, p50 %.4f %%, "
                            "p99 %.3f %% (truth %.1f s, its error bound %.2e relative); "
                            "%.1f %% of the pixels in shafts' shadow\n",
                            f, args.width, args.height, result.smape * 100.0, result.p50 * 100.0,
                            result.p99 * 100.0, result.truthSeconds, result.maxRelativeErrorBound,
                            result.shadowedFraction * 100.0);
                if (args.minShadowed >= 0.0 && !(result.shadowedFraction >= args.minShadowed)) {
                    std::fprintf(stderr,
                                 "error: no shafts: %.1f %% of the pixels shadowed < %.1f %%\n",
                                 result.shadowedFraction * 100.0, args.minShadowed * 100.0);
                    status = 1;
                }
                if (args.truthBound >= 0.0 && !(result.smape <= args.truthBound)) {
                    std::fprintf(stderr, "error: SMAPE %.4f %% is above the bound %.4f %%\n",
                                 result.smape * 100.0, args.truthBound * 100.0);
                    status = 1;
                }
                if (args.truthBoundP99 >= 0.0 && !(result.p99 <= args.truthBoundP99)) {
                    std::fprintf(stderr, "error: p99 %.3f %% is above the bound %.3f %%\n",
                                 result.p99 * 100.0, args.truthBoundP99 * 100.0);
                    status = 1;
                }
            }
        }
        if (f % 30 == 0 || f == frames - 1) {
            vkWaitForFences(gpu.device, 1, &pacing.fences[slot], VK_TRUE, UINT64_MAX);
            std::printf("frame %d: %s\n", f,
                        timingText(renderer, engineTimings(renderer, slot)).c_str());
        }
    }
    vkDeviceWaitIdle(gpu.device);
    if (status == 0 && frames > 0 &&
        !checkLuminance(args, frameLuminance(renderer, uint32_t(frames - 1) % kFramesInFlight)))
        status = 1;
    if (check && !truthRan && status == 0) {
        std::fprintf(stderr, "error: the truth check's frame %d was never rendered\n",
                     args.checkTruth);
        status = 1;
    }
    std::printf("mean display value %.4f\n", lastMean);
    if (args.minMean >= 0.0 && !(lastMean >= args.minMean)) {
        std::fprintf(stderr, "error: the frame is too dark (mean %.4f < %.4f)\n", lastMean,
                     args.minMean);
        status = 1;
    }
    destroyTruthReadbacks(gpu, &truth);
    destroyReadback(gpu, &ldr);
    destroyReadback(gpu, &hdr);
    destroyPacing(gpu, &pacing);
    destroyImage(gpu, &display);
    destroyRenderer(&renderer);
    const uint32_t messages = gpu.validationMessages.load();
    destroyGpu(&gpu);
    if (args.validation) std::printf("validation messages: %u\n", messages);
    return messages ? 1 : status;
}

// ---------------------------------------------------------------------------------------------
struct WindowState {
    bool resized = false;
    int presetKey = -1;
    bool toggleLamps = false, cycleMedium = false, togglePause = false, cut = false;
    bool toggleSunLayout = false, cycleLampLayout = false;
};

void onKey(GLFWwindow* window, int key, int, int action, int) {
    if (action != GLFW_PRESS) return;
    auto* s = static_cast<WindowState*>(glfwGetWindowUserPointer(window));
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_4) s->presetKey = key - GLFW_KEY_1;
    if (key == GLFW_KEY_L) s->toggleLamps = true;
    if (key == GLFW_KEY_M) s->cycleMedium = true;
    if (key == GLFW_KEY_T) s->togglePause = true;
    if (key == GLFW_KEY_C) s->cut = true;
    if (key == GLFW_KEY_K) s->toggleSunLayout = true;
    if (key == GLFW_KEY_P) s->cycleLampLayout = true;
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, GLFW_TRUE);
}

void onFramebufferSize(GLFWwindow* window, int, int) {
    static_cast<WindowState*>(glfwGetWindowUserPointer(window))->resized = true;
}

int runWindowed(const Args& args, const tyndall::scene::Scene& scene) {
    if (!glfwInit()) {
        std::fprintf(stderr, "error: glfwInit failed (no display?)\n");
        return 1;
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    GLFWwindow* window = glfwCreateWindow(int(args.width), int(args.height),
                                          "Tyndall sample engine", nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "error: glfwCreateWindow failed\n");
        glfwTerminate();
        return 1;
    }
    WindowState state;
    glfwSetWindowUserPointer(window, &state);
    glfwSetKeyCallback(window, onKey);
    glfwSetFramebufferSizeCallback(window, onFramebufferSize);

    Gpu gpu;
    GpuOptions options;
    options.validation = args.validation;
    options.swapchain = true;
    uint32_t glfwCount = 0;
    const char** glfwExtensions = glfwGetRequiredInstanceExtensions(&glfwCount);
    options.instanceExtensions.assign(glfwExtensions, glfwExtensions + glfwCount);
    std::string error;
    Swapchain swapchain;
    Renderer renderer;
    Pacing pacing;
    int status = 0;
    int fbWidth = 0, fbHeight = 0;
    glfwGetFramebufferSize(window, &fbWidth, &fbHeight);
    if (!createGpu(options, &gpu, &error) ||
        glfwCreateWindowSurface(gpu.instance, window, nullptr, &swapchain.surface) != VK_SUCCESS) {
        std::fprintf(stderr, "error: %s\n", error.empty() ? "no window surface" : error.c_str());
        status = 1;
    }
    RendererSettings settings;
    settings.quality = args.quality;
    settings.sunShadowSize = args.sunShadowSize;
    settings.sunLayout = args.sunLayout;
    settings.lampLayout = args.lampLayout;
    settings.taa = args.taa;
    if (status == 0) {
        swapchain.format = chooseSurfaceFormat(gpu, swapchain.surface);
        settings.displayFormat = swapchain.format;
        if (!createSwapchain(gpu, &swapchain, uint32_t(fbWidth), uint32_t(fbHeight), &error)) {
            std::fprintf(stderr, "error: %s\n", error.c_str());
            status = 1;
        }
    }
    if (status == 0) {
        settings.width = swapchain.extent.width;
        settings.height = swapchain.extent.height;
        if (!createRenderer(gpu, scene, settings, &renderer, &error) ||
            !createPacing(gpu, &pacing)) {
            std::fprintf(stderr, "error: %s\n", error.c_str());
            status = 1;
        }
    }

    FrameInput input;
    input.time = args.time;
    input.lampsOn = args.lampsOn;
    input.medium = args.medium;
    bool paused = false;
    auto last = std::chrono::steady_clock::now();
    double fpsTime = 0.0;
    int fpsFrames = 0;
    double fps = 0.0;
    int frame = 0;
    EngineTimings lastTimings;
    const bool fixedStep = args.frames >= 0;
    auto recreate = [&]() {
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        while ((w == 0 || h == 0) && !glfwWindowShouldClose(window)) { // minimized
            glfwWaitEvents();
            glfwGetFramebufferSize(window, &w, &h);
        }
        if (!createSwapchain(gpu, &swapchain, uint32_t(w), uint32_t(h), &error) ||
            !resizeRenderer(&renderer, swapchain.extent.width, swapchain.extent.height, &error)) {
            std::fprintf(stderr, "error: %s\n", error.c_str());
            status = 1;
        }
        state.resized = false;
        std::printf("frame %d: swapchain %ux%u\n", frame, swapchain.extent.width,
                    swapchain.extent.height);
    };
    while (status == 0 && !glfwWindowShouldClose(window) &&
           (args.frames < 0 || frame < args.frames)) {
        glfwPollEvents();
        // The test script: a resize and back, the presets, the lamps and the medium.
        if (args.scriptResize && frame == 30)
            glfwSetWindowSize(window, int(args.width * 3 / 4), int(args.height * 3 / 4));
        if (args.scriptResize && frame == 75)
            glfwSetWindowSize(window, int(args.width), int(args.height));
        if (args.scriptPresets) { // each preset for a few frames, then back to the first
            const int startKey = int(args.quality);
            if (frame == 40) state.presetKey = 1;
            if (frame == 48) state.presetKey = 2;
            if (frame == 52) state.presetKey = 3;
            if (frame == 54) state.presetKey = 0;
            if (frame == 62) state.presetKey = startKey;
            if (frame == 95 || frame == 105) state.toggleLamps = true;
            if (frame == 100 || frame == 110 || frame == 115) state.cycleMedium = true;
            if (frame == 120) state.cut = true;
        }
        if (args.scriptLayouts) { // the sun's atlas and back; every lamp layout, lamps on and off
            if (frame == 15 || frame == 85) state.toggleSunLayout = true;
            if (frame == 25 || frame == 35 || frame == 45 || frame == 100 || frame == 124)
                state.cycleLampLayout = true;
        }
        if (state.toggleSunLayout || state.cycleLampLayout) {
            const tyndall::ShadowMapLayout sunLayout =
                state.toggleSunLayout ^
                        (renderer.settings.sunLayout == tyndall::ShadowMapLayout::CascadedAtlas)
                    ? tyndall::ShadowMapLayout::CascadedAtlas
                    : tyndall::ShadowMapLayout::CascadedArray;
            const LampLayout lampLayout =
                state.cycleLampLayout ? LampLayout((uint32_t(renderer.settings.lampLayout) + 1) % 3)
                                      : renderer.settings.lampLayout;
            state.toggleSunLayout = state.cycleLampLayout = false;
            if (!setShadowLayouts(&renderer, sunLayout, lampLayout, &error)) {
                std::fprintf(stderr, "error: %s\n", error.c_str());
                status = 1;
                break;
            }
            std::printf("frame %d: sun %s, lamps %s\n", frame,
                        sunLayout == tyndall::ShadowMapLayout::CascadedAtlas ? "atlas" : "array",
                        toString(lampLayout));
        }
        if (state.presetKey >= 0) {
            const auto q = tyndall::Quality(uint32_t(state.presetKey));
            state.presetKey = -1;
            if (!setQuality(&renderer, q, &error)) {
                std::fprintf(stderr, "error: %s\n", error.c_str());
                status = 1;
                break;
            }
        }
        if (state.toggleLamps) input.lampsOn = !input.lampsOn;
        if (state.cycleMedium) input.medium = MediumKind((uint32_t(input.medium) + 1) % 3);
        if (state.togglePause) paused = !paused;
        if (state.cut) { // a camera cut: half a path away, and every history dropped
            input.time += 0.5f * kPathPeriod;
            input.resetHistory = true;
        }
        state.toggleLamps = state.cycleMedium = state.togglePause = state.cut = false;
        if (state.resized) recreate();
        if (status) break;

        const auto now = std::chrono::steady_clock::now();
        const double real = std::chrono::duration<double>(now - last).count();
        last = now;
        input.dt = fixedStep ? 1.0f / 30.0f : float(std::min(real, 0.25));
        if (!paused) input.time += input.dt;

        const uint32_t slot = uint32_t(frame) % kFramesInFlight;
        vkWaitForFences(gpu.device, 1, &pacing.fences[slot], VK_TRUE, UINT64_MAX);
        // The slot's last frame is complete: its timestamps are in (until this frame resets them).
        if (frame >= int(kFramesInFlight)) lastTimings = engineTimings(renderer, slot);
        uint32_t imageIndex = 0;
        VkResult r = vkAcquireNextImageKHR(gpu.device, swapchain.swapchain, UINT64_MAX,
                                           pacing.acquired[slot], VK_NULL_HANDLE, &imageIndex);
        if (r == VK_ERROR_OUT_OF_DATE_KHR) {
            recreate();
            continue;
        }
        if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR) {
            std::fprintf(stderr, "error: %s\n", vkError("vkAcquireNextImageKHR", r).c_str());
            status = 1;
            break;
        }
        vkResetFences(gpu.device, 1, &pacing.fences[slot]);
        VkCommandBuffer cmd = pacing.commands[slot];
        DisplayTarget target{swapchain.images[imageIndex], swapchain.views[imageIndex],
                             VK_IMAGE_LAYOUT_PRESENT_SRC_KHR};
        const bool ok = recordFrame(&renderer, cmd, slot, input, target, &error);
        vkEndCommandBuffer(cmd);
        input.resetHistory = false;
        const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
        VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        submit.waitSemaphoreCount = 1;
        submit.pWaitSemaphores = &pacing.acquired[slot];
        submit.pWaitDstStageMask = &waitStage;
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &cmd;
        submit.signalSemaphoreCount = 1;
        submit.pSignalSemaphores = &swapchain.renderFinished[imageIndex];
        if (vkQueueSubmit(gpu.queue, 1, &submit, pacing.fences[slot]) != VK_SUCCESS) {
            status = 1;
            break;
        }
        if (!ok) {
            std::fprintf(stderr, "error: frame %d: %s\n", frame, error.c_str());
            status = 1;
        }
        VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
        present.waitSemaphoreCount = 1;
        present.pWaitSemaphores = &swapchain.renderFinished[imageIndex];
        present.swapchainCount = 1;
        present.pSwapchains = &swapchain.swapchain;
        present.pImageIndices = &imageIndex;
        r = vkQueuePresentKHR(gpu.queue, &present);
        if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR)
            state.resized = true;
        else if (r != VK_SUCCESS) {
            std::fprintf(stderr, "error: %s\n", vkError("vkQueuePresentKHR", r).c_str());
            status = 1;
        }
        ++frame;
        fpsTime += real;
        ++fpsFrames;
        if (fpsTime >= 0.5) {
            fps = fpsFrames / fpsTime;
            fpsTime = 0.0;
            fpsFrames = 0;
            char title[512];
            std::snprintf(title, sizeof title,
                          "Tyndall sample engine | %.1f fps | %s, %s, lamps %s | %s", fps,
                          tyndall::toString(renderer.settings.quality), toString(input.medium),
                          input.lampsOn ? "on" : "off", timingText(renderer, lastTimings).c_str());
            glfwSetWindowTitle(window, title);
            if (fixedStep) std::printf("frame %d: %s\n", frame, title);
        }
    }
    if (gpu.device) vkDeviceWaitIdle(gpu.device);
    if (status == 0 && frame > 0 &&
        !checkLuminance(args, frameLuminance(renderer, uint32_t(frame - 1) % kFramesInFlight)))
        status = 1;
    destroyPacing(gpu, &pacing);
    destroyRenderer(&renderer);
    if (gpu.device) destroySwapchain(gpu, &swapchain);
    if (swapchain.surface) vkDestroySurfaceKHR(gpu.instance, swapchain.surface, nullptr);
    const uint32_t messages = gpu.validationMessages.load();
    destroyGpu(&gpu);
    glfwDestroyWindow(window);
    glfwTerminate();
    std::printf("rendered %d frames\n", frame);
    if (args.validation) std::printf("validation messages: %u\n", messages);
    if (args.frames >= 0 && frame < args.frames && status == 0) status = 1;
    return messages ? 1 : status;
}

} // namespace

int main(int argc, char** argv) {
    Args args;
    if (!parseArgs(argc, argv, &args)) {
        std::fprintf(
            stderr,
            "usage: tyndall-sample-engine [--headless] [--frames N] [--out DIR] "
            "[--size WxH] [--quality low|medium|high|ultra] [--validation] "
            "[--check-truth FRAME] [--truth-bound SMAPE] [--truth-bound-p99 P] [--scene FILE] "
            "[--time S] [--min-shadowed F] [--sun-shadow N] [--no-lamps] [--no-taa] "
            "[--medium clear|dusty|foggy] [--sun-layout array|atlas] "
            "[--lamp-layout cube|paraboloid|mixed] "
            "[--min-luminance L] "
            "[--script resize,presets,layouts] [--min-mean V]\n");
        return 2;
    }
    tyndall::scene::Scene scene;
    std::string error;
    if (!tyndall::scene::loadScene(args.scene, &scene, &error)) {
        std::fprintf(stderr, "error: %s\n", error.c_str());
        return 1;
    }
    if (args.checkTruth >= 0) args.headless = true;
    if (args.width == 0) {
        args.width = args.headless ? 480 : 960;
        args.height = args.headless ? 270 : 540;
    }
    if (!args.out.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(args.out, ec);
        if (ec) {
            std::fprintf(stderr, "error: cannot create %s: %s\n", args.out.c_str(),
                         ec.message().c_str());
            return 1;
        }
    }
    return args.headless ? runHeadless(args, scene) : runWindowed(args, scene);
}
