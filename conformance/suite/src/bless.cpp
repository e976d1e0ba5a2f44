#include "tyndall/suite/bless.h"

#include <cmath>
#include <filesystem>
#include <system_error>

#include "suite_support.h"
#include "tyndall/image/temporal_stability.h"
#include "tyndall/suite/derive.h"
#include "tyndall/scene/baker.h"
#include "tyndall/suite/case_data.h"

namespace tyndall::suite {
namespace {

namespace fs = std::filesystem;

// Writes an image and reads it back, so what is used afterwards is exactly what is stored.
bool store(const std::string& path, const image::Image& image, image::ExrPixel pixel,
           image::Image* stored, std::string* error) {
    if (!image::writeExr(path, image, pixel, error)) return false;
    return image::readExr(path, stored,
                          image::expectedExr(image.width, image.height, image.channels), error);
}

// A reference must be finite as stored: half holds at most 65504, so a larger value (the
// in-scatter of a ray passing very close to a local light, say) becomes +Inf, and a metric
// against it, the radiance floor and the manifest's eps with it, would mean nothing.
bool checkFinite(const std::string& path, const image::Image& stored, std::string* error) {
    for (uint32_t y = 0; y < stored.height; ++y)
        for (uint32_t x = 0; x < stored.width; ++x)
            for (uint32_t c = 0; c < stored.channels; ++c)
                if (!std::isfinite(stored.at(x, y, c)))
                    return fail(error, path + ": pixel (" + std::to_string(x) + ", " +
                                           std::to_string(y) + ") is not finite as stored (half "
                                           "holds at most 65504): move the scene off whatever "
                                           "makes it that bright there, e.g. a view ray grazing "
                                           "a local light");
    return true;
}

} // namespace

double radianceFloor(const image::Image& referenceInScatter) {
    double sum = 0.0;
    for (float v : referenceInScatter.data)
        sum += double(v);
    const double mean =
        referenceInScatter.data.empty() ? 0.0 : sum / double(referenceInScatter.data.size());
    return mean > 0.0 ? 1e-3 * mean : 1e-9;
}

Manifest defaultManifest(const std::string& sceneText) {
    Manifest m;
    // The leading comment block of the scene file, joined into one line.
    size_t start = 0;
    while (start < sceneText.size()) {
        size_t end = sceneText.find('\n', start);
        if (end == std::string::npos) end = sceneText.size();
        std::string line = sceneText.substr(start, end - start);
        start = end + 1;
        if (line.empty() || line[0] != '#') break;
        line.erase(0, line.find_first_not_of("# \t"));
        if (line.empty()) continue;
        if (!m.note.empty()) m.note += m.note.back() == '-' ? "" : " ";
        m.note += line;
    }
    if (m.note.empty()) m.note = "(what this case stresses)";
    for (Quality q : {Quality::Low, Quality::Medium, Quality::High, Quality::Ultra}) {
        PresetTolerances t;
        t.preset = q;
        t.transmittanceMaxAbs = 1e-3;
        // Ultra by the exactness argument of docs/conformance.md; the coarse presets check only
        // NaN/Inf and T until `tyndall-conformance derive-tolerances` writes theirs.
        if (q == Quality::Ultra) {
            t.bounds.smape = 0.01;
            t.bounds.p99RelativeError = 0.05;
            t.bounds.p50RelativeError = kMedianBound;
            t.bounds.temporalMeanChange = roundUp2(kMeanFlickerSteps * image::kDisplayStep);
        }
        m.tolerances.push_back(t);
    }
    return m;
}

bool integrateTruth(const scene::Scene& scene, const ViewerDesc& viewer, const image::Image& depth,
                    const std::vector<image::Image>& shadowMaps,
                    const std::vector<ShadowMapDesc>& shadowDescs, const truth::Options& options,
                    truth::Result* result, std::string* error) {
    std::vector<truth::LightInput> lights(scene.lights.size());
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        truth::LightInput& light = lights[i];
        light.light = scene.lights[i].light;
        if (shadowDescs[i].elementCount > 0) {
            light.visibility = truth::Visibility::ShadowMap;
            light.shadowMap = &shadowMaps[i];
            light.shadowDesc = shadowDescs[i];
        }
        // Every preset renders with VolumeDesc::depthBias 0 (presetVolume), as the truth does.
        light.depthBias = 0.0f;
    }
    truth::Inputs inputs;
    inputs.viewer = viewer;
    inputs.depth = &depth;
    inputs.medium = scene.medium;
    inputs.lights = lights.data();
    inputs.lightCount = uint32_t(lights.size());
    return truth::integrate(inputs, options, result, error);
}

image::Image composite(const image::Image& colour, const image::Image& transmittance,
                       const image::Image& inScatter) {
    image::Image out(inScatter.width, inScatter.height, 3);
    for (size_t i = 0; i < out.data.size(); ++i)
        out.data[i] = colour.data[i] * transmittance.data[i] + inScatter.data[i];
    return out;
}

bool blessCase(const std::string& casesDir, const std::string& name, const BlessOptions& options,
               Manifest* blessed, std::string* error) {
    const fs::path dir = fs::path(casesDir) / name;
    const std::string scenePath = (dir / kSceneFile).string();
    const std::string manifestPath = (dir / kManifestFile).string();
    std::string sceneText, manifestText;
    scene::Scene scene;
    if (!readTextFile(scenePath, &sceneText, error) ||
        !scene::parseScene(sceneText, scenePath, &scene, error))
        return false;
    Manifest manifest;
    std::error_code ec;
    const bool hadManifest = fs::exists(manifestPath, ec);
    if (hadManifest) {
        if (!readTextFile(manifestPath, &manifestText, error) ||
            !parseManifest(manifestText, manifestPath, &manifest, error))
            return false;
    } else {
        manifest = defaultManifest(sceneText);
    }

    const fs::path inputs = dir / kInputsDir, refs = dir / kReferenceDir;
    fs::create_directories(inputs, ec);
    if (ec) return fail(error, inputs.string() + ": " + ec.message());
    fs::create_directories(refs, ec);
    if (ec) return fail(error, refs.string() + ": " + ec.message());
    // Stale inputs of lights that no longer exist or cast no shadow must not linger.
    for (const fs::directory_entry& entry : fs::directory_iterator(inputs, ec))
        if (entry.path().filename().string().rfind("shadow", 0) == 0) fs::remove(entry.path(), ec);

    const scene::BakedScene baked = scene::bake(scene, options.threads);
    image::Image depth, colour;
    if (!store((inputs / kDepthFile).string(), baked.depth, image::ExrPixel::Float, &depth,
               error) ||
        !store((inputs / kColourFile).string(), baked.colour, image::ExrPixel::Half, &colour,
               error))
        return false;
    std::vector<image::Image> shadowMaps(scene.lights.size());
    std::vector<ShadowMapDesc> shadowDescs(scene.lights.size());
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        shadowDescs[i] = baked.lights[i].shadowDesc;
        if (shadowDescs[i].elementCount == 0) continue;
        if (!store((inputs / shadowFileName(i)).string(), baked.lights[i].shadowMap,
                   image::ExrPixel::Float, &shadowMaps[i], error))
            return false;
    }

    truth::Options truthOptions;
    truthOptions.relativeTolerance = options.relativeTolerance;
    truthOptions.threads = options.threads;
    truth::Result truthResult;
    if (!integrateTruth(scene, baked.viewer, depth, shadowMaps, shadowDescs, truthOptions,
                        &truthResult, error))
        return fail(error, scenePath + ": ground truth: " + *error);

    image::Image inScatter, transmittance, stored;
    if (!store((refs / kInScatterFile).string(), truthResult.inScatter, options.referencePixel,
               &inScatter, error) ||
        !store((refs / kTransmittanceFile).string(), truthResult.transmittance,
               options.referencePixel, &transmittance, error) ||
        !store((refs / kCompositeFile).string(),
               composite(colour, truthResult.transmittance, truthResult.inScatter),
               image::ExrPixel::Half, &stored, error))
        return false;
    if (!checkFinite((refs / kInScatterFile).string(), inScatter, error) ||
        !checkFinite((refs / kTransmittanceFile).string(), transmittance, error) ||
        !checkFinite((refs / kCompositeFile).string(), stored, error))
        return false;

    manifest.eps = radianceFloor(inScatter);
    Provenance& p = manifest.provenance;
    p.present = true;
    p.integratorVersion = truth::kIntegratorVersion;
    p.relativeTolerance = options.relativeTolerance;
    p.maxRelativeErrorBound = truthResult.maxRelativeErrorBound;
    p.seconds = truthResult.seconds;
    p.sceneHash = fnv1a64(sceneText);
    p.blessedAt = options.blessedAt.empty() ? utcNow() : options.blessedAt;
    p.referencePixel = options.referencePixel == image::ExrPixel::Half ? "half" : "float";

    const std::string text =
        hadManifest ? replaceBlessedLines(manifestText, manifest) : formatManifest(manifest);
    if (!writeTextFile(manifestPath, text, error)) return false;
    *blessed = manifest;
    return true;
}

} // namespace tyndall::suite
