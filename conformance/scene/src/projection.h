// The camera's and the directional shadow's view and projection, in double precision, shared by
// the descriptors (rounded to float) and the baker (which casts its rays with them).
#pragma once

#include <vector>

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

// How one element's texels are cast into the scene.
enum class ElementKind {
    Orthographic, // rays along `forward` from eye + right·x·halfExtent + up·y·halfExtent
    Perspective,  // rays from eye through forward + (right·x + up·y)·tanHalf, t = view depth
    Paraboloid,   // rays from eye along the hemisphere direction of (x, y), t = distance
};

// One element of a light's shadow map in double precision: the frame its texels are cast with
// and the matrix its depths are measured with.
struct ShadowElementFrame {
    ElementKind kind = ElementKind::Orthographic;
    glm::dmat4 viewProjection{1.0}; // Paraboloid: world → the hemisphere's view space
    glm::dvec3 eye{0.0}, right{1, 0, 0}, up{0, 1, 0}, forward{0, 0, -1};
    double halfExtent = 0.0; // Orthographic: metres
    double tanHalf = 1.0;    // Perspective: tangent of the half field of view (square)
    double tMin = 0.0, tMax = 0.0; // the rays' range: [0, depthRange], or [zNear, zFar]
    double zNear = 0.0, zFar = 0.0; // Paraboloid: the stored depth's range of distances
    bool reversed = false;
    // Where the element's texels are in the baked image (layers stacked top to bottom).
    uint32_t imageX = 0, imageY = 0, size = 0;
    float splitNear = 0.0f, splitFar = 3.0e38f;
    uint32_t arrayLayer = 0;
};

struct ShadowLayoutFrames {
    ShadowMapLayout layout = ShadowMapLayout::Single;
    uint32_t width = 0, height = 0; // one layer's texels
    uint32_t imageWidth = 0, imageHeight = 0; // the baked image: every layer
    std::vector<ShadowElementFrame> elements; // empty: no shadow
};
// The frames of every element of `light`'s shadow map (scene.h: shadowMapDesc).
ShadowLayoutFrames shadowLayoutFrames(const SceneLight& light, const Camera& camera);

// Cascade split k of count (k = 0 .. count) over view depths [zNear, zFar]: the practical scheme.
double cascadeSplit(double zNear, double zFar, uint32_t k, uint32_t count, double lambda);

} // namespace tyndall::scene
