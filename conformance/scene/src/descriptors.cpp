// The SDK descriptors a scene implies, rounded to float from the baker's double-precision frames
// so that a backend sees the same camera and shadow spaces the inputs were baked with.
#include "projection.h"
#include "vector_math.h"

namespace tyndall::scene {

ViewerDesc viewerDesc(const Camera& camera) {
    const CameraFrame frame = cameraFrame(camera);
    ViewerDesc viewer;
    viewer.projection = toFloat(frame.projection);
    viewer.viewProjection = toFloat(frame.projection * frame.view);
    viewer.eyePosition = camera.eye;
    viewer.viewport = {0, 0, camera.width, camera.height};
    viewer.zNear = camera.zNear;
    viewer.zFar = camera.zFar;
    viewer.depthConvention = camera.depth;
    return viewer;
}

ShadowMapDesc shadowMapDesc(const SceneLight& light, const Camera& camera) {
    ShadowMapDesc desc;
    desc.depth = light.shadow.depth;
    const ShadowLayoutFrames frames = shadowLayoutFrames(light, camera);
    desc.elementCount = uint32_t(frames.elements.size());
    if (desc.elementCount == 0) return desc;
    desc.layout = frames.layout;
    desc.width = frames.width;
    desc.height = frames.height;
    for (uint32_t k = 0; k < desc.elementCount; ++k) {
        const ShadowElementFrame& frame = frames.elements[k];
        ShadowMapElement& element = desc.elements[k];
        element.viewProjection = toFloat(frame.viewProjection);
        element.offsetX = frame.imageX; // atlas and paraboloid: side by side; otherwise 0
        element.offsetY = 0;
        element.width = element.height = frame.size;
        element.arrayLayer = frame.arrayLayer;
        element.splitNear = frame.splitNear;
        element.splitFar = frame.splitFar;
    }
    return desc;
}

} // namespace tyndall::scene
