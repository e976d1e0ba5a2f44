// Composite: the one full-screen pass at framebuffer resolution (composite.frag): upsampling of
// the accumulation (or of the temporal filter's output), transmittance and fog from the pixel's
// own distance (from the engine's depth), dual-source blend onto the engine's target.
#include "recording.h"

namespace tyndall::vk::detail {

void recordComposite(Backend& b, VkCommandBuffer cmd, const PassDesc&, VkPipeline pipeline,
                     const Texture& target, const Texture& sceneDepth,
                     const VkRect2D& viewportRect) {
    LowResolution& low = b.low;
    Descriptors d;
    d.view(b);
    d.composite(b);
    d.image(kBindingSceneDepth, sceneDepth.view, sceneDepth.layout);
    d.shaderRead(kBindingAccumulation,
                 low.filtered ? low.history[low.current].view : b.accumulationView);
    d.shaderRead(kBindingAccumulationDistance, low.accumulationDistanceTexture.view);
    drawFullscreen(b, cmd, target.view, target.layout, viewportRect, pipeline, d);
    low.filtered = false;
}

} // namespace tyndall::vk::detail
