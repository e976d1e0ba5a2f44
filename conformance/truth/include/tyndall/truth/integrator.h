// The ground-truth integrator: CPU, double precision, adaptive quadrature with an error estimate.
// It is the truth the polygonal method is measured against and shares none of its code: it walks
// each view ray through the shadow map's texel cells, finds exactly where canonical visibility
// (ARCHITECTURE.md §2) changes — the ray against the bilinear depth surface is a quadratic per
// cell — and integrates each lit interval adaptively.
//
// Model (docs/conventions.md), per pixel centre and RGB channel:
//   L_S = ∫_0^d σs·p(θ)·E(t)·V(t)·e^{-σt (t + D(t))} dt,  T = e^{-σt d},
// summed over the lights, d = sceneDistance(). Directional: E = intensity (irradiance), θ
// constant, D = 0. Spot and omni, r(t) = distance from the light to the sample, D = r:
//   E = intensity · A(r) · S(cos α), zero where r > LocalLight::zFar,
//   A: AttenuationMode None → 1/r²; InvPolynomial → 1/(a0 + a1·r + a2·r²) (0 where that
//      denominator is <= 0); Polynomial → max(0, a0 + a1·r + a2·r²)/r²,
//   S (spots; α between the spot axis and the direction light → sample, x = (cos α − cosOuter) /
//      (1 − cosOuter), zero outside the cone x < 0):
//      None → 1; Variable → x^falloffPower;
//      Fixed → smoothstep: x²·(3 − 2x). This is the definition of SpotFalloffMode::Fixed; the GPU
//              solver's look-up terms must reproduce it.
// cos θ = dot(direction of propagation at the sample, −view direction).
//
// Visibility V per light (Visibility):
// - ShadowMap: canonical visibility. The point's element:
//   Single: the one element. Cube: the first face whose frustum (x, y in [-w, w], w > 0) holds
//     the point — for 6 faces of 90° about the light, the face of the major axis of
//     (p − light) in the faces' frame. DualParaboloid: element 0 where the point's z in element
//     0's view space is >= 0, else element 1. CascadedAtlas, CascadedArray (directional only):
//     the cascade whose [splitNear, splitFar) holds the point's view depth (clip w of
//     the viewer's viewProjection, LightInput::viewer or Inputs::viewer), so each point of a
//     view ray has exactly one cascade however their volumes overlap; beyond the last split the
//     medium is lit.
//   Layered layouts (CascadedArray, Cube) stack the layers top to bottom in the image, layer k in
//   rows [k·ShadowMapDesc::height, (k+1)·ShadowMapDesc::height); the others (Single,
//   CascadedAtlas, DualParaboloid) place each element at its offsetX, offsetY in one texture.
//   Projective elements (all but the paraboloid) are found exactly: each ray is walked through
//   the element's cells (boundaries at the texel-centre lines, plus the edge-clamped border
//   bands); in a cell, (bilinear depth − ray depth)·w² is a quadratic in t, solved in closed
//   form, so lit intervals start and end where canonical visibility changes, to rounding.
//   Paraboloid elements map a view-space point v to (x, y) = (v.x, v.y) / (|v| + v.z), texel
//   (s, t) = ((x, y) + 1)/2·size − 1/2, depth (|v| − zNear)/(zFar − zNear) (1 − that when
//   reversed): not projective, so the walk samples instead. The ray is split at the hemispheres'
//   boundary; samples are at most max(r, zNear)/(5·size) metres apart (r: distance to the
//   light), which moves (x, y) by at most an eighth of a texel, and each change of state between
//   two samples is bisected to rounding. A lit or dark piece narrower than one step (under an
//   eighth of a texel, in the map's parametrisation) can be missed; errorBound does not include
//   such misses.
//   Outside every element's volume (u, v ∉ [0, 1], depth ∉ [0, 1]) a directional light lights
//   the medium; a spot lights nothing outside its element's u, v ∈ [0, 1], w > 0 (the cone must
//   lie inside the shadow frustum), and before the near plane the depth comparison itself
//   decides (it passes).
// - Analytic: scene::analyticallyLit sampled densely along the ray (Options::analyticSamples,
//   and a step of at most a quarter of the scene's smallest primitive feature), each change
//   refined by bisection to ~1e-9·d. A shadow or gap narrower than the sampling step can be
//   missed, and the points are passed in single precision, which limits the change points to
//   ~1e-7 relative to their coordinates. This mode exists to show the shadow map's own error,
//   not to be the reference.
//
// Quadrature: adaptive Gauss–Kronrod G7/K15 per contributing interval (split at the point of
// closest approach to a local light), error estimate |K15 − G7| (at least 50 ulps of the
// interval's value, for rounding), subdividing the interval with the largest error until the
// sum is within max(absoluteTolerance, relativeTolerance·|value|) per channel. errorBound adds, at
// each interval end inside the ray (a shadow, cone or range edge), the integrand there times the
// rounding of that end (8 ulps of the coordinates' magnitude).
// Threading: rows are shared among threads; every pixel's result is independent of the thread
// count, so the output is bit-identical for any Options::threads.
#pragma once

#include <cstdint>
#include <string>

#include "tyndall/image/image.h"
#include "tyndall/light.h"
#include "tyndall/medium.h"
#include "tyndall/shadow_map.h"
#include "tyndall/viewer.h"

namespace tyndall::scene {
struct Scene;
struct SceneLight;
} // namespace tyndall::scene

namespace tyndall::truth {

constexpr const char* kIntegratorVersion = "1.0";

enum class Visibility {
    None,      // unshadowed: V = 1 (up to zFar for local lights)
    ShadowMap, // canonical visibility from the given shadow map
    Analytic,  // the scene's analytic primitives (shows the shadow map's own error)
};

struct LightInput {
    LightDesc light;
    Visibility visibility = Visibility::None;
    // ShadowMap mode: the map (1 channel, texel centres) and its description.
    const image::Image* shadowMap = nullptr;
    ShadowMapDesc shadowDesc;
    float depthBias = 0.0f; // VolumeDesc::depthBias
    // Cascaded layouts: the viewer whose view depth (clip w of its viewProjection) picks the
    // cascade. integrate() uses Inputs::viewer where this is null; the single-point and
    // single-ray entry points refuse a cascaded map without it.
    const ViewerDesc* viewer = nullptr;
    // Analytic mode: the scene and the light in it.
    const scene::Scene* scene = nullptr;
    const scene::SceneLight* sceneLight = nullptr;
};

struct Inputs {
    ViewerDesc viewer;
    const image::Image* depth = nullptr; // 1 channel camera clip depth per pixel centre
    MediumDesc medium;
    const LightInput* lights = nullptr;
    uint32_t lightCount = 0;
};

struct Options {
    double relativeTolerance = 1e-6; // per lit interval, of the interval's integral
    double absoluteTolerance = 1e-12;
    unsigned threads = 0;            // 0: hardware concurrency
    // Most subintervals one contributing interval may be split into, [1, 1024]; reaching it ends
    // the refinement with the estimate as it is (still reported in errorBound).
    uint32_t maxSubdivisions = 256;
    // Analytic visibility: samples per ray at least, [2, 65536]; the step is also at most a
    // quarter of the scene's smallest feature (box extent, sphere radius, alpha-quad cell), but
    // never below length / 65536.
    uint32_t analyticSamples = 512;
};

struct Result {
    image::Image inScatter;     // 3 channels, L_S, W·m⁻²·sr⁻¹ (radiance units of the light)
    image::Image transmittance; // 3 channels, e^{-σt d}
    image::Image errorBound;    // 3 channels, estimated absolute error of inScatter
    // Max over pixels and channels with inScatter > 0 of errorBound / inScatter (computed in
    // double precision, before the images are rounded to float).
    double maxRelativeErrorBound = 0.0;
    double seconds = 0.0;
};

// Distance from the eye to the scene point of pixel (x, y) (its centre), metres: the depth
// un-projected, the far plane for sky pixels.
double sceneDistance(const ViewerDesc& viewer, const image::Image& depth, uint32_t x, uint32_t y);

// In-scattered radiance and transmittance per pixel. Returns false and sets *error for unusable
// inputs (missing depth, size mismatch, ...), and for a view ray that passes through a spot or
// omni light (through a spot's apex inside its cone) to within the rounding of the float inputs,
// 8·2⁻²⁴ of the coordinates' magnitude: 1/r² is not integrable across the light, so that pixel
// has no finite in-scattering (and near it L ∝ 1/h is set by how the inputs were rounded); the
// error names the pixel and the light. A ray passing farther away is integrated. Never throws.
bool integrate(const Inputs& inputs, const Options& options, Result* result, std::string* error);

// Canonical visibility of a world point under one light, in its Visibility mode (ShadowMap: the
// rule above; Analytic: scene::analyticallyLit; None: lit), and for local lights nothing beyond
// zFar. Emission (cone, attenuation) is not part of visibility. Exposed for tests. Returns false
// also for an unusable LightInput (the same checks as integrate()).
bool canonicallyLit(const LightInput& light, const Float3& worldPoint);

} // namespace tyndall::truth
