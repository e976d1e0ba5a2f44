// How finely a light's volume is built and rendered.
#pragma once

#include <cstdint>

namespace tyndall {

enum class TessellationQuality : uint32_t { Low, Medium, High };

struct VolumeDesc {
    // Target screen length of a light-volume mesh edge, pixels, [1, 64]. Smaller is finer and
    // slower; the core picks the coarsest mesh that meets it, capped by maxMeshResolution.
    float targetRayResolution = 12.0f;
    // Upper bound on the light-volume grid's cells per side, [1, 4096]. The mesh never exceeds the
    // shadow map's own resolution: one cell per texel reproduces canonical visibility.
    uint32_t maxMeshResolution = 2048;
    // Added to the stored shadow depth before comparing, shadow-map depth units, [0, 1).
    float depthBias = 0.0f;
    TessellationQuality tessellationQuality = TessellationQuality::High;
};

} // namespace tyndall
