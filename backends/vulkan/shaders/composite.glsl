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
#include "scattering.glsl"
#include "low_resolution.glsl"

// Specialization constants (resources.cpp, ensurePipelines), the same for both entry shaders: the
// accumulation factor and the UpsampleQuality, so only the chosen upsampling is compiled in.
layout(constant_id = 0) const int kFactor = 1;
layout(constant_id = 1) const int kUpsampleQuality = 2;
// The fill fallback's factor k, 0 in the pipeline without it. A frame draws with this one only
// when a light drew into the fallback (the gate pass switches the composite's indirect draws).
layout(constant_id = 2) const int kFallbackFactor = 0;

// L at framebuffer pixel `pixel` of distance d. Accumulation pixel i's sample sits at framebuffer
// position f (i + 0.5), so the pixel centre lies at u = (pixel + 0.5) / f - 0.5 in accumulation
// texel-centre units; Bilinear weighs the 2 x 2 around u. Bilateral multiplies each weight by
// exp(-(|d_i - d| / (scale d))^2): samples on another surface (a silhouette) drop out; if all do,
// the sample nearest in distance stands in.
vec3 upsample(ivec2 pixel, float d) {
    const int f = kFactor;
    if (f == 1) return texelFetch(accumulation, pixel, 0).rgb;
    ivec2 lo, hi;
    accumulationTapRange(lo, hi);
    ivec2 block = pixel / f;
    const int quality = kUpsampleQuality;
    if (quality == 0) return texelFetch(accumulation, clamp(block, lo, hi), 0).rgb;
    vec2 u = (vec2(pixel) + 0.5) / float(f) - 0.5;
    ivec2 base = ivec2(floor(u));
    vec2 t = u - vec2(base);
    float invScale = 1.0 / (composite.upsample.z * max(d, 1e-6));
    vec3 sum = vec3(0.0);
    float weights = 0.0;
    for (int y = 0; y <= 1; ++y)
        for (int x = 0; x <= 1; ++x) {
            ivec2 texel = clamp(base + ivec2(x, y), lo, hi); // clamp-to-edge sampling
            float w = (x == 1 ? t.x : 1.0 - t.x) * (y == 1 ? t.y : 1.0 - t.y);
            if (quality == 2) {
                float r = (texelFetch(accumulationDistance, texel, 0).r - d) * invScale;
                w *= exp(-r * r);
            }
            sum += w * texelFetch(accumulation, texel, 0).rgb;
            weights += w;
        }
    // Bilinear weights sum to 1; 1e-4 of that means every sample was on another surface. Then the
    // nearest in distance among the 3 x 3 blocks around the pixel's own stands in: next to a
    // silhouette the 2 x 2 footprint may hold only blocks that took the other surface (the depth
    // copy's checkerboard of nearest and farthest texels, distance_downsample.frag).
    if (quality != 2 || weights > 1e-4) return sum / weights;
    // Written as a loop of at most one pass: a SIMD CPU rasterizer (lavapipe) runs an if-block
    // for every lane under a mask, but leaves a loop as soon as no lane needs it, so pixels away
    // from silhouettes do not pay for the search. GPUs treat both forms alike.
    ivec2 nearest = clamp(block, lo, hi);
    for (int pass = 0; pass < 1 && weights <= 1e-4; ++pass) {
        float nearestGap = 3.4e38;
        for (int y = -1; y <= 1; ++y)
            for (int x = -1; x <= 1; ++x) {
                ivec2 texel = clamp(block + ivec2(x, y), lo, hi);
                float gap = abs(texelFetch(accumulationDistance, texel, 0).r - d);
                if (gap < nearestGap) nearestGap = gap, nearest = texel;
            }
    }
    return texelFetch(accumulation, nearest, 0).rgb;
}

// The fill fallback's part of L at framebuffer pixel `pixel` of distance d: the shadowed sums
// (negative) of the lights drawn into it, at 1/k of the accumulation's resolution. Fallback pixel
// a holds the sum along the ray of accumulation pixel k a (exactly: its faces read that pixel's
// factor), whose sample sits at framebuffer position f (k a + 0.5); the 2 x 2 taps around the
// pixel are weighed bilinearly and by their distance as the bilateral upsampling weighs them, so
// at a sample's own pixel its value is taken as it is. If every tap is on another surface, the
// nearest in distance stands in.
vec3 fallbackSum(ivec2 pixel, float d, int k) {
    ivec2 lo, hi;
    accumulationTapRange(lo, hi);
    // The taps whose accumulation pixel k a lies in the range.
    ivec2 tapLo = (lo + k - 1) / k, tapHi = max(hi / k, tapLo);
    vec2 u = ((vec2(pixel) + 0.5) / float(kFactor) - 0.5) / float(k);
    ivec2 base = ivec2(floor(u));
    vec2 t = u - vec2(base);
    float invScale = 1.0 / (composite.upsample.z * max(d, 1e-6));
    vec3 sum = vec3(0.0);
    float weights = 0.0, nearestGap = 3.4e38;
    ivec2 nearest = clamp(base, tapLo, tapHi);
    for (int y = 0; y <= 1; ++y)
        for (int x = 0; x <= 1; ++x) {
            ivec2 tap = clamp(base + ivec2(x, y), tapLo, tapHi);
            float gap = abs(texelFetch(accumulationDistance, tap * k, 0).r - d);
            float r = gap * invScale;
            float w = (x == 1 ? t.x : 1.0 - t.x) * (y == 1 ? t.y : 1.0 - t.y) * exp(-r * r);
            sum += w * texelFetch(fillFallback, tap, 0).rgb;
            weights += w;
            if (gap < nearestGap) nearestGap = gap, nearest = tap;
        }
    return weights > 1e-4 ? sum / weights : texelFetch(fillFallback, nearest, 0).rgb;
}

// The two factors of framebuffer pixel `pixel`.
void compositeFactors(ivec2 pixel, out vec4 radiance, out vec4 transmittance) {
    float d = engineDepthDistance(pixel, texelFetch(engineDepth, pixel, 0).r);
    vec3 sigmaT = view.extinction.rgb;
    vec3 T = exp(-sigmaT * d);
    vec3 fog = composite.fogLight.rgb * totalScattering() * transmittanceIntegral(sigmaT, d);
    vec3 L = upsample(pixel, d);
    // Reconstructed at another resolution, the shadowed part may exceed the pixel's unshadowed
    // in-scattering by a little at a silhouette: L is kept >= 0. (Not behind a test of a value
    // read at run time: lavapipe ran such a loop's body for every pixel, 39 ms at 1080p.)
    if (kFallbackFactor > 0)
        L = max(L + fallbackSum(pixel, d, kFallbackFactor), vec3(0.0));
    float blend = composite.blend.x;
    radiance = vec4(blend * (L + fog), 0.0);
    transmittance = vec4(vec3(1.0 - blend) + blend * T, 1.0);
}
