// The camera the scattering is rendered for.
#pragma once

#include "tyndall/types.h"

namespace tyndall {

// How the depth buffer maps the view depth D (metres along the view axis, from the eye) to its
// value z/w, with n = ViewerDesc::zNear and f = ViewerDesc::zFar. `projection` and
// `viewProjection` must implement it (validation un-projects their near and far planes along the
// view axis, the direction in which clip w grows, and names the matrix that disagrees).
//
// Sky pixels. Every convention integrates the medium at most to the plane at view depth zFar:
// a pixel whose depth lies at or beyond it (the sky, the depth buffer's clear value) integrates
// the medium up to that plane, at distance zFar / cos(angle between its ray and the view axis).
// For the finite conventions that plane is the far plane itself. With an infinite far plane
// zFar is the SKY DISTANCE: not a clipping plane (geometry beyond it is drawn), but where the
// medium ends for the scattering; a surface beyond it is treated as lying on it. Why not
// infinity: a homogeneous medium to infinity has T = 0 in every sky pixel (the sky disappears
// behind a uniform wall of in-scatter), which describes no engine's haze, and its distance would
// not be finite in fp32; an engine picks its sky distance, e.g. the extent of its world or of
// its fog. A finite projection with its far plane at zFar and an infinite one with the same zFar
// give the same image.
enum class DepthConvention : uint32_t {
    Standard,         // 0 at zNear, 1 at zFar:        z = f (D - n) / (D (f - n))
    Reversed,         // 1 at zNear, 0 at zFar:        z = n (f - D) / (D (f - n))
    ReversedInfinite, // 1 at zNear, 0 at infinity:    z = n / D; zFar is the sky distance
    StandardInfinite, // 0 at zNear, 1 at infinity:    z = 1 - n / D; zFar is the sky distance
};

struct ViewerDesc {
    // View → clip of a perspective projection, Vulkan conventions (see types.h) and
    // `depthConvention`; must be invertible. The eye is the view-space origin. Validated (its
    // near and far planes against zNear, zFar and the convention); view rays are rebuilt from
    // viewProjection.
    Float4x4 projection;
    // World → clip (projection * view), the same perspective projection; must be invertible. View
    // rays are un-projected with it. Orthographic views are rejected: view rays start at the eye.
    Float4x4 viewProjection;
    // The eye in world space, metres: the point where viewProjection's clip x, y and w vanish
    // (validated to float precision of the matrix; it is where view rays start).
    Float3 eyePosition;
    // The pixels of the scene target this frame renders, inside the context's maximum size
    // (ContextDesc::framebufferWidth/Height); width, height > 0. Dynamic resolution: any
    // rectangle per frame, nothing is recreated.
    Viewport viewport;
    // View depths (metres along the view axis) of the near plane and of the far plane, or with an
    // infinite convention the sky distance (DepthConvention above): 0 < zNear < zFar <= 1e12.
    // Standard and StandardInfinite also need zFar / zNear <= 2^17 (131072): their fp32 depth
    // near 1 steps by 2^-24, which resolves the view depth at the far (sky) plane to
    // 2^-24 · zFar / zNear relative, 1/128 at the limit; a reversed depth buffer has no such
    // limit. The planes are checked against the matrices to their float precision (16 · 2^-24
    // of the terms that cancel: ~32 · 2^-24 · zFar / zNear relative for a Standard far plane).
    float zNear = 0.1f;
    float zFar = 1000.0f;
    DepthConvention depthConvention = DepthConvention::Standard;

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
    // The previous frame's viewport may differ from this one's (dynamic resolution): the history
    // is reprojected into the pixels it was rendered at.
    Float4x4 previousViewProjection;
    // A camera cut (or any discontinuity of the view or scene): the temporal filter drops its
    // history and restarts its jitter sequence, so nothing of earlier frames shows.
    bool resetHistory = false;
};

} // namespace tyndall
