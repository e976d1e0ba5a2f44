// The whole-scene checks (scene_checks.h): resource limits first (they need no descriptor), then
// the SDK's validation of the viewer, each light and each shadow map, with the SDK's message.
#include "scene_checks.h"

#include <algorithm>
#include <string>
#include <vector>

#include "tyndall/scene/limits.h"
#include "tyndall/validation.h"

namespace tyndall::scene {
namespace {

std::string figures(uint64_t value) {
    return std::to_string(value);
}

size_t lineOf(const std::vector<size_t>& lines, size_t i) {
    return i < lines.size() ? lines[i] : 0;
}

} // namespace

void collectFirstError(Severity severity, const char* text, void* userData) {
    std::string* first = static_cast<std::string*>(userData);
    if (severity == Severity::Error && first->empty()) *first = text;
}

std::string lineMessage(const std::string& source, size_t line, const char* keyword,
                        const std::string& what) {
    if (line == 0) return source.empty() ? what : source + ": " + what;
    return source + ":" + std::to_string(line) + ": " + keyword + ": " + what;
}

uint64_t shadowTexels(const SceneLight& light) {
    const ShadowSetup& s = light.shadow;
    if (!s.enabled) return 0;
    const uint64_t element = uint64_t(s.resolution) * s.resolution;
    if (light.light.type == LightType::Omni)
        return element * (s.layout == ShadowMapLayout::DualParaboloid ? 2 : 6);
    if (s.layout == ShadowMapLayout::CascadedAtlas || s.layout == ShadowMapLayout::CascadedArray)
        return element * s.cascades;
    return element;
}

uint64_t sceneBytes(const Scene& scene) {
    uint64_t bytes = kBytesPerPixel * uint64_t(scene.camera.width) * scene.camera.height;
    for (const SceneLight& light : scene.lights)
        bytes += kBytesPerShadowTexel * shadowTexels(light);
    return bytes;
}

bool checkLimits(const Scene& scene, const StatementLines* lines, const std::string& source,
                 std::string* error) {
    auto failAt = [&](size_t line, const char* keyword, const std::string& what) {
        if (error) *error = lineMessage(source, line, keyword, what);
        return false;
    };
    const Camera& c = scene.camera;
    const size_t cameraLine = lines ? lines->camera : 0;
    if (c.width < 1 || c.width > kMaxImageSide || c.height < 1 || c.height > kMaxImageSide)
        return failAt(cameraLine, "camera",
                      "field 'size' must lie in [1, " + figures(kMaxImageSide) +
                          "] per side, got " + figures(c.width) + " x " + figures(c.height));
    const uint64_t pixels = uint64_t(c.width) * c.height;
    if (pixels > kMaxImagePixels)
        return failAt(cameraLine, "camera",
                      "field 'size' makes " + figures(pixels) + " pixels, more than the " +
                          figures(kMaxImagePixels) + " a scene may have");
    if (scene.lights.size() > kMaxLights)
        return failAt(lines ? lineOf(lines->light, kMaxLights) : 0, "light",
                      "more than " + figures(kMaxLights) + " lights");
    const size_t primitives =
        scene.planes.size() + scene.boxes.size() + scene.spheres.size() + scene.quads.size();
    if (primitives > kMaxPrimitives)
        return failAt(0, "", "more than " + figures(kMaxPrimitives) + " primitives (" +
                                 figures(primitives) + ")");

    // Texels and bytes in file order, so the line that crosses a limit is the one named. The
    // camera's pixels count from its line (or before everything when it has none).
    struct Item {
        size_t line;
        size_t light; // index, or SIZE_MAX for the camera
    };
    std::vector<Item> items{{cameraLine, SIZE_MAX}};
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const size_t shadowLine = lines ? lineOf(lines->shadow, i) : 0;
        items.push_back({shadowLine != 0 ? shadowLine : (lines ? lineOf(lines->light, i) : 0), i});
    }
    std::stable_sort(items.begin(), items.end(),
                     [](const Item& a, const Item& b) { return a.line < b.line; });
    uint64_t texels = 0, bytes = 0;
    for (const Item& item : items) {
        if (item.light == SIZE_MAX) {
            bytes += kBytesPerPixel * pixels;
        } else {
            const SceneLight& light = scene.lights[item.light];
            const uint64_t own = shadowTexels(light);
            texels += own;
            bytes += kBytesPerShadowTexel * own;
            const bool ownLine = lines && lineOf(lines->shadow, item.light) != 0;
            const char* keyword = ownLine ? "shadow" : "light";
            const std::string field = ownLine ? "field 'resolution' " : "its default shadow ";
            if (light.shadow.resolution < 2 || light.shadow.resolution > kMaxShadowResolution)
                return failAt(item.line, keyword,
                              field + "must lie in [2, " + figures(kMaxShadowResolution) +
                                  "], got " + figures(light.shadow.resolution));
            if (texels > kMaxShadowTexels)
                return failAt(item.line, keyword,
                              field + "brings the scene's shadow maps to " + figures(texels) +
                                  " texels, more than " + figures(kMaxShadowTexels));
        }
        if (bytes > kMaxSceneBytes)
            return failAt(item.line, item.light == SIZE_MAX ? "camera"
                                     : (lines && lineOf(lines->shadow, item.light) != 0)
                                         ? "shadow"
                                         : "light",
                          "brings what the case holds in memory to " + figures(bytes) +
                              " bytes, more than " + figures(kMaxSceneBytes) +
                              " (camera pixels at " + figures(kBytesPerPixel) +
                              " bytes, shadow texels at " + figures(kBytesPerShadowTexel) + ")");
    }
    return true;
}

bool checkSceneLimits(const Scene& scene, std::string* error) {
    return checkLimits(scene, nullptr, "", error);
}

namespace {

// A field of a statement (or two that only make sense together: `second`) and how to put it
// back to its default.
template <class T>
struct Field {
    const char* name;
    void (*reset)(T&);
    const char* second = nullptr;
};

const Field<Camera> kCameraFields[] = {
    {"eye", [](Camera& c) { c.eye = Camera{}.eye; }},
    {"target", [](Camera& c) { c.target = Camera{}.target; }},
    {"up", [](Camera& c) { c.up = Camera{}.up; }},
    {"fov", [](Camera& c) { c.fovYDegrees = Camera{}.fovYDegrees; }},
    {"near", [](Camera& c) { c.zNear = Camera{}.zNear; }},
    {"far", [](Camera& c) { c.zFar = Camera{}.zFar; }},
    {"size", [](Camera& c) { c.width = Camera{}.width, c.height = Camera{}.height; }},
    {"depth", [](Camera& c) { c.depth = Camera{}.depth; }},
    {"near",
     [](Camera& c) {
         c.zNear = Camera{}.zNear;
         c.zFar = Camera{}.zFar;
     },
     "far"},
};

const Field<ShadowSetup> kShadowFields[] = {
    {"centre", [](ShadowSetup& s) { s.centre = ShadowSetup{}.centre; }},
    {"half_extent", [](ShadowSetup& s) { s.halfExtent = ShadowSetup{}.halfExtent; }},
    {"depth_range", [](ShadowSetup& s) { s.depthRange = ShadowSetup{}.depthRange; }},
    {"resolution", [](ShadowSetup& s) { s.resolution = ShadowSetup{}.resolution; }},
    {"cascades", [](ShadowSetup& s) { s.cascades = ShadowSetup{}.cascades; }},
    {"split_lambda", [](ShadowSetup& s) { s.splitLambda = ShadowSetup{}.splitLambda; }},
    {"depth", [](ShadowSetup& s) { s.depth = ShadowSetup{}.depth; }},
};

// A light's fields; a field its type does not read resets harmlessly. The planes and the cone come
// before the position and direction: with the light at the origin a degenerate near plane can
// still make an invertible matrix, so the position would take the blame for the plane.
const Field<LightDesc> kLightFields[] = {
    {"near", [](LightDesc& l) { l.local.zNear = LocalLight{}.zNear; }},
    {"far", [](LightDesc& l) { l.local.zFar = LocalLight{}.zFar; }},
    // Both out of reach (near 1e-38, far 1e-37): a lone reset of either leaves far <= near.
    {"near",
     [](LightDesc& l) {
         l.local.zNear = LocalLight{}.zNear;
         l.local.zFar = LocalLight{}.zFar;
     },
     "far"},
    {"cos_outer", [](LightDesc& l) { l.spot.cosOuter = SpotLight{}.cosOuter; }},
    {"power", [](LightDesc& l) { l.spot.falloffPower = SpotLight{}.falloffPower; }},
    {"direction",
     [](LightDesc& l) {
         l.directional.direction = {0, -1, 0};
         l.spot.direction = {0, -1, 0};
     }},
    {"position", [](LightDesc& l) { l.local.position = {0, 0, 0}; }},
    {"intensity", [](LightDesc& l) { l.intensity = {1, 1, 1}; }},
    {"factors",
     [](LightDesc& l) {
         const LocalLight d{};
         for (int i = 0; i < 3; ++i) l.local.attenuationFactors[i] = d.attenuationFactors[i];
     }},
};

// "field 'x' makes" (or "fields 'x' and 'y' make") for the field whose default alone makes
// `accepts` true: the one to blame. Empty when none is (the fields together are).
template <class T, size_t N, class Accepts>
std::string blame(const T& value, const Field<T> (&fields)[N], Accepts accepts) {
    for (const Field<T>& field : fields) {
        T changed = value;
        field.reset(changed);
        if (!accepts(changed)) continue;
        if (field.second)
            return "fields '" + std::string(field.name) + "' and '" + field.second + "' make";
        return "field '" + std::string(field.name) + "' makes";
    }
    return "";
}

bool viewerAccepted(const Camera& camera, std::string* message) {
    return validateViewer(viewerDesc(camera), camera.width, camera.height, collectFirstError,
                          message) == Status::Ok;
}

bool shadowAccepted(const SceneLight& light, const Camera& camera, std::string* message) {
    const ShadowMapDesc desc = shadowMapDesc(light, camera);
    return validateLightForViewer(light.light, &desc, viewerDesc(camera), collectFirstError,
                                  message) == Status::Ok;
}

// The blamed field's words, or `together` when none is to blame.
std::string subject(const std::string& blamed, const char* together) {
    return blamed.empty() ? std::string(together) : blamed;
}

} // namespace

// The SDK decides; the fields are blamed by turning each back to its default in turn, so the
// message names the field whose value the SDK cannot take.
bool checkWithSdk(const Scene& scene, const StatementLines& lines, const std::string& source,
                  std::string* error) {
    auto sdkFail = [&](size_t line, const char* keyword, const std::string& what,
                       const std::string& message) {
        if (error) *error = lineMessage(source, line, keyword, what + ", which the SDK refuses: " +
                                                                   message);
        return false;
    };
    std::string message, ignored;
    const Camera& camera = scene.camera;
    if (!viewerAccepted(camera, &message)) {
        const std::string field = blame(camera, kCameraFields,
                                  [&](const Camera& c) { return viewerAccepted(c, &ignored); });
        return sdkFail(lines.camera, "camera",
                       subject(field, "the fields together make") + " a viewer", message);
    }
    if (validateMedium(scene.medium, collectFirstError, &message) != Status::Ok)
        return sdkFail(0, "", "the medium", message);
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const SceneLight& light = scene.lights[i];
        const size_t lightLine = lineOf(lines.light, i);
        auto lightAccepted = [&](const LightDesc& l) {
            return validateLight(l, nullptr, collectFirstError, &ignored) == Status::Ok;
        };
        if (validateLight(light.light, nullptr, collectFirstError, &message) != Status::Ok)
            return sdkFail(lightLine, "light",
                           subject(blame(light.light, kLightFields, lightAccepted),
                                   "the fields together make") +
                               " a light",
                           message);
        if (!light.shadow.enabled || shadowAccepted(light, camera, &message)) continue;
        // The shadow line's fields first, then the light's (its direction or planes shape the
        // map), then the camera's (cascades are fitted to its frustum).
        const size_t shadowLine = lineOf(lines.shadow, i);
        std::string field = blame(light.shadow, kShadowFields, [&](const ShadowSetup& s) {
            SceneLight changed = light;
            changed.shadow = s;
            return shadowAccepted(changed, camera, &ignored);
        });
        if (!field.empty() && shadowLine != 0)
            return sdkFail(shadowLine, "shadow", field + " a shadow map", message);
        field = blame(light.light, kLightFields, [&](const LightDesc& l) {
            SceneLight changed = light;
            changed.light = l;
            return shadowAccepted(changed, camera, &ignored);
        });
        if (!field.empty())
            return sdkFail(lightLine, "light", field + " a shadow map", message);
        field = blame(camera, kCameraFields, [&](const Camera& c) {
            return viewerAccepted(c, &ignored) && shadowAccepted(light, c, &ignored);
        });
        if (!field.empty())
            return sdkFail(lines.camera, "camera",
                           field + " the shadow map of light " + std::to_string(i) + " (line " +
                               std::to_string(lightLine) + ")",
                           message);
        return sdkFail(shadowLine != 0 ? shadowLine : lightLine,
                       shadowLine != 0 ? "shadow" : "light",
                       "the light's and its shadow's fields together make a shadow map", message);
    }
    return true;
}

} // namespace tyndall::scene
