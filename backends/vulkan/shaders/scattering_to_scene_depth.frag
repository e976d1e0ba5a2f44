#version 450
#extension GL_GOOGLE_include_directive : require
// ScatteringToSceneDepth: +F(d) per pixel, d = the scene distance, F = K (1 - e^{-σt d}) / σt with
// the light's per-pixel factor K (directional_factor.frag). Additive (ONE, ONE).
//
// Two variants move a directional light's term to the fill fallback when its volume went there
// (volume/light_volume.h; drawn indirectly, the gate pass giving them their instance): with
// TYNDALL_NEGATE, -F(d) into the accumulation, which cancels the term this pass added there; with
// TYNDALL_FILL_FALLBACK, +F(d_s) into the fallback at each of its rays: K at the centre of its
// k x k block of accumulation pixels, d_s the fallback's own distance, the same K and d_s its
// volume's faces read (shadow_volume_mesh.frag), so that each fallback pixel holds its ray's lit
// part, as the accumulation of a downsampled context does.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_LIGHT_FACTOR
#ifdef TYNDALL_FILL_FALLBACK
TYNDALL_DECLARE_VOLUME_TILES_READONLY
TYNDALL_DECLARE_FILL_FALLBACK_DISTANCE
#endif
#include "scattering.glsl"

layout(location = 0) out vec4 outScattering;

void main() {
#ifdef TYNDALL_FILL_FALLBACK
    int k = int(tiles.draws[TYNDALL_CONTROL_SLOT].firstVertex);
    vec3 K = texelFetch(lightFactor, ivec2(gl_FragCoord.xy) * k + k / 2, 0).rgb;
    float d = texelFetch(fillFallbackDistance, ivec2(gl_FragCoord.xy), 0).r;
    outScattering = vec4(K * transmittanceIntegral(view.extinction.rgb, d), 0.0);
#else
    vec4 factor = texelFetch(lightFactor, ivec2(gl_FragCoord.xy), 0); // K, scene distance
    vec3 F = factor.rgb * transmittanceIntegral(view.extinction.rgb, factor.w);
#ifdef TYNDALL_NEGATE
    F = -F;
#endif
    outScattering = vec4(F, 0.0);
#endif
}
