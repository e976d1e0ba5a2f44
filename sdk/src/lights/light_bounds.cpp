#include "lights/light_bounds.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace tyndall::lights {
namespace {

enum class Hull { Visible, Invisible, Unbounded };

// The framebuffer rectangle [x0, x1) × [y0, y1) of `count` points' projections.
Hull project(const glm::dmat4& m, const glm::dvec3* points, int count, const Viewport& vp,
             double* x0, double* y0, double* x1, double* y1) {
    bool right = true, left = true, below = true, above = true, behind = true, nearEye = false;
    *x0 = *y0 = 1e300;
    *x1 = *y1 = -1e300;
    for (int i = 0; i < count; ++i) {
        const glm::dvec4 c = m * glm::dvec4(points[i], 1.0);
        right = right && c.x > c.w;
        left = left && c.x < -c.w;
        below = below && c.y > c.w;
        above = above && c.y < -c.w;
        behind = behind && c.w <= 0.0;
        if (!(c.w > 1e-9)) {
            nearEye = true;
            continue;
        }
        const double fx = vp.x + 0.5 * vp.width * (1.0 + c.x / c.w);
        const double fy = vp.y + 0.5 * vp.height * (1.0 + c.y / c.w);
        *x0 = std::min(*x0, fx), *x1 = std::max(*x1, fx);
        *y0 = std::min(*y0, fy), *y1 = std::max(*y1, fy);
    }
    if (right || left || below || above || behind) return Hull::Invisible;
    return nearEye ? Hull::Unbounded : Hull::Visible;
}

glm::dmat4 toMatrix(const float* columnMajor) {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = double(columnMajor[4 * c + r]);
    return m;
}

} // namespace

bool projectiveElementVisible(const float* viewProjection, const float* shadowInverseViewProjection,
                              const Float3& apex, bool reversed) {
    const glm::dmat4 inv = toMatrix(shadowInverseViewProjection);
    glm::dvec3 hull[5] = {glm::dvec3(apex.x, apex.y, apex.z)};
    for (int i = 0; i < 4; ++i) {
        const glm::dvec4 q =
            inv * glm::dvec4(i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, reversed ? 0.0 : 1.0, 1.0);
        if (!(q.w != 0.0)) return true; // no finite far plane: keep it
        hull[1 + i] = glm::dvec3(q) / q.w;
    }
    double x0, y0, x1, y1;
    return project(toMatrix(viewProjection), hull, 5, Viewport{0, 0, 1, 1}, &x0, &y0, &x1, &y1) !=
           Hull::Invisible;
}

ScreenBounds localLightBounds(const LightDesc& light, const float* viewProjection,
                              const Float3& lightPosition, const Float3& spotAxis,
                              const Viewport& viewport) {
    const glm::dmat4 m = toMatrix(viewProjection);
    const glm::dvec3 centre(lightPosition.x, lightPosition.y, lightPosition.z);
    const double range = light.local.zFar;

    glm::dvec3 box[8];
    for (int i = 0; i < 8; ++i)
        box[i] = centre + range * glm::dvec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    double x0, y0, x1, y1;
    Hull hull = project(m, box, 8, viewport, &x0, &y0, &x1, &y1);
    if (hull == Hull::Invisible) return {false, {}};

    if (light.type == LightType::Spot) {
        const glm::dvec3 a(spotAxis.x, spotAxis.y, spotAxis.z);
        const double k = std::clamp(double(light.spot.cosOuter), 1e-6, 1.0);
        const double radius = range * std::sqrt(std::max(0.0, 1.0 - k * k)) / k; // R tan θ
        const glm::dvec3 helper = std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
        const glm::dvec3 u = glm::normalize(glm::cross(a, helper)), v = glm::cross(a, u);
        glm::dvec3 pyramid[5] = {centre};
        for (int i = 0; i < 4; ++i)
            pyramid[1 + i] = centre + range * a + radius * ((i & 1 ? 1.0 : -1.0) * u +
                                                           (i & 2 ? 1.0 : -1.0) * v);
        double cx0, cy0, cx1, cy1;
        const Hull cone = project(m, pyramid, 5, viewport, &cx0, &cy0, &cx1, &cy1);
        if (cone == Hull::Invisible) return {false, {}};
        if (cone == Hull::Visible) {
            if (hull == Hull::Visible) {
                x0 = std::max(x0, cx0), y0 = std::max(y0, cy0);
                x1 = std::min(x1, cx1), y1 = std::min(y1, cy1);
            } else {
                hull = Hull::Visible;
                x0 = cx0, y0 = cy0, x1 = cx1, y1 = cy1;
            }
        }
    }
    if (hull == Hull::Unbounded) return {true, {}};

    const double left = viewport.x, top = viewport.y;
    const double right = left + viewport.width, bottom = top + viewport.height;
    const double rx0 = std::max(left, std::floor(x0) - 1.0);
    const double ry0 = std::max(top, std::floor(y0) - 1.0);
    const double rx1 = std::min(right, std::ceil(x1) + 1.0);
    const double ry1 = std::min(bottom, std::ceil(y1) + 1.0);
    if (!(rx1 > rx0) || !(ry1 > ry0)) return {false, {}};
    ScreenBounds b;
    b.rect = {uint32_t(rx0), uint32_t(ry0), uint32_t(rx1 - rx0), uint32_t(ry1 - ry0)};
    return b;
}

} // namespace tyndall::lights
