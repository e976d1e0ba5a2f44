#include "validation.h"

#include "shadows/shadow_elements.h"

#include "tyndall/backend.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>

#include <glm/glm.hpp>

#include "tyndall/detail/matrix_conversion.h"
#include "view_geometry.h"

namespace tyndall::detail {
namespace {

// printf arguments of a Float3: "(%.9g, %.9g, %.9g)".
#define TYNDALL_FLOAT3 "(%.9g, %.9g, %.9g)"
#define TYNDALL_FLOAT3_ARGS(v) double((v).x), double((v).y), double((v).z)

bool isFinite(const Float3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace

void Field::write(char* out, size_t size) const {
    if (index < 0)
        std::snprintf(out, size, "%s", name);
    else
        std::snprintf(out, size, "%s[%lld]%s", name, (long long)index, member);
}

void Validator::fail(const Field& field, const char* format, ...) {
    ok_ = false;
    if (!diagnostics_.callback) return;
    char path[256], problem[kMessageChars];
    field.write(path, sizeof path);
    va_list arguments;
    va_start(arguments, format);
    std::vsnprintf(problem, sizeof problem, format, arguments);
    va_end(arguments);
    diagnostics_.report(Severity::Error, "%s: %s", path, problem);
}

void Validator::finite(const Field& field, float value) {
    if (!std::isfinite(value)) fail(field, "= %.9g, must be finite", double(value));
}

void Validator::nonNegative(const Field& field, float value) {
    if (!std::isfinite(value) || value < 0.0f)
        fail(field, "= %.9g, must be finite and >= 0", double(value));
}

void Validator::positive(const Field& field, float value) {
    if (!std::isfinite(value) || value <= 0.0f)
        fail(field, "= %.9g, must be finite and > 0", double(value));
}

void Validator::range(const Field& field, float value, float lo, float hi, bool loOpen,
                      bool hiOpen) {
    const bool inside = std::isfinite(value) && (loOpen ? value > lo : value >= lo) &&
                        (hiOpen ? value < hi : value <= hi);
    if (!inside)
        fail(field, "= %.9g, must be in %s%.9g, %.9g%s", double(value), loOpen ? "(" : "[",
             double(lo), double(hi), hiOpen ? ")" : "]");
}

void Validator::finite(const Field& field, const Float3& value) {
    if (!isFinite(value)) fail(field, "= " TYNDALL_FLOAT3 ", must be finite", TYNDALL_FLOAT3_ARGS(value));
}

void Validator::nonNegative(const Field& field, const Float3& value) {
    if (!isFinite(value) || value.x < 0.0f || value.y < 0.0f || value.z < 0.0f)
        fail(field, "= " TYNDALL_FLOAT3 ", each channel must be finite and >= 0",
             TYNDALL_FLOAT3_ARGS(value));
}

void Validator::nonZeroDirection(const Field& field, const Float3& value) {
    const double length2 = double(value.x) * value.x + double(value.y) * value.y +
                           double(value.z) * value.z;
    if (!isFinite(value) || !(length2 > 1e-20))
        fail(field, "= " TYNDALL_FLOAT3 ", must be a finite non-zero direction",
             TYNDALL_FLOAT3_ARGS(value));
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

void Validator::invertible(const Field& field, const Float4x4& matrix) {
    for (float value : matrix.m)
        if (!std::isfinite(value)) {
            fail(field, "has a non-finite element (%.9g)", double(value));
            return;
        }
    if (!(determinantRatio(matrix) > kSingularRatio)) fail(field, "is singular (not invertible)");
}

void validate(Validator& v, const ContextDesc& d) {
    if (d.headerVersion >> 22 != TYNDALL_VERSION_MAJOR)
        v.fail("ContextDesc.headerVersion", "major version %u does not match the library's %u",
               d.headerVersion >> 22, uint32_t(TYNDALL_VERSION_MAJOR));
    if (d.framebufferWidth < 1 || d.framebufferWidth > 16384)
        v.fail("ContextDesc.framebufferWidth", "= %u, must be in [1, 16384]", d.framebufferWidth);
    if (d.framebufferHeight < 1 || d.framebufferHeight > 16384)
        v.fail("ContextDesc.framebufferHeight", "= %u, must be in [1, 16384]",
               d.framebufferHeight);
    if (uint32_t(d.downsample) > uint32_t(DownsampleMode::Quarter))
        v.fail("ContextDesc.downsample", "is not a DownsampleMode");
    if (d.msaaSamples != 1 && d.msaaSamples != 2 && d.msaaSamples != 4 && d.msaaSamples != 8)
        v.fail("ContextDesc.msaaSamples", "= %u, must be 1, 2, 4 or 8", d.msaaSamples);
    if (uint32_t(d.fillFallback) > uint32_t(DownsampleMode::Quarter))
        v.fail("ContextDesc.fillFallback", "is not a DownsampleMode");
    else if (d.fillFallback != DownsampleMode::Full && d.msaaSamples != 1)
        v.fail("ContextDesc.fillFallback", "must be Full with msaaSamples = %u (the fallback is "
               "single-sampled)", d.msaaSamples);
    if (d.maxLightsPerFrame < 1 || d.maxLightsPerFrame > 1024)
        v.fail("ContextDesc.maxLightsPerFrame", "= %u, must be in [1, 1024]",
               d.maxLightsPerFrame);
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

bool perspective(Validator& v, const char* field, const glm::dmat4& m) {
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
    char where[256] = "is not where viewProjection's clip x, y and w vanish";
    if (matrixEye(m, &matrixEyePoint))
        std::snprintf(where, sizeof where,
                      "lies %.9g m from the point where viewProjection's clip x, y and w vanish "
                      "(%.9g, %.9g, %.9g)",
                      glm::length(matrixEyePoint - eye), matrixEyePoint.x, matrixEyePoint.y,
                      matrixEyePoint.z);
    v.fail("ViewerDesc.eyePosition",
           "= " TYNDALL_FLOAT3 " %s (its eye; float precision allows %.9g m): pass the eye "
           "viewProjection was built for",
           TYNDALL_FLOAT3_ARGS(d.eyePosition), where, allowed);
    return false;
}

// A world → clip matrix as the shaders get it: rebased in double to the viewer's eye
// (cameraRelative, view_geometry.h) and stored in float, with its inverse where a
// shader takes that too. Finite and invertible as given is not enough: entries near the float
// range times the eye's coordinates overflow in the rebase, and a matrix of tiny entries passes
// the (scale-free) invertibility test with an inverse beyond float. Either would hand ±Inf to
// the shaders. `use` says which shader input it is, for the message.
bool fitsCameraRelative(const glm::dmat4& m, int* column, int* row, double* value) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!(std::abs(m[c][r]) <= double(std::numeric_limits<float>::max()))) {
                *column = c, *row = r, *value = m[c][r];
                return false;
            }
    return true;
}

void checkCameraRelative(Validator& v, const Field& field, const Float4x4& matrix,
                         const Float3& eye, bool inverse, const char* use) {
    const glm::dmat4 rebased = cameraRelative(matrix, eye);
    int column = 0, row = 0;
    double value = 0.0;
    const char* which = nullptr;
    if (!fitsCameraRelative(rebased, &column, &row, &value))
        which = "its";
    else if (inverse && !fitsCameraRelative(glm::inverse(rebased), &column, &row, &value))
        which = "its inverse's";
    if (!which) return;
    v.fail(field,
           "rebased to the eye " TYNDALL_FLOAT3 " for %s: %s element [column %d][row %d] = %.9g "
           "is beyond float (pass matrices in the viewer's world frame, at a scale float clip "
           "space can hold)",
           TYNDALL_FLOAT3_ARGS(eye), use, which, column, row, value);
}

// Where a plane lies on the view axis, in words, into out.
const char* planeText(const AxisPlane& plane, double zNear, char* out, size_t size) {
    if (!plane.found) return "nowhere on the view axis";
    if (plane.s == 0.0) return "at infinity";
    if (plane.s < 0.0) return "behind the eye";
    std::snprintf(out, size, "at %.9g m", zNear / plane.s);
    return out;
}

// Un-projects the view axis at the convention's near and far depths and compares the view
// depths found with zNear and zFar (or infinity), as s = zNear / D: float rounding of the matrix
// bounds s's error absolutely (AxisPlane), and the declared zNear, zFar carry u relative each.
void checkDepthPlanes(Validator& v, const char* field, const ViewerDesc& d,
                      const glm::dmat4& clipFromEye, const double (&rowScale)[4]) {
    const DepthConvention convention = d.depthConvention;
    const double zNear = d.zNear, zFar = d.zFar;
    const double slack = kMatrixRoundings * kFloatUnit;
    const double nearDepth = nearPlaneDepth(convention), farDepth = farPlaneDepth(convention);
    const AxisPlane nearPlane = axisPlane(clipFromEye, rowScale, zNear, nearDepth);
    char text[64];
    if (!nearPlane.found || !(std::abs(nearPlane.s - 1.0) <= nearPlane.tolerance + slack))
        v.fail(field,
               "its near plane (depth %.9g) is %s along the view axis, but zNear = %.9g m and %s "
               "puts depth %.9g there",
               nearDepth, planeText(nearPlane, zNear, text, sizeof text), zNear,
               toString(convention), nearDepth);
    const bool infinite = isInfinite(convention);
    const double expected = infinite ? 0.0 : zNear / zFar;
    const AxisPlane farPlane = axisPlane(clipFromEye, rowScale, zNear, farDepth);
    if (farPlane.found &&
        std::abs(farPlane.s - expected) <= farPlane.tolerance + slack * zNear / zFar)
        return;
    const bool hint = !infinite && farPlane.found && std::abs(farPlane.s) <= farPlane.tolerance;
    char expectedText[64] = "at infinity";
    if (!infinite) std::snprintf(expectedText, sizeof expectedText, "at zFar = %.9g m", zFar);
    v.fail(field, "its far plane (depth %.9g) is %s along the view axis, but %s puts it %s%s%s",
           farDepth, planeText(farPlane, zNear, text, sizeof text), toString(convention),
           expectedText, hint ? "; for an infinite projection declare " : "",
           hint ? toString(isReversed(convention) ? DepthConvention::ReversedInfinite
                                                  : DepthConvention::StandardInfinite)
                : "");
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
               "(x %u, y %u, width %u, height %u) reaches past the context's %u x %u framebuffer "
               "(x + width = %llu, y + height = %llu)",
               d.viewport.x, d.viewport.y, d.viewport.width, d.viewport.height, framebufferWidth,
               framebufferHeight, (unsigned long long)right, (unsigned long long)bottom);
    v.range("ViewerDesc.jitterX", d.jitterX, -1.0f, 1.0f, false, false);
    v.range("ViewerDesc.jitterY", d.jitterY, -1.0f, 1.0f, false, false);
    v.invertible("ViewerDesc.previousViewProjection", d.previousViewProjection);
    if (usable(d.previousViewProjection) && isFinite(d.eyePosition))
        checkCameraRelative(v, "ViewerDesc.previousViewProjection", d.previousViewProjection,
                            d.eyePosition, false, "the temporal filter's reprojection");
    v.positive("ViewerDesc.zNear", d.zNear);
    v.positive("ViewerDesc.zFar", d.zFar);
    // The planes are compared with the matrices only for a valid convention, zNear and zFar.
    bool planes = std::isfinite(d.zNear) && d.zNear > 0.0f && std::isfinite(d.zFar) &&
                  d.zFar > 0.0f;
    if (uint32_t(d.depthConvention) > uint32_t(DepthConvention::StandardInfinite)) {
        v.fail("ViewerDesc.depthConvention", "is not a DepthConvention");
        planes = false;
    } else if (planes && d.zFar <= d.zNear) {
        v.fail("ViewerDesc.zFar", "= %.9g, must be > zNear (%.9g)", double(d.zFar),
               double(d.zNear));
        planes = false;
    } else if (planes && double(d.zFar) > kMaxViewDistance) {
        v.fail("ViewerDesc.zFar",
               "= %.9g m, must be <= %.9g (with an infinite projection zFar is the sky distance, "
               "where the medium ends, not infinity)",
               double(d.zFar), kMaxViewDistance);
        planes = false;
    } else if (planes && !isReversed(d.depthConvention) &&
               double(d.zFar) / double(d.zNear) > kMaxStandardDepthRatio) {
        v.fail("ViewerDesc.zFar",
               "zFar / zNear = %.9g exceeds %.9g (2^17) for %s: fp32 depth resolves the view "
               "depth at its far plane only to 2^-24 · zFar / zNear; use a reversed "
               "DepthConvention",
               double(d.zFar) / double(d.zNear), kMaxStandardDepthRatio,
               toString(d.depthConvention));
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
        v.fail("MediumDesc.phaseTermCount", "= %u, must be in [0, %u]", d.phaseTermCount,
               kMaxPhaseTerms);
        return;
    }
    for (uint32_t i = 0; i < d.phaseTermCount; ++i) {
        const char* terms = "MediumDesc.phaseTerms";
        const PhaseTerm& t = d.phaseTerms[i];
        if (uint32_t(t.function) > uint32_t(PhaseFunction::MieMurky))
            v.fail({terms, i, ".function"}, "is not a PhaseFunction");
        v.nonNegative({terms, i, ".density"}, t.density);
        if (t.function == PhaseFunction::HenyeyGreenstein)
            v.range({terms, i, ".eccentricity"}, t.eccentricity, -kMaxEccentricity,
                    kMaxEccentricity, false, false);
    }
    // The extinction the shaders take, summed in float as makeViewConstants sums it: finite
    // coefficients can still overflow together (two terms of 3e38), and an infinite σt makes
    // (1 − e^{−σt d}) / σt a NaN.
    Float3 sigmaT = d.absorption;
    for (uint32_t i = 0; i < d.phaseTermCount; ++i) {
        const Float3& density = d.phaseTerms[i].density;
        sigmaT.x += density.x, sigmaT.y += density.y, sigmaT.z += density.z;
    }
    if (v.ok() && !(std::isfinite(sigmaT.x) && std::isfinite(sigmaT.y) && std::isfinite(sigmaT.z)))
        v.fail("MediumDesc.phaseTerms", "densities and absorption sum to an infinite extinction "
                                        "(absorption + the densities must stay finite in float)");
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
        v.fail("LightDesc.local.zFar", "= %.9g, must be > zNear (%.9g)", double(l.zFar),
               double(l.zNear));
    if (uint32_t(l.attenuation) > uint32_t(AttenuationMode::Polynomial))
        v.fail("LightDesc.local.attenuation", "is not an AttenuationMode");
    for (uint32_t i = 0; i < 3; ++i)
        v.finite({"LightDesc.local.attenuationFactors", i}, l.attenuationFactors[i]);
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
        if (lo == hi)
            v.fail("ShadowMapDesc.elementCount", "= %u, this layout takes %u", d.elementCount, lo);
        else
            v.fail("ShadowMapDesc.elementCount", "= %u, this layout takes [%u, %u]",
                   d.elementCount, lo, hi);
        return;
    }
    const bool layered = d.layout == ShadowMapLayout::CascadedArray || d.layout == ShadowMapLayout::Cube;
    for (uint32_t i = 0; i < d.elementCount; ++i) {
        const char* elements = "ShadowMapDesc.elements";
        const ShadowMapElement& e = d.elements[i];
        v.invertible({elements, i, ".viewProjection"}, e.viewProjection);
        if (e.width == 0) v.fail({elements, i, ".width"}, "= 0, must be > 0");
        if (e.height == 0) v.fail({elements, i, ".height"}, "= 0, must be > 0");
        if (uint64_t(e.offsetX) + e.width > d.width)
            v.fail({elements, i, ".offsetX"}, "offsetX + width = %llu exceeds ShadowMapDesc.width %u",
                   (unsigned long long)(uint64_t(e.offsetX) + e.width), d.width);
        if (uint64_t(e.offsetY) + e.height > d.height)
            v.fail({elements, i, ".offsetY"},
                   "offsetY + height = %llu exceeds ShadowMapDesc.height %u",
                   (unsigned long long)(uint64_t(e.offsetY) + e.height), d.height);
        if (!layered && e.arrayLayer != 0)
            v.fail({elements, i, ".arrayLayer"}, "= %u, must be 0 for this layout", e.arrayLayer);
    }
    validateLayout(v, d);
}

void validate(Validator& v, const LightDesc& light, const ShadowMapDesc* shadowMap) {
    validate(v, light);
    if (!shadowMap) return;
    validate(v, *shadowMap);
    if (v.ok()) validateLightLayout(v, light, *shadowMap);
}

void validateCameraRelative(Validator& v, const ShadowMapDesc* shadowMap, const Float3& eye) {
    // GpuLightConstants::position, a local light relative to the eye, needs no check: the
    // viewer's invertibility test already bounds the eye (a translation column past ~1e12 m makes
    // viewProjection singular by the scale-free ratio), so position − eye stays within float.
    if (!shadowMap) return;
    for (uint32_t i = 0; i < shadowMap->elementCount && i < kMaxShadowElements; ++i)
        checkCameraRelative(v, {"ShadowMapDesc.elements", i, ".viewProjection"},
                            shadowMap->elements[i].viewProjection, eye, true,
                            "the light constants' shadowViewProjection");
}

void validate(Validator& v, const VolumeDesc& d) {
    v.range("VolumeDesc.targetRayResolution", d.targetRayResolution, 0.0f, 64.0f, false, false);
    if (d.maxMeshResolution < 1 || d.maxMeshResolution > kMaxVolumeMeshCells)
        v.fail("VolumeDesc.maxMeshResolution", "= %u, must be in [1, %u]", d.maxMeshResolution,
               kMaxVolumeMeshCells);
    v.range("VolumeDesc.depthBias", d.depthBias, 0.0f, 1.0f, false, true);
    v.range("VolumeDesc.flatTolerance", d.flatTolerance, 0.0f, 0.01f, false, false);
    v.range("VolumeDesc.twistTolerance", d.twistTolerance, 0.0f, 1.0f, false, false);
    v.range("VolumeDesc.twistFillBudget", d.twistFillBudget, 0.0f, 1e6f, false, false);
    v.range("VolumeDesc.fillBudget", d.fillBudget, 0.0f, 1e6f, false, false);
    if (uint32_t(d.tessellationQuality) > uint32_t(TessellationQuality::High))
        v.fail("VolumeDesc.tessellationQuality", "is not a TessellationQuality");
    v.range("VolumeDesc.solverErrorBudget", d.solverErrorBudget, 0.0f, 1.0f, true, false);
    if (d.integrationPanels < 2 || d.integrationPanels > 64 || (d.integrationPanels & 1u))
        v.fail("VolumeDesc.integrationPanels", "= %u, must be even and in [2, 64]",
               d.integrationPanels);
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
