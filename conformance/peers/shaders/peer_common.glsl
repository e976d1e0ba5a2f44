// What the peer methods share: the core's view block (the same phase functions, scene distance
// and view rays as Tyndall's own passes, backends/vulkan/shaders/), the peers' block, the frame's
// depth and shadow texels, and the canonical shadow-map visibility of docs/conventions.md.
//
// Bindings (one descriptor set, src/peer_renderer.cpp): 0 the core's ViewConstants, 1
// PeerConstants, 2 the camera depth (one float per pixel, row-major), 3 every light's shadow
// image (one float per texel, layers stacked top to bottom), 4 the result (per pixel: in-scatter
// rgb, then transmittance rgb), 5 the froxel grid, 6 a temporal froxel setting's history (the
// last frame's blended injection, the grid's layout).
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
#include "scattering.glsl"
#include "low_resolution.glsl"
#include "peer_constants.h"

layout(std140, set = 0, binding = 1) uniform PeerBlock { PeerConstants peer; };
layout(std430, set = 0, binding = 2) readonly buffer DepthTexels { float depthTexels[]; };
layout(std430, set = 0, binding = 3) readonly buffer ShadowTexels { float shadowTexels[]; };

// Jimenez 2014's interleaved gradient noise, [0, 1): neighbouring pixels get well-spread offsets,
// so a jittered march's error turns into fine noise instead of banding.
float interleavedGradientNoise(vec2 pixel) {
    return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
}

int lightCount() { return int(peer.frame.z + 0.5); }

// Irradiance times Σ σs,i p_i(θ) of directional light `l` for a view ray of direction `ray`:
// constant along the ray (W·m⁻³·sr⁻¹ per channel).
vec3 lightPhase(int l, vec3 ray) {
    return peer.lights[l].intensity.rgb *
           scatteringPhase(phaseAngle(peer.lights[l].direction.xyz, -ray));
}

float shadowTexel(int l, ivec2 texel) {
    uint row = uint(peer.lights[l].shadowImage.x + 0.5);
    uint base = uint(peer.lights[l].shadowImage.w + 0.5);
    return shadowTexels[base + uint(texel.y) * row + uint(texel.x)];
}

int elementCount(int l) { return int(peer.lights[l].intensity.w + 0.5); }
bool cascaded(int l) { return peer.lights[l].direction.w > 0.5; }

// The bilinear depth of element e of light l at its clip coordinates, compared with the point's:
// lit iff the point's element depth is <= the stored depth interpolated bilinearly between texel
// centres (edge texels extend to the border), >= with reversed depth. The depth bias is 0, as in
// the suite's references.
float projectiveVisibility(int l, int e, vec4 clip) {
    vec4 rect = peer.lights[l].elementRect[e];
    ivec2 size = ivec2(rect.zw + 0.5);
    vec2 st = clamp((clip.xy / clip.w + 1.0) * 0.5 * rect.zw - 0.5, vec2(0.0), rect.zw - 1.0);
    ivec2 i0 = min(ivec2(st), max(size - 2, ivec2(0)));
    ivec2 i1 = min(i0 + 1, size - 1);
    vec2 f = st - vec2(i0);
    ivec2 origin = ivec2(rect.xy + 0.5);
    float d00 = shadowTexel(l, origin + i0);
    float d10 = shadowTexel(l, origin + ivec2(i1.x, i0.y));
    float d01 = shadowTexel(l, origin + ivec2(i0.x, i1.y));
    float d11 = shadowTexel(l, origin + i1);
    float surface = mix(mix(d00, d10, f.x), mix(d01, d11, f.x), f.y);
    float depth = clip.z / clip.w;
    bool lit = peer.lights[l].shadowImage.z > 0.5 ? depth >= surface : depth <= surface;
    return lit ? 1.0 : 0.0;
}

// Canonical visibility of a directional light's element e at clip coordinates `clip`: 1 lit,
// 0 shadowed; outside the element's volume the medium is lit.
float elementVisibility(int l, int e, vec4 clip) {
    if (!(clip.w > 0.0) || abs(clip.x) > clip.w || abs(clip.y) > clip.w || clip.z < 0.0 ||
        clip.z > clip.w)
        return 1.0;
    return projectiveVisibility(l, e, clip);
}

bool isLocal(int l) { return peer.lights[l].position.w > 0.5; }

// A dual paraboloid texel's inverse distance 1 / r (its stored depth, linear in r, clamped to
// the far plane): what the canonical visibility interpolates between texel centres.
float inverseDistance(int l, ivec2 texel) {
    float stored = shadowTexel(l, texel);
    float depth = min(1.0, peer.lights[l].shadowImage.z > 0.5 ? 1.0 - stored : stored);
    float zNear = peer.lights[l].local.x, zFar = peer.lights[l].local.y;
    return 1.0 / (zNear + depth * (zFar - zNear));
}

// Canonical visibility of camera-relative point p under local light l's shadow map: projective
// elements (a spot's frustum, a cube's faces) take the first element whose frustum holds the
// point and light nothing outside every one; a dual paraboloid the hemisphere of the point's z
// in element 0's view space, lit iff r times the interpolated inverse distance is <= 1.
float localVisibility(int l, vec3 p) {
    int count = elementCount(l);
    if (count == 0) return 1.0;
    if (peer.lights[l].local.z > 0.5) {
        vec3 v = (peer.lights[l].elementMatrix[0] * vec4(p, 1.0)).xyz;
        int e = 0;
        if (v.z < 0.0) {
            e = 1;
            v = (peer.lights[l].elementMatrix[1] * vec4(p, 1.0)).xyz;
        }
        float r = length(v);
        float denominator = r + max(v.z, 0.0);
        if (!(denominator > 0.0)) return 1.0;
        vec4 rect = peer.lights[l].elementRect[e];
        ivec2 size = ivec2(rect.zw + 0.5);
        vec2 st = clamp((v.xy / denominator + 1.0) * 0.5 * rect.zw - 0.5, vec2(0.0),
                        rect.zw - 1.0);
        ivec2 i0 = min(ivec2(st), max(size - 2, ivec2(0)));
        ivec2 i1 = min(i0 + 1, size - 1);
        vec2 f = st - vec2(i0);
        ivec2 origin = ivec2(rect.xy + 0.5);
        float q = mix(mix(inverseDistance(l, origin + i0),
                          inverseDistance(l, origin + ivec2(i1.x, i0.y)), f.x),
                      mix(inverseDistance(l, origin + ivec2(i0.x, i1.y)),
                          inverseDistance(l, origin + i1), f.x),
                      f.y);
        return r * q <= 1.0 ? 1.0 : 0.0;
    }
    for (int e = 0; e < count; ++e) {
        vec4 clip = peer.lights[l].elementMatrix[e] * vec4(p, 1.0);
        if (!(clip.w > 0.0) || abs(clip.x) > clip.w || abs(clip.y) > clip.w) continue;
        return projectiveVisibility(l, e, clip);
    }
    return 0.0;
}

// The in-scattered radiance per metre of a local light at camera-relative p on a view ray of
// direction `ray` (W·m⁻³·sr⁻¹ per channel): σs p(θ) · I · A(r) · S(cos α) · e^{-σt r} · V, zero
// beyond the range and outside a spot's cone (docs/conventions.md, "Local lights").
vec3 localInScatter(int l, vec3 p, vec3 ray) {
    vec3 fromLight = p - peer.lights[l].position.xyz;
    float r = length(fromLight);
    if (!(r > 0.0) || r > peer.lights[l].local.y) return vec3(0.0);
    vec3 propagation = fromLight / r;
    float emission = 1.0;
    float cosOuter = peer.lights[l].spot.x;
    if (cosOuter > -1.5) {
        float x = (dot(propagation, peer.lights[l].direction.xyz) - cosOuter) / (1.0 - cosOuter);
        if (x < 0.0) return vec3(0.0);
        x = min(x, 1.0);
        int falloff = int(peer.lights[l].spot.y + 0.5);
        if (falloff == 1) emission = x * x * (3.0 - 2.0 * x);
        if (falloff == 2) emission = pow(x, peer.lights[l].spot.z);
    }
    int mode = int(peer.lights[l].local.w + 0.5);
    vec3 a = peer.lights[l].attenuation.xyz;
    float polynomial = a.x + r * (a.y + r * a.z);
    if (mode == 0) emission /= r * r;
    if (mode == 1) emission = polynomial > 0.0 ? emission / polynomial : 0.0;
    if (mode == 2) emission *= max(polynomial, 0.0) / (r * r);
    if (emission == 0.0 || localVisibility(l, p) == 0.0) return vec3(0.0);
    return peer.lights[l].intensity.rgb * emission * exp(-view.extinction.rgb * r) *
           scatteringPhase(phaseAngle(propagation, -ray));
}

// Canonical visibility of camera-relative point p at view depth `viewDepth` under directional
// light l. The element is the one cascade whose split range holds the view depth (or the single
// element); beyond the last split the medium is lit.
float lightVisibility(int l, vec3 p, float viewDepth) {
    int count = elementCount(l);
    if (count == 0) return 1.0;
    int e = 0;
    if (cascaded(l)) {
        e = -1;
        for (int k = 0; k < count; ++k) {
            vec4 split = peer.lights[l].elementSplit[k];
            if (viewDepth >= split.x && viewDepth < split.y) {
                e = k;
                break;
            }
        }
        if (e < 0) return 1.0;
    }
    return elementVisibility(l, e, peer.lights[l].elementMatrix[e] * vec4(p, 1.0));
}

// The pixel's scene distance (metres, the sky clamped to zFar) and view ray, as Tyndall's passes
// compute them.
float pixelDistance(ivec2 pixel) {
    return engineDepthDistance(pixel, depthTexels[uint(pixel.y) * uint(peer.frame.x + 0.5) +
                                                  uint(pixel.x)]);
}

// Froxel slice boundary s (in [0, grid.z]) -> view depth, metres.
float sliceDepth(float s) {
    return peer.froxelDepth.x * (exp2(s / peer.froxelDepth.y) - 1.0);
}
// View depth -> continuous slice coordinate.
float depthSlice(float viewDepth) {
    return peer.froxelDepth.y * log2(viewDepth / peer.froxelDepth.x + 1.0);
}
