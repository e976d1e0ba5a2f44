// The shadow-map adapter: what a light renders from one ShadowMapDesc, whatever its layout. The
// planner loops over these elements and knows nothing of layouts; each layout's rules (which
// elements, which layers, which split ranges) and its validation live here.
#pragma once

#include "tyndall/light.h"
#include "tyndall/shadow_map.h"

namespace tyndall::detail {

class Validator;

// One element a light renders: one light volume (one ShadowVolumeMesh pass).
struct ShadowElement {
    static constexpr float kUnboundedSplit = 3.0e38f;
    uint32_t index = 0;                     // into ShadowMapDesc::elements
    const ShadowMapElement* desc = nullptr; // world → clip matrix and texel rectangle
    uint32_t arrayLayer = 0;                // the texture layer the element's texels are in
    // The view-depth range [splitNear, splitFar) of the view ray the element shadows, metres. The
    // ranges of a light's elements partition [0, ∞) up to the last split; for the layouts that
    // are not cascades, [0, kUnboundedSplit).
    float splitNear = 0.0f;
    float splitFar = kUnboundedSplit;
};

bool isCascaded(ShadowMapLayout layout);
// CascadedArray and Cube: each element a layer of an array (a cube's faces +x, -x, +y, -y, +z, -z).
bool isLayered(ShadowMapLayout layout);

// The elements a light renders from `desc` (validated), in order, into out; returns their count.
// Single: element 0. CascadedAtlas / CascadedArray: every element, each with its split range.
// Cube: the six faces, each a layer. DualParaboloid: the two hemispheres.
uint32_t shadowElements(const ShadowMapDesc& desc, ShadowElement (&out)[kMaxShadowElements]);

// The layout-specific rules (validate(Validator&, const ShadowMapDesc&) calls it once the element
// count is known to suit the layout): cascades' splits increasing and contiguous from 0, the
// elements of an array whole layers.
void validateLayout(Validator& v, const ShadowMapDesc& desc);
// The layouts each light type takes: directional Single or cascades, spot Single (perspective),
// omni Cube or DualParaboloid.
void validateLightLayout(Validator& v, const LightDesc& light, const ShadowMapDesc& desc);

} // namespace tyndall::detail
