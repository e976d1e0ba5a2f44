#version 450
#extension GL_GOOGLE_include_directive : require
// The per-pixel ray march (the peer of Bevy's volumetric fog, 64 steps by default): N equal steps
// from the eye to the scene point, one shadow-map visibility sample per step at a per-pixel
// jittered offset (interleaved gradient noise), each step's transmittance integrated exactly
// ((1 - e^{-σt Δ}) / σt, energy conserving): unshadowed, the march is exact at any N; shadowed,
// its error is the visibility's sampling error.
//
// Written for speed as a shipping march is: the phase term of a directional light is constant
// along the ray, so each light's steps only sum T · V; a step's element clip coordinates are
// affine in t (one multiply-add instead of a matrix per step); cascades are walked as the runs of
// steps whose view depth lies in each one's split range, in order, with no per-step search.
// Local lights (spot, omni) evaluate their whole in-scatter at each step: emission, phase and
// the light-to-sample transmittance change along the ray.
#include "peer_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, set = 0, binding = 4) writeonly buffer Result { vec4 result[]; };

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = ivec2(peer.frame.xy + 0.5);
    if (pixel.x >= size.x || pixel.y >= size.y) return;
    float d = pixelDistance(pixel);
    vec3 ray = viewRayThrough(vec2(pixel) + 0.5);
    float axial = dot(ray, peer.viewAxis.xyz);
    vec3 sigmaT = view.extinction.rgb;
    int steps = int(peer.march.x + 0.5);
    float dt = d / float(steps);
    vec3 stepTransmittance = exp(-sigmaT * dt);
    float jitter = interleavedGradientNoise(vec2(pixel));

    vec3 inScatter = vec3(0.0);
    int lights = lightCount();
    for (int l = 0; l < lights && dt > 0.0; ++l) {
        if (isLocal(l)) {
            vec3 transmittance = vec3(1.0);
            for (int i = 0; i < steps; ++i) {
                vec3 p = ray * ((float(i) + jitter) * dt);
                inScatter += transmittance * localInScatter(l, p, ray);
                transmittance *= stepTransmittance;
            }
            continue;
        }
        vec3 weight = vec3(0.0); // Σ_i T(step i's start) · V(t_i)
        vec3 transmittance = vec3(1.0);
        int i = 0;
        int count = elementCount(l);
        for (int e = 0; e < count; ++e) {
            // The steps of this element: all of them for a single map, else those whose view
            // depth (t_i · axial, t_i = (i + jitter) dt) is in [splitNear, splitFar).
            int end = steps;
            if (cascaded(l)) {
                float splitFar = peer.lights[l].elementSplit[e].y / axial;
                end = int(clamp(ceil(splitFar / dt - jitter), float(i), float(steps)));
            }
            mat4 m = peer.lights[l].elementMatrix[e];
            vec4 clipOrigin = m[3], clipStep = m * vec4(ray * dt, 0.0);
            for (; i < end; ++i) {
                weight += transmittance *
                          elementVisibility(l, e, clipOrigin + (float(i) + jitter) * clipStep);
                transmittance *= stepTransmittance;
            }
        }
        // Unshadowed, or beyond the last cascade: lit.
        for (; i < steps; ++i) {
            weight += transmittance;
            transmittance *= stepTransmittance;
        }
        inScatter += lightPhase(l, ray) * weight;
    }
    inScatter *= transmittanceIntegral(sigmaT, dt);
    uint index = uint(pixel.y * size.x + pixel.x);
    result[2u * index] = vec4(inScatter, 0.0);
    result[2u * index + 1u] = vec4(exp(-sigmaT * d), 0.0);
}
