// Scene equality over exactly the fields the file format can express (see scene.h).
#include "tyndall/scene/scene.h"

namespace tyndall::scene {
namespace {

bool same(const Float3& a, const Float3& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
}

bool same(const Camera& a, const Camera& b) {
    return same(a.eye, b.eye) && same(a.target, b.target) && same(a.up, b.up) &&
           a.fovYDegrees == b.fovYDegrees && a.zNear == b.zNear && a.zFar == b.zFar &&
           a.width == b.width && a.height == b.height && a.depth == b.depth &&
           a.jitterX == b.jitterX && a.jitterY == b.jitterY;
}

bool same(const PhaseTerm& a, const PhaseTerm& b) {
    if (a.function != b.function || !same(a.density, b.density)) return false;
    return a.function != PhaseFunction::HenyeyGreenstein || a.eccentricity == b.eccentricity;
}

bool same(const MediumDesc& a, const MediumDesc& b) {
    if (!same(a.absorption, b.absorption) || a.phaseTermCount != b.phaseTermCount) return false;
    for (uint32_t i = 0; i < a.phaseTermCount && i < kMaxPhaseTerms; ++i)
        if (!same(a.phaseTerms[i], b.phaseTerms[i])) return false;
    return true;
}

bool same(const LocalLight& a, const LocalLight& b) {
    return same(a.position, b.position) && a.zNear == b.zNear && a.zFar == b.zFar &&
           a.attenuation == b.attenuation && a.attenuationFactors[0] == b.attenuationFactors[0] &&
           a.attenuationFactors[1] == b.attenuationFactors[1] &&
           a.attenuationFactors[2] == b.attenuationFactors[2];
}

bool same(const SpotLight& a, const SpotLight& b) {
    return same(a.direction, b.direction) && a.cosOuter == b.cosOuter && a.falloff == b.falloff &&
           a.falloffPower == b.falloffPower;
}

bool same(const ShadowSetup& a, const ShadowSetup& b) {
    const bool cascaded = a.layout == ShadowMapLayout::CascadedAtlas ||
                          a.layout == ShadowMapLayout::CascadedArray;
    if (cascaded && (a.cascades != b.cascades || a.splitLambda != b.splitLambda)) return false;
    return a.layout == b.layout && a.resolution == b.resolution && a.depth == b.depth &&
           same(a.centre, b.centre) && a.halfExtent == b.halfExtent &&
           a.depthRange == b.depthRange && a.enabled == b.enabled;
}

bool same(const SceneLight& a, const SceneLight& b) {
    const LightDesc &x = a.light, &y = b.light;
    if (x.type != y.type || !same(x.intensity, y.intensity) || !same(a.shadow, b.shadow))
        return false;
    switch (x.type) {
    case LightType::Directional:
        return same(x.directional.direction, y.directional.direction);
    case LightType::Spot:
        return same(x.local, y.local) && same(x.spot, y.spot);
    case LightType::Omni:
        return same(x.local, y.local);
    }
    return false;
}

bool same(const Plane& a, const Plane& b) {
    return same(a.normal, b.normal) && a.offset == b.offset && same(a.albedo, b.albedo);
}
bool same(const Box& a, const Box& b) {
    return same(a.min, b.min) && same(a.max, b.max) && same(a.albedo, b.albedo) &&
           a.shadowOnly == b.shadowOnly;
}
bool same(const Sphere& a, const Sphere& b) {
    return same(a.centre, b.centre) && a.radius == b.radius && same(a.albedo, b.albedo);
}
bool same(const AlphaQuad& a, const AlphaQuad& b) {
    return same(a.origin, b.origin) && same(a.edgeU, b.edgeU) && same(a.edgeV, b.edgeV) &&
           a.cells == b.cells && a.coverage == b.coverage && a.seed == b.seed &&
           same(a.albedo, b.albedo);
}

template <class T> bool sameList(const std::vector<T>& a, const std::vector<T>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (!same(a[i], b[i])) return false;
    return true;
}

} // namespace

bool operator==(const Scene& a, const Scene& b) {
    return a.name == b.name && same(a.camera, b.camera) && same(a.medium, b.medium) &&
           sameList(a.lights, b.lights) && same(a.ambient, b.ambient) && same(a.sky, b.sky) &&
           sameList(a.planes, b.planes) && sameList(a.boxes, b.boxes) &&
           sameList(a.spheres, b.spheres) && sameList(a.quads, b.quads);
}

bool operator!=(const Scene& a, const Scene& b) {
    return !(a == b);
}

} // namespace tyndall::scene
