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

ShadowMapDesc shadowMapDesc(const SceneLight& light) {
    ShadowMapDesc desc;
    desc.depth = light.shadow.depth;
    if (!light.shadow.enabled || light.light.type != LightType::Directional) {
        // Spot and omni layouts (perspective, cube, dual paraboloid) are a later addition; until
        // then those lights have no shadow map.
        desc.elementCount = 0;
        return desc;
    }
    const DirectionalShadowFrame frame =
        directionalShadowFrame(light.light.directional.direction, light.shadow);
    desc.layout = ShadowMapLayout::Single;
    desc.width = desc.height = light.shadow.resolution;
    desc.elementCount = 1;
    ShadowMapElement& element = desc.elements[0];
    element.viewProjection = toFloat(frame.projection * frame.view);
    element.width = element.height = light.shadow.resolution;
    return desc;
}

} // namespace tyndall::scene
