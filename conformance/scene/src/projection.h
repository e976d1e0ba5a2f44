// The camera's and the directional shadow's view and projection, in double precision, shared by
// the descriptors (rounded to float) and the baker (which casts its rays with them).
#pragma once

#include <glm/glm.hpp>

#include "tyndall/scene/scene.h"

namespace tyndall::scene {

struct CameraFrame {
    glm::dmat4 view, projection; // projection: Vulkan clip, y flipped, depth [0, 1] or reversed
    glm::dvec3 eye;
    // World directions of the view's axes: right (+x), up (+y: top of the image), forward.
    glm::dvec3 right, up, forward;
    double tanHalfFovY = 0.0, aspect = 1.0;
    // Camera::jitter in NDC units (already in `projection`): ray generation subtracts it.
    glm::dvec2 jitterNdc{0.0, 0.0};
};
CameraFrame cameraFrame(const Camera& camera);

// Clip depth z/w of a point at view-space distance `viewDepth` (> 0) in front of the camera.
double clipDepth(const CameraFrame& frame, double viewDepth);

struct DirectionalShadowFrame {
    glm::dmat4 view, projection;
    glm::dvec3 eye;       // centre of the box's near face
    glm::dvec3 right, up; // world directions of the element's x and y
    glm::dvec3 direction; // unit propagation direction, the view's forward
    double halfExtent = 0.0, depthRange = 0.0;
    bool reversed = false;
};
DirectionalShadowFrame directionalShadowFrame(const Float3& direction, const ShadowSetup& setup);

} // namespace tyndall::scene
