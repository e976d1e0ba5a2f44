// The peer methods' constant block: one definition read by C++ (src/peer_renderer.cpp) and by
// GLSL (peer_common.glsl), laid out for std140 with vec4 and mat4 members only, as
// sdk/include/tyndall/gpu_constants.h does for the core's blocks. Positions and matrices are in
// the camera-relative frame (world − eye, rebased in double precision on the host).
#ifndef TYNDALL_PEER_CONSTANTS_H
#define TYNDALL_PEER_CONSTANTS_H

#ifdef __cplusplus
#define TYNDALL_PEER_STRUCT(name) struct name
#define TYNDALL_PEER_VEC4(name) float name[4]
#define TYNDALL_PEER_MAT4(name) float name[16]
#define TYNDALL_PEER_VEC4_ARRAY(name, count) float name[count][4]
#define TYNDALL_PEER_MAT4_ARRAY(name, count) float name[count][16]
namespace tyndall::peers {
#else
#define TYNDALL_PEER_STRUCT(name) struct name
#define TYNDALL_PEER_VEC4(name) vec4 name
#define TYNDALL_PEER_MAT4(name) mat4 name
#define TYNDALL_PEER_VEC4_ARRAY(name, count) vec4 name[count]
#define TYNDALL_PEER_MAT4_ARRAY(name, count) mat4 name[count]
#endif

#define TYNDALL_PEER_MAX_LIGHTS 32
#define TYNDALL_PEER_MAX_ELEMENTS 6

// One light and its shadow map (docs/conventions.md: local lights, canonical visibility).
TYNDALL_PEER_STRUCT(PeerLight) {
    // rgb = irradiance (directional, W·m⁻² per channel) or radiant intensity (spot, omni,
    // W·sr⁻¹), w = shadow elements (0: unshadowed)
    TYNDALL_PEER_VEC4(intensity);
    // xyz = unit propagation direction (directional) or spot axis, w = 1 when the elements are
    // cascades (picked by view depth), else 0
    TYNDALL_PEER_VEC4(direction);
    // xyz = the light's camera-relative position (local lights), w = LightType as float
    TYNDALL_PEER_VEC4(position);
    // local lights: x = zNear, y = zFar (metres; nothing beyond is lit), z = 1 for a dual
    // paraboloid map (else projective elements: a spot's frustum, a cube's faces), w =
    // AttenuationMode as float
    TYNDALL_PEER_VEC4(local);
    // x = SpotLight::cosOuter (omni lights: -2, no cone), y = SpotFalloffMode as float, z =
    // falloffPower, w = 0
    TYNDALL_PEER_VEC4(spot);
    // xyz = LocalLight::attenuationFactors a0, a1, a2, w = 0
    TYNDALL_PEER_VEC4(attenuation);
    // x = texels per row of the shadow image, y = 0, z = 1 for reversed shadow depth, w = index of
    // the image's first texel in the shadow buffer
    TYNDALL_PEER_VEC4(shadowImage);
    // per element: x = first column, y = first row (layered layouts: layer · height), z = width,
    // w = height, texels
    TYNDALL_PEER_VEC4_ARRAY(elementRect, TYNDALL_PEER_MAX_ELEMENTS);
    // per element: x = splitNear, y = splitFar (view depth, metres), zw = 0
    TYNDALL_PEER_VEC4_ARRAY(elementSplit, TYNDALL_PEER_MAX_ELEMENTS);
    // per element: camera-relative world → element clip space
    TYNDALL_PEER_MAT4_ARRAY(elementMatrix, TYNDALL_PEER_MAX_ELEMENTS);
};

TYNDALL_PEER_STRUCT(PeerConstants) {
    // x = frame width, y = frame height (pixels), z = light count, w = 0
    TYNDALL_PEER_VEC4(frame);
    // xyz = the viewer's forward axis (unit; view depth of p is dot(p, viewAxis)), w = 0
    TYNDALL_PEER_VEC4(viewAxis);
    // Ray march: x = steps per pixel, yzw = 0
    TYNDALL_PEER_VEC4(march);
    // Froxel grid: x, y, z = cells across, down and in depth, w = pixels per cell's side
    TYNDALL_PEER_VEC4(froxelGrid);
    // Froxel slices, view depth z(s) = x · (2^(s / y) − 1) for s in [0, grid.z]: x = zFar /
    // (2^(grid.z / y) − 1), y = slices per doubling of z + x, zw = 0
    TYNDALL_PEER_VEC4(froxelDepth);
    // Froxel temporal reprojection (all zero for a single-frame grid): xyz = this frame's offset
    // of every cell's sample point from its centre, in cells across, down and in slices, each in
    // [-0.5, 0.5); w = the history's blend weight, [0, 1) (0: no history, nothing is read)
    TYNDALL_PEER_VEC4(froxelJitter);
    // xyz = this frame's eye minus the history's eye (metres: camera-relative p + xyz is relative
    // to the previous eye), w = 0
    TYNDALL_PEER_VEC4(historyOffset);
    // xyz = the history's view axis (unit; its view depth of previous-camera-relative q is
    // dot(q, xyz)), w = 0
    TYNDALL_PEER_VEC4(historyAxis);
    // this frame's camera-relative position → the history's clip space (its view-projection)
    TYNDALL_PEER_MAT4(historyViewProjection);
    PeerLight lights[TYNDALL_PEER_MAX_LIGHTS];
};

#ifdef __cplusplus
static_assert(sizeof(PeerLight) == 19 * 16 + 6 * 64, "PeerLight: std140 vec4 / mat4 members only");
static_assert(sizeof(PeerConstants) == 128 + 64 + TYNDALL_PEER_MAX_LIGHTS * sizeof(PeerLight),
              "PeerConstants: std140 vec4 / mat4 members only");
} // namespace tyndall::peers
#endif

#undef TYNDALL_PEER_STRUCT
#undef TYNDALL_PEER_VEC4
#undef TYNDALL_PEER_MAT4
#undef TYNDALL_PEER_VEC4_ARRAY
#undef TYNDALL_PEER_MAT4_ARRAY

#endif // TYNDALL_PEER_CONSTANTS_H
