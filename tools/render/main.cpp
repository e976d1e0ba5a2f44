// tyndall-render: the main job. Bakes an analytic scene, renders it through the Vulkan backend
// (headless), integrates the ground truth on the same inputs, writes both frames as EXR and PNG
// and prints the error between them and the GPU stage timings.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "tyndall/image/image.h"
#include "tyndall/image/metrics.h"
#include "tyndall/presets.h"
#include "tyndall/scene/baker.h"
#include "tyndall/scene/limits.h"
#include "tyndall/scene/scene.h"
#include "tyndall/suite/bless.h"
#include "tyndall/truth/integrator.h"
#include "tyndall/vulkan/frame_renderer.h"

namespace {

using namespace tyndall;

const char* kUsage = R"(usage: tyndall-render [options]
  --scene PATH        scene file (default conformance/scenes/default.scene)
  --out DIR           output folder (default out/default)
  --quality Q         low | medium | high | ultra | all, or a comma list (default ultra); with
                      several, each goes to OUT/<quality>/ and a table compares them side by
                      side: stage times, their ratio to the first, error against the truth
  --size WxH          override the scene camera's image size (e.g. 1920x1080)
  --repeat N          render N frames and print the median stage timings (default 1)
  --downsample M      accumulation resolution: full | half | quarter (default: the preset's)
  --msaa N            accumulation samples, e.g. 1 or 4 (default: the preset's)
  --fill-budget B     VolumeDesc::fillBudget, millions of fragments (> 0; no preset sets one),
                      with --fill-fallback half | quarter (default quarter), ContextDesc::fillFallback
  --fill-fallback M   the fill fallback's resolution with --fill-budget
  --solver-budget B   VolumeDesc::solverErrorBudget, > 0 (default: the preset's): the error a
                      local light's solver may make, relative to its whole-ray in-scattering
  --upsample U        point | bilinear | bilateral (default: the preset's)
  --exposure E        preview exposure (default: automatic, shared by all previews)
  --no-truth          skip the ground-truth integrator
  --validation        enable the Vulkan validation layer and fail on any message
Writes composite.exr/.png (scene · T + L), inscatter.exr/.png, transmittance.exr, scene.png (unlit),
and with the ground truth truth_composite.exr/.png, truth_inscatter.exr, truth_error.exr.
The ground truth always holds every light. A light the GPU path refuses (a light type or shadow
layout it does not support yet) is reported and left out of the GPU frame, which is then compared
with the truth of the lights it rendered.
Exit status: 0 every light rendered; 1 an error; 2 a usage error; 3 the GPU path refused some
lights (everything else written).
)";

struct Options {
    std::string scene = "conformance/scenes/default.scene";
    std::string out = "out/default";
    std::vector<Quality> qualities = {Quality::Ultra};
    uint32_t width = 0, height = 0;
    uint32_t repeat = 1;
    int downsample = -1;  // DownsampleMode, -1: the preset's
    uint32_t msaa = 0;    // 0: the preset's
    float fillBudget = 0.0f;                  // 0: the preset's (none)
    int fillFallback = int(DownsampleMode::Quarter);
    double solverBudget = 0.0; // 0: the preset's
    int upsample = -1;    // UpsampleQuality, -1: the preset's
    float exposure = 0.0f;
    bool truth = true;
    bool validation = false;
};

int usageError(const std::string& text) {
    std::fprintf(stderr, "tyndall-render: %s\n%s", text.c_str(), kUsage);
    return 2;
}

bool parseQuality(const std::string& s, Quality* q) {
    const std::pair<const char*, Quality> names[] = {
        {"low", Quality::Low}, {"medium", Quality::Medium}, {"high", Quality::High}, {"ultra", Quality::Ultra}};
    for (const auto& [name, value] : names)
        if (s == name) return *q = value, true;
    return false;
}

bool parseQualities(const std::string& s, std::vector<Quality>* out) {
    out->clear();
    if (s == "all") {
        *out = {Quality::Low, Quality::Medium, Quality::High, Quality::Ultra};
        return true;
    }
    size_t start = 0;
    while (start <= s.size()) {
        const size_t end = std::min(s.find(',', start), s.size());
        Quality q;
        if (!parseQuality(s.substr(start, end - start), &q)) return false;
        out->push_back(q);
        start = end + 1;
    }
    return !out->empty();
}

std::string lowercase(const char* text) {
    std::string out(text);
    for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// Returns 0 to go on, else the exit code.
int parseArgs(int argc, char** argv, Options* o) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&](std::string* v) {
            if (i + 1 >= argc) return false;
            *v = argv[++i];
            return true;
        };
        std::string v;
        if (arg == "--help" || arg == "-h") {
            std::fputs(kUsage, stdout);
            return -1;
        } else if (arg == "--scene") {
            if (!value(&o->scene)) return usageError("--scene needs a path");
        } else if (arg == "--out") {
            if (!value(&o->out)) return usageError("--out needs a folder");
        } else if (arg == "--quality") {
            if (!value(&v) || !parseQualities(v, &o->qualities))
                return usageError("--quality takes low, medium, high, ultra, all or a comma list");
        } else if (arg == "--size") {
            unsigned w = 0, h = 0;
            if (!value(&v) || std::sscanf(v.c_str(), "%ux%u", &w, &h) != 2 || w == 0 || h == 0 ||
                w > 16384 || h > 16384)
                return usageError("--size takes WxH, each in [1, 16384], e.g. 1920x1080");
            o->width = w, o->height = h;
        } else if (arg == "--repeat") {
            if (!value(&v) || (o->repeat = uint32_t(std::strtoul(v.c_str(), nullptr, 10))) == 0 ||
                o->repeat > 1000)
                return usageError("--repeat takes a count in [1, 1000]");
        } else if (arg == "--downsample") {
            const char* names[] = {"full", "half", "quarter"};
            o->downsample = -1;
            if (value(&v))
                for (int k = 0; k < 3; ++k)
                    if (v == names[k]) o->downsample = k;
            if (o->downsample < 0) return usageError("--downsample takes full, half or quarter");
        } else if (arg == "--solver-budget") {
            if (!value(&v) || !(std::isfinite(o->solverBudget = std::strtod(v.c_str(), nullptr)) &&
                                o->solverBudget > 0.0 && o->solverBudget <= 1e30))
                return usageError("--solver-budget takes a positive number, e.g. 0.01");
        } else if (arg == "--fill-budget") {
            if (!value(&v) || !((o->fillBudget = std::strtof(v.c_str(), nullptr)) > 0.0f) ||
                !(o->fillBudget <= 1e6f))
                return usageError("--fill-budget takes millions of fragments in (0, 1e6]");
        } else if (arg == "--fill-fallback") {
            if (!value(&v) || (v != "half" && v != "quarter"))
                return usageError("--fill-fallback takes half or quarter");
            o->fillFallback = int(v == "half" ? DownsampleMode::Half : DownsampleMode::Quarter);
        } else if (arg == "--msaa") {
            if (!value(&v) || (o->msaa = uint32_t(std::strtoul(v.c_str(), nullptr, 10))) == 0)
                return usageError("--msaa takes a sample count (1, 2, 4 or 8)");
        } else if (arg == "--upsample") {
            const char* names[] = {"point", "bilinear", "bilateral"};
            o->upsample = -1;
            if (value(&v))
                for (int k = 0; k < 3; ++k)
                    if (v == names[k]) o->upsample = k;
            if (o->upsample < 0) return usageError("--upsample takes point, bilinear or bilateral");
        } else if (arg == "--exposure") {
            if (!value(&v) || !(std::strtof(v.c_str(), nullptr) > 0.0f))
                return usageError("--exposure takes a number > 0");
            o->exposure = std::strtof(v.c_str(), nullptr);
        } else if (arg == "--no-truth") {
            o->truth = false;
        } else if (arg == "--validation") {
            o->validation = true;
        } else {
            return usageError("unknown option '" + arg + "'");
        }
    }
    return 0;
}

int fail(const std::string& text) {
    std::fprintf(stderr, "tyndall-render: %s\n", text.c_str());
    return 1;
}

const char* lightName(const scene::SceneLight& light) {
    switch (light.light.type) {
    case LightType::Directional:
        return "directional";
    case LightType::Spot:
        return "spot";
    case LightType::Omni:
        return "omni";
    }
    return "?";
}

const char* layoutName(const ShadowMapDesc& desc) {
    if (desc.elementCount == 0) return "no shadow map";
    switch (desc.layout) {
    case ShadowMapLayout::Single:
        return "single shadow map";
    case ShadowMapLayout::CascadedAtlas:
        return "cascaded atlas";
    case ShadowMapLayout::CascadedArray:
        return "cascaded array";
    case ShadowMapLayout::DualParaboloid:
        return "dual paraboloid";
    case ShadowMapLayout::Cube:
        return "cube map";
    }
    return "?";
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}


// One quality's frame: the median stage times over the repeats and the last frame's images.
struct Measured {
    Quality quality = Quality::Ultra;
    vk::headless::FrameOutputs frame;
    FrameTimings median;
    double cpuMs = 0.0;
    size_t timedFrames = 0;
    image::Metrics error; // against the truth, when integrated
    std::string solvers;  // the last frame's LightReports, summed up: which solver took how many
};

// "3 analytic, 10 point table, 1 culled": the core's per-light choice (getLightReports).
std::string solverSummary(Context* context) {
    const LightReport* reports = nullptr;
    uint32_t count = 0;
    if (getLightReports(context, &reports, &count) != Status::Ok) return "no reports";
    const char* const names[] = {"analytic", "point table", "numerical", "falloff table"};
    uint32_t bySolver[4] = {}, culled = 0;
    for (uint32_t i = 0; i < count; ++i) {
        if (reports[i].culled) ++culled;
        else if (uint32_t(reports[i].solver) < 4) ++bySolver[uint32_t(reports[i].solver)];
    }
    std::string text;
    for (uint32_t s = 0; s < 4; ++s)
        if (bySolver[s]) text += (text.empty() ? "" : ", ") + std::to_string(bySolver[s]) + " " + names[s];
    if (culled) text += (text.empty() ? "" : ", ") + std::to_string(culled) + " out of view";
    return text;
}

bool renderQuality(vk::headless::Device& device, vk::headless::FrameInputs in, Quality quality,
                   uint32_t w, uint32_t h, const Options& o, Measured* out, std::string* error) {
    const uint32_t repeat = o.repeat;
    in.volume = presetVolume(quality);
    if (o.solverBudget > 0.0) in.volume.solverErrorBudget = float(o.solverBudget);
    if (o.fillBudget > 0.0f) in.volume.fillBudget = o.fillBudget;
    in.postprocess = presetPostprocess(quality);
    if (o.upsample >= 0) in.postprocess.upsampleQuality = UpsampleQuality(o.upsample);
    ContextDesc desc = presetContext(quality, w, h);
    if (o.downsample >= 0) desc.downsample = DownsampleMode(o.downsample);
    if (o.msaa) desc.msaaSamples = o.msaa;
    // The fill fallback is single-sampled: with --msaa > 1 the preset's bound is dropped (an
    // explicit --fill-budget keeps it, and createContext then says why it cannot be).
    if (desc.msaaSamples > 1 && !(o.fillBudget > 0.0f)) {
        desc.fillFallback = DownsampleMode::Full;
        in.volume.fillBudget = 0.0f;
    }
    if (o.fillBudget > 0.0f) desc.fillFallback = DownsampleMode(o.fillFallback);
    vk::headless::FrameRenderer renderer;
    if (!renderer.create(device, desc, error)) return false;
    std::vector<double> begin, volume, composite, total, cpu;
    for (uint32_t k = 0; k < repeat; ++k) {
        if (!renderer.renderSeparated(in, &out->frame, error)) return false;
        if (!out->frame.timings.valid) continue;
        begin.push_back(out->frame.timings.beginMs);
        volume.push_back(out->frame.timings.renderVolumeMs);
        composite.push_back(out->frame.timings.filterCompositeMs);
        total.push_back(out->frame.timings.totalMs);
        cpu.push_back(out->frame.cpuMs);
    }
    out->quality = quality;
    out->solvers = solverSummary(renderer.context());
    out->timedFrames = total.size();
    out->median.valid = !total.empty();
    out->median.beginMs = median(begin);
    out->median.renderVolumeMs = median(volume);
    out->median.filterCompositeMs = median(composite);
    out->median.totalMs = median(total);
    out->cpuMs = median(cpu);
    return true;
}

bool writeFrame(const std::string& dir, const vk::headless::FrameOutputs& frame,
                const image::Image& colour, float exposure, std::string* error) {
    return image::writeExr(dir + "composite.exr", frame.composite, image::ExrPixel::Half, error) &&
           image::writePngPreview(dir + "composite.png", frame.composite, exposure, error) &&
           image::writeExr(dir + "inscatter.exr", frame.inScatter, image::ExrPixel::Float, error) &&
           image::writePngPreview(dir + "inscatter.png", frame.inScatter,
                                  image::autoExposure(frame.inScatter), error) &&
           image::writeExr(dir + "transmittance.exr", frame.transmittance, image::ExrPixel::Half,
                           error) &&
           image::writePngPreview(dir + "scene.png", colour, exposure, error);
}

bool makeFolder(const std::string& dir, std::string* error) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec && error) *error = "cannot create '" + dir + "': " + ec.message();
    return !ec;
}

} // namespace

int main(int argc, char** argv) {
    Options o;
    if (int code = parseArgs(argc, argv, &o); code != 0) return code < 0 ? 0 : code;

    scene::Scene scene;
    std::string error;
    if (!scene::loadScene(o.scene, &scene, &error)) return fail(error);
    if (o.width) scene.camera.width = o.width, scene.camera.height = o.height;
    // The size override is held to the scene's own limits (docs/scene-format.md, Limits).
    if (!scene::checkSceneLimits(scene, &error)) return fail(o.scene + ": --size: " + error);
    const uint32_t w = scene.camera.width, h = scene.camera.height;
    std::printf("scene '%s' (%s), %u×%u, %zu light(s)\n", scene.name.c_str(), o.scene.c_str(), w,
                h, scene.lights.size());

    const scene::BakedScene baked = scene::bake(scene);

    vk::headless::Device device;
    vk::headless::DeviceOptions deviceOptions;
    deviceOptions.validation = o.validation;
    if (!device.create(deviceOptions, &error)) return fail("Vulkan: " + error);
    std::printf("device: %s\n", device.properties.deviceName);

    vk::headless::FrameInputs in;
    in.viewer = baked.viewer;
    in.medium = scene.medium;
    in.depth = &baked.depth;
    in.colour = &baked.colour;
    std::vector<vk::headless::FrameLight> allLights;
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        vk::headless::FrameLight light;
        light.light = scene.lights[i].light;
        if (baked.lights[i].shadowDesc.elementCount > 0) {
            light.shadowMap = &baked.lights[i].shadowMap;
            light.shadowDesc = baked.lights[i].shadowDesc;
        }
        allLights.push_back(light);
    }
    in.lights = allLights;

    // Every quality is rendered in this one run, on the same device, so their times compare as
    // ratios (absolute times of a CPU rasterizer are noisy).
    std::vector<Measured> runs(o.qualities.size());
    // Lights the GPU path renders (indices into scene.lights). When the frame with every light
    // fails, each light is tried alone: those refused are reported and left out.
    std::vector<size_t> rendered(scene.lights.size());
    for (size_t i = 0; i < rendered.size(); ++i)
        rendered[i] = i;
    if (!renderQuality(device, in, o.qualities[0], w, h, o, &runs[0], &error)) {
        const std::string frameError = error;
        Options once = o;
        once.repeat = 1;
        rendered.clear();
        for (size_t i = 0; i < allLights.size(); ++i) {
            vk::headless::FrameInputs alone = in;
            alone.lights = {allLights[i]};
            Measured probe;
            std::string why;
            if (renderQuality(device, alone, o.qualities[0], w, h, once, &probe, &why)) {
                rendered.push_back(i);
                continue;
            }
            std::printf("light %zu (%s, %s): the GPU path refused it: %s; it is in the ground "
                        "truth only\n",
                        i, lightName(scene.lights[i]), layoutName(baked.lights[i].shadowDesc),
                        why.c_str());
        }
        if (rendered.size() == allLights.size())
            return fail(frameError); // no light is to blame: the frame itself failed
        in.lights.clear();
        for (size_t i : rendered)
            in.lights.push_back(allLights[i]);
        if (!renderQuality(device, in, o.qualities[0], w, h, o, &runs[0], &error))
            return fail(error);
    }
    const size_t refused = scene.lights.size() - rendered.size();
    for (size_t i = 0; i < runs.size(); ++i) {
        if (i > 0 && !renderQuality(device, in, o.qualities[i], w, h, o, &runs[i], &error))
            return fail(error);
        const Measured& m = runs[i];
        if (m.median.valid)
            std::printf("%s: GPU stages (median of %zu frames): begin %.3f ms, render volume "
                        "%.3f ms, filter & composite %.3f ms, total %.3f ms (host %.1f ms)\n",
                        toString(m.quality), m.timedFrames, m.median.beginMs,
                        m.median.renderVolumeMs, m.median.filterCompositeMs, m.median.totalMs,
                        m.cpuMs);
        std::printf("%s: lights by solver: %s\n", toString(m.quality), m.solvers.c_str());
    }
    if (refused > 0)
        std::printf("the GPU frame holds %zu of %zu light(s)\n", rendered.size(),
                    scene.lights.size());
    const int status = refused > 0 ? 3 : 0;
    if (o.validation && device.validationMessages > 0)
        return fail("the validation layer reported " + std::to_string(device.validationMessages) +
                    " message(s)");

    // The ground truth first, so that the previews share an exposure that shows every light.
    std::vector<image::Image> shadowMaps;
    std::vector<ShadowMapDesc> shadowDescs;
    for (const scene::BakedLight& light : baked.lights) {
        shadowMaps.push_back(light.shadowMap);
        shadowDescs.push_back(light.shadowDesc);
    }
    truth::Result truth;
    if (o.truth && !suite::integrateTruth(scene, baked.viewer, baked.depth, shadowMaps,
                                          shadowDescs, truth::Options{}, &truth, &error))
        return fail(error);
    image::Image truthComposite;
    if (o.truth) truthComposite = suite::composite(baked.colour, truth.transmittance, truth.inScatter);
    const float exposure = o.exposure > 0.0f ? o.exposure
                           : refused > 0 && o.truth ? image::autoExposure(truthComposite)
                                                    : image::autoExposure(runs.front().frame.composite);
    auto folder = [&](const Measured& m) {
        return runs.size() == 1 ? o.out + "/" : o.out + "/" + lowercase(toString(m.quality)) + "/";
    };
    for (const Measured& m : runs) {
        if (!makeFolder(folder(m), &error) || !writeFrame(folder(m), m.frame, baked.colour, exposure, &error))
            return fail(error);
        std::printf("wrote %scomposite.exr, composite.png (exposure %.4g), inscatter.exr/.png, "
                    "transmittance.exr, scene.png\n",
                    folder(m).c_str(), double(exposure));
    }

    if (!o.truth) return status;
    std::printf("ground truth: %.2f s, max relative error bound %.2g\n", truth.seconds,
                truth.maxRelativeErrorBound);
    const std::string dir = o.out + "/";
    if (!makeFolder(dir, &error) ||
        !image::writeExr(dir + "truth_composite.exr", truthComposite, image::ExrPixel::Half, &error) ||
        !image::writePngPreview(dir + "truth_composite.png", truthComposite, exposure, &error) ||
        !image::writeExr(dir + "truth_inscatter.exr", truth.inScatter, image::ExrPixel::Float, &error))
        return fail(error);
    // The GPU frame is compared with the truth of the lights it rendered.
    truth::Result renderedTruth;
    const truth::Result* compared = &truth;
    if (refused > 0) {
        scene::Scene subset = scene;
        subset.lights.clear();
        std::vector<image::Image> subsetMaps;
        std::vector<ShadowMapDesc> subsetDescs;
        for (size_t i : rendered) {
            subset.lights.push_back(scene.lights[i]);
            subsetMaps.push_back(shadowMaps[i]);
            subsetDescs.push_back(shadowDescs[i]);
        }
        if (!suite::integrateTruth(subset, baked.viewer, baked.depth, subsetMaps, subsetDescs,
                                   truth::Options{}, &renderedTruth, &error))
            return fail(error);
        compared = &renderedTruth;
    }
    for (Measured& m : runs) {
        if (!image::computeMetrics(m.frame.inScatter, compared->inScatter, 1e-4, &m.error, &error))
            return fail(error);
        image::Image relError(w, h, 3);
        for (size_t i = 0; i < relError.data.size(); ++i)
            relError.data[i] = std::abs(m.frame.inScatter.data[i] - compared->inScatter.data[i]) /
                               (std::abs(compared->inScatter.data[i]) + 1e-4f);
        if (!image::writeExr(folder(m) + "truth_error.exr", relError, image::ExrPixel::Half, &error))
            return fail(error);
        std::printf("%s: in-scatter vs ground truth%s: SMAPE %.4f %%, p99 relative error %.3f %%, "
                    "relMSE %.3g, max error %.4g, NaN/Inf %llu\n",
                    toString(m.quality), refused > 0 ? " (of the rendered lights)" : "",
                    100.0 * m.error.smape, 100.0 * m.error.relErrorP99,
                    m.error.relMse, m.error.maxAbsError,
                    static_cast<unsigned long long>(m.error.nonFiniteCount));
    }
    std::printf("wrote %struth_composite.exr/.png, truth_inscatter.exr and per quality "
                "truth_error.exr (|L - L_truth| / (L_truth + 1e-4))\n",
                dir.c_str());

    if (runs.size() > 1) {
        std::printf("\n%-8s %12s %12s %12s %10s %10s %10s\n", "quality", "volume ms", "total ms",
                    "total ratio", "SMAPE %", "p99 %", "NaN/Inf");
        for (const Measured& m : runs)
            std::printf("%-8s %12.3f %12.3f %12.3f %10.4f %10.3f %10llu\n", toString(m.quality),
                        m.median.renderVolumeMs, m.median.totalMs,
                        m.median.totalMs / std::max(runs.front().median.totalMs, 1e-9),
                        100.0 * m.error.smape, 100.0 * m.error.relErrorP99,
                        static_cast<unsigned long long>(m.error.nonFiniteCount));
    }
    if (refused > 0)
        std::printf("exit status 3: the GPU path refused %zu light(s); the ground truth holds "
                    "them all\n",
                    refused);
    return status;
}
