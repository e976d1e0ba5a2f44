// How an engine's shadow map is laid out. Tyndall reads the map, it never renders it: the engine
// passes its own depth texture and this description of what is in it.
//
// Canonical visibility (ARCHITECTURE.md §2): a point is lit iff its depth in an element's space is
// <= the stored depth interpolated bilinearly between texel centres at its coordinates (plus
// VolumeDesc::depthBias). Directional lights light everything outside the map's volume; local
// lights light nothing beyond LocalLight::zFar.
#pragma once

#include "tyndall/types.h"

namespace tyndall {

constexpr uint32_t kMaxShadowElements = 6;  // a cube map's faces
constexpr uint32_t kMaxShadowCascades = 4;

enum class ShadowMapLayout : uint32_t {
    Single,         // one element covering the whole texture
    CascadedAtlas,  // 1..kMaxShadowCascades elements, each a rectangle of one 2D texture
    CascadedArray,  // 1..kMaxShadowCascades elements, each a layer of a 2D array texture
    DualParaboloid, // 2 elements: hemisphere +z then -z of the light's view space, two
                    // rectangles of one 2D texture (side by side: the baker puts +z left)
    Cube,           // 6 elements: the faces +x, -x, +y, -y, +z, -z of a cube texture
};

enum class ShadowDepth : uint32_t {
    Standard, // 0 at the element's near plane, 1 at its far plane
    Reversed, // 1 at the near plane, 0 at the far plane
};

struct ShadowMapElement {
    // World → element clip space (Vulkan conventions). For DualParaboloid: world → the
    // hemisphere's view space (looking down +z), the stored depth being
    // (distance − zNear) / (zFar − zNear). Must be invertible.
    Float4x4 viewProjection;
    // Texel rectangle of this element inside the texture. CascadedAtlas and DualParaboloid:
    // anywhere inside it; otherwise the whole layer. width, height > 0.
    uint32_t offsetX = 0, offsetY = 0;
    uint32_t width = 0, height = 0;
    uint32_t arrayLayer = 0; // CascadedArray and Cube: the layer; otherwise 0
    // Cascades (CascadedAtlas, CascadedArray): the camera's view-depth range this element shadows,
    // [splitNear, splitFar) in metres along the view axis (ViewerDesc: the direction clip w grows
    // in, from the eye). Consecutive cascades meet (elements[i].splitFar ==
    // elements[i + 1].splitNear), the first starts at 0 and the last may stay unbounded (3e38,
    // the default). Each point of a view ray is shadowed by exactly the one cascade whose range
    // holds its view depth (so no interval is counted twice or lost where the cascades' volumes
    // overlap); beyond the last range a directional light lights the medium. Ignored by the other
    // layouts.
    float splitNear = 0.0f;
    float splitFar = 3.0e38f;
};

struct ShadowMapDesc {
    ShadowMapLayout layout = ShadowMapLayout::Single;
    uint32_t width = 0, height = 0; // texels of the texture (one layer), > 0
    ShadowDepth depth = ShadowDepth::Standard;
    uint32_t elementCount = 1;      // see ShadowMapLayout for the count each layout takes
    ShadowMapElement elements[kMaxShadowElements];
};

} // namespace tyndall
