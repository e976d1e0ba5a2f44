#include "frame_plan.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "tyndall/detail/matrix_conversion.h"
#include "view_geometry.h"
#include "volume/light_volume_plan.h"

namespace tyndall::detail {
namespace {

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
        // g is ignored (and unvalidated) for the functions other than Henyey-Greenstein: 0 then.
        const float g = t.function == PhaseFunction::HenyeyGreenstein ? t.eccentricity : 0.0f;
        set(c.phaseParams[i], g, 0.0f, 0.0f, 0.0f);
    }
    set(c.extinction, sigmaT.x, sigmaT.y, sigmaT.z, 0.0f);
    set(c.mediumParams, float(medium.phaseTermCount), 0.0f, 0.0f, 0.0f);
    return c;
}

namespace {

// The sign of the Jacobian determinant of the element's clip → world map, the same everywhere:
// for a projective map p = (M c)_xyz / (M c)_w it is det(M) / w⁴, so the sign of det(M) (an
// orthographic M: det of its 3×3 part times m33). A paraboloid element's map is the affine
// view → world M after (x, y, depth) → r d(x, y), whose Jacobian 4 r² (zFar − zNear) / (1 + x² +
// y²)³ is positive: again the sign of det(M).
float orientation(const glm::dmat4& m) { return glm::determinant(m) >= 0.0 ? 1.0f : -1.0f; }

} // namespace

float fillBoundViews(float fillBudget, const Viewport& viewport, uint32_t accumulationFactor) {
    const double f = double(accumulationFactor);
    const double pixels = (double(viewport.width) / f) * (double(viewport.height) / f);
    if (!(fillBudget > 0.0f) || !(pixels > 0.0)) return 0.0f;
    return float(double(fillBudget) * 1e6 / pixels);
}

float shadowOrientation(const Float4x4& inverseViewProjection) {
    return orientation(toGlm(inverseViewProjection));
}

GpuLightConstants makeLightConstants(const LightDesc& light, const ShadowMapDesc* shadowDesc,
                                     uint32_t element, const VolumeDesc& volume, const Float3& eye,
                                     LightSolver solver, uint32_t fillFallbackFactor,
                                     float fillBoundViews) {
    GpuLightConstants c{};
    set(c.intensity, light.intensity.x, light.intensity.y, light.intensity.z, float(light.type));
    // An omni light has no axis: LightDesc::spot is ignored for it (unvalidated, any value), so
    // its direction is 0 rather than a normalized copy of an ignored field (finding 8).
    if (light.type == LightType::Omni) {
        set(c.direction, 0.0f, 0.0f, 0.0f, 0.0f);
    } else {
        const Float3& axis = light.type == LightType::Directional ? light.directional.direction
                                                                  : light.spot.direction;
        const glm::dvec3 dir = normalized(axis);
        set(c.direction, float(dir.x), float(dir.y), float(dir.z), 0.0f);
    }
    // A directional light's LightDesc::local is ignored (unvalidated, any value): its position
    // is 0 rather than an ignored field rebased.
    if (light.type == LightType::Directional) {
        set(c.position, 0.0f, 0.0f, 0.0f, 0.0f);
    } else {
        const Float3& p = light.local.position;
        set(c.position, float(double(p.x) - eye.x), float(double(p.y) - eye.y),
            float(double(p.z) - eye.z), light.local.zFar);
    }
    if (shadowDesc) {
        const ShadowMapElement& e = shadowDesc->elements[element];
        const glm::dmat4 viewProjection = cameraRelative(e.viewProjection, eye);
        const glm::dmat4 inv = glm::inverse(viewProjection);
        copy(c.shadowViewProjection, viewProjection);
        copy(c.shadowInverseViewProjection, inv);
        set(c.shadowParams, volume.depthBias, orientation(inv),
            shadowDesc->depth == ShadowDepth::Reversed ? 1.0f : 0.0f, 0.0f);
        set(c.shadowRect, float(e.offsetX), float(e.offsetY), float(e.width), float(e.height));
        const MeshPlan plan = planElementVolume(*shadowDesc, element, volume);
        set(c.meshParams, float(plan.cellsU), float(plan.cellsV), float(plan.strideNumerator),
            float(plan.strideDenominator));
        set(c.meshLod, volume.targetRayResolution, volume.flatTolerance,
            volume.prefilterShadowMap ? 1.0f : 0.0f, 0.0f);
        // Only a half-texel grid has midpoints to leave out (backend.h).
        const bool halfTexel = plan.strideNumerator == 1 && plan.strideDenominator == 2 &&
                               shadowDesc->layout != ShadowMapLayout::DualParaboloid;
        // The fill bound: directional lights with one shadow element, in a context with a
        // fallback to draw into. Not cascades: the bound is decided per element, one pass after
        // another, while the scene term it moves belongs to the whole light, so an element over
        // the bound could not take it along without the others.
        const bool bounded = light.type == LightType::Directional && fillFallbackFactor > 1 &&
                             fillBoundViews > 0.0f && shadowDesc->layout == ShadowMapLayout::Single;
        set(c.meshRefine, halfTexel ? volume.twistTolerance : 0.0f,
            volume.twistFillBudget > 0.0f ? volume.twistFillBudget : kUnlimitedFillBudget,
            bounded ? fillBoundViews : kUnlimitedFillBudget, float(fillFallbackFactor));
    }
    set(c.shadowSplit, 0.0f, ShadowElement::kUnboundedSplit, 0.0f, 0.0f);
    set(c.elementPlane, 0.0f, 0.0f, 0.0f, 1.0f);
    if (light.type == LightType::Directional) return c;

    const bool paraboloid = shadowDesc && shadowDesc->layout == ShadowMapLayout::DualParaboloid;
    set(c.localParams, light.local.zNear, light.local.zFar,
        !shadowDesc ? 2.0f : paraboloid ? 1.0f : 0.0f, float(solver));
    const bool spot = light.type == LightType::Spot;
    // falloffPower only where it is used (and validated): a Variable falloff's.
    const bool variable = spot && light.spot.falloff == SpotFalloffMode::Variable;
    set(c.spotParams, spot ? light.spot.cosOuter : -2.0f,
        spot ? float(light.spot.falloff) : float(SpotFalloffMode::None),
        variable ? light.spot.falloffPower : 1.0f, float(light.local.attenuation));
    const float* a = light.local.attenuationFactors;
    set(c.attenuation, a[0], a[1], a[2], float(volume.integrationPanels));
    if (paraboloid) {
        // Hemisphere 0 is z >= 0 of element 0's view space (the truth's split), hemisphere 1 the
        // rest: row z of element 0's camera-relative matrix, normalized, negated for element 1.
        const glm::dmat4 m = cameraRelative(shadowDesc->elements[0].viewProjection, eye);
        glm::dvec4 plane(m[0][2], m[1][2], m[2][2], m[3][2]);
        plane /= glm::length(glm::dvec3(plane));
        if (element != 0) plane = -plane;
        set(c.elementPlane, float(plane.x), float(plane.y), float(plane.z), float(plane.w));
        // A tile of constant paraboloid depth is a piece of a sphere, not of a plane: no tile is
        // merged into one quad (a negative tolerance).
        c.meshLod[1] = -1.0f;
        // Far vertices 1 / cos(a tile's half-diagonal angle) zFar out, so the far quad over a
        // tile keeps zFar from the light: (x, y) turn the direction by at most 2 rad per unit, a
        // texel is 2 / W units, a tile kVolumeTileCells cells of `stride` texels.
        const ShadowMapElement& e = shadowDesc->elements[element];
        const MeshPlan plan = planElementVolume(*shadowDesc, element, volume);
        const double stride = double(plan.strideNumerator) / double(plan.strideDenominator);
        const double halfDiagonal = std::sqrt(2.0) * 0.5 * kVolumeTileCells * stride * 4.0 /
                                    double(std::min(e.width, e.height));
        c.meshLod[3] = float(1.0 / std::cos(std::min(halfDiagonal, 1.3)));
    }
    return c;
}

Float3 viewForwardAxis(const Float4x4& viewProjection) {
    const glm::dmat4 m = toGlm(viewProjection);
    const glm::dvec3 w = glm::normalize(glm::dvec3(m[0][3], m[1][3], m[2][3]));
    return {float(w.x), float(w.y), float(w.z)};
}

double viewHalfDiagonal(const GpuViewConstants& view, const Float3& viewAxis) {
    glm::dmat4 inv;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) inv[c][r] = double(view.inverseViewProjection[4 * c + r]);
    const glm::dvec3 axis(viewAxis.x, viewAxis.y, viewAxis.z);
    const double farDepth = view.depthParams[2] > 0.5f ? 0.0 : 1.0;
    double widest = 0.0;
    for (int i = 0; i < 4; ++i) {
        // Homogeneous, so an infinite far plane (w = 0) still gives the direction.
        const glm::dvec4 q = inv * glm::dvec4(i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, farDepth, 1.0);
        const glm::dvec3 d = glm::normalize(glm::dvec3(q) * (q.w < 0.0 ? -1.0 : 1.0));
        widest = std::max(widest, std::acos(std::clamp(glm::dot(d, axis), -1.0, 1.0)));
    }
    return widest;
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
