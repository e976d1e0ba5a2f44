// The camera the scattering is rendered for.
#pragma once

#include "tyndall/types.h"

namespace tyndall {

struct ViewerDesc {
    // View → clip, Vulkan conventions (see types.h); must be invertible. View rays are rebuilt
    // from viewProjection; the projection alone serves the temporal filter's reprojection and
    // jitter handling of the low-resolution pipeline.
    Float4x4 projection;
    // World → clip (projection * view). Must be invertible; view rays are un-projected with it.
    Float4x4 viewProjection;
    // The eye in world space, metres. Must agree with viewProjection (it is where view rays start).
    Float3 eyePosition;
    // Pixels of the scene target covered by the view; width, height > 0.
    Viewport viewport;
    // Distances along the view axis to the near and far planes, metres: 0 < zNear < zFar.
    // Pixels whose scene depth is at the far plane (sky) integrate the medium up to zFar.
    float zNear = 0.1f;
    float zFar = 1000.0f;
    // true when the depth buffer stores 1 at the near plane and 0 at the far plane.
    bool reversedZ = false;
};

} // namespace tyndall
