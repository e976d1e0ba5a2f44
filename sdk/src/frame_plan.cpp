#include "frame_plan.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "matrix_conversion.h"
#include "view_geometry.h"
#include "volume/light_volume_plan.h"

namespace tyndall::detail {
namespace {

// world → clip matrices rebased to take camera-relative positions: M · translate(eye), in double
// so the large translations cancel before anything is rounded to float.
glm::dmat4 cameraRelative(const Float4x4& worldToClip, const Float3& eye) {
    glm::dmat4 translate(1.0);
    translate[3] = glm::dvec4(double(eye.x), double(eye.y), double(eye.z), 1.0);
    return toGlm(worldToClip) * translate;
}
void set(float (&dst)[4], float x, float y, float z, float w) {
    dst[0] = x, dst[1] = y, dst[2] = z, dst[3] = w;
}

glm::dvec3 normalized(const Float3& v) {
    return glm::normalize(glm::dvec3(double(v.x), double(v.y), double(v.z)));
}

} // namespace

Float4x4 inverse(const Float4x4& matrix) { return fromGlm(glm::inverse(toGlm(matrix))); }

GpuViewConstants makeViewConstants(const ViewerDesc& viewer, const MediumDesc& medium) {
    GpuViewConstants c{};
    const glm::dmat4 viewProjection = cameraRelative(viewer.viewProjection, viewer.eyePosition);
    copy(c.viewProjection, viewProjection);
    copy(c.inverseViewProjection, glm::inverse(viewProjection));
    set(c.eyePosition, 0.0f, 0.0f, 0.0f, 0.0f);
    set(c.viewport, float(viewer.viewport.x), float(viewer.viewport.y), float(viewer.viewport.width),
        float(viewer.viewport.height));
    set(c.depthParams, viewer.zNear, viewer.zFar, isReversed(viewer.depthConvention) ? 1.0f : 0.0f,
        float(skyDepth(viewer)));
    Float3 sigmaT = medium.absorption;
    for (uint32_t i = 0; i < medium.phaseTermCount; ++i) {
        const PhaseTerm& t = medium.phaseTerms[i];
        sigmaT.x += t.density.x, sigmaT.y += t.density.y, sigmaT.z += t.density.z;
        set(c.phaseScattering[i], t.density.x, t.density.y, t.density.z, float(t.function));
        set(c.phaseParams[i], t.eccentricity, 0.0f, 0.0f, 0.0f);
    }
    set(c.extinction, sigmaT.x, sigmaT.y, sigmaT.z, 0.0f);
    set(c.mediumParams, float(medium.phaseTermCount), 0.0f, 0.0f, 0.0f);
    return c;
}

namespace {

// Orthographic elements map clip space to world affinely, so the sign of the 3×3 linear part's
// determinant is the orientation everywhere. (Perspective elements need the Jacobian of the
// projective map; they arrive with local lights.)
float orientation(const glm::dmat4& m) {
    return glm::determinant(glm::dmat3(m)) * m[3][3] >= 0.0 ? 1.0f : -1.0f;
}

} // namespace

float shadowOrientation(const Float4x4& inverseViewProjection) {
    return orientation(toGlm(inverseViewProjection));
}

GpuLightConstants makeLightConstants(const LightDesc& light, const ShadowMapDesc* shadowDesc,
                                     uint32_t element, const VolumeDesc& volume, const Float3& eye) {
    GpuLightConstants c{};
    set(c.intensity, light.intensity.x, light.intensity.y, light.intensity.z, float(light.type));
    const Float3& axis =
        light.type == LightType::Directional ? light.directional.direction : light.spot.direction;
    const glm::dvec3 dir = normalized(axis);
    set(c.direction, float(dir.x), float(dir.y), float(dir.z), 0.0f);
    const Float3& p = light.local.position;
    set(c.position, float(double(p.x) - eye.x), float(double(p.y) - eye.y),
        float(double(p.z) - eye.z), light.type == LightType::Directional ? 0.0f : light.local.zFar);
    if (shadowDesc) {
        const ShadowMapElement& e = shadowDesc->elements[element];
        const glm::dmat4 viewProjection = cameraRelative(e.viewProjection, eye);
        const glm::dmat4 inv = glm::inverse(viewProjection);
        copy(c.shadowViewProjection, viewProjection);
        copy(c.shadowInverseViewProjection, inv);
        set(c.shadowParams, volume.depthBias, orientation(inv),
            shadowDesc->depth == ShadowDepth::Reversed ? 1.0f : 0.0f, 0.0f);
        set(c.shadowRect, float(e.offsetX), float(e.offsetY), float(e.width), float(e.height));
        const MeshPlan plan = planLightVolume(e, volume);
        set(c.meshParams, float(plan.cellsU), float(plan.cellsV), float(plan.strideNumerator),
            float(plan.strideDenominator));
        set(c.meshLod, volume.targetRayResolution, volume.flatTolerance,
            volume.prefilterShadowMap ? 1.0f : 0.0f, 0.0f);
    }
    set(c.shadowSplit, 0.0f, ShadowElement::kUnboundedSplit, 0.0f, 0.0f);
    return c;
}

Float3 viewForwardAxis(const Float4x4& viewProjection) {
    const glm::dmat4 m = toGlm(viewProjection);
    const glm::dvec3 w = glm::normalize(glm::dvec3(m[0][3], m[1][3], m[2][3]));
    return {float(w.x), float(w.y), float(w.z)};
}

void setShadowSplit(GpuLightConstants* c, const ShadowElement& element, const Float3& viewAxis) {
    set(c->shadowSplit, element.splitNear, element.splitFar, float(element.arrayLayer), 0.0f);
    set(c->viewAxis, viewAxis.x, viewAxis.y, viewAxis.z, 0.0f);
}

GpuCompositeConstants makeCompositeConstants(const PostprocessDesc& postprocess,
                                             uint32_t accumulationWidth,
                                             uint32_t accumulationHeight) {
    GpuCompositeConstants c{};
    if (postprocess.fog)
        set(c.fogLight, postprocess.fogLight.x, postprocess.fogLight.y, postprocess.fogLight.z, 0.0f);
    set(c.blend, postprocess.blendFactor, postprocess.temporalFactor, postprocess.filterThreshold,
        0.0f);
    set(c.accumulation, float(accumulationWidth), float(accumulationHeight),
        1.0f / float(accumulationWidth), 1.0f / float(accumulationHeight));
    return c;
}

} // namespace tyndall::detail
