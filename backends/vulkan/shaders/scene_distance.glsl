// The view ray of an ACCUMULATION pixel. Accumulation pixel (i, j) is shaded for the ray through
// the framebuffer position f (i + 0.5 + jitter) (GpuViewConstants::accumulation). The backend
// shifts the rasterizer's viewport by the same jitter, so the light-volume mesh is rasterized at
// that same sample, and every pass of a light uses this one ray per pixel (through the light
// factor, directional_factor.frag): the terms beyond the scene cancel exactly. Needs
// scattering.glsl.

// The framebuffer position (pixels, not rounded) of accumulation pixel `pixel`'s sample.
vec2 accumulationSamplePosition(ivec2 pixel) {
    return (vec2(pixel) + 0.5 + view.accumulation.zw) * view.accumulation.x;
}
