// Shared by the temporal filter and the composite (needs TYNDALL_DECLARE_VIEW).

// The samples, of a target whose sample i sits at framebuffer position (i + 0.5) / invFactor,
// that lie strictly inside `viewport`: a partial block at the far edge of a view whose size is
// not a multiple of the factor has its sample on or beyond the edge, where the passes rasterize
// nothing; reads clamp to this range instead.
void tapRangeAt(vec4 viewport, float invFactor, out ivec2 lo, out ivec2 hi) {
    vec2 first = viewport.xy * invFactor;
    vec2 last = (viewport.xy + viewport.zw) * invFactor;
    lo = ivec2(floor(first - 0.5)) + 1;
    hi = ivec2(ceil(last - 0.5)) - 1;
    hi = max(hi, lo);
}

// The accumulation pixels whose (unjittered) sample lies strictly inside `viewport`.
void tapRange(vec4 viewport, out ivec2 lo, out ivec2 hi) {
    tapRangeAt(viewport, view.accumulation.y, lo, hi);
}

// This frame's range.
void accumulationTapRange(out ivec2 lo, out ivec2 hi) { tapRange(view.viewport, lo, hi); }

// The engine's depth clamped to the sky depth (GpuViewConstants::depthParams.w, the depth of view
// depth zFar): sky pixels and anything beyond integrate the medium to that plane, and a depth at
// an infinite far plane (w = 0) is never un-projected. A no-op for finite depth conventions,
// whose sky depth is the far plane's own 1 (or 0 reversed).
float skyClampedDepth(float depth) {
    return view.depthParams.z > 0.5 ? max(depth, view.depthParams.w)
                                    : min(depth, view.depthParams.w);
}

// The distance eye -> scene point of the engine's depth texel `pixel` (framebuffer pixels). The
// depth was rendered with the engine's jitter, so it is un-projected at its pixel centre minus
// that jitter with the unjittered matrices.
float engineDepthDistance(ivec2 pixel, float depth) {
    vec2 position = vec2(pixel) + 0.5 - view.engineJitter.xy;
    vec2 ndc = (position - view.viewport.xy) / view.viewport.zw * 2.0 - 1.0;
    vec4 p = view.inverseViewProjection * vec4(ndc, skyClampedDepth(depth), 1.0);
    return length(p.xyz / p.w - view.eyePosition.xyz);
}
