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
    VolumeDesc desc;
    switch (quality) {
    case Quality::Low:
        desc.maxMeshResolution = 128;
        desc.targetRayResolution = 24.0f;
        desc.tessellationQuality = TessellationQuality::Low;
        break;
    case Quality::Medium:
        desc.maxMeshResolution = 512;
        desc.targetRayResolution = 16.0f;
        desc.tessellationQuality = TessellationQuality::Low;
        break;
    case Quality::High:
        desc.maxMeshResolution = 2048;
        desc.targetRayResolution = 8.0f;
        desc.tessellationQuality = TessellationQuality::Medium;
        break;
    case Quality::Ultra:
        desc.maxMeshResolution = 4096;
        desc.targetRayResolution = 4.0f;
        desc.tessellationQuality = TessellationQuality::High;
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
