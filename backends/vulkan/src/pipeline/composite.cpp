// Composite: the one full-screen pass at framebuffer resolution (composite.frag): upsampling of
// the accumulation (or of the temporal filter's output), transmittance and fog from the pixel's
// own distance (from the engine's depth), dual-source blend onto the engine's target.
#include "recording.h"

namespace tyndall::vk::detail {

void recordComposite(View& v, VkCommandBuffer cmd, const PassDesc&, VkPipeline pipeline,
                     const Texture& target, const Texture& sceneDepth,
                     const VkRect2D& viewportRect) {
    LowResolution& low = v.low;
    Descriptors d;
    d.view(v);
    d.composite(v);
    d.image(kBindingSceneDepth, sceneDepth.view, sceneDepth.layout);
    d.shaderRead(kBindingAccumulation,
                 low.filtered ? low.history[low.current].view : v.accumulationView);
    d.shaderRead(kBindingAccumulationDistance, low.accumulationDistanceTexture.view);
    drawFullscreen(v, cmd, target.view, target.layout, viewportRect, pipeline, d);
    low.filtered = false;
}

} // namespace tyndall::vk::detail
