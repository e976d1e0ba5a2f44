#include "projection.h"

#include <cmath>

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
