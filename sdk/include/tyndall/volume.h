// How finely a light's volume is built and rendered.
#pragma once

#include <cstdint>

namespace tyndall {

// How finely the light-volume mesh samples the shadow map. The mesh draws each bilinear patch of
// the canonical visibility surface as triangles; its error shrinks with the square of the cell
// size, its cost grows with the cell count.
enum class TessellationQuality : uint32_t {
    Low,    // one cell per 2 × 2 texels: occluders thinner than 2 texels can vanish
    Medium, // one cell per texel: vertices on the texel centres, each patch drawn as 2 triangles
    High,   // 2 × 2 cells per texel: about a quarter of Medium's error, 4 × its vertices
};

struct VolumeDesc {
    // Target screen length of a light-volume mesh edge, pixels, [1, 64], for the view-adaptive
    // tessellation. Validated, not used yet: the mesh is a uniform grid set by
    // tessellationQuality and maxMeshResolution.
    float targetRayResolution = 12.0f;
    // Upper bound on the light-volume grid's cells per side, [1, 4096] (at least 3 are drawn).
    uint32_t maxMeshResolution = 2048;
    // Added to the stored shadow depth before comparing, shadow-map depth units, [0, 1).
    float depthBias = 0.0f;
    TessellationQuality tessellationQuality = TessellationQuality::Medium;
};

} // namespace tyndall
