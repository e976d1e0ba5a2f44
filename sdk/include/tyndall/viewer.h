// The camera the scattering is rendered for.
#pragma once

#include "tyndall/types.h"

namespace tyndall {

struct ViewerDesc {
    // View → clip of a perspective projection, Vulkan conventions (see types.h); must be
    // invertible. The eye is the view-space origin. View rays are rebuilt from viewProjection
    // (the projection is validated, kept for future use).
    Float4x4 projection;
    // World → clip (projection * view), the same perspective projection; must be invertible. View
    // rays are un-projected with it. Orthographic views are rejected: view rays start at the eye.
    Float4x4 viewProjection;
    // The eye in world space, metres: the point where viewProjection's clip x, y and w vanish
    // (validated to float precision of the matrix; it is where view rays start).
    Float3 eyePosition;
    // Pixels of the scene target covered by the view; width, height > 0, inside the context's
    // framebuffer (x + width <= ContextDesc::framebufferWidth, likewise y + height).
    Viewport viewport;
    // Distances along the view axis to the near and far planes, metres: 0 < zNear < zFar.
    // Pixels whose scene depth is at the far plane (sky) integrate the medium up to zFar.
    float zNear = 0.1f;
    float zFar = 1000.0f;
    // true when the depth buffer stores 1 at the near plane and 0 at the far plane.
    bool reversedZ = false;

    // ---- Temporal filter of the low-resolution buffer (ContextDesc::temporalFilter) ----
    // The engine's own sub-pixel jitter (its TAA), already contained in projection and
    // viewProjection: the offset of the projected image in pixels of the scene target (+x right,
    // +y down, i.e. an NDC offset of 2 · jitter / viewport size), each in [-1, 1]; 0 when the
    // engine does not jitter. Tyndall removes it (its accumulation is unjittered or jittered by
    // its own sequence) and still reads the depth at the engine's jittered pixel centres.
    float jitterX = 0.0f;
    float jitterY = 0.0f;
    // The previous frame's world → clip (projection * view) WITHOUT jitter; must be invertible.
    // Only read with the temporal filter, and ignored on the first frame and with resetHistory.
    // Assumed to have the same viewport as this frame.
    Float4x4 previousViewProjection;
    // A camera cut (or any discontinuity of the view or scene): the temporal filter drops its
    // history and restarts its jitter sequence, so nothing of earlier frames shows.
    bool resetHistory = false;
};

} // namespace tyndall
