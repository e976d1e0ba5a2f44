#include "shadows/shadow_elements.h"

#include <cmath>

#include <glm/glm.hpp>

#include "tyndall/detail/matrix_conversion.h"

#include "validation.h"

namespace tyndall::detail {

bool isCascaded(ShadowMapLayout layout) {
    return layout == ShadowMapLayout::CascadedAtlas || layout == ShadowMapLayout::CascadedArray;
}

bool isLayered(ShadowMapLayout layout) {
    return layout == ShadowMapLayout::CascadedArray || layout == ShadowMapLayout::Cube;
}

uint32_t shadowElements(const ShadowMapDesc& desc, ShadowElement (&out)[kMaxShadowElements]) {
    const uint32_t count = desc.layout == ShadowMapLayout::Single ? 1 : desc.elementCount;
    for (uint32_t i = 0; i < count; ++i) {
        const ShadowMapElement& e = desc.elements[i];
        ShadowElement& element = out[i];
        element = ShadowElement{};
        element.index = i;
        element.desc = &e;
        element.arrayLayer = isLayered(desc.layout) ? e.arrayLayer : 0;
        if (isCascaded(desc.layout)) {
            element.splitNear = e.splitNear;
            element.splitFar = e.splitFar;
        }
    }
    return count;
}

void validateLayout(Validator& v, const ShadowMapDesc& d) {
    const char* elements = "ShadowMapDesc.elements";
    for (uint32_t i = 0; i < d.elementCount; ++i) {
        const ShadowMapElement& e = d.elements[i];
        if (isLayered(d.layout) &&
            (e.offsetX != 0 || e.offsetY != 0 || e.width != d.width || e.height != d.height))
            v.fail({elements, i, ".width"},
                   "a %s element is a whole layer: offset (%u, %u), %u x %u texels, but the "
                   "layer is %u x %u at (0, 0)",
                   d.layout == ShadowMapLayout::Cube ? "Cube" : "CascadedArray", e.offsetX,
                   e.offsetY, e.width, e.height, d.width, d.height);
        if (!isCascaded(d.layout)) continue;
        // Each point of a view ray is shadowed by the one cascade whose range holds its view
        // depth, so the ranges must tile [0, last split) without gaps or overlaps.
        if (i == 0 && e.splitNear != 0.0f)
            v.fail({elements, i, ".splitNear"}, "= %g, the first cascade must start at 0",
                   double(e.splitNear));
        if (i > 0 && e.splitNear != d.elements[i - 1].splitFar)
            v.fail({elements, i, ".splitNear"},
                   "= %g, must equal ShadowMapDesc.elements[%u].splitFar = %g (consecutive "
                   "cascades meet)",
                   double(e.splitNear), i - 1, double(d.elements[i - 1].splitFar));
        if (!std::isfinite(e.splitFar) || !(e.splitFar > e.splitNear) ||
            e.splitFar > ShadowElement::kUnboundedSplit)
            v.fail({elements, i, ".splitFar"}, "= %g, must be finite, > splitNear = %g and <= 3e38",
                   double(e.splitFar), double(e.splitNear));
    }
}

void validateLightLayout(Validator& v, const LightDesc& light, const ShadowMapDesc& d) {
    const ShadowMapLayout l = d.layout;
    switch (light.type) {
    case LightType::Directional:
        if (l != ShadowMapLayout::Single && !isCascaded(l))
            v.fail("ShadowMapDesc.layout", "a directional light takes Single, CascadedAtlas or "
                                           "CascadedArray shadow maps");
        break;
    case LightType::Spot:
        if (l != ShadowMapLayout::Single)
            v.fail("ShadowMapDesc.layout", "a spot light takes a Single (perspective) shadow map");
        break;
    case LightType::Omni:
        if (l != ShadowMapLayout::Cube && l != ShadowMapLayout::DualParaboloid)
            v.fail("ShadowMapDesc.layout", "an omni light takes Cube or DualParaboloid shadow maps");
        break;
    }
    if (!v.ok() || light.type == LightType::Directional || l == ShadowMapLayout::DualParaboloid)
        return;
    // A perspective element's far plane closes its light volume (backend.h, ShadowVolumeMesh):
    // it must lie beyond the light's range, where nothing is lit, or the part of the range beyond
    // it would count as unshadowed where the canonical visibility has it dark.
    const glm::dvec3 c(light.local.position.x, light.local.position.y, light.local.position.z);
    const double farDepth = d.depth == ShadowDepth::Reversed ? 0.0 : 1.0;
    for (uint32_t i = 0; i < d.elementCount; ++i) {
        const glm::dvec4 q = glm::inverse(toGlm(d.elements[i].viewProjection)) *
                             glm::dvec4(0.0, 0.0, farDepth, 1.0);
        const double distance = q.w != 0.0 ? glm::length(glm::dvec3(q) / q.w - c) : 1e300;
        if (!(distance >= double(light.local.zFar) * (1.0 - 1e-4)))
            v.fail({"ShadowMapDesc.elements", i, ".viewProjection"},
                   "its far plane lies %.6g m from the light along its axis, inside the light's "
                   "range LightDesc.local.zFar = %.6g m (set the shadow projection's far plane "
                   "to the range or beyond)",
                   distance, double(light.local.zFar));
    }
}

} // namespace tyndall::detail
