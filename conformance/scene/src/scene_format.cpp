#include <charconv>
#include <sstream>
#include <string>

#include "scene_names.h"
#include "tyndall/scene/scene.h"

namespace tyndall::scene {

std::string formatFloat(float value) {
    char buffer[32];
    const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return std::string(buffer, result.ptr);
}

namespace {

// Builds one statement line: keyword, then " key value..." pairs.
class Line {
  public:
    explicit Line(const std::string& keyword) : text_(keyword) {}
    Line& word(const std::string& w) {
        text_ += ' ' + w;
        return *this;
    }
    Line& number(float value) { return word(formatFloat(value)); }
    Line& field(const char* key, float value) { return word(key).number(value); }
    Line& field(const char* key, const Float3& v) {
        return word(key).number(v.x).number(v.y).number(v.z);
    }
    Line& field(const char* key, uint32_t value) { return word(key).word(std::to_string(value)); }
    Line& field(const char* key, const char* name) { return word(key).word(name); }
    std::string str() const { return text_ + '\n'; }

  private:
    std::string text_;
};

void formatLight(const SceneLight& sceneLight, std::ostringstream& out) {
    const LightDesc& light = sceneLight.light;
    Line line("light");
    line.word(nameOf(kLightTypeNames, light.type));
    if (light.type == LightType::Directional) {
        line.field("direction", light.directional.direction).field("irradiance", light.intensity);
    } else {
        const LocalLight& local = light.local;
        line.field("position", local.position).field("intensity", light.intensity);
        if (light.type == LightType::Spot)
            line.field("direction", light.spot.direction)
                .field("cos_outer", light.spot.cosOuter)
                .field("falloff", nameOf(kFalloffNames, light.spot.falloff))
                .field("power", light.spot.falloffPower);
        line.field("near", local.zNear)
            .field("far", local.zFar)
            .field("attenuation", nameOf(kAttenuationNames, local.attenuation))
            .word("factors")
            .number(local.attenuationFactors[0])
            .number(local.attenuationFactors[1])
            .number(local.attenuationFactors[2]);
    }
    out << line.str();
    const ShadowSetup& shadow = sceneLight.shadow;
    Line shadowLine("shadow");
    shadowLine.field("layout", nameOf(kLayoutNames, shadow.layout))
        .field("resolution", shadow.resolution)
        .field("depth", nameOf(kDepthNames, shadow.depth))
        .field("centre", shadow.centre)
        .field("half_extent", shadow.halfExtent)
        .field("depth_range", shadow.depthRange);
    if (shadow.layout == ShadowMapLayout::CascadedAtlas ||
        shadow.layout == ShadowMapLayout::CascadedArray)
        shadowLine.field("cascades", shadow.cascades).field("split_lambda", shadow.splitLambda);
    out << shadowLine.field("enabled", nameOf(kBoolNames, shadow.enabled))
               .str();
}

} // namespace

std::string formatScene(const Scene& scene) {
    std::ostringstream out;
    if (!scene.name.empty()) out << "name " << scene.name << '\n';
    const Camera& camera = scene.camera;
    out << Line("camera")
               .field("eye", camera.eye)
               .field("target", camera.target)
               .field("up", camera.up)
               .field("fov", camera.fovYDegrees)
               .field("near", camera.zNear)
               .field("far", camera.zFar)
               .field("size", camera.width)
               .word(std::to_string(camera.height))
               .field("depth", nameOf(kCameraDepthNames, camera.depth))
               .str();
    out << Line("medium").field("absorption", scene.medium.absorption).str();
    for (uint32_t i = 0; i < scene.medium.phaseTermCount && i < kMaxPhaseTerms; ++i) {
        const PhaseTerm& term = scene.medium.phaseTerms[i];
        Line line("phase");
        line.word(nameOf(kPhaseNames, term.function)).field("density", term.density);
        if (term.function == PhaseFunction::HenyeyGreenstein) line.field("g", term.eccentricity);
        out << line.str();
    }
    out << Line("ambient")
               .number(scene.ambient.x)
               .number(scene.ambient.y)
               .number(scene.ambient.z)
               .str();
    out << Line("sky").number(scene.sky.x).number(scene.sky.y).number(scene.sky.z).str();
    for (const SceneLight& light : scene.lights)
        formatLight(light, out);
    for (const Plane& p : scene.planes)
        out << Line("plane")
                   .field("normal", p.normal)
                   .field("offset", p.offset)
                   .field("albedo", p.albedo)
                   .str();
    for (const Box& b : scene.boxes) {
        Line line("box");
        line.field("min", b.min).field("max", b.max).field("albedo", b.albedo);
        if (b.shadowOnly) line.field("shadow_only", nameOf(kBoolNames, true));
        out << line.str();
    }
    for (const Sphere& s : scene.spheres)
        out << Line("sphere")
                   .field("centre", s.centre)
                   .field("radius", s.radius)
                   .field("albedo", s.albedo)
                   .str();
    for (const AlphaQuad& q : scene.quads)
        out << Line("quad")
                   .field("origin", q.origin)
                   .field("edge_u", q.edgeU)
                   .field("edge_v", q.edgeV)
                   .field("cells", q.cells)
                   .field("coverage", q.coverage)
                   .field("seed", q.seed)
                   .field("albedo", q.albedo)
                   .str();
    return out.str();
}

} // namespace tyndall::scene
