// What each preset trades. So far the pipeline accumulates at full resolution without MSAA or
// temporal filtering, so the presets differ in the light-volume mesh: the mesh is what costs
// (fill and vertices), and coarser meshes lose occluders smaller than a cell. The downsampled,
// MSAA and temporal settings join the presets with the low-resolution pipeline.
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
        desc.maxMeshResolution = 64;
        desc.targetRayResolution = 24.0f;
        desc.tessellationQuality = TessellationQuality::Low;
        break;
    case Quality::Medium:
        desc.maxMeshResolution = 128;
        desc.targetRayResolution = 16.0f;
        desc.tessellationQuality = TessellationQuality::Medium;
        break;
    case Quality::High:
        desc.maxMeshResolution = 256;
        desc.targetRayResolution = 8.0f;
        desc.tessellationQuality = TessellationQuality::High;
        break;
    case Quality::Ultra:
        // One cell per shadow-map texel (the cap only binds above 4096²): canonical visibility.
        desc.maxMeshResolution = 4096;
        desc.targetRayResolution = 1.0f;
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
