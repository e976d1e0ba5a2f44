// What each preset trades. So far the pipeline accumulates at full resolution without MSAA or
// temporal filtering, so the presets differ in the light-volume mesh: the mesh is what costs
// (vertices and fill), coarser meshes lose occluders smaller than a cell, and finer ones shrink
// the error of drawing the bilinear shadow surface as triangles. For a 512² shadow map: Low 128
// cells per side, Medium 258, High 513 (a vertex per texel), Ultra 1024 (2 × 2 per texel). The
// downsampled, MSAA and temporal settings join the presets with the low-resolution pipeline.
#include "tyndall/presets.h"

namespace tyndall {

const char* toString(Quality quality) {
    switch (quality) {
    case Quality::Low: return "Low";
    case Quality::Medium: return "Medium";
    case Quality::High: return "High";
    case Quality::Ultra: return "Ultra";
    }
    return "Unknown";
}

ContextDesc presetContext(Quality, uint32_t framebufferWidth, uint32_t framebufferHeight) {
    ContextDesc desc;
    desc.framebufferWidth = framebufferWidth;
    desc.framebufferHeight = framebufferHeight;
    desc.downsample = DownsampleMode::Full;
    desc.msaaSamples = 1;
    desc.temporalFilter = false;
    return desc;
}

VolumeDesc presetVolume(Quality quality) {
    // The grid density sets what the volume can represent (Low loses occluders thinner than two
    // texels); targetRayResolution sets how far the view may coarsen it where cells look small;
    // flatTolerance how far from a plane a tile may be and still be drawn as one quad. Ultra never
    // coarsens a tile that is not flat: it is the preset that keeps the method exact.
    VolumeDesc desc;
    desc.maxMeshResolution = kMaxVolumeMeshCells;
    switch (quality) {
    case Quality::Low:
        desc.tessellationQuality = TessellationQuality::Low;
        desc.targetRayResolution = 8.0f;
        desc.flatTolerance = 1e-5f;
        break;
    case Quality::Medium:
        desc.tessellationQuality = TessellationQuality::Medium;
        desc.targetRayResolution = 4.0f;
        desc.flatTolerance = 4e-6f;
        break;
    case Quality::High:
        desc.tessellationQuality = TessellationQuality::Medium;
        desc.targetRayResolution = 1.0f;
        desc.flatTolerance = 1e-6f;
        break;
    case Quality::Ultra:
        desc.tessellationQuality = TessellationQuality::High;
        desc.targetRayResolution = 0.0f;
        desc.flatTolerance = 1e-6f;
        break;
    }
    return desc;
}

PostprocessDesc presetPostprocess(Quality) {
    PostprocessDesc desc;
    desc.temporalFactor = 0.0f;
    desc.upsampleQuality = UpsampleQuality::Bilateral;
    desc.blendFactor = 1.0f;
    return desc;
}

} // namespace tyndall
