#include "tyndall/suite/case_data.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "suite_support.h"
#include "tyndall/suite/case_checks.h"

namespace tyndall::suite {
namespace {

namespace fs = std::filesystem;

bool readImage(const std::string& path, uint32_t width, uint32_t height, uint32_t channels,
               image::Image* out, std::string* error) {
    std::error_code ec;
    if (!fs::exists(path, ec))
        return fail(error, path + ": missing (bless the case: tyndall-conformance bless --case "
                                  "NAME)");
    // The size the scene implies is checked against the file's header before anything is
    // allocated for its pixels (the scene's own size is within scene::limits).
    return image::readExr(path, out, image::expectedExr(width, height, channels), error);
}

} // namespace

std::string shadowFileName(size_t lightIndex) {
    return "shadow" + std::to_string(lightIndex) + ".exr";
}

bool readTextFile(const std::string& path, std::string* text, std::string* error) {
    std::ifstream file(path, std::ios::binary);
    if (!file) return fail(error, path + ": cannot open");
    std::ostringstream stream;
    stream << file.rdbuf();
    *text = stream.str();
    return true;
}

bool writeTextFile(const std::string& path, const std::string& text, std::string* error) {
    const std::string temporary = path + ".tmp";
    {
        std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
        if (!file) return fail(error, path + ": cannot write");
        file << text;
        if (!file.flush()) return fail(error, path + ": cannot write");
    }
    std::error_code ec;
    fs::rename(temporary, path, ec);
    if (ec) return fail(error, path + ": cannot replace: " + ec.message());
    return true;
}

bool listCases(const std::string& casesDir, std::vector<std::string>* names, std::string* error) {
    std::error_code ec;
    if (!fs::is_directory(casesDir, ec))
        return fail(error, casesDir + ": no cases folder here (run from the repository root or "
                                      "pass --cases DIR)");
    names->clear();
    for (const fs::directory_entry& entry : fs::directory_iterator(casesDir, ec))
        if (entry.is_directory() && fs::exists(entry.path() / kSceneFile))
            names->push_back(entry.path().filename().string());
    if (ec) return fail(error, casesDir + ": " + ec.message());
    std::sort(names->begin(), names->end());
    return true;
}

bool loadCase(const std::string& casesDir, const std::string& name, CaseData* data,
              std::string* error) {
    CaseData c;
    c.name = name;
    c.dir = (fs::path(casesDir) / name).string();
    const std::string scenePath = (fs::path(c.dir) / kSceneFile).string();
    std::error_code ec;
    if (!fs::exists(scenePath, ec))
        return fail(error, scenePath + ": no such case (tyndall-conformance list shows them)");
    if (!readTextFile(scenePath, &c.sceneText, error)) return false;
    if (!scene::parseScene(c.sceneText, scenePath, &c.scene, error)) return false;
    const std::string manifestPath = (fs::path(c.dir) / kManifestFile).string();
    if (!loadManifest(manifestPath, &c.manifest, error)) return false;
    const Provenance& p = c.manifest.provenance;
    if (!p.present)
        return fail(error, manifestPath + ": no 'provenance': the references were never blessed");
    if (p.sceneHash != fnv1a64(c.sceneText))
        return fail(error, manifestPath + ": provenance: field 'scene_fnv1a' does not match " +
                               scenePath +
                               ": the scene changed since the references were "
                               "blessed (bless it again and review the change)");
    if (c.manifest.eps <= 0.0) return fail(error, manifestPath + ": missing 'metric eps'");

    const uint32_t w = c.scene.camera.width, h = c.scene.camera.height;
    const fs::path inputs = fs::path(c.dir) / kInputsDir, refs = fs::path(c.dir) / kReferenceDir;
    if (!readImage((inputs / kDepthFile).string(), w, h, 1, &c.depth, error) ||
        !readImage((inputs / kColourFile).string(), w, h, 3, &c.colour, error) ||
        !readImage((refs / kInScatterFile).string(), w, h, 3, &c.inScatter, error) ||
        !readImage((refs / kTransmittanceFile).string(), w, h, 3, &c.transmittance, error) ||
        !readImage((refs / kCompositeFile).string(), w, h, 3, &c.composite, error))
        return false;
    c.shadowMaps.resize(c.scene.lights.size());
    for (size_t i = 0; i < c.scene.lights.size(); ++i) {
        c.shadowDescs.push_back(scene::shadowMapDesc(c.scene.lights[i], c.scene.camera));
        const ShadowMapDesc& desc = c.shadowDescs.back();
        if (desc.elementCount == 0) continue;
        // Layered maps (array, cube) are stored with their layers top to bottom.
        uint32_t layers = 1;
        if (desc.layout != ShadowMapLayout::Single && desc.layout != ShadowMapLayout::CascadedAtlas)
            for (uint32_t e = 0; e < desc.elementCount; ++e)
                layers = std::max(layers, desc.elements[e].arrayLayer + 1);
        if (!readImage((inputs / shadowFileName(i)).string(), desc.width, desc.height * layers, 1,
                       &c.shadowMaps[i], error))
            return false;
    }
    if (!checkCaseData(c, error)) return false;
    *data = std::move(c);
    return true;
}

} // namespace tyndall::suite
