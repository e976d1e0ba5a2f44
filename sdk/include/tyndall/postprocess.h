// How the accumulated scattering is filtered and composited onto the scene.
#pragma once

#include "tyndall/types.h"

namespace tyndall {

enum class UpsampleQuality : uint32_t { Point, Bilinear, Bilateral };

struct PostprocessDesc {
    // The temporal filter and the upsampling belong to the low-resolution pipeline. Until it lands
    // the accumulation is at full resolution: these three fields are validated and passed to the
    // backend (GpuCompositeConstants), and change nothing yet.
    // Weight of the history in the temporal filter, [0, 1): 0 disables the filter.
    float temporalFactor = 0.0f;
    // Relative change above which the history sample is rejected, > 0.
    float filterThreshold = 0.2f;
    UpsampleQuality upsampleQuality = UpsampleQuality::Bilateral;
    // Fog: in-scattering of a uniform ambient light (no shadows) added on top, W·m⁻²·sr⁻¹.
    bool fog = false;
    Float3 fogLight;
    // Blend of the result with the unlit scene, [0, 1]: 1 applies the full scattering.
    float blendFactor = 1.0f;
};

} // namespace tyndall
