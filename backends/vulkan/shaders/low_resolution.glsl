// Shared by the temporal filter and the composite (needs TYNDALL_DECLARE_VIEW).

// The accumulation pixels whose (unjittered) sample lies strictly inside the view: a partial
// block at the far edge of a view whose size is not a multiple of f has its sample on or beyond
// the edge, where the accumulation passes rasterize nothing; reads clamp to this range instead.
void accumulationTapRange(out ivec2 lo, out ivec2 hi) {
    vec2 first = view.viewport.xy * view.accumulation.y;
    vec2 last = (view.viewport.xy + view.viewport.zw) * view.accumulation.y;
    lo = ivec2(floor(first - 0.5)) + 1;
    hi = ivec2(ceil(last - 0.5)) - 1;
    hi = max(hi, lo);
}
