// The composite's two factors at one framebuffer pixel, shared by its two entry shaders:
// composite.frag (dual-source blend onto the engine's target) and composite_outputs.frag (the
// separate output textures, PassKind::WriteOutputs), so both write the same values:
//   radiance      = vec4(blend (L + fog), 0)
//   transmittance = vec4((1 - blend) + blend T, 1)
// T = e^{-sigma_t d}, fog = fogLight sigma_s (1 - e^{-sigma_t d}) / sigma_t (isotropic ambient),
// d the pixel's own distance (un-projected from the engine's depth at binding 3, so T and fog are
// exact per pixel) and L upsampled from the accumulation (or the temporal filter's output), plus,
// in a frame where a light went over its fill bound, the fill fallback's part reconstructed.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_COMPOSITE
layout(set = 0, binding = TYNDALL_BINDING_SCENE_DEPTH) uniform sampler2D engineDepth;
TYNDALL_DECLARE_ACCUMULATION
TYNDALL_DECLARE_ACCUMULATION_DISTANCE
TYNDALL_DECLARE_FILL_FALLBACK
TYNDALL_DECLARE_FILL_FALLBACK_DISTANCE
#include "scattering.glsl"
#include "low_resolution.glsl"

// Specialization constants (resources.cpp, ensurePipelines), the same for both entry shaders: the
// accumulation factor and the UpsampleQuality, so only the chosen upsampling is compiled in.
layout(constant_id = 0) const int kFactor = 1;
layout(constant_id = 1) const int kUpsampleQuality = 2;
// The fill fallback's factor k, 0 in the pipeline without it. A frame draws with this one only
// when a light drew into the fallback (the gate pass switches the composite's indirect draws).
layout(constant_id = 2) const int kFallbackFactor = 0;

// Bilateral upsampling of `values` (distances `distances`) at framebuffer pixel `pixel` of
// distance d, sample i of `values` sitting at framebuffer position f (i + 0.5), taps clamped to
// [lo, hi]: the pixel centre lies at u = (pixel + 0.5) / f - 0.5 in sample units; each of the
// 2 x 2 around u weighs bilinearly times exp(-(|d_i - d| / (scale d))^2), so samples on another
// surface (a silhouette) drop out; if all do, the sample nearest in distance among the 3 x 3
// blocks around the pixel's own stands in: next to a silhouette the 2 x 2 footprint may hold only
// blocks that took the other surface (the depth copy's checkerboard of nearest and farthest
// texels, distance_downsample.frag).
vec3 bilateralUpsample(sampler2D values, sampler2D distances, int f, ivec2 lo, ivec2 hi,
                       ivec2 pixel, float d) {
    vec2 u = (vec2(pixel) + 0.5) / float(f) - 0.5;
    ivec2 base = ivec2(floor(u));
    vec2 t = u - vec2(base);
    float invScale = 1.0 / (composite.upsample.z * max(d, 1e-6));
    vec3 sum = vec3(0.0);
    float weights = 0.0;
    for (int y = 0; y <= 1; ++y)
        for (int x = 0; x <= 1; ++x) {
            ivec2 texel = clamp(base + ivec2(x, y), lo, hi); // clamp-to-edge sampling
            float r = (texelFetch(distances, texel, 0).r - d) * invScale;
            float w = (x == 1 ? t.x : 1.0 - t.x) * (y == 1 ? t.y : 1.0 - t.y) * exp(-r * r);
            sum += w * texelFetch(values, texel, 0).rgb;
            weights += w;
        }
    // Bilinear weights sum to 1; 1e-4 of that means every sample was on another surface.
    if (weights > 1e-4) return sum / weights;
    // Written as a loop of at most one pass: a SIMD CPU rasterizer (lavapipe) runs an if-block
    // for every lane under a mask, but leaves a loop as soon as no lane needs it, so pixels away
    // from silhouettes do not pay for the search. GPUs treat both forms alike.
    ivec2 block = pixel / f;
    ivec2 nearest = clamp(block, lo, hi);
    for (int pass = 0; pass < 1 && weights <= 1e-4; ++pass) {
        float nearestGap = 3.4e38;
        for (int y = -1; y <= 1; ++y)
            for (int x = -1; x <= 1; ++x) {
                ivec2 texel = clamp(block + ivec2(x, y), lo, hi);
                float gap = abs(texelFetch(distances, texel, 0).r - d);
                if (gap < nearestGap) nearestGap = gap, nearest = texel;
            }
    }
    return texelFetch(values, nearest, 0).rgb;
}

// L at framebuffer pixel `pixel` of distance d, from the accumulation at factor f; Bilinear
// weighs the 2 x 2 around the pixel centre, Bilateral as bilateralUpsample.
vec3 upsample(ivec2 pixel, float d) {
    const int f = kFactor;
    if (f == 1) return texelFetch(accumulation, pixel, 0).rgb;
    ivec2 lo, hi;
    accumulationTapRange(lo, hi);
    const int quality = kUpsampleQuality;
    if (quality == 0) return texelFetch(accumulation, clamp(pixel / f, lo, hi), 0).rgb;
    if (quality == 2)
        return bilateralUpsample(accumulation, accumulationDistance, f, lo, hi, pixel, d);
    vec2 u = (vec2(pixel) + 0.5) / float(f) - 0.5;
    ivec2 base = ivec2(floor(u));
    vec2 t = u - vec2(base);
    vec3 sum = vec3(0.0);
    for (int y = 0; y <= 1; ++y)
        for (int x = 0; x <= 1; ++x) {
            ivec2 texel = clamp(base + ivec2(x, y), lo, hi);
            float w = (x == 1 ? t.x : 1.0 - t.x) * (y == 1 ? t.y : 1.0 - t.y);
            sum += w * texelFetch(accumulation, texel, 0).rgb;
        }
    return sum;
}

// The fill fallback's part of L at framebuffer pixel `pixel` of distance d: the lit parts of the
// lights drawn into it, at 1/k of the accumulation's resolution, upsampled as a downsampled
// accumulation is (bilateralUpsample, f k framebuffer pixels a sample) with the fallback's own
// distances, over the fallback pixels whose ray lies strictly inside the view (tapRangeAt).
vec3 fallbackSum(ivec2 pixel, float d, int k) {
    ivec2 lo, hi;
    tapRangeAt(view.viewport, 1.0 / float(kFactor * k), lo, hi);
    return bilateralUpsample(fillFallback, fillFallbackDistance, kFactor * k, lo, hi, pixel, d);
}

// The two factors of framebuffer pixel `pixel`.
void compositeFactors(ivec2 pixel, out vec4 radiance, out vec4 transmittance) {
    float d = engineDepthDistance(pixel, texelFetch(engineDepth, pixel, 0).r);
    vec3 sigmaT = view.extinction.rgb;
    vec3 T = exp(-sigmaT * d);
    vec3 fog = composite.fogLight.rgb * totalScattering() * transmittanceIntegral(sigmaT, d);
    vec3 L = upsample(pixel, d);
    // A light moved to the fallback leaves +F - F in the accumulation, 0 up to rounding: L is
    // kept >= 0. (Not behind a test of a value read at run time: lavapipe ran such a loop's body
    // for every pixel, 39 ms at 1080p.)
    if (kFallbackFactor > 0)
        L = max(L + fallbackSum(pixel, d, kFallbackFactor), vec3(0.0));
    float blend = composite.blend.x;
    radiance = vec4(blend * (L + fog), 0.0);
    transmittance = vec4(vec3(1.0 - blend) + blend * T, 1.0);
}
