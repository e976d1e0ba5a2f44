// How the accumulated scattering is filtered and composited onto the scene.
#pragma once

#include "tyndall/types.h"

namespace tyndall {

enum class UpsampleQuality : uint32_t { Point, Bilinear, Bilateral };

struct PostprocessDesc {
    // Temporal filter (only with ContextDesc::temporalFilter). Weight of the history, [0, 1): 0
    // composites the current (jittered) frame alone, 0.9 averages about the last 10 frames.
    float temporalFactor = 0.0f;
    // Relative change of the scene distance above which a history sample is rejected (a
    // disocclusion), > 0: |d_history - d_expected| > filterThreshold · d_expected. The history's
    // colour is also clamped to the 3 x 3 neighbourhood of the current frame.
    float filterThreshold = 0.2f;
    // How the accumulation is brought to full resolution (ContextDesc::downsample Half or
    // Quarter; at Full every quality reads the pixel's own accumulation texel): Point takes the
    // accumulation pixel covering the pixel, Bilinear interpolates the 2 x 2 nearest, Bilateral
    // also weighs each by how close its scene distance is to the pixel's (keeps silhouettes).
    UpsampleQuality upsampleQuality = UpsampleQuality::Bilateral;
    // Fog: in-scattering of a uniform ambient light (no shadows) added on top, W·m⁻²·sr⁻¹.
    bool fog = false;
    Float3 fogLight;
    // Blend of the result with the unlit scene, [0, 1]: 1 applies the full scattering.
    float blendFactor = 1.0f;
};

} // namespace tyndall
