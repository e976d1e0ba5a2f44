// The scene file parser. Statements are validated field by field as they are read, so every
// message can name the line and the field (docs/scene-format.md lists the ranges).
#include <charconv>
#include <cmath>
#include <exception>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "scene_checks.h"
#include "scene_names.h"
#include "tyndall/scene/limits.h"
#include "tyndall/scene/scene.h"
#include "tyndall/scene/statement.h"
#include "tyndall/validation.h"

namespace tyndall::scene {
namespace {

// A scene statement: the shared Statement with the readers of numbers and named values.
class SceneStatement : public Statement {
  public:
    explicit SceneStatement(Statement&& statement) : Statement(std::move(statement)) {}

    bool floats(const std::string& key, float* values, size_t count) {
        for (size_t i = 0; i < count; ++i) {
            const std::string what =
                count == 1 ? "needs a number" : "needs " + std::to_string(count) + " numbers";
            if (atEnd()) return fieldFail(key, what + ", the line ends after " + std::to_string(i));
            const std::string& token = take();
            float value = 0.0f;
            const char* end = token.data() + token.size();
            const std::from_chars_result result = std::from_chars(token.data(), end, value);
            if (result.ec == std::errc::result_out_of_range)
                return fieldFail(key, quoted(token) + " is out of float range");
            if (result.ec != std::errc() || result.ptr != end)
                return fieldFail(key, what + ": " + quoted(token) + " is not a number");
            if (!std::isfinite(value)) return fieldFail(key, quoted(token) + " is not finite");
            values[i] = value;
        }
        return true;
    }
    bool number(const std::string& key, float* value) { return floats(key, value, 1); }
    bool float3(const std::string& key, Float3* value) {
        float v[3];
        if (!floats(key, v, 3)) return false;
        *value = {v[0], v[1], v[2]};
        return true;
    }
    bool integer(const std::string& key, uint32_t* value) {
        if (atEnd()) return fieldFail(key, "needs an integer, the line ends");
        const std::string& token = take();
        const char* end = token.data() + token.size();
        const std::from_chars_result result = std::from_chars(token.data(), end, *value);
        if (result.ec == std::errc::result_out_of_range)
            return fieldFail(key, quoted(token) + " is too large");
        if (result.ec != std::errc() || result.ptr != end)
            return fieldFail(key, quoted(token) + " is not a non-negative integer");
        return true;
    }
    template <class Enum, size_t N>
    bool named(const std::string& key, const NamedValue<Enum> (&table)[N], Enum* value) {
        if (atEnd()) return fieldFail(key, "needs one of " + namesOf(table));
        const std::string& token = take();
        if (!valueOf(table, token, value))
            return fieldFail(key, quoted(token) + " is not one of " + namesOf(table));
        return true;
    }
};

// Range checks: each returns false with a message naming the field.
bool positive(const Statement& st, const std::string& key, float value) {
    return value > 0.0f || st.fieldFail(key, "must be > 0, got " + formatFloat(value));
}
bool nonNegative(const Statement& st, const std::string& key, const Float3& v) {
    return (v.x >= 0.0f && v.y >= 0.0f && v.z >= 0.0f) ||
           st.fieldFail(key, "must be >= 0 in every channel");
}
bool unitInterval(const Statement& st, const std::string& key, const Float3& v) {
    return (v.x >= 0.0f && v.y >= 0.0f && v.z >= 0.0f && v.x <= 1.0f && v.y <= 1.0f &&
            v.z <= 1.0f) ||
           st.fieldFail(key, "must lie in [0, 1] in every channel");
}
bool nonZero(const Statement& st, const std::string& key, const Float3& v) {
    return (v.x != 0.0f || v.y != 0.0f || v.z != 0.0f) || st.fieldFail(key, "must not be zero");
}
bool inRange(const Statement& st, const std::string& key, uint32_t value, uint32_t lo,
             uint32_t hi) {
    return (value >= lo && value <= hi) ||
           st.fieldFail(key, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                 "], got " + std::to_string(value));
}
bool openInterval(const Statement& st, const std::string& key, float value, float lo, float hi) {
    return (value > lo && value < hi) ||
           st.fieldFail(key, "must lie in (" + formatFloat(lo) + ", " + formatFloat(hi) +
                                 "), got " + formatFloat(value));
}

double dot(const Float3& a, const Float3& b) {
    return double(a.x) * b.x + double(a.y) * b.y + double(a.z) * b.z;
}
bool parallel(const Float3& a, const Float3& b) {
    const double c = dot(a, b);
    return c * c >= dot(a, a) * dot(b, b) * (1.0 - 1e-12);
}

bool albedoField(SceneStatement& st, const std::string& key, Float3* albedo) {
    return st.float3(key, albedo) && unitInterval(st, key, *albedo);
}

bool parseCamera(SceneStatement& st, Camera* camera) {
    Camera c;
    std::string key;
    while (!st.atEnd()) {
        if (!st.nextKey(&key)) return false;
        bool ok;
        if (key == "eye")
            ok = st.float3(key, &c.eye);
        else if (key == "target")
            ok = st.float3(key, &c.target);
        else if (key == "up")
            ok = st.float3(key, &c.up) && nonZero(st, key, c.up);
        else if (key == "fov")
            ok = st.number(key, &c.fovYDegrees) &&
                 openInterval(st, key, c.fovYDegrees, 0.0f, 180.0f);
        else if (key == "near")
            ok = st.number(key, &c.zNear) && positive(st, key, c.zNear);
        else if (key == "far")
            ok = st.number(key, &c.zFar) && positive(st, key, c.zFar);
        else if (key == "size")
            ok = st.integer(key, &c.width) && st.integer(key, &c.height) &&
                 inRange(st, key, c.width, 1, kMaxImageSide) &&
                 inRange(st, key, c.height, 1, kMaxImageSide);
        else if (key == "depth")
            ok = st.named(key, kCameraDepthNames, &c.depth);
        else
            return st.unknownField(key);
        if (!ok) return false;
    }
    if (!(c.zFar > c.zNear))
        return st.fieldFail("far", "must exceed 'near' (" + formatFloat(c.zNear) + "), got " +
                                       formatFloat(c.zFar));
    const Float3 view = {c.target.x - c.eye.x, c.target.y - c.eye.y, c.target.z - c.eye.z};
    if (dot(view, view) == 0.0) return st.fieldFail("target", "must differ from 'eye'");
    if (parallel(view, c.up))
        return st.fieldFail("up", "must not be parallel to the view direction");
    *camera = c;
    return true;
}

bool parseMedium(SceneStatement& st, MediumDesc* medium) {
    std::string key;
    while (!st.atEnd()) {
        if (!st.nextKey(&key)) return false;
        if (key != "absorption") return st.unknownField(key);
        if (!st.float3(key, &medium->absorption) || !nonNegative(st, key, medium->absorption))
            return false;
    }
    return true;
}

bool parsePhase(SceneStatement& st, MediumDesc* medium) {
    std::string functionName;
    if (!st.positional("phase function (" + namesOf(kPhaseNames) + ")", &functionName))
        return false;
    PhaseTerm term;
    if (!valueOf(kPhaseNames, functionName, &term.function))
        return st.fail(quoted(functionName) + " is not a phase function (" + namesOf(kPhaseNames) +
                       ")");
    if (medium->phaseTermCount >= kMaxPhaseTerms)
        return st.fail("more than " + std::to_string(kMaxPhaseTerms) + " phase terms");
    std::string key;
    while (!st.atEnd()) {
        if (!st.nextKey(&key)) return false;
        bool ok;
        if (key == "density")
            ok = st.float3(key, &term.density) && nonNegative(st, key, term.density);
        else if (key == "g" && term.function == PhaseFunction::HenyeyGreenstein)
            ok = st.number(key, &term.eccentricity) &&
                 ((term.eccentricity >= -kMaxEccentricity &&
                   term.eccentricity <= kMaxEccentricity) ||
                  st.fieldFail(key, "must lie in [" + formatFloat(-kMaxEccentricity) + ", " +
                                        formatFloat(kMaxEccentricity) + "], got " +
                                        formatFloat(term.eccentricity)));
        else if (key == "g")
            return st.fieldFail(key, "applies to hg only, not " + functionName);
        else
            return st.unknownField(key);
        if (!ok) return false;
    }
    if (!st.require("density")) return false;
    medium->phaseTerms[medium->phaseTermCount++] = term;
    return true;
}

bool parseLight(SceneStatement& st, SceneLight* sceneLight) {
    std::string typeName;
    if (!st.positional("light type (" + namesOf(kLightTypeNames) + ")", &typeName)) return false;
    LightDesc light;
    if (!valueOf(kLightTypeNames, typeName, &light.type))
        return st.fail(quoted(typeName) + " is not a light type (" + namesOf(kLightTypeNames) +
                       ")");
    const bool directional = light.type == LightType::Directional;
    const bool spot = light.type == LightType::Spot;
    LocalLight& local = light.local;
    std::string key;
    while (!st.atEnd()) {
        if (!st.nextKey(&key)) return false;
        bool ok;
        if (key == "direction" && (directional || spot)) {
            Float3& direction = directional ? light.directional.direction : light.spot.direction;
            ok = st.float3(key, &direction) && nonZero(st, key, direction);
        } else if (key == (directional ? "irradiance" : "intensity"))
            ok = st.float3(key, &light.intensity) && nonNegative(st, key, light.intensity);
        else if (directional && key == "intensity")
            return st.fieldFail(key, "is for local lights: a directional light takes 'irradiance'");
        else if (directional)
            return st.unknownField(key);
        else if (key == "position")
            ok = st.float3(key, &local.position);
        else if (key == "near")
            ok = st.number(key, &local.zNear) && positive(st, key, local.zNear);
        else if (key == "far")
            ok = st.number(key, &local.zFar) && positive(st, key, local.zFar);
        else if (key == "attenuation")
            ok = st.named(key, kAttenuationNames, &local.attenuation);
        else if (key == "factors")
            ok = st.floats(key, local.attenuationFactors, 3);
        else if (spot && key == "cos_outer")
            ok = st.number(key, &light.spot.cosOuter) &&
                 openInterval(st, key, light.spot.cosOuter, 0.0f, 1.0f);
        else if (spot && key == "falloff")
            ok = st.named(key, kFalloffNames, &light.spot.falloff);
        else if (spot && key == "power")
            ok = st.number(key, &light.spot.falloffPower) &&
                 positive(st, key, light.spot.falloffPower);
        else
            return st.unknownField(key);
        if (!ok) return false;
    }
    if (directional || spot) {
        if (!st.require("direction")) return false;
    }
    if (!directional) {
        if (!st.require("position")) return false;
        if (!(local.zFar > local.zNear))
            return st.fieldFail("far", "must exceed 'near' (" + formatFloat(local.zNear) +
                                           "), got " + formatFloat(local.zFar));
        const float* a = local.attenuationFactors;
        if (local.attenuation == AttenuationMode::InvPolynomial &&
            !(a[0] >= 0.0f && a[1] >= 0.0f && a[2] >= 0.0f && a[0] + a[1] + a[2] > 0.0f))
            return st.fieldFail("factors", "must be >= 0 and not all 0 for inv_polynomial");
    }
    sceneLight->light = light;
    // An omni light is shadowed by a cube or a paraboloid map: the cube unless its shadow says.
    if (light.type == LightType::Omni) sceneLight->shadow.layout = ShadowMapLayout::Cube;
    return true;
}

bool cascadedLayout(ShadowMapLayout layout) {
    return layout == ShadowMapLayout::CascadedAtlas || layout == ShadowMapLayout::CascadedArray;
}

bool parseShadow(SceneStatement& st, LightType type, ShadowSetup* shadow) {
    ShadowSetup s = *shadow;
    std::string key;
    while (!st.atEnd()) {
        if (!st.nextKey(&key)) return false;
        bool ok;
        if (key == "layout")
            ok = st.named(key, kLayoutNames, &s.layout);
        else if (key == "resolution")
            ok = st.integer(key, &s.resolution) &&
                 inRange(st, key, s.resolution, 2, kMaxShadowResolution);
        else if (key == "depth")
            ok = st.named(key, kDepthNames, &s.depth);
        else if (key == "centre")
            ok = st.float3(key, &s.centre);
        else if (key == "half_extent")
            ok = st.number(key, &s.halfExtent) && positive(st, key, s.halfExtent);
        else if (key == "depth_range")
            ok = st.number(key, &s.depthRange) && positive(st, key, s.depthRange);
        else if (key == "cascades")
            ok = st.integer(key, &s.cascades) && inRange(st, key, s.cascades, 1, kMaxShadowCascades);
        else if (key == "split_lambda") {
            ok = st.number(key, &s.splitLambda);
            if (ok && !(s.splitLambda >= 0.0f && s.splitLambda <= 1.0f))
                return st.fieldFail(key, "must lie in [0, 1], got " + formatFloat(s.splitLambda));
        } else if (key == "enabled")
            ok = st.named(key, kBoolNames, &s.enabled);
        else
            return st.unknownField(key);
        if (!ok) return false;
    }
    const char* allowed = type == LightType::Directional ? "single, atlas or array"
                          : type == LightType::Spot      ? "single"
                                                         : "cube or paraboloid";
    const bool fits =
        type == LightType::Directional
            ? s.layout == ShadowMapLayout::Single || cascadedLayout(s.layout)
        : type == LightType::Spot
            ? s.layout == ShadowMapLayout::Single
            : s.layout == ShadowMapLayout::Cube || s.layout == ShadowMapLayout::DualParaboloid;
    if (!fits)
        return st.fieldFail("layout", quoted(nameOf(kLayoutNames, s.layout)) + " is not a " +
                                          nameOf(kLightTypeNames, type) +
                                          " light's layout (" + allowed + ")");
    for (const char* cascadeKey : {"cascades", "split_lambda"})
        if (st.has(cascadeKey) && !cascadedLayout(s.layout))
            return st.fieldFail(cascadeKey, "applies to the atlas and array layouts only");
    *shadow = s;
    return true;
}

bool parseColour(SceneStatement& st, Float3* colour) {
    float v[3];
    // The values are positional, so the keyword stands in for the field name in messages.
    if (!st.floats(st.keyword(), v, 3)) return false;
    if (!st.atEnd()) return st.fail("expects exactly 3 numbers");
    *colour = {v[0], v[1], v[2]};
    return nonNegative(st, st.keyword(), *colour);
}

// The medium so far as the SDK sees it: a phase term the SDK would refuse is refused on its line.
bool sdkAcceptsMedium(const Statement& st, const MediumDesc& medium) {
    std::string message;
    return validateMedium(medium, collectFirstError, &message) == Status::Ok ||
           st.fail("makes a medium that the SDK refuses: " + message);
}

bool parsePlane(SceneStatement& st, Plane* plane) {
    std::string key;
    while (!st.atEnd()) {
        if (!st.nextKey(&key)) return false;
        bool ok;
        if (key == "normal")
            ok = st.float3(key, &plane->normal) && nonZero(st, key, plane->normal);
        else if (key == "offset")
            ok = st.number(key, &plane->offset);
        else if (key == "albedo")
            ok = albedoField(st, key, &plane->albedo);
        else
            return st.unknownField(key);
        if (!ok) return false;
    }
    return st.require("normal");
}

bool parseBox(SceneStatement& st, Box* box) {
    std::string key;
    while (!st.atEnd()) {
        if (!st.nextKey(&key)) return false;
        bool ok;
        if (key == "min")
            ok = st.float3(key, &box->min);
        else if (key == "max")
            ok = st.float3(key, &box->max);
        else if (key == "albedo")
            ok = albedoField(st, key, &box->albedo);
        else if (key == "shadow_only")
            ok = st.named(key, kBoolNames, &box->shadowOnly);
        else
            return st.unknownField(key);
        if (!ok) return false;
    }
    if (!st.require("min") || !st.require("max")) return false;
    if (!(box->max.x > box->min.x && box->max.y > box->min.y && box->max.z > box->min.z))
        return st.fieldFail("max", "must exceed 'min' on every axis");
    return true;
}

bool parseSphere(SceneStatement& st, Sphere* sphere) {
    std::string key;
    while (!st.atEnd()) {
        if (!st.nextKey(&key)) return false;
        bool ok;
        if (key == "centre")
            ok = st.float3(key, &sphere->centre);
        else if (key == "radius")
            ok = st.number(key, &sphere->radius) && positive(st, key, sphere->radius);
        else if (key == "albedo")
            ok = albedoField(st, key, &sphere->albedo);
        else
            return st.unknownField(key);
        if (!ok) return false;
    }
    return st.require("centre") && st.require("radius");
}

bool parseQuad(SceneStatement& st, AlphaQuad* quad) {
    std::string key;
    while (!st.atEnd()) {
        if (!st.nextKey(&key)) return false;
        bool ok;
        if (key == "origin")
            ok = st.float3(key, &quad->origin);
        else if (key == "edge_u")
            ok = st.float3(key, &quad->edgeU) && nonZero(st, key, quad->edgeU);
        else if (key == "edge_v")
            ok = st.float3(key, &quad->edgeV) && nonZero(st, key, quad->edgeV);
        else if (key == "cells")
            ok = st.integer(key, &quad->cells) && inRange(st, key, quad->cells, 1, 4096);
        else if (key == "coverage")
            ok = st.number(key, &quad->coverage) &&
                 ((quad->coverage > 0.0f && quad->coverage <= 1.0f) ||
                  st.fieldFail(key, "must lie in (0, 1], got " + formatFloat(quad->coverage)));
        else if (key == "seed")
            ok = st.integer(key, &quad->seed);
        else if (key == "albedo")
            ok = albedoField(st, key, &quad->albedo);
        else
            return st.unknownField(key);
        if (!ok) return false;
    }
    if (!st.require("origin") || !st.require("edge_u") || !st.require("edge_v")) return false;
    if (parallel(quad->edgeU, quad->edgeV))
        return st.fieldFail("edge_v", "must not be parallel to 'edge_u'");
    return true;
}

bool parseText(const std::string& text, const std::string& sourceName, Scene* scene,
               std::string* error) {
    Scene result;
    result.medium = MediumDesc{};
    std::map<std::string, size_t> singletonLines; // statements allowed once: where they were
    std::set<size_t> lightsWithShadow;
    StatementLines lines;
    size_t primitives = 0;
    const bool parsed = forEachStatement(
        text, sourceName,
        [&](Statement& statement) {
            SceneStatement st(std::move(statement));
            const std::string& keyword = st.keyword();
            if (keyword == "camera" || keyword == "medium" || keyword == "ambient" ||
                keyword == "sky" || keyword == "name") {
                const auto [it, first] = singletonLines.emplace(keyword, st.line());
                if (!first)
                    return st.fail("given twice (first on line " + std::to_string(it->second) +
                                   ")");
            }
            if (keyword == "name") {
                result.name = st.restOfLine();
                return !result.name.empty() || st.fail("missing the name");
            }
            if (keyword == "camera") {
                lines.camera = st.line();
                return parseCamera(st, &result.camera);
            }
            if (keyword == "medium")
                return parseMedium(st, &result.medium) && sdkAcceptsMedium(st, result.medium);
            if (keyword == "phase")
                return parsePhase(st, &result.medium) && sdkAcceptsMedium(st, result.medium);
            if (keyword == "light") {
                // Refused before it is stored: a file of a million lights costs nothing.
                if (result.lights.size() >= kMaxLights)
                    return st.fail("more than " + std::to_string(kMaxLights) +
                                   " lights (docs/scene-format.md, Limits)");
                result.lights.emplace_back();
                lines.light.push_back(st.line());
                lines.shadow.push_back(0);
                return parseLight(st, &result.lights.back());
            }
            if (keyword == "shadow") {
                if (result.lights.empty())
                    return st.fail(
                        "no light before it (a shadow statement sets up the light above it)");
                if (!lightsWithShadow.insert(result.lights.size() - 1).second)
                    return st.fail("given twice for the same light");
                lines.shadow.back() = st.line();
                SceneLight& light = result.lights.back();
                return parseShadow(st, light.light.type, &light.shadow);
            }
            if (keyword == "ambient") return parseColour(st, &result.ambient);
            if (keyword == "sky") return parseColour(st, &result.sky);
            const bool primitive = keyword == "plane" || keyword == "box" ||
                                   keyword == "sphere" || keyword == "quad";
            if (primitive && ++primitives > kMaxPrimitives)
                return st.fail("more than " + std::to_string(kMaxPrimitives) +
                               " primitives (planes, boxes, spheres and quads; "
                               "docs/scene-format.md, Limits)");
            if (keyword == "plane") return parsePlane(st, &result.planes.emplace_back());
            if (keyword == "box") return parseBox(st, &result.boxes.emplace_back());
            if (keyword == "sphere") return parseSphere(st, &result.spheres.emplace_back());
            if (keyword == "quad") return parseQuad(st, &result.quads.emplace_back());
            return st.unknownKeyword();
        },
        error);
    if (!parsed) return false;
    if (!checkLimits(result, &lines, sourceName, error) ||
        !checkWithSdk(result, lines, sourceName, error))
        return false;
    if (scene) *scene = std::move(result);
    return true;
}

} // namespace

bool parseScene(const std::string& text, const std::string& sourceName, Scene* scene,
                std::string* error) {
    try {
        return parseText(text, sourceName, scene, error);
    } catch (const std::exception& e) { // only allocation failure can get here
        if (error) *error = sourceName + ": " + e.what();
        return false;
    }
}

bool loadScene(const std::string& path, Scene* scene, std::string* error) {
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        if (error) *error = path + ": cannot open the scene file";
        return false;
    }
    std::ostringstream text;
    text << file.rdbuf();
    if (file.bad()) {
        if (error) *error = path + ": read error";
        return false;
    }
    return parseScene(text.str(), path, scene, error);
}

} // namespace tyndall::scene
