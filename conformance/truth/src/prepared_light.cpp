#include "prepared_light.h"

#include <algorithm>
#include <cmath>

#include "tyndall/scene/scene.h"

namespace tyndall::truth::internal {
namespace {

bool fail(std::string* error, const std::string& text) {
    if (error) *error = text;
    return false;
}

bool finite3(const Float3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

glm::dvec3 toDvec3(const Float3& v) {
    return {v.x, v.y, v.z};
}

glm::dmat4 toDmat4(const Float4x4& m) {
    glm::dmat4 r;
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row)
            r[c][row] = double(m.m[c * 4 + row]);
    return r;
}

double length3(const glm::dvec3& v) {
    return std::sqrt(glm::dot(v, v));
}

double norm(const Float3& v) {
    return length3(toDvec3(v));
}

// The smallest scale at which analytic visibility can change along a ray, for the sampling step.
double smallestFeature(const scene::Scene& s) {
    double feature = 0.0;
    auto take = [&](double f) {
        if (f > 0.0 && std::isfinite(f)) feature = feature > 0.0 ? std::min(feature, f) : f;
    };
    for (const scene::Box& b : s.boxes)
        take(std::min(
            {double(b.max.x) - b.min.x, double(b.max.y) - b.min.y, double(b.max.z) - b.min.z}));
    for (const scene::Sphere& sp : s.spheres)
        take(sp.radius);
    for (const scene::AlphaQuad& q : s.quads)
        take(std::min(norm(q.edgeU), norm(q.edgeV)) / std::max<uint32_t>(q.cells, 1));
    return feature;
}

bool prepareShadowMap(const LightInput& input, const ViewerDesc* viewer, PreparedLight* light,
                      std::string* error) {
    const ShadowMapDesc& desc = input.shadowDesc;
    const image::Image* map = input.shadowMap;
    if (!map) return fail(error, "LightInput::shadowMap: null in ShadowMap visibility mode");
    if (map->channels < 1 || map->width == 0 || map->height == 0 ||
        map->data.size() < size_t(map->width) * map->height * map->channels)
        return fail(error, "LightInput::shadowMap: empty or inconsistent image");
    uint32_t minElements = 1, maxElements = 1;
    switch (desc.layout) {
    case ShadowMapLayout::Single:
        break;
    case ShadowMapLayout::CascadedAtlas:
    case ShadowMapLayout::CascadedArray:
        maxElements = kMaxShadowCascades;
        if (light->isLocal())
            return fail(error, "ShadowMapDesc::layout: cascades shadow directional lights only");
        if (!viewer)
            return fail(error, "LightInput::viewer: cascaded layouts need the viewer whose view "
                               "depth picks the cascade");
        break;
    case ShadowMapLayout::DualParaboloid:
        minElements = maxElements = 2;
        if (!light->isLocal())
            return fail(error, "ShadowMapDesc::layout: DualParaboloid shadows local lights only");
        if (!(light->zNear > 0.0 && light->zNear < light->zFar))
            return fail(error, "LightDesc::local.zNear: the paraboloid's depth needs 0 < zNear < "
                               "zFar");
        break;
    case ShadowMapLayout::Cube:
        minElements = maxElements = 6;
        if (!light->isLocal())
            return fail(error, "ShadowMapDesc::layout: Cube shadows local lights only");
        break;
    default:
        return fail(error, "ShadowMapDesc::layout: unknown value");
    }
    if (desc.elementCount < minElements || desc.elementCount > maxElements)
        return fail(error, "ShadowMapDesc::elementCount: " + std::to_string(desc.elementCount) +
                               " is outside [" + std::to_string(minElements) + ", " +
                               std::to_string(maxElements) + "] for this layout");
    light->layout = desc.layout;
    if (viewer) {
        const glm::dmat4 vp = toDmat4(viewer->viewProjection);
        light->viewDepthRow = {vp[0][3], vp[1][3], vp[2][3], vp[3][3]};
    }
    if (desc.width != map->width)
        return fail(error, "ShadowMapDesc::width: " + std::to_string(desc.width) +
                               " differs from the shadow map image's " +
                               std::to_string(map->width));
    // Layered layouts: the image stacks the layers top to bottom.
    const bool layered =
        desc.layout == ShadowMapLayout::CascadedArray || desc.layout == ShadowMapLayout::Cube;
    uint32_t layers = 1;
    if (layered)
        for (uint32_t e = 0; e < desc.elementCount; ++e)
            layers = std::max(layers, desc.elements[e].arrayLayer + 1);
    if (desc.height == 0 || uint64_t(desc.height) * layers != map->height)
        return fail(error, "ShadowMapDesc::height: the shadow map image has " +
                               std::to_string(map->height) + " rows, expected " +
                               std::to_string(uint64_t(desc.height) * layers) +
                               " (height × layers stacked top to bottom)");
    light->reversedDepth = desc.depth == ShadowDepth::Reversed;
    light->depthBias = double(input.depthBias);
    if (!std::isfinite(light->depthBias)) return fail(error, "LightInput::depthBias: not finite");
    light->elements.clear();
    for (uint32_t e = 0; e < desc.elementCount; ++e) {
        const ShadowMapElement& el = desc.elements[e];
        const std::string name = "ShadowMapDesc::elements[" + std::to_string(e) + "]";
        if (el.width == 0 || el.height == 0 || uint64_t(el.offsetX) + el.width > desc.width ||
            uint64_t(el.offsetY) + el.height > desc.height)
            return fail(error, name + ": texel rectangle empty or outside the texture");
        ShadowElement out;
        out.viewProjection = toDmat4(el.viewProjection);
        const double det = glm::determinant(out.viewProjection);
        if (!std::isfinite(det) || det == 0.0)
            return fail(error, name + ".viewProjection: not invertible");
        out.width = el.width;
        out.height = el.height;
        if (light->cascaded()) {
            if (!(el.splitNear < el.splitFar) || !std::isfinite(el.splitNear) ||
                (e == 0 && el.splitNear != 0.0f) ||
                (e > 0 && el.splitNear != desc.elements[e - 1].splitFar))
                return fail(error, name + ".splitNear, splitFar: the ranges must start at 0, "
                                          "meet and be non-empty");
            out.splitNear = el.splitNear;
            out.splitFar = el.splitFar;
        }
        const uint32_t layerRow = layered ? el.arrayLayer * desc.height : 0;
        out.texelStride = map->channels;
        out.rowStride = size_t(map->width) * map->channels;
        out.texels = map->data.data() +
                     (size_t(layerRow + el.offsetY) * map->width + el.offsetX) * map->channels;
        light->elements.push_back(out);
    }
    return true;
}

} // namespace

bool prepareLight(const LightInput& input, PreparedLight* light, std::string* error,
                  const ViewerDesc* viewer) {
    *light = PreparedLight{};
    const LightDesc& desc = input.light;
    light->type = desc.type;
    if (desc.type != LightType::Directional && desc.type != LightType::Spot &&
        desc.type != LightType::Omni)
        return fail(error, "LightDesc::type: unknown value");
    if (!finite3(desc.intensity) || desc.intensity.x < 0.0f || desc.intensity.y < 0.0f ||
        desc.intensity.z < 0.0f)
        return fail(error, "LightDesc::intensity: each channel must be finite and >= 0");
    light->intensity[0] = desc.intensity.x;
    light->intensity[1] = desc.intensity.y;
    light->intensity[2] = desc.intensity.z;
    if (desc.type == LightType::Directional) {
        const double n = norm(desc.directional.direction);
        if (!finite3(desc.directional.direction) || !(n > 0.0))
            return fail(error, "LightDesc::directional.direction: must be finite and non-zero");
        light->direction = toDvec3(desc.directional.direction) / n;
    } else {
        const LocalLight& local = desc.local;
        if (!finite3(local.position)) return fail(error, "LightDesc::local.position: not finite");
        if (!std::isfinite(local.zFar) || !(local.zFar > 0.0f))
            return fail(error, "LightDesc::local.zFar: must be finite and > 0");
        if (local.attenuation != AttenuationMode::None &&
            local.attenuation != AttenuationMode::InvPolynomial &&
            local.attenuation != AttenuationMode::Polynomial)
            return fail(error, "LightDesc::local.attenuation: unknown value");
        for (int k = 0; k < 3; ++k) {
            if (!std::isfinite(local.attenuationFactors[k]))
                return fail(error, "LightDesc::local.attenuationFactors: not finite");
            light->attenuationFactors[k] = local.attenuationFactors[k];
        }
        light->position = toDvec3(local.position);
        light->zNear = local.zNear;
        light->zFar = local.zFar;
        light->attenuation = local.attenuation;
        if (desc.type == LightType::Spot) {
            const SpotLight& spot = desc.spot;
            const double n = norm(spot.direction);
            if (!finite3(spot.direction) || !(n > 0.0))
                return fail(error, "LightDesc::spot.direction: must be finite and non-zero");
            if (!(spot.cosOuter > 0.0f && spot.cosOuter < 1.0f))
                return fail(error, "LightDesc::spot.cosOuter: must lie in (0, 1)");
            if (spot.falloff != SpotFalloffMode::None && spot.falloff != SpotFalloffMode::Fixed &&
                spot.falloff != SpotFalloffMode::Variable)
                return fail(error, "LightDesc::spot.falloff: unknown value");
            if (spot.falloff == SpotFalloffMode::Variable &&
                !(std::isfinite(spot.falloffPower) && spot.falloffPower > 0.0f))
                return fail(error, "LightDesc::spot.falloffPower: must be finite and > 0");
            light->spotAxis = toDvec3(spot.direction) / n;
            light->cosOuter = spot.cosOuter;
            light->falloff = spot.falloff;
            light->falloffPower = spot.falloffPower;
        }
    }

    light->visibility = input.visibility;
    switch (input.visibility) {
    case Visibility::None:
        return true;
    case Visibility::ShadowMap:
        return prepareShadowMap(input, input.viewer ? input.viewer : viewer, light, error);
    case Visibility::Analytic:
        if (!input.scene || !input.sceneLight)
            return fail(error,
                        "LightInput::scene, sceneLight: required in Analytic visibility mode");
        light->scene = input.scene;
        light->sceneLight = input.sceneLight;
        light->analyticFeature = smallestFeature(*input.scene);
        return true;
    }
    return fail(error, "LightInput::visibility: unknown value");
}

} // namespace tyndall::truth::internal
