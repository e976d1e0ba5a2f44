// The scene distance and view ray of an ACCUMULATION pixel (the accumulation passes:
// ScatteringToSceneDepth and ShadowVolumeMesh call sceneDistance(ivec2(gl_FragCoord.xy), rayDir)).
// Needs scattering.glsl and TYNDALL_DECLARE_SCENE_DEPTH, whose texture holds, in these passes, the
// accumulation-resolution distance BeginAccumulation wrote (R32F, metres from the eye; the far
// plane's distance for sky pixels, so the medium is integrated up to it).
//
// Accumulation pixel (i, j) is shaded for the ray through the framebuffer position
// f (i + 0.5 + jitter) (GpuViewConstants::accumulation). The backend shifts the rasterizer's
// viewport by the same jitter, so the light-volume mesh is rasterized at that same sample, and
// both accumulation passes use this one ray per pixel: the terms beyond the scene cancel exactly.

// The framebuffer position (pixels, not rounded) of accumulation pixel `pixel`'s sample.
vec2 accumulationSamplePosition(ivec2 pixel) {
    return (vec2(pixel) + 0.5 + view.accumulation.zw) * view.accumulation.x;
}

// Also returns the normalized ray direction eye -> scene point of the pixel's sample.
float sceneDistance(ivec2 pixel, out vec3 rayDir) {
    rayDir = viewRayThrough(accumulationSamplePosition(pixel));
    return texelFetch(sceneDepth, pixel, 0).r;
}
