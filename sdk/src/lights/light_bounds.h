// Where on screen a local light can add anything: the rectangle its passes are restricted to
// (PassDesc::bounds), and whether it misses the view altogether, so that a light costs what its
// range covers on screen and nothing when it is out of view (ARCHITECTURE.md §3, cost model).
// Pure function, CPU side.
#pragma once

#include "tyndall/light.h"
#include "tyndall/types.h"

namespace tyndall::lights {

struct ScreenBounds {
    bool visible = true; // false: no view ray meets the light's range (or cone)
    Viewport rect;       // framebuffer pixels inside the viewport; width 0: the whole viewport
};

// `viewProjection`: camera-relative world → clip (GpuViewConstants::viewProjection, column-major);
// `lightPosition`: the light's position in the camera-relative frame; `spotAxis` unit (spots).
// The bound is the projection of a convex hull around the light's range: the box around its
// sphere (radius zFar) and, for spots, the pyramid from the apex over the square around the cone's
// disk at axial distance zFar (which holds cone ∩ sphere: a point within zFar of the apex has an
// axial distance <= zFar); the two rectangles intersect. A hull with a point on or behind the eye
// plane gives the whole viewport; one wholly beyond a side plane of the view, or behind the eye,
// is not visible. Rounded outward by a pixel.
// Whether the light volume of a projective element of a local light can show: the pyramid from
// `apex` over the element's frustum to its far plane (depth 1, or 0 `reversed`; the mesh lies
// within it: backend.h, ShadowVolumeMesh), against the view. Both matrices camera-relative,
// column-major.
bool projectiveElementVisible(const float* viewProjection, const float* shadowInverseViewProjection,
                              const Float3& apex, bool reversed);

ScreenBounds localLightBounds(const LightDesc& light, const float* viewProjection,
                              const Float3& lightPosition, const Float3& spotAxis,
                              const Viewport& viewport);

} // namespace tyndall::lights
