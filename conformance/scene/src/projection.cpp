#include "projection.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "vector_math.h"

namespace tyndall::scene {

CameraFrame cameraFrame(const Camera& camera) {
    CameraFrame frame;
    frame.eye = toDouble(camera.eye);
    frame.view = glm::lookAtRH(frame.eye, toDouble(camera.target), toDouble(camera.up));
    frame.aspect = double(camera.width) / double(camera.height);
    const double fovY = glm::radians(double(camera.fovYDegrees));
    frame.tanHalfFovY = std::tan(fovY / 2.0);
    const double zNear = camera.zNear, zFar = camera.zFar;
    // Reversed Z is the same projection with the planes' roles exchanged: depth 1 at zNear. The
    // infinite ones are its limits zFar -> infinity: z = zNear / D and z = 1 - zNear / D at view
    // depth D (clip z = zNear, or D - zNear, over w = D).
    switch (camera.depth) {
    case DepthConvention::Standard:
        frame.projection = glm::perspectiveRH_ZO(fovY, frame.aspect, zNear, zFar);
        break;
    case DepthConvention::Reversed:
        frame.projection = glm::perspectiveRH_ZO(fovY, frame.aspect, zFar, zNear);
        break;
    case DepthConvention::ReversedInfinite:
    case DepthConvention::StandardInfinite: {
        const bool reversed = camera.depth == DepthConvention::ReversedInfinite;
        frame.projection = glm::perspectiveRH_ZO(fovY, frame.aspect, zNear, zFar);
        frame.projection[2][2] = reversed ? 0.0 : -1.0;
        frame.projection[3][2] = reversed ? zNear : -zNear;
        break;
    }
    }
    frame.projection[1][1] *= -1.0; // Vulkan: NDC y = -1 is the top row, world up shows on top
    // Jitter: a clip-space translation (x += offset·w), so every point's NDC moves by the offset.
    frame.jitterNdc = {2.0 * double(camera.jitterX) / double(camera.width),
                       2.0 * double(camera.jitterY) / double(camera.height)};
    glm::dmat4 jitter(1.0);
    jitter[3][0] = frame.jitterNdc.x;
    jitter[3][1] = frame.jitterNdc.y;
    frame.projection = jitter * frame.projection;
    // lookAtRH's rows are the camera's right, up and backward axes.
    frame.right = {frame.view[0][0], frame.view[1][0], frame.view[2][0]};
    frame.up = {frame.view[0][1], frame.view[1][1], frame.view[2][1]};
    frame.forward = -glm::dvec3(frame.view[0][2], frame.view[1][2], frame.view[2][2]);
    return frame;
}

double clipDepth(const CameraFrame& frame, double viewDepth) {
    const glm::dvec4 clip = frame.projection * glm::dvec4(0.0, 0.0, -viewDepth, 1.0);
    return clip.z / clip.w;
}

DirectionalShadowFrame directionalShadowFrame(const Float3& direction, const ShadowSetup& setup) {
    DirectionalShadowFrame frame;
    frame.direction = glm::normalize(toDouble(direction));
    frame.halfExtent = setup.halfExtent;
    frame.depthRange = setup.depthRange;
    frame.reversed = setup.depth == ShadowDepth::Reversed;
    const glm::dvec3 centre = toDouble(setup.centre);
    frame.eye = centre - frame.direction * (frame.depthRange / 2.0);
    // cos 8° ≈ 0.99: beyond it world +y is too close to the view axis to give a stable basis.
    const glm::dvec3 upHint =
        std::fabs(frame.direction.y) > 0.99 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
    frame.view = glm::lookAtRH(frame.eye, centre, upHint);
    const double h = frame.halfExtent, d = frame.depthRange;
    frame.projection = frame.reversed ? glm::orthoRH_ZO(-h, h, -h, h, d, 0.0)
                                      : glm::orthoRH_ZO(-h, h, -h, h, 0.0, d);
    frame.right = {frame.view[0][0], frame.view[1][0], frame.view[2][0]};
    frame.up = {frame.view[0][1], frame.view[1][1], frame.view[2][1]};
    return frame;
}

} // namespace tyndall::scene

namespace tyndall::scene {
namespace {

// A view matrix from its axes: view x = right, y = up, and the view looks down -z = forward.
glm::dmat4 viewFromAxes(const glm::dvec3& eye, const glm::dvec3& right, const glm::dvec3& up,
                        const glm::dvec3& back) {
    glm::dmat4 view(1.0);
    for (int c = 0; c < 3; ++c) {
        view[c][0] = right[c];
        view[c][1] = up[c];
        view[c][2] = back[c];
    }
    view[3][0] = -glm::dot(right, eye);
    view[3][1] = -glm::dot(up, eye);
    view[3][2] = -glm::dot(back, eye);
    return view;
}

// Square perspective: clip x = view x / tanHalf, clip y = view y / tanHalf (no flip: element rows
// grow with clip y), w = view depth, depth 0 at zNear (1 when reversed).
glm::dmat4 squarePerspective(double tanHalf, double zNear, double zFar, bool reversed) {
    const double fov = 2.0 * std::atan(tanHalf);
    return reversed ? glm::perspectiveRH_ZO(fov, 1.0, zFar, zNear)
                    : glm::perspectiveRH_ZO(fov, 1.0, zNear, zFar);
}

ShadowElementFrame fromDirectional(const DirectionalShadowFrame& d, uint32_t size) {
    ShadowElementFrame e;
    e.kind = ElementKind::Orthographic;
    e.viewProjection = d.projection * d.view;
    e.eye = d.eye;
    e.right = d.right;
    e.up = d.up;
    e.forward = d.direction;
    e.halfExtent = d.halfExtent;
    e.tMin = 0.0;
    e.tMax = d.depthRange;
    e.reversed = d.reversed;
    e.size = size;
    return e;
}

glm::dvec3 upHintFor(const glm::dvec3& axis) {
    // cos 8° ≈ 0.99: beyond it world +y is too close to the view axis to give a stable basis.
    return std::fabs(axis.y) > 0.99 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
}

} // namespace

double cascadeSplit(double zNear, double zFar, uint32_t k, uint32_t count, double lambda) {
    const double f = double(k) / double(count);
    const double logarithmic = zNear * std::pow(zFar / zNear, f);
    const double uniform = zNear + (zFar - zNear) * f;
    return lambda * logarithmic + (1.0 - lambda) * uniform;
}

ShadowLayoutFrames shadowLayoutFrames(const SceneLight& light, const Camera& camera) {
    ShadowLayoutFrames out;
    const ShadowSetup& setup = light.shadow;
    if (!setup.enabled) return out;
    const uint32_t size = setup.resolution;
    const bool reversed = setup.depth == ShadowDepth::Reversed;
    const LightDesc& desc = light.light;
    const double zNear = desc.local.zNear, zFar = desc.local.zFar;
    const glm::dvec3 position = toDouble(desc.local.position);
    out.width = out.height = size;

    if (desc.type == LightType::Directional) {
        const bool cascaded = setup.layout == ShadowMapLayout::CascadedAtlas ||
                              setup.layout == ShadowMapLayout::CascadedArray;
        if (!cascaded) {
            out.layout = ShadowMapLayout::Single;
            out.elements.push_back(
                fromDirectional(directionalShadowFrame(desc.directional.direction, setup), size));
        } else {
            out.layout = setup.layout;
            const uint32_t count = std::clamp<uint32_t>(setup.cascades, 1, kMaxShadowCascades);
            const CameraFrame cam = cameraFrame(camera);
            const DirectionalShadowFrame basis = directionalShadowFrame(
                desc.directional.direction, setup); // only its axes are used
            const double margin = 1.0 + 2.0 / double(size); // a texel either side
            for (uint32_t k = 0; k < count; ++k) {
                const double s0 = cascadeSplit(camera.zNear, camera.zFar, k, count,
                                               setup.splitLambda);
                const double s1 = cascadeSplit(camera.zNear, camera.zFar, k + 1, count,
                                               setup.splitLambda);
                glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
                for (const double s : {s0, s1})
                    for (const double sx : {-1.0, 1.0})
                        for (const double sy : {-1.0, 1.0}) {
                            const glm::dvec3 corner =
                                cam.eye + s * (cam.forward + cam.right * (sx * cam.tanHalfFovY *
                                                                          cam.aspect) +
                                               cam.up * (sy * cam.tanHalfFovY));
                            const glm::dvec3 l(glm::dot(corner, basis.right),
                                               glm::dot(corner, basis.up),
                                               glm::dot(corner, basis.direction));
                            lo = glm::min(lo, l);
                            hi = glm::max(hi, l);
                        }
                const glm::dvec3 mid = 0.5 * (lo + hi);
                ShadowSetup box = setup;
                box.centre = toFloat(basis.right * mid.x + basis.up * mid.y +
                                     basis.direction * mid.z);
                box.halfExtent = float(0.5 * std::max(hi.x - lo.x, hi.y - lo.y) * margin);
                box.depthRange =
                    float(std::max(double(setup.depthRange), (hi.z - lo.z) * margin));
                ShadowElementFrame e = fromDirectional(
                    directionalShadowFrame(desc.directional.direction, box), size);
                e.splitNear = k == 0 ? 0.0f : float(s0);
                e.splitFar = k + 1 == count ? 3.0e38f : float(s1);
                if (setup.layout == ShadowMapLayout::CascadedAtlas) {
                    e.imageX = k * size;
                } else {
                    e.arrayLayer = k;
                    e.imageY = k * size;
                }
                out.elements.push_back(e);
            }
            // Consecutive cascades meet exactly: each splitFar is the next splitNear.
            for (size_t k = 0; k + 1 < out.elements.size(); ++k)
                out.elements[k].splitFar = out.elements[k + 1].splitNear;
        }
    } else if (desc.type == LightType::Spot) {
        out.layout = ShadowMapLayout::Single;
        const glm::dvec3 axis = glm::normalize(toDouble(desc.spot.direction));
        const glm::dmat4 view = glm::lookAtRH(position, position + axis, upHintFor(axis));
        const double cosOuter = desc.spot.cosOuter;
        const double tanCone = std::sqrt(1.0 - cosOuter * cosOuter) / cosOuter;
        ShadowElementFrame e;
        e.kind = ElementKind::Perspective;
        e.tanHalf = tanCone * (1.0 + 4.0 / double(size)); // two texels of margin
        e.viewProjection = squarePerspective(e.tanHalf, zNear, zFar, reversed) * view;
        e.eye = position;
        e.right = {view[0][0], view[1][0], view[2][0]};
        e.up = {view[0][1], view[1][1], view[2][1]};
        e.forward = axis;
        e.tMin = zNear;
        e.tMax = zFar;
        e.reversed = reversed;
        e.size = size;
        out.elements.push_back(e);
    } else if (setup.layout == ShadowMapLayout::DualParaboloid) {
        out.layout = ShadowMapLayout::DualParaboloid;
        for (uint32_t k = 0; k < 2; ++k) {
            ShadowElementFrame e;
            e.kind = ElementKind::Paraboloid;
            const double sign = k == 0 ? 1.0 : -1.0; // element 1: rotated by π about +y
            e.right = {sign, 0, 0};
            e.up = {0, 1, 0};
            e.forward = {0, 0, sign};
            // The hemisphere's view space looks down +z: its z axis is `forward`.
            e.viewProjection = viewFromAxes(position, e.right, e.up, e.forward);
            e.eye = position;
            e.tMin = zNear;
            e.tMax = zFar;
            e.zNear = zNear;
            e.zFar = zFar;
            e.reversed = reversed;
            e.size = size;
            e.imageX = k * size; // side by side in one texture
            out.elements.push_back(e);
        }
    } else {
        // Vulkan cube maps: the major axis picks the face and (sc, tc) / |ma| + 1) / 2 are its
        // (s, t), t growing down the rows: +x (−z, −y), −x (+z, −y), +y (+x, +z), −y (+x, −z),
        // +z (+x, −y), −z (−x, −y). Element x = sc, element y = tc, view depth = the major axis.
        out.layout = ShadowMapLayout::Cube;
        const glm::dvec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
        const glm::dvec3 faces[6][3] = {{X, -Z, -Y}, {-X, Z, -Y}, {Y, X, Z},
                                        {-Y, X, -Z}, {Z, X, -Y}, {-Z, -X, -Y}};
        for (uint32_t k = 0; k < 6; ++k) {
            ShadowElementFrame e;
            e.kind = ElementKind::Perspective;
            e.forward = faces[k][0];
            e.right = faces[k][1];
            e.up = faces[k][2];
            e.tanHalf = 1.0;
            e.viewProjection = squarePerspective(1.0, zNear, zFar, reversed) *
                               viewFromAxes(position, e.right, e.up, -e.forward);
            e.eye = position;
            e.tMin = zNear;
            e.tMax = zFar;
            e.reversed = reversed;
            e.size = size;
            e.arrayLayer = k;
            e.imageY = k * size;
            out.elements.push_back(e);
        }
    }
    const bool sideBySide = out.layout == ShadowMapLayout::CascadedAtlas ||
                            out.layout == ShadowMapLayout::DualParaboloid;
    out.imageWidth = sideBySide ? size * uint32_t(out.elements.size()) : size;
    out.imageHeight = 0;
    for (const ShadowElementFrame& e : out.elements)
        out.imageHeight = std::max(out.imageHeight, e.imageY + size);
    if (sideBySide) out.width = out.imageWidth;
    return out;
}

} // namespace tyndall::scene
