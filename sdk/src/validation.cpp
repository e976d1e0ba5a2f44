#include "validation.h"

#include "tyndall/backend.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/glm.hpp>

#include "matrix_conversion.h"
#include "view_geometry.h"

namespace tyndall::detail {
namespace {

std::string show(double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.9g", value);
    return buffer;
}

std::string show(const Float3& v) {
    return "(" + show(v.x) + ", " + show(v.y) + ", " + show(v.z) + ")";
}

std::string indexed(const std::string& field, uint32_t index) {
    return field + "[" + std::to_string(index) + "]";
}

bool isFinite(const Float3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace

void Validator::fail(const std::string& field, const std::string& problem) {
    ok_ = false;
    diagnostics_.report(Severity::Error, field + ": " + problem);
}

void Validator::finite(const std::string& field, float value) {
    if (!std::isfinite(value)) fail(field, "= " + show(value) + ", must be finite");
}

void Validator::nonNegative(const std::string& field, float value) {
    if (!std::isfinite(value) || value < 0.0f)
        fail(field, "= " + show(value) + ", must be finite and >= 0");
}

void Validator::positive(const std::string& field, float value) {
    if (!std::isfinite(value) || value <= 0.0f)
        fail(field, "= " + show(value) + ", must be finite and > 0");
}

void Validator::range(const std::string& field, float value, float lo, float hi, bool loOpen,
                      bool hiOpen) {
    const bool inside = std::isfinite(value) && (loOpen ? value > lo : value >= lo) &&
                        (hiOpen ? value < hi : value <= hi);
    if (!inside)
        fail(field, "= " + show(value) + ", must be in " + (loOpen ? "(" : "[") + show(lo) + ", " +
                        show(hi) + (hiOpen ? ")" : "]"));
}

void Validator::finite(const std::string& field, const Float3& value) {
    if (!isFinite(value)) fail(field, "= " + show(value) + ", must be finite");
}

void Validator::nonNegative(const std::string& field, const Float3& value) {
    if (!isFinite(value) || value.x < 0.0f || value.y < 0.0f || value.z < 0.0f)
        fail(field, "= " + show(value) + ", each channel must be finite and >= 0");
}

void Validator::nonZeroDirection(const std::string& field, const Float3& value) {
    const double length2 = double(value.x) * value.x + double(value.y) * value.y +
                           double(value.z) * value.z;
    if (!isFinite(value) || !(length2 > 1e-20))
        fail(field, "= " + show(value) + ", must be a finite non-zero direction");
}

double determinantRatio(const Float4x4& matrix) {
    glm::dmat4 m;
    double columnProduct = 1.0;
    for (int c = 0; c < 4; ++c) {
        double norm2 = 0.0;
        for (int r = 0; r < 4; ++r) {
            m[c][r] = matrix.m[c * 4 + r];
            norm2 += m[c][r] * m[c][r];
        }
        columnProduct *= std::sqrt(norm2);
    }
    if (!(columnProduct > 0.0) || !std::isfinite(columnProduct)) return 0.0;
    return std::abs(glm::determinant(m)) / columnProduct;
}

void Validator::invertible(const std::string& field, const Float4x4& matrix) {
    for (float value : matrix.m)
        if (!std::isfinite(value)) {
            fail(field, "has a non-finite element (" + show(value) + ")");
            return;
        }
    if (!(determinantRatio(matrix) > kSingularRatio)) fail(field, "is singular (not invertible)");
}

void validate(Validator& v, const ContextDesc& d) {
    if (d.headerVersion >> 22 != TYNDALL_VERSION_MAJOR)
        v.fail("ContextDesc.headerVersion", "major version " + std::to_string(d.headerVersion >> 22) +
                                                " does not match the library's " +
                                                std::to_string(TYNDALL_VERSION_MAJOR));
    if (d.framebufferWidth < 1 || d.framebufferWidth > 16384)
        v.fail("ContextDesc.framebufferWidth",
               "= " + std::to_string(d.framebufferWidth) + ", must be in [1, 16384]");
    if (d.framebufferHeight < 1 || d.framebufferHeight > 16384)
        v.fail("ContextDesc.framebufferHeight",
               "= " + std::to_string(d.framebufferHeight) + ", must be in [1, 16384]");
    if (uint32_t(d.downsample) > uint32_t(DownsampleMode::Quarter))
        v.fail("ContextDesc.downsample", "is not a DownsampleMode");
    if (d.msaaSamples != 1 && d.msaaSamples != 2 && d.msaaSamples != 4 && d.msaaSamples != 8)
        v.fail("ContextDesc.msaaSamples",
               "= " + std::to_string(d.msaaSamples) + ", must be 1, 2, 4 or 8");
    if (d.maxLightsPerFrame < 1 || d.maxLightsPerFrame > 1024)
        v.fail("ContextDesc.maxLightsPerFrame",
               "= " + std::to_string(d.maxLightsPerFrame) + ", must be in [1, 1024]");
    const AllocationCallbacks& a = d.allocator;
    const bool none = !a.allocate && !a.free;
    const bool all = a.allocate && a.free;
    if (!none && !all) v.fail("ContextDesc.allocator", "must set both allocate and free, or neither");
}

namespace {

bool usable(const Float4x4& matrix) {
    for (float value : matrix.m)
        if (!std::isfinite(value)) return false;
    return determinantRatio(matrix) > kSingularRatio;
}

glm::dvec4 row(const glm::dmat4& m, int i) { return {m[0][i], m[1][i], m[2][i], m[3][i]}; }

bool perspective(Validator& v, const std::string& field, const glm::dmat4& m) {
    if (glm::dvec3(row(m, 3)) != glm::dvec3(0.0)) return true;
    v.fail(field, "is orthographic (its clip w does not depend on the position): view rays start "
                  "at the eye, so only perspective projections are supported");
    return false;
}

// The eye is where clip x, y and w vanish. Each residual r_i · (eye, 1) of a float matrix built
// for that eye is at most kMatrixRoundings · u times the magnitude of its terms (view_geometry.h);
// zNear adds a floor for an eye at the origin (an error below 16 u · zNear moves no distance the
// view can show by more than 16 u relative).
bool checkEye(Validator& v, const ViewerDesc& d, const glm::dmat4& m, double zNear) {
    const glm::dvec3 eye(d.eyePosition.x, d.eyePosition.y, d.eyePosition.z);
    bool agrees = true;
    double allowed = 0.0;
    for (int i : {0, 1, 3}) {
        const glm::dvec4 r = row(m, i);
        const double length = glm::length(glm::dvec3(r));
        if (!(length > 0.0)) continue;
        const double terms = std::abs(r.x * eye.x) + std::abs(r.y * eye.y) +
                             std::abs(r.z * eye.z) + std::abs(r.w) + length * zNear;
        const double tolerance = kMatrixRoundings * kFloatUnit * terms / length; // metres
        const double distance = std::abs(glm::dot(r, glm::dvec4(eye, 1.0))) / length;
        allowed = std::max(allowed, tolerance);
        agrees = agrees && distance <= tolerance;
    }
    if (agrees) return true;
    glm::dvec3 matrixEyePoint;
    std::string where = "is not where viewProjection's clip x, y and w vanish";
    if (matrixEye(m, &matrixEyePoint))
        where = "lies " + show(glm::length(matrixEyePoint - eye)) +
                " m from the point where viewProjection's clip x, y and w vanish " +
                show(Float3{float(matrixEyePoint.x), float(matrixEyePoint.y),
                            float(matrixEyePoint.z)});
    v.fail("ViewerDesc.eyePosition", "= " + show(d.eyePosition) + " " + where +
                                         " (its eye; float precision allows " + show(allowed) +
                                         " m): pass the eye viewProjection was built for");
    return false;
}

std::string planeText(const AxisPlane& plane, double zNear) {
    if (!plane.found) return "nowhere on the view axis";
    if (plane.s == 0.0) return "at infinity";
    if (plane.s < 0.0) return "behind the eye";
    return "at " + show(zNear / plane.s) + " m";
}

// Un-projects the view axis at the convention's near and far depths and compares the view
// depths found with zNear and zFar (or infinity), as s = zNear / D: float rounding of the matrix
// bounds s's error absolutely (AxisPlane), and the declared zNear, zFar carry u relative each.
void checkDepthPlanes(Validator& v, const std::string& field, const ViewerDesc& d,
                      const glm::dmat4& clipFromEye, const double (&rowScale)[4]) {
    const DepthConvention convention = d.depthConvention;
    const double zNear = d.zNear, zFar = d.zFar;
    const double slack = kMatrixRoundings * kFloatUnit;
    const double nearDepth = nearPlaneDepth(convention), farDepth = farPlaneDepth(convention);
    const AxisPlane nearPlane = axisPlane(clipFromEye, rowScale, zNear, nearDepth);
    if (!nearPlane.found || !(std::abs(nearPlane.s - 1.0) <= nearPlane.tolerance + slack))
        v.fail(field, "its near plane (depth " + show(nearDepth) + ") is " +
                          planeText(nearPlane, zNear) + " along the view axis, but zNear = " +
                          show(zNear) + " m and " + toString(convention) + " puts depth " +
                          show(nearDepth) + " there");
    const bool infinite = isInfinite(convention);
    const double expected = infinite ? 0.0 : zNear / zFar;
    const AxisPlane farPlane = axisPlane(clipFromEye, rowScale, zNear, farDepth);
    if (farPlane.found &&
        std::abs(farPlane.s - expected) <= farPlane.tolerance + slack * zNear / zFar)
        return;
    std::string hint;
    if (!infinite && farPlane.found && std::abs(farPlane.s) <= farPlane.tolerance)
        hint = "; for an infinite projection declare " +
               std::string(toString(isReversed(convention) ? DepthConvention::ReversedInfinite
                                                           : DepthConvention::StandardInfinite));
    v.fail(field, "its far plane (depth " + show(farDepth) + ") is " + planeText(farPlane, zNear) +
                      " along the view axis, but " + toString(convention) + " puts it " +
                      (infinite ? std::string("at infinity") : "at zFar = " + show(zFar) + " m") +
                      hint);
}

} // namespace

void validate(Validator& v, const ViewerDesc& d, uint32_t framebufferWidth,
              uint32_t framebufferHeight) {
    v.invertible("ViewerDesc.projection", d.projection);
    v.invertible("ViewerDesc.viewProjection", d.viewProjection);
    v.finite("ViewerDesc.eyePosition", d.eyePosition);
    if (d.viewport.width == 0) v.fail("ViewerDesc.viewport.width", "= 0, must be > 0");
    if (d.viewport.height == 0) v.fail("ViewerDesc.viewport.height", "= 0, must be > 0");
    const uint64_t right = uint64_t(d.viewport.x) + d.viewport.width;
    const uint64_t bottom = uint64_t(d.viewport.y) + d.viewport.height;
    if (right > framebufferWidth || bottom > framebufferHeight)
        v.fail("ViewerDesc.viewport",
               "(x " + std::to_string(d.viewport.x) + ", y " + std::to_string(d.viewport.y) +
                   ", width " + std::to_string(d.viewport.width) + ", height " +
                   std::to_string(d.viewport.height) + ") reaches past the context's " +
                   std::to_string(framebufferWidth) + " x " + std::to_string(framebufferHeight) +
                   " framebuffer (x + width = " + std::to_string(right) +
                   ", y + height = " + std::to_string(bottom) + ")");
    v.range("ViewerDesc.jitterX", d.jitterX, -1.0f, 1.0f, false, false);
    v.range("ViewerDesc.jitterY", d.jitterY, -1.0f, 1.0f, false, false);
    v.invertible("ViewerDesc.previousViewProjection", d.previousViewProjection);
    v.positive("ViewerDesc.zNear", d.zNear);
    v.positive("ViewerDesc.zFar", d.zFar);
    // The planes are compared with the matrices only for a valid convention, zNear and zFar.
    bool planes = std::isfinite(d.zNear) && d.zNear > 0.0f && std::isfinite(d.zFar) &&
                  d.zFar > 0.0f;
    if (uint32_t(d.depthConvention) > uint32_t(DepthConvention::StandardInfinite)) {
        v.fail("ViewerDesc.depthConvention", "is not a DepthConvention");
        planes = false;
    } else if (planes && d.zFar <= d.zNear) {
        v.fail("ViewerDesc.zFar", "= " + show(d.zFar) + ", must be > zNear (" + show(d.zNear) + ")");
        planes = false;
    } else if (planes && double(d.zFar) > kMaxViewDistance) {
        v.fail("ViewerDesc.zFar", "= " + show(d.zFar) + " m, must be <= " + show(kMaxViewDistance) +
                                      " (with an infinite projection zFar is the sky distance, "
                                      "where the medium ends, not infinity)");
        planes = false;
    } else if (planes && !isReversed(d.depthConvention) &&
               double(d.zFar) / double(d.zNear) > kMaxStandardDepthRatio) {
        v.fail("ViewerDesc.zFar",
               "zFar / zNear = " + show(double(d.zFar) / double(d.zNear)) + " exceeds " +
                   show(kMaxStandardDepthRatio) + " (2^17) for " + toString(d.depthConvention) +
                   ": fp32 depth resolves the view depth at its far plane only to 2^-24 · zFar / "
                   "zNear; use a reversed DepthConvention");
        planes = false;
    }

    if (usable(d.projection)) {
        const glm::dmat4 p = toGlm(d.projection);
        if (perspective(v, "ViewerDesc.projection", p) && planes) {
            double rowScale[4];
            for (int i = 0; i < 4; ++i) rowScale[i] = std::abs(p[3][i]);
            checkDepthPlanes(v, "ViewerDesc.projection", d, p, rowScale);
        }
    }
    if (!usable(d.viewProjection) || !isFinite(d.eyePosition)) return;
    const glm::dmat4 m = toGlm(d.viewProjection);
    if (!perspective(v, "ViewerDesc.viewProjection", m)) return;
    const double zNearFloor = std::isfinite(d.zNear) && d.zNear > 0.0f ? d.zNear : 0.0;
    // The rebased matrix below is meaningless with the wrong eye.
    if (!checkEye(v, d, m, zNearFloor) || !planes) return;
    // Rebased to the eye in double, as the frame plan does: the planes the shaders see.
    const glm::dvec3 eye(d.eyePosition.x, d.eyePosition.y, d.eyePosition.z);
    glm::dmat4 translate(1.0);
    translate[3] = glm::dvec4(eye, 1.0);
    double rowScale[4];
    for (int i = 0; i < 4; ++i) {
        const glm::dvec4 r = row(m, i);
        rowScale[i] =
            std::abs(r.x * eye.x) + std::abs(r.y * eye.y) + std::abs(r.z * eye.z) + std::abs(r.w);
    }
    checkDepthPlanes(v, "ViewerDesc.viewProjection", d, m * translate, rowScale);
}

void validate(Validator& v, const MediumDesc& d) {
    v.nonNegative("MediumDesc.absorption", d.absorption);
    if (d.phaseTermCount > kMaxPhaseTerms) {
        v.fail("MediumDesc.phaseTermCount", "= " + std::to_string(d.phaseTermCount) +
                                                ", must be in [0, " +
                                                std::to_string(kMaxPhaseTerms) + "]");
        return;
    }
    for (uint32_t i = 0; i < d.phaseTermCount; ++i) {
        const std::string term = indexed("MediumDesc.phaseTerms", i);
        const PhaseTerm& t = d.phaseTerms[i];
        if (uint32_t(t.function) > uint32_t(PhaseFunction::MieMurky))
            v.fail(term + ".function", "is not a PhaseFunction");
        v.nonNegative(term + ".density", t.density);
        if (t.function == PhaseFunction::HenyeyGreenstein)
            v.range(term + ".eccentricity", t.eccentricity, -kMaxEccentricity, kMaxEccentricity,
                    false, false);
    }
}

void validate(Validator& v, const LightDesc& d) {
    if (uint32_t(d.type) > uint32_t(LightType::Omni)) {
        v.fail("LightDesc.type", "is not a LightType");
        return;
    }
    v.nonNegative("LightDesc.intensity", d.intensity);
    if (d.type == LightType::Directional) {
        v.nonZeroDirection("LightDesc.directional.direction", d.directional.direction);
        return;
    }
    const LocalLight& l = d.local;
    v.finite("LightDesc.local.position", l.position);
    v.positive("LightDesc.local.zNear", l.zNear);
    v.positive("LightDesc.local.zFar", l.zFar);
    if (std::isfinite(l.zNear) && std::isfinite(l.zFar) && l.zFar <= l.zNear)
        v.fail("LightDesc.local.zFar", "= " + show(l.zFar) + ", must be > zNear (" + show(l.zNear) + ")");
    if (uint32_t(l.attenuation) > uint32_t(AttenuationMode::Polynomial))
        v.fail("LightDesc.local.attenuation", "is not an AttenuationMode");
    for (uint32_t i = 0; i < 3; ++i)
        v.finite(indexed("LightDesc.local.attenuationFactors", i), l.attenuationFactors[i]);
    if (d.type == LightType::Spot) {
        v.nonZeroDirection("LightDesc.spot.direction", d.spot.direction);
        v.range("LightDesc.spot.cosOuter", d.spot.cosOuter, 0.0f, 1.0f, true, true);
        if (uint32_t(d.spot.falloff) > uint32_t(SpotFalloffMode::Variable))
            v.fail("LightDesc.spot.falloff", "is not a SpotFalloffMode");
        if (d.spot.falloff == SpotFalloffMode::Variable)
            v.positive("LightDesc.spot.falloffPower", d.spot.falloffPower);
    }
}

void validate(Validator& v, const ShadowMapDesc& d) {
    if (uint32_t(d.layout) > uint32_t(ShadowMapLayout::Cube)) {
        v.fail("ShadowMapDesc.layout", "is not a ShadowMapLayout");
        return;
    }
    if (uint32_t(d.depth) > uint32_t(ShadowDepth::Reversed))
        v.fail("ShadowMapDesc.depth", "is not a ShadowDepth");
    if (d.width == 0) v.fail("ShadowMapDesc.width", "= 0, must be > 0");
    if (d.height == 0) v.fail("ShadowMapDesc.height", "= 0, must be > 0");

    uint32_t lo = 1, hi = 1;
    switch (d.layout) {
    case ShadowMapLayout::Single: break;
    case ShadowMapLayout::CascadedAtlas:
    case ShadowMapLayout::CascadedArray: hi = kMaxShadowCascades; break;
    case ShadowMapLayout::DualParaboloid: lo = hi = 2; break;
    case ShadowMapLayout::Cube: lo = hi = 6; break;
    }
    if (d.elementCount < lo || d.elementCount > hi) {
        v.fail("ShadowMapDesc.elementCount",
               "= " + std::to_string(d.elementCount) + ", this layout takes " +
                   (lo == hi ? std::to_string(lo)
                             : "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]"));
        return;
    }
    const bool layered = d.layout == ShadowMapLayout::CascadedArray || d.layout == ShadowMapLayout::Cube;
    for (uint32_t i = 0; i < d.elementCount; ++i) {
        const std::string element = indexed("ShadowMapDesc.elements", i);
        const ShadowMapElement& e = d.elements[i];
        v.invertible(element + ".viewProjection", e.viewProjection);
        if (e.width == 0) v.fail(element + ".width", "= 0, must be > 0");
        if (e.height == 0) v.fail(element + ".height", "= 0, must be > 0");
        if (uint64_t(e.offsetX) + e.width > d.width)
            v.fail(element + ".offsetX", "offsetX + width = " + std::to_string(uint64_t(e.offsetX) + e.width) +
                                             " exceeds ShadowMapDesc.width " + std::to_string(d.width));
        if (uint64_t(e.offsetY) + e.height > d.height)
            v.fail(element + ".offsetY", "offsetY + height = " + std::to_string(uint64_t(e.offsetY) + e.height) +
                                             " exceeds ShadowMapDesc.height " + std::to_string(d.height));
        if (!layered && e.arrayLayer != 0)
            v.fail(element + ".arrayLayer", "= " + std::to_string(e.arrayLayer) +
                                                ", must be 0 for this layout");
    }
}

void validate(Validator& v, const VolumeDesc& d) {
    v.range("VolumeDesc.targetRayResolution", d.targetRayResolution, 0.0f, 64.0f, false, false);
    if (d.maxMeshResolution < 1 || d.maxMeshResolution > kMaxVolumeMeshCells)
        v.fail("VolumeDesc.maxMeshResolution", "= " + std::to_string(d.maxMeshResolution) +
                                                   ", must be in [1, " +
                                                   std::to_string(kMaxVolumeMeshCells) + "]");
    v.range("VolumeDesc.depthBias", d.depthBias, 0.0f, 1.0f, false, true);
    v.range("VolumeDesc.flatTolerance", d.flatTolerance, 0.0f, 0.01f, false, false);
    if (uint32_t(d.tessellationQuality) > uint32_t(TessellationQuality::High))
        v.fail("VolumeDesc.tessellationQuality", "is not a TessellationQuality");
}

void validate(Validator& v, const PostprocessDesc& d) {
    v.range("PostprocessDesc.temporalFactor", d.temporalFactor, 0.0f, 1.0f, false, true);
    v.positive("PostprocessDesc.filterThreshold", d.filterThreshold);
    if (uint32_t(d.upsampleQuality) > uint32_t(UpsampleQuality::Bilateral))
        v.fail("PostprocessDesc.upsampleQuality", "is not an UpsampleQuality");
    if (d.fog) v.nonNegative("PostprocessDesc.fogLight", d.fogLight);
    v.range("PostprocessDesc.blendFactor", d.blendFactor, 0.0f, 1.0f, false, false);
}

} // namespace tyndall::detail
