#include "shadows/shadow_elements.h"

#include <cmath>

#include "validation.h"

namespace tyndall::detail {

bool isCascaded(ShadowMapLayout layout) {
    return layout == ShadowMapLayout::CascadedAtlas || layout == ShadowMapLayout::CascadedArray;
}

uint32_t shadowElements(const ShadowMapDesc& desc, ShadowElement (&out)[kMaxShadowElements]) {
    const uint32_t count = isCascaded(desc.layout) ? desc.elementCount : 1;
    for (uint32_t i = 0; i < count; ++i) {
        const ShadowMapElement& e = desc.elements[i];
        ShadowElement& element = out[i];
        element = ShadowElement{};
        element.index = i;
        element.desc = &e;
        element.arrayLayer = desc.layout == ShadowMapLayout::CascadedArray ? e.arrayLayer : 0;
        if (isCascaded(desc.layout)) {
            element.splitNear = e.splitNear;
            element.splitFar = e.splitFar;
        }
    }
    return count;
}

void validateLayout(Validator& v, const ShadowMapDesc& d) {
    if (!isCascaded(d.layout)) return;
    const char* elements = "ShadowMapDesc.elements";
    for (uint32_t i = 0; i < d.elementCount; ++i) {
        const ShadowMapElement& e = d.elements[i];
        if (d.layout == ShadowMapLayout::CascadedArray &&
            (e.offsetX != 0 || e.offsetY != 0 || e.width != d.width || e.height != d.height))
            v.fail({elements, i, ".width"},
                   "a CascadedArray element is a whole layer: offset (%u, %u), %u x %u texels, "
                   "but the layer is %u x %u at (0, 0)",
                   e.offsetX, e.offsetY, e.width, e.height, d.width, d.height);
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

} // namespace tyndall::detail
