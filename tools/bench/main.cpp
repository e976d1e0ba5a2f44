// tyndall-bench: the cost model's benchmark (ARCHITECTURE.md §3, docs/benchmark.md). Per
// conformance case and quality preset: GPU stage times and host frame time, their ratio to one
// full-screen reference pass measured in the same run, the light volume's primitive and fragment
// counts, and the in-scatter's error against the ground truth; then a summary per preset.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench_results.h"
#include "preset_frames.h"
#include "reference_pass.h"
#include "scaling_sweep.h"
#include "tyndall/image/image.h"
#include "tyndall/image/metrics.h"
#include "tyndall/peers/peer_renderer.h"
#include "tyndall/presets.h"
#include "tyndall/scene/baker.h"
#include "tyndall/scene/limits.h"
#include "tyndall/scene/scene.h"
#include "tyndall/suite/bless.h"
#include "tyndall/suite/case_checks.h"
#include "tyndall/suite/case_data.h"
#include "tyndall/suite/manifest.h"
#include "tyndall/truth/integrator.h"
#include "tyndall/vulkan/headless.h"

namespace {

using namespace tyndall;
using namespace tyndall::bench;

const char* kUsage = R"(usage: tyndall-bench [options]
  --cases a,b,c       cases to run (default: every case under the cases folder)
  --cases-dir DIR     the conformance cases (default conformance/cases)
  --quality Q         low | medium | high | ultra | all, or a comma list (default all)
  --size WxH          frame size (default 1920x1080); inputs are baked from the scene at that size
                      and the ground truth is integrated there (cached, see --cache)
  --stored-size       use each case's stored size, stored inputs and stored reference instead
  --repeat N          measured frames per preset and case, [1, 1000] (default 5)
  --warmup N          frames per preset rendered first and not measured, [0, 100] (default 1)
  --cache DIR         ground-truth cache (default out/bench/cache)
  --json PATH         also write the figures as JSON
  --validation        enable the Vulkan validation layer and fail on any message
  --fill-budget B     a fill bound for every preset: VolumeDesc::fillBudget = B (millions of
                      fragments, > 0), with --fill-fallback half | quarter (default quarter) as
                      ContextDesc::fillFallback (no preset sets one)
  --fill-fallback M   the fill fallback's resolution with --fill-budget: half or quarter
  --peers M,M         also measure peer methods, march and/or froxel, at each setting of their
                      ladders, interleaved with the presets, and compare at equal error
  --march-steps N,N   the ray march's ladder (default 8,16,32,64,128,256,512,1024)
  --froxel-grids TxS  the froxel ladder, cells of T pixels x S slices, TxStK with temporal
                      reprojection measured after K frames (default
                      24x32,16x48,12x64,12x64t16,8x96,6x128,4x192)
  --sweep A,A         scaling sweeps instead of the cases: resolution, shadow and/or lights.
                      Host time only (no truth, no error), per method: the --quality presets
                      (default high) and the --peers settings (default march 64, froxel 12x64
                      and 12x64t16); --repeat defaults to 3. Prints each sweep's times and the
                      exponent of a power law fitted to them
  --sweep-case NAME   the case the sweeps' scenes come from (default sunset_town)
  --sweep-sizes WxH,WxH      resolution points (default 320x180,640x360,960x540,1280x720,
                             1920x1080)
  --sweep-shadows N,N        shadow-map resolutions, texels per side, at --size (default
                             256,512,1024,2048,4096 at 640x360)
  --sweep-lights N,N         directional light counts, [1, 64], at --size (default 1,2,4,8,16 at
                             320x180): the case's first light repeated, turned about the vertical
Prints one row per case and preset, and the reference pass's row per case; with --peers one row
per peer setting and the comparison; docs/benchmark.md says what each column means.
)";

struct Options {
    std::string casesDir = "conformance/cases";
    std::vector<std::string> cases;
    std::vector<Quality> qualities = {Quality::Low, Quality::Medium, Quality::High, Quality::Ultra};
    uint32_t width = 1920, height = 1080;
    bool sizeGiven = false;
    bool storedSize = false;
    uint32_t repeat = 5, warmup = 1;
    std::string cache = "out/bench/cache";
    std::string json;
    bool validation = false;
    // --fill-budget, --fill-fallback: a fill bound for every preset (0: the presets' own).
    float fillBudget = 0.0f;
    DownsampleMode fillFallback = DownsampleMode::Quarter;
    bool fillFallbackGiven = false;
    std::vector<peers::PeerSetting> peerSettings; // --peers: every setting, ladder order
    bool qualityGiven = false, peersGiven = false, repeatGiven = false;
    // --sweep: the axes in the order given, their case and points.
    std::vector<SweepAxis> sweeps;
    std::string sweepCase = "sunset_town";
    std::vector<std::pair<uint32_t, uint32_t>> sweepSizes = {
        {320, 180}, {640, 360}, {960, 540}, {1280, 720}, {1920, 1080}};
    std::vector<uint32_t> sweepShadows = {256, 512, 1024, 2048, 4096};
    std::vector<uint32_t> sweepLights = {1, 2, 4, 8, 16};
};

int usageError(const std::string& text) {
    std::fprintf(stderr, "tyndall-bench: %s\n%s", text.c_str(), kUsage);
    return 2;
}

std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> out;
    size_t start = 0;
    while (start <= s.size()) {
        const size_t end = std::min(s.find(',', start), s.size());
        out.push_back(s.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

bool parseCount(const std::string& s, uint32_t lo, uint32_t hi, uint32_t* out) {
    char* end = nullptr;
    const unsigned long v = std::strtoul(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || v < lo || v > hi) return false;
    *out = uint32_t(v);
    return true;
}

bool parseSize(const std::string& s, uint32_t* w, uint32_t* h) {
    unsigned a = 0, b = 0;
    char tail = 0;
    if (std::sscanf(s.c_str(), "%ux%u%c", &a, &b, &tail) != 2 || a == 0 || b == 0 ||
        a > 16384 || b > 16384)
        return false;
    *w = a, *h = b;
    return true;
}

// A comma list of counts in [lo, hi], each at most once, in the order given; false on any other.
bool parseCounts(const std::string& s, uint32_t lo, uint32_t hi, std::vector<uint32_t>* out) {
    out->clear();
    for (const std::string& item : splitList(s)) {
        uint32_t v = 0;
        if (!parseCount(item, lo, hi, &v) ||
            std::find(out->begin(), out->end(), v) != out->end())
            return false;
        out->push_back(v);
    }
    return !out->empty();
}

// Returns 0 to go on, -1 to exit 0 (help), else the exit code.
int parseArgs(int argc, char** argv, Options* o) {
    std::vector<peers::PeerMethod> peerMethods;
    std::vector<uint32_t> marchSteps;
    for (const peers::PeerSetting& s : peers::settingLadder(peers::PeerMethod::RayMarch, true))
        marchSteps.push_back(s.steps);
    std::vector<peers::PeerSetting> froxelGrids =
        peers::settingLadder(peers::PeerMethod::Froxel, true);
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        std::string v;
        auto value = [&]() {
            if (i + 1 >= argc) return false;
            v = argv[++i];
            return true;
        };
        if (arg == "--help" || arg == "-h") {
            std::fputs(kUsage, stdout);
            return -1;
        } else if (arg == "--cases") {
            if (!value() || v.empty())
                return usageError("--cases needs a comma list of case names");
            o->cases = splitList(v);
            for (const std::string& c : o->cases)
                if (c.empty()) return usageError("--cases: empty name in '" + v + "'");
        } else if (arg == "--cases-dir") {
            if (!value()) return usageError("--cases-dir needs a folder");
            o->casesDir = v;
        } else if (arg == "--quality") {
            if (!value())
                return usageError("--quality needs low, medium, high, ultra, all or a list");
            o->qualities.clear();
            o->qualityGiven = true;
            if (v == "all") {
                o->qualities = {Quality::Low, Quality::Medium, Quality::High, Quality::Ultra};
            } else {
                for (const std::string& name : splitList(v)) {
                    Quality q;
                    if (!suite::parsePresetName(name, &q))
                        return usageError("--quality: unknown preset '" + name +
                                          "' (low, medium, high, ultra, all)");
                    if (std::find(o->qualities.begin(), o->qualities.end(), q) ==
                        o->qualities.end())
                        o->qualities.push_back(q);
                }
                // Rows in the presets' own order, whatever order the list named them in.
                std::sort(o->qualities.begin(), o->qualities.end());
            }
        } else if (arg == "--size") {
            if (!value() || !parseSize(v, &o->width, &o->height))
                return usageError("--size takes WxH, each in [1, 16384], e.g. 1920x1080");
            o->sizeGiven = true;
        } else if (arg == "--stored-size") {
            o->storedSize = true;
        } else if (arg == "--repeat") {
            if (!value() || !parseCount(v, 1, 1000, &o->repeat))
                return usageError("--repeat takes a count in [1, 1000]");
            o->repeatGiven = true;
        } else if (arg == "--warmup") {
            if (!value() || !parseCount(v, 0, 100, &o->warmup))
                return usageError("--warmup takes a count in [0, 100]");
        } else if (arg == "--cache") {
            if (!value() || v.empty()) return usageError("--cache needs a folder");
            o->cache = v;
        } else if (arg == "--json") {
            if (!value() || v.empty()) return usageError("--json needs a path");
            o->json = v;
        } else if (arg == "--validation") {
            o->validation = true;
        } else if (arg == "--fill-budget") {
            char* end = nullptr;
            const float b = value() ? std::strtof(v.c_str(), &end) : 0.0f;
            if (v.empty() || !end || *end != 0 || !(b > 0.0f) || !(b <= 1e6f))
                return usageError("--fill-budget takes millions of fragments in (0, 1e6]");
            o->fillBudget = b;
        } else if (arg == "--fill-fallback") {
            if (!value() || (v != "half" && v != "quarter"))
                return usageError("--fill-fallback takes half or quarter");
            o->fillFallback = v == "half" ? DownsampleMode::Half : DownsampleMode::Quarter;
            o->fillFallbackGiven = true;
        } else if (arg == "--peers") {
            if (!value() || v.empty()) return usageError("--peers needs march, froxel or both");
            o->peersGiven = true;
            for (const std::string& name : splitList(v)) {
                peers::PeerMethod m;
                if (!peers::parseMethodName(name, &m))
                    return usageError("--peers: unknown method '" + name + "' (march, froxel)");
                if (std::find(peerMethods.begin(), peerMethods.end(), m) == peerMethods.end())
                    peerMethods.push_back(m);
            }
        } else if (arg == "--march-steps") {
            if (!value()) return usageError("--march-steps needs a comma list of step counts");
            marchSteps.clear();
            for (const std::string& n : splitList(v)) {
                uint32_t steps = 0;
                if (!parseCount(n, 1, 4096, &steps))
                    return usageError("--march-steps: each count in [1, 4096], not '" + n + "'");
                marchSteps.push_back(steps);
            }
        } else if (arg == "--froxel-grids") {
            if (!value()) return usageError("--froxel-grids needs a comma list like 12x64");
            froxelGrids.clear();
            for (const std::string& g : splitList(v)) {
                unsigned tile = 0, slices = 0, frames = 0;
                char tail = 0;
                peers::PeerSetting setting;
                setting.method = peers::PeerMethod::Froxel;
                const bool plain =
                    std::sscanf(g.c_str(), "%ux%u%c", &tile, &slices, &tail) == 2;
                const bool temporal =
                    !plain &&
                    std::sscanf(g.c_str(), "%ux%ut%u%c", &tile, &slices, &frames, &tail) == 3;
                if (plain || temporal) {
                    setting.tilePixels = tile;
                    setting.slices = slices;
                    setting.temporalFrames = temporal ? frames : 0;
                }
                if (!(plain || temporal) || !peers::settingError(setting).empty() ||
                    tile == 0 || (temporal && frames == 0))
                    return usageError("--froxel-grids: '" + g +
                                      "' is not TxS or TxStK with T in [1, 256] pixels, S in "
                                      "[2, 1024], K in [2, 256] frames");
                froxelGrids.push_back(setting);
            }
        } else if (arg == "--sweep") {
            if (!value() || v.empty())
                return usageError("--sweep needs resolution, shadow and/or lights");
            for (const std::string& name : splitList(v)) {
                SweepAxis axis;
                if (!parseSweepAxis(name, &axis))
                    return usageError("--sweep: unknown sweep '" + name +
                                      "' (resolution, shadow, lights)");
                if (std::find(o->sweeps.begin(), o->sweeps.end(), axis) == o->sweeps.end())
                    o->sweeps.push_back(axis);
            }
        } else if (arg == "--sweep-case") {
            if (!value() || v.empty()) return usageError("--sweep-case needs a case name");
            o->sweepCase = v;
        } else if (arg == "--sweep-sizes") {
            if (!value() || v.empty()) return usageError("--sweep-sizes needs a list of WxH");
            o->sweepSizes.clear();
            for (const std::string& item : splitList(v)) {
                uint32_t w = 0, h = 0;
                if (!parseSize(item, &w, &h))
                    return usageError("--sweep-sizes: '" + item +
                                      "' is not WxH, each in [1, 16384]");
                o->sweepSizes.push_back({w, h});
            }
        } else if (arg == "--sweep-shadows") {
            if (!value() || !parseCounts(v, 2, 8192, &o->sweepShadows))
                return usageError("--sweep-shadows takes distinct resolutions in [2, 8192], "
                                  "e.g. 256,1024,4096");
        } else if (arg == "--sweep-lights") {
            if (!value() || !parseCounts(v, 1, 64, &o->sweepLights))
                return usageError("--sweep-lights takes distinct light counts in [1, 64], "
                                  "e.g. 1,4,16");
        } else {
            return usageError("unknown option '" + arg + "'");
        }
    }
    if (o->storedSize && o->sizeGiven)
        return usageError("--size and --stored-size exclude each other");
    if (o->fillFallbackGiven && !(o->fillBudget > 0.0f))
        return usageError("--fill-fallback needs --fill-budget");
    if (!o->sweeps.empty()) {
        if (o->storedSize)
            return usageError("--sweep and --stored-size exclude each other (a sweep bakes its "
                              "scenes at its own sizes)");
        if (!o->cases.empty())
            return usageError("--sweep and --cases exclude each other (--sweep-case names the "
                              "sweeps' case)");
        if (!o->qualityGiven) o->qualities = {Quality::High};
        if (!o->repeatGiven) o->repeat = 3;
        if (!o->peersGiven) {
            o->peerSettings = {{peers::PeerMethod::RayMarch, 64, 12, 64, 0},
                               {peers::PeerMethod::Froxel, 64, 12, 64, 0},
                               {peers::PeerMethod::Froxel, 64, 12, 64, peers::kTemporalFrames}};
            return 0;
        }
    }
    for (peers::PeerMethod m : peerMethods) {
        if (m == peers::PeerMethod::RayMarch)
            for (uint32_t steps : marchSteps)
                o->peerSettings.push_back({peers::PeerMethod::RayMarch, steps, 12, 64});
        else
            o->peerSettings.insert(o->peerSettings.end(), froxelGrids.begin(), froxelGrids.end());
    }
    return 0;
}

int fail(const std::string& text) {
    std::fprintf(stderr, "tyndall-bench: %s\n", text.c_str());
    return 1;
}

double median(std::vector<double> v) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

std::string bytesOf(const image::Image& image) {
    return std::string(reinterpret_cast<const char*>(image.data.data()),
                       image.data.size() * sizeof(float));
}

// One case's frame inputs on the host and the in-scatter its frames are compared with.
struct CaseInputs {
    std::string name;
    scene::Scene scene;
    ViewerDesc viewer;
    image::Image depth;
    std::vector<image::Image> shadowMaps;   // parallel to scene.lights (empty: unshadowed)
    std::vector<ShadowMapDesc> shadowDescs; // parallel to scene.lights
    image::Image truthInScatter; // empty for a sweep's point: times only, no error
    std::string truthSource;
    double truthSeconds = 0.0;
    double eps = 0.0;
};

// Bakes c->scene (at its camera's size) into c's viewer, depth and shadow maps, appending one map
// and its description per light.
void bakeInputs(CaseInputs* c) {
    scene::BakedScene baked = scene::bake(c->scene);
    c->viewer = baked.viewer;
    c->depth = std::move(baked.depth);
    for (scene::BakedLight& light : baked.lights) {
        c->shadowMaps.push_back(std::move(light.shadowMap));
        c->shadowDescs.push_back(light.shadowDesc);
    }
}

// The truth at a size other than the stored one: from the cache when a file for exactly these
// inputs is there, else integrated and stored. The key hashes everything the truth depends on
// (the integrator's version and tolerance, the scene text, the baked depth and shadow maps), so a
// changed baker, scene or integrator misses the cache rather than reading a stale truth.
bool truthAtSize(const Options& o, const std::string& sceneText, CaseInputs* c,
                 std::string* error) {
    const truth::Options truthOptions;
    std::string key = std::string(truth::kIntegratorVersion) + "\n" +
                      std::to_string(truthOptions.relativeTolerance) + "\n" + sceneText;
    key += bytesOf(c->depth);
    for (const image::Image& map : c->shadowMaps)
        key += bytesOf(map);
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx",
                  static_cast<unsigned long long>(suite::fnv1a64(key)));
    const std::filesystem::path dir = std::filesystem::path(o.cache) / c->name;
    const std::string path = (dir / (std::to_string(c->depth.width) + "x" +
                                     std::to_string(c->depth.height) + "-" + hash +
                                     "-inscatter.exr"))
                                 .string();
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) {
        std::string readError;
        // A cache file is data like a case's: its size is checked in its header before it is
        // read, its values as a reference's (case_checks.h).
        if (image::readExr(path, &c->truthInScatter,
                           image::expectedExr(c->depth.width, c->depth.height, 3), &readError) &&
            suite::checkValues(c->truthInScatter, suite::kRadianceRange, path, &readError)) {
            c->truthSource = "cache";
            return true;
        }
        std::fprintf(stderr, "tyndall-bench: %s: ignoring the unreadable cache file %s%s\n",
                     c->name.c_str(), path.c_str(),
                     readError.empty() ? "" : (": " + readError).c_str());
    }
    std::fprintf(stderr, "%s: integrating the ground truth at %ux%u ...\n", c->name.c_str(),
                 c->depth.width, c->depth.height);
    truth::Result truth;
    if (!suite::integrateTruth(c->scene, c->viewer, c->depth, c->shadowMaps, c->shadowDescs,
                               truthOptions, &truth, error))
        return false;
    c->truthInScatter = std::move(truth.inScatter);
    c->truthSource = "integrated";
    c->truthSeconds = truth.seconds;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        *error = "--cache: cannot create '" + dir.string() + "': " + ec.message();
        return false;
    }
    // Float, so a cached truth compares exactly as the freshly integrated one.
    return image::writeExr(path, c->truthInScatter, image::ExrPixel::Float, error);
}

bool prepareCase(const Options& o, const std::string& name, CaseInputs* c, std::string* error) {
    c->name = name;
    if (o.storedSize) {
        suite::CaseData data;
        if (!suite::loadCase(o.casesDir, name, &data, error)) return false;
        c->scene = std::move(data.scene);
        c->viewer = scene::viewerDesc(c->scene.camera);
        c->depth = std::move(data.depth);
        c->shadowMaps = std::move(data.shadowMaps);
        c->shadowDescs = std::move(data.shadowDescs);
        c->truthInScatter = std::move(data.inScatter);
        c->truthSource = "stored reference";
        c->eps = data.manifest.eps;
        return true;
    }
    const std::filesystem::path dir = std::filesystem::path(o.casesDir) / name;
    std::string sceneText;
    suite::Manifest manifest;
    if (!suite::readTextFile((dir / suite::kSceneFile).string(), &sceneText, error) ||
        !scene::parseScene(sceneText, (dir / suite::kSceneFile).string(), &c->scene, error) ||
        !suite::loadManifest((dir / suite::kManifestFile).string(), &manifest, error))
        return false;
    c->scene.camera.width = o.width;
    c->scene.camera.height = o.height;
    // The size override is held to the scene's own limits (docs/scene-format.md, Limits).
    if (!scene::checkSceneLimits(c->scene, error)) {
        *error = (dir / suite::kSceneFile).string() + ": --size: " + *error;
        return false;
    }
    std::fprintf(stderr, "%s: baking the inputs at %ux%u ...\n", name.c_str(), o.width, o.height);
    bakeInputs(c);
    if (!truthAtSize(o, sceneText, c, error)) return false;
    // The case's own radiance floor: it scales with the scene's radiance, not with the frame size.
    c->eps = manifest.eps > 0.0 ? manifest.eps : suite::radianceFloor(c->truthInScatter);
    return true;
}

std::string deviceLine(const vk::headless::Device& device, bool validation) {
    const VkPhysicalDeviceProperties& p = device.properties;
    return std::string(p.deviceName) + ", Vulkan " +
           std::to_string(VK_API_VERSION_MAJOR(p.apiVersion)) + "." +
           std::to_string(VK_API_VERSION_MINOR(p.apiVersion)) + "." +
           std::to_string(VK_API_VERSION_PATCH(p.apiVersion)) + ", driver " +
           std::to_string(p.driverVersion) +
           (validation ? ", validation layer on" : ", validation layer off");
}

// Device images of one case, destroyed with it.
struct CaseImages {
    vk::headless::Device& device;
    vk::headless::DeviceImage depth;
    std::vector<vk::headless::DeviceImage> shadowMaps;
    std::vector<vk::headless::DeviceImage> targets; // one per preset
    explicit CaseImages(vk::headless::Device& d) : device(d) {}
    ~CaseImages() {
        vkDeviceWaitIdle(device.device);
        vk::headless::destroyImage(device, &depth);
        for (auto& image : shadowMaps)
            vk::headless::destroyImage(device, &image);
        for (auto& image : targets)
            vk::headless::destroyImage(device, &image);
    }
};

// Renders one case: warm-up rounds, then `repeat` measured rounds. A round renders every preset
// once, each frame preceded by one reference pass, each in its own submission waited for before
// the next; the presets' order rotates by one per round so that none always comes first. The
// targets are cleared to black before the last round, so its composite is L alone (the
// composite's blend is scene · T + L).
//
// A temporal froxel setting renders one frame of its sequence per round, its history carried
// from round to round; its error is measured on the last round's frame, which is its K-th
// (temporalFrames) from an empty history: with fewer rounds than K the first K − rounds frames
// are rendered, untimed, before the first round; with more, its history is emptied at round
// rounds − K. Without a truth (a sweep) it is only emptied before the first round: every
// measured frame after the first then blends a history, as in steady state.
bool runCase(const Options& o, vk::headless::Device& device, const CaseInputs& c,
             CaseResult* result, std::string* error) {
    const uint32_t w = c.depth.width, h = c.depth.height;
    result->name = c.name;
    result->width = w;
    result->height = h;
    result->truthSource = c.truthSource;
    result->truthSeconds = c.truthSeconds;
    result->eps = c.eps;

    CaseImages images(device);
    const image::Image black(w, h, 3, 0.0f);
    if (!vk::headless::createDepthImage(device, c.depth,
                                        VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                                        &images.depth, error))
        return false;
    images.shadowMaps.resize(c.scene.lights.size());
    BenchFrame frame;
    frame.viewer = c.viewer;
    frame.medium = c.scene.medium;
    frame.depth = &images.depth;
    for (size_t i = 0; i < c.scene.lights.size(); ++i) {
        BenchLight light;
        light.light = c.scene.lights[i].light;
        if (c.shadowDescs[i].elementCount > 0) {
            // CascadedArray and Cube: the layers stacked top to bottom, a 2D-array texture.
            const ShadowMapLayout layout = c.shadowDescs[i].layout;
            const bool layered =
                layout == ShadowMapLayout::CascadedArray || layout == ShadowMapLayout::Cube;
            const uint32_t layers =
                layered && c.shadowDescs[i].height > 0
                    ? c.shadowMaps[i].height / c.shadowDescs[i].height
                    : 0;
            if (!vk::headless::createDepthImage(device, c.shadowMaps[i],
                                                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                                &images.shadowMaps[i], error, layers))
                return false;
            light.shadowMap = &images.shadowMaps[i];
            light.shadowDesc = c.shadowDescs[i];
        }
        frame.lights.push_back(light);
    }
    images.targets.resize(o.qualities.size());
    std::vector<std::unique_ptr<PresetFrames>> presets;
    for (size_t i = 0; i < o.qualities.size(); ++i) {
        if (!vk::headless::createColorTarget(device, black, &images.targets[i], error))
            return false;
        presets.push_back(std::make_unique<PresetFrames>());
        if (!presets.back()->create(device, o.qualities[i], w, h, error, o.fillFallback,
                                    o.fillBudget))
            return false;
    }
    ReferencePass reference;
    if (!reference.create(device, w, h, error) || !reference.setDepth(images.depth, error))
        return false;

    // The peers read the same host inputs, copied into their buffers once per case.
    std::vector<peers::PeerSetting> peerSettings;
    peers::PeerRenderer peerRenderer;
    if (!o.peerSettings.empty()) {
        vk::headless::FrameInputs peerInputs;
        peerInputs.viewer = c.viewer;
        peerInputs.medium = c.scene.medium;
        peerInputs.depth = &c.depth;
        for (size_t i = 0; i < c.scene.lights.size(); ++i)
            peerInputs.lights.push_back({c.scene.lights[i].light,
                                         c.shadowDescs[i].elementCount > 0 ? &c.shadowMaps[i]
                                                                           : nullptr,
                                         c.shadowDescs[i]});
        const std::string reason = peers::unsupportedReason(peerInputs.lights);
        if (!reason.empty()) {
            for (const peers::PeerSetting& s : o.peerSettings) {
                const std::string method = peers::methodName(s.method);
                bool listed = false;
                for (const PeerSkip& k : result->peerSkips)
                    listed = listed || k.method == method;
                if (!listed) result->peerSkips.push_back({method, reason});
            }
        } else {
            peerSettings = o.peerSettings;
            if (!peerRenderer.create(device, error) || !peerRenderer.setFrame(peerInputs, error))
                return false;
        }
    }
    std::vector<std::vector<double>> peerHost(peerSettings.size());
    std::vector<image::Metrics> peerError(peerSettings.size());
    const bool withError = !c.truthInScatter.data.empty();
    const uint32_t rounds = o.warmup + o.repeat;
    std::vector<uint32_t> resetRound(peerSettings.size(), UINT32_MAX);
    for (size_t i = 0; i < peerSettings.size(); ++i) {
        const uint32_t k = peerSettings[i].temporalFrames;
        if (peerSettings[i].method != peers::PeerMethod::Froxel || k == 0 || !withError) continue;
        if (rounds > k) {
            resetRound[i] = rounds - k;
            continue;
        }
        peerRenderer.resetHistory(peerSettings[i]);
        for (uint32_t f = 0; f + rounds < k; ++f) {
            peers::PeerOutputs primed;
            if (!peerRenderer.render(peerSettings[i], &primed, error)) return false;
        }
    }

    struct Samples {
        std::vector<double> begin, volume, composite, total, host;
        FrameTimings last;
        PipelineCounts counts;
    };
    std::vector<Samples> samples(presets.size());
    std::vector<double> refGpu, refHost;
    const size_t n = presets.size() + peerSettings.size();
    for (uint32_t round = 0; round < rounds; ++round) {
        const bool measured = round >= o.warmup;
        if (round + 1 == rounds)
            for (const auto& target : images.targets)
                if (!vk::headless::upload(device, target, black, error)) return false;
        for (size_t k = 0; k < n; ++k) {
            // A reference pass before every preset frame: its samples are spread over the round
            // as the frames are, so a change of the machine's load between the start and the end
            // of a round reaches the reference as it reaches the frames.
            double hostMs = 0.0;
            // hostMs: from vkQueueSubmit to the fence (recording and allocation excluded).
            if (!device.submitAndWait([&](VkCommandBuffer cmd) { reference.record(cmd); }, error,
                                      &hostMs))
                return false;
            double gpuMs = NAN;
            if (reference.timestampsSupported() && !reference.gpuMs(&gpuMs, error)) return false;
            if (measured) refGpu.push_back(gpuMs), refHost.push_back(hostMs);

            const size_t slot = (k + round) % n;
            if (slot >= presets.size()) {
                const size_t peer = slot - presets.size();
                if (round == resetRound[peer]) peerRenderer.resetHistory(peerSettings[peer]);
                peers::PeerOutputs peerOut;
                if (!peerRenderer.render(peerSettings[peer], &peerOut, error)) return false;
                if (measured) peerHost[peer].push_back(peerOut.hostMs);
                if (round + 1 == rounds && withError &&
                    !image::computeMetrics(peerOut.inScatter, c.truthInScatter, c.eps,
                                           &peerError[peer], error))
                    return false;
                continue;
            }
            PresetFrames& preset = *presets[slot];
            const vk::headless::DeviceImage& target = images.targets[slot];
            const auto record = [&](VkCommandBuffer cmd) { preset.record(cmd, frame, target); };
            if (!device.submitAndWait(record, error, &hostMs)) return false;
            Samples& s = samples[slot];
            if (!preset.finishFrame(&s.last, &s.counts, error)) return false;
            if (!measured) continue;
            s.host.push_back(hostMs);
            if (!s.last.valid) continue;
            s.begin.push_back(s.last.beginMs);
            s.volume.push_back(s.last.renderVolumeMs);
            s.composite.push_back(s.last.filterCompositeMs);
            s.total.push_back(s.last.totalMs);
        }
    }
    result->referenceGpuValid = reference.timestampsSupported();
    result->referenceMs = median(refGpu);
    result->referenceHostMs = median(refHost);

    for (size_t i = 0; i < peerSettings.size(); ++i) {
        PeerResult p;
        p.setting = peerSettings[i];
        p.label = peers::settingLabel(p.setting);
        p.frames = uint32_t(peerHost[i].size());
        p.hostMs = median(peerHost[i]);
        p.hostRatio = result->referenceHostMs > 0.0 ? p.hostMs / result->referenceHostMs : NAN;
        p.error = peerError[i];
        result->peers.push_back(p);
    }
    for (size_t i = 0; i < presets.size(); ++i) {
        const Samples& s = samples[i];
        PresetResult p;
        p.preset = o.qualities[i];
        p.frames = uint32_t(s.total.size());
        p.gpuValid = !s.total.empty();
        p.beginMs = median(s.begin);
        p.renderVolumeMs = median(s.volume);
        p.filterCompositeMs = median(s.composite);
        p.totalMs = median(s.total);
        p.hostMs = median(s.host);
        p.ratio = p.gpuValid && result->referenceGpuValid && result->referenceMs > 0.0
                      ? p.totalMs / result->referenceMs
                      : NAN;
        p.hostRatio = result->referenceHostMs > 0.0 ? p.hostMs / result->referenceHostMs : NAN;
        p.counts = s.counts;
        image::Image inScatter;
        if (withError &&
            (!vk::headless::readback(device, images.targets[i], 3, &inScatter, error) ||
             !image::computeMetrics(inScatter, c.truthInScatter, c.eps, &p.error, error)))
            return false;
        result->presets.push_back(p);
    }
    return true;
}

// The host's 1-minute load average (/proc/loadavg), NaN where there is none. On a CPU
// rasterizer every other process on the machine competes with the frames; the run states it.
double loadAverage() {
    FILE* file = std::fopen("/proc/loadavg", "r");
    double load = NAN;
    if (file) {
        if (std::fscanf(file, "%lf", &load) != 1) load = NAN;
        std::fclose(file);
    }
    return load;
}

// A sweep point's inputs: the scene baked at its own size, no truth (a sweep measures time).
bool prepareSweepPoint(const scene::Scene& scene, const std::string& name, CaseInputs* c,
                       std::string* error) {
    c->name = name;
    c->scene = scene;
    if (!scene::checkSceneLimits(c->scene, error)) return false;
    bakeInputs(c);
    c->truthSource = "none (time only)";
    return true;
}

// The scene at point `i` of `axis`, from the case's scene, with its label and abscissa:
// resolution: the camera's size (x: pixels); shadow: every light's shadow resolution at the
// --size frame (x: the shadow maps' texels, every element); lights: the first light, which must
// be directional, repeated N times at the --size frame, copy k turned about the vertical by
// (k − (N − 1)/2) · 3 degrees and carrying 1/N of its irradiance (the same elevation, each its own
// shadow map at the case's resolution; x: N).
bool sweepPoint(const Options& o, SweepAxis axis, size_t i, const scene::Scene& base,
                scene::Scene* out, std::string* label, double* x, std::string* error) {
    *out = base;
    const uint32_t w = o.sizeGiven ? o.width : (axis == SweepAxis::Lights ? 320 : 640);
    const uint32_t h = o.sizeGiven ? o.height : (axis == SweepAxis::Lights ? 180 : 360);
    out->camera.width = w, out->camera.height = h;
    if (axis == SweepAxis::Resolution) {
        out->camera.width = o.sweepSizes[i].first, out->camera.height = o.sweepSizes[i].second;
        *label = std::to_string(out->camera.width) + "x" + std::to_string(out->camera.height);
        *x = double(out->camera.width) * double(out->camera.height);
        return true;
    }
    if (axis == SweepAxis::Shadow) {
        const uint32_t r = o.sweepShadows[i];
        for (scene::SceneLight& l : out->lights)
            l.shadow.resolution = r;
        *label = std::to_string(r) + "^2";
        *x = 0.0;
        for (const scene::SceneLight& l : out->lights)
            *x += double(scene::shadowTexels(l));
        if (!(*x > 0.0)) {
            *error = "--sweep shadow: the case has no shadowed light";
            return false;
        }
        return true;
    }
    if (base.lights.empty() || base.lights[0].light.type != LightType::Directional) {
        *error = "--sweep lights: the case's first light must be directional";
        return false;
    }
    const uint32_t n = o.sweepLights[i];
    const scene::SceneLight first = base.lights[0];
    out->lights.clear();
    const double pi = 3.14159265358979323846;
    for (uint32_t k = 0; k < n; ++k) {
        scene::SceneLight l = first;
        const double angle = (double(k) - 0.5 * double(n - 1)) * 3.0 * pi / 180.0;
        const Float3 d = first.light.directional.direction;
        const double cs = std::cos(angle), sn = std::sin(angle);
        l.light.directional.direction = {float(cs * d.x + sn * d.z), d.y,
                                         float(-sn * d.x + cs * d.z)};
        l.light.intensity = {first.light.intensity.x / float(n),
                             first.light.intensity.y / float(n),
                             first.light.intensity.z / float(n)};
        out->lights.push_back(l);
    }
    *label = std::to_string(n);
    *x = double(n);
    return true;
}

// Every --sweep axis: per point, one case run (runCase's interleaved rounds, no truth) and each
// method's host median; then the fits.
bool runSweeps(const Options& o, vk::headless::Device& device, std::vector<SweepResult>* sweeps,
               std::string* error) {
    const std::filesystem::path dir = std::filesystem::path(o.casesDir) / o.sweepCase;
    std::string sceneText;
    scene::Scene base;
    if (!suite::readTextFile((dir / suite::kSceneFile).string(), &sceneText, error) ||
        !scene::parseScene(sceneText, (dir / suite::kSceneFile).string(), &base, error))
        return false;
    for (SweepAxis axis : o.sweeps) {
        SweepResult sweep;
        sweep.axis = axis;
        sweep.caseName = o.sweepCase;
        const size_t points = axis == SweepAxis::Resolution ? o.sweepSizes.size()
                              : axis == SweepAxis::Shadow   ? o.sweepShadows.size()
                                                            : o.sweepLights.size();
        for (Quality q : o.qualities)
            sweep.series.push_back({"Tyndall " + std::string(toString(q)), {}, {}});
        for (const peers::PeerSetting& p : o.peerSettings)
            sweep.series.push_back({peers::settingLabel(p), {}, {}});
        for (size_t i = 0; i < points; ++i) {
            scene::Scene sc;
            std::string label;
            double x = 0.0;
            if (!sweepPoint(o, axis, i, base, &sc, &label, &x, error)) return false;
            if (i == 0) {
                const std::string frame =
                    std::to_string(sc.camera.width) + "x" + std::to_string(sc.camera.height);
                const std::string shadow = std::to_string(base.lights.empty()
                                                              ? 0u
                                                              : base.lights[0].shadow.resolution);
                sweep.xName = axis == SweepAxis::Resolution ? "pixels"
                              : axis == SweepAxis::Shadow   ? "shadow texels"
                                                            : "lights";
                sweep.scene =
                    axis == SweepAxis::Resolution
                        ? "the output's size; the case's lights and shadow maps"
                    : axis == SweepAxis::Shadow
                        ? "every light's shadow-map resolution, at " + frame
                        : "N copies of its first light turned 3 degrees apart about the "
                          "vertical, 1/N of its irradiance each, shadow maps " +
                              shadow + "^2, at " + frame;
            }
            std::fprintf(stderr, "sweep %s %s: baking ...\n", sweepAxisName(axis), label.c_str());
            CaseInputs inputs;
            if (!prepareSweepPoint(sc, o.sweepCase, &inputs, error)) {
                *error = "--sweep " + std::string(sweepAxisName(axis)) + " " + label + ": " +
                         *error;
                return false;
            }
            const auto start = std::chrono::steady_clock::now();
            CaseResult result;
            if (!runCase(o, device, inputs, &result, error)) {
                *error = "--sweep " + std::string(sweepAxisName(axis)) + " " + label + ": " +
                         *error;
                return false;
            }
            std::fprintf(stderr, "sweep %s %s: frames rendered in %.1f s\n", sweepAxisName(axis),
                         label.c_str(),
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                             .count());
            sweep.points.push_back(label);
            sweep.x.push_back(x);
            sweep.referenceHostMs.push_back(result.referenceHostMs);
            size_t k = 0;
            for (size_t q = 0; q < o.qualities.size(); ++q, ++k)
                sweep.series[k].hostMs.push_back(result.presets[q].hostMs);
            // A point the peers cannot render (more lights than they take) is NaN for them.
            for (size_t p = 0; p < o.peerSettings.size(); ++p, ++k)
                sweep.series[k].hostMs.push_back(p < result.peers.size() ? result.peers[p].hostMs
                                                                         : NAN);
        }
        fitSweep(&sweep);
        sweeps->push_back(std::move(sweep));
    }
    return true;
}

std::string commandLine(int argc, char** argv) {
    std::string text = "tyndall-bench";
    for (int i = 1; i < argc; ++i)
        text += std::string(" ") + argv[i];
    return text;
}

} // namespace

int main(int argc, char** argv) {
    Options o;
    if (int code = parseArgs(argc, argv, &o); code != 0) return code < 0 ? 0 : code;

    std::string error;
    std::vector<std::string> names;
    if (!suite::listCases(o.casesDir, &names, &error)) return fail("--cases-dir: " + error);
    if (!o.sweeps.empty()) {
        if (std::find(names.begin(), names.end(), o.sweepCase) == names.end())
            return usageError("--sweep-case: no case '" + o.sweepCase + "' in " + o.casesDir);
        names.clear();
    } else if (!o.cases.empty()) {
        for (const std::string& name : o.cases)
            if (std::find(names.begin(), names.end(), name) == names.end())
                return usageError("--cases: no case '" + name + "' in " + o.casesDir);
        names = o.cases;
    }
    if (names.empty() && o.sweeps.empty()) return fail("no cases under " + o.casesDir);

    vk::headless::Device device;
    vk::headless::DeviceOptions deviceOptions;
    deviceOptions.validation = o.validation;
    if (!device.create(deviceOptions, &error)) return fail("Vulkan: " + error);

    BenchRun run;
    run.device = deviceLine(device, o.validation);
    run.command = commandLine(argc, argv);
    run.size = !o.sweeps.empty() ? "sweep"
               : o.storedSize    ? "stored"
                                 : std::to_string(o.width) + "x" + std::to_string(o.height);
    run.repeat = o.repeat;
    run.warmup = o.warmup;
    const VkPhysicalDeviceFeatures2* enabled = device.initInfo().enabledFeatures;
    run.statistics = enabled && enabled->features.pipelineStatisticsQuery;
    run.loadBefore = loadAverage();
    std::printf("device: %s\n", run.device.c_str());
    std::printf("size: %s, %zu case(s), %zu preset(s), pipeline statistics %s\n", run.size.c_str(),
                names.size(), o.qualities.size(), run.statistics ? "on" : "unavailable");
    if (o.fillBudget > 0.0f)
        std::printf("fill bound on every preset: %g million fragments, fallback at %s "
                    "resolution\n",
                    double(o.fillBudget),
                    o.fillFallback == DownsampleMode::Half ? "half" : "quarter");
    std::fflush(stdout);

    if (!o.sweeps.empty()) {
        if (!runSweeps(o, device, &run.sweeps, &error)) return fail(error);
        if (o.validation && device.validationMessages > 0)
            return fail("the validation layer reported " +
                        std::to_string(device.validationMessages) + " message(s)");
        run.loadAfter = loadAverage();
        std::printf("load average %.1f before, %.1f after\n", run.loadBefore, run.loadAfter);
        printSweeps(stdout, run.sweeps, o.repeat);
        if (!o.json.empty()) {
            if (!writeJson(o.json, run, {}, &error)) return fail("--json: " + error);
            std::printf("\nwrote %s\n", o.json.c_str());
        }
        return 0;
    }

    for (const std::string& name : names) {
        CaseInputs inputs;
        if (!prepareCase(o, name, &inputs, &error)) return fail(name + ": " + error);
        const auto start = std::chrono::steady_clock::now();
        CaseResult result;
        if (!runCase(o, device, inputs, &result, &error)) return fail(name + ": " + error);
        std::fprintf(stderr, "%s: %ux%u, truth from %s, frames rendered in %.1f s\n",
                     name.c_str(), result.width, result.height, result.truthSource.c_str(),
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                         .count());
        run.cases.push_back(std::move(result));
    }
    if (o.validation && device.validationMessages > 0)
        return fail("the validation layer reported " + std::to_string(device.validationMessages) +
                    " message(s)");

    run.loadAfter = loadAverage();
    const std::vector<PresetSummary> summary = summarize(run);
    printTable(stdout, run, summary);
    printPeerTables(stdout, run);
    if (!o.json.empty()) {
        if (!writeJson(o.json, run, summary, &error)) return fail("--json: " + error);
        std::printf("\nwrote %s\n", o.json.c_str());
    }
    return 0;
}
