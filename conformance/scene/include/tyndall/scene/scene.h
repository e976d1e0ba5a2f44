// Analytic test scenes: the data format, the types it parses into, and what the SDK descriptors
// derived from them are. A scene file is line-based text (docs/scene-format.md); every parse error
// names the file, the line and the field.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tyndall/light.h"
#include "tyndall/medium.h"
#include "tyndall/shadow_map.h"
#include "tyndall/viewer.h"

namespace tyndall::scene {

struct Camera {
    Float3 eye = {0, 2, -10};
    Float3 target = {0, 2, 0};
    Float3 up = {0, 1, 0};
    float fovYDegrees = 60.0f; // (0, 180)
    float zNear = 0.1f;        // metres, > 0
    float zFar = 500.0f;       // metres, > zNear: the far plane, or the sky distance when infinite
    uint32_t width = 320, height = 180;
    // The camera depth's convention (ViewerDesc::depthConvention): with an infinite one the baker
    // sees geometry at any distance and the medium ends at view depth zFar.
    DepthConvention depth = DepthConvention::Standard;
    // Sub-pixel offset of the image, pixels (e.g. a TAA jitter sequence in [-0.5, 0.5)): the
    // projection is translated by 2·jitter/size in NDC, so image content moves by +jitter pixels
    // and pixel centre (x, y) sees what the unjittered camera sees at (x + 0.5 - jitterX,
    // y + 0.5 - jitterY). viewerDesc() and the baker both apply it, so a jittered bake and its
    // viewer agree. Not part of the scene file format (formatScene does not write it); compared
    // by operator==.
    float jitterX = 0.0f, jitterY = 0.0f;
};

// Surfaces are grey-diffuse with this albedo in the scene colour.
struct Plane {
    Float3 normal = {0, 1, 0}; // points p with dot(normal, p) == offset; normal non-zero
    float offset = 0.0f;
    Float3 albedo = {0.5f, 0.5f, 0.5f};
};

struct Box { // axis-aligned
    Float3 min, max;
    Float3 albedo = {0.5f, 0.5f, 0.5f};
    // Casts shadows (it is in the shadow map and blocks analytic visibility) but the camera does
    // not see it: the shadow map / scene inconsistency engines produce (talk: "make sure shadow
    // maps are consistent"), kept as a worst case to test against.
    bool shadowOnly = false;
};

struct Sphere {
    Float3 centre;
    float radius = 1.0f; // metres, > 0
    Float3 albedo = {0.5f, 0.5f, 0.5f};
};

// A parallelogram origin + a·edgeU + b·edgeV, (a, b) in [0, 1]², opaque where its procedural
// "leaves" alpha pattern is (alpha-tested foliage): `cells` × `cells` jittered discs, seeded.
// Two-sided; the discs live in (a, b) space (ellipses in the world when the edges differ).
struct AlphaQuad {
    Float3 origin, edgeU = {1, 0, 0}, edgeV = {0, 1, 0};
    uint32_t cells = 8;    // [1, 4096]
    float coverage = 0.5f; // approximate opaque fraction, (0, 1]
    uint32_t seed = 1;
    Float3 albedo = {0.2f, 0.4f, 0.1f};
};

// How the baker renders one light's shadow map.
struct ShadowSetup {
    // Layout of the map: Single (directional and spot lights), CascadedAtlas or CascadedArray
    // (directional), Cube or DualParaboloid (omni; any other value gives an omni light a Cube).
    // A `light omni` line sets Cube; the parser refuses a layout the light's type cannot have.
    ShadowMapLayout layout = ShadowMapLayout::Single;
    uint32_t resolution = 512; // texels per side of each element, [2, 8192]
    ShadowDepth depth = ShadowDepth::Standard;
    // Directional Single: an orthographic box around `centre`, `halfExtent` metres across in the
    // light's u and v, depth from centre - depthRange/2 to centre + depthRange/2 along the light.
    Float3 centre;
    float halfExtent = 50.0f;  // metres, > 0
    float depthRange = 200.0f; // metres, > 0; cascades: the least depth of each box
    // Cascades: `cascades` elements over the camera's view depths [zNear, zFar], split by the
    // practical scheme mixing the logarithmic and uniform splits with weight `splitLambda` (1: all
    // logarithmic). Compared and written only for the cascaded layouts.
    uint32_t cascades = 4;    // [1, kMaxShadowCascades]
    float splitLambda = 0.5f; // [0, 1]
    bool enabled = true;      // false: the light casts no shadow (no shadow map)
};

struct SceneLight {
    LightDesc light;
    ShadowSetup shadow;
};

struct Scene {
    std::string name;
    Camera camera;
    MediumDesc medium;
    std::vector<SceneLight> lights;
    // Scene colour: diffuse albedo · (Σ lights' irradiance · cos · visibility / π + ambient), and
    // `sky` where the view ray hits nothing. Linear radiance.
    Float3 ambient = {0.02f, 0.02f, 0.025f};
    Float3 sky = {0.1f, 0.15f, 0.25f};
    std::vector<Plane> planes;
    std::vector<Box> boxes;
    std::vector<Sphere> spheres;
    std::vector<AlphaQuad> quads;
};

// Parses a scene file. On failure returns false and sets *error to "<path>:<line>: <what>",
// naming the keyword or field that was wrong. Never throws.
bool loadScene(const std::string& path, Scene* scene, std::string* error);
bool parseScene(const std::string& text, const std::string& sourceName, Scene* scene,
                std::string* error);
// Writes a scene that parseScene reads back identically (floats in their shortest exact form).
std::string formatScene(const Scene& scene);

// Equal when every field that affects the scene is equal. Fields the light's type or a phase
// term's function ignores (a directional light's LocalLight, a Rayleigh term's eccentricity) are
// not compared: the file format has no place for them.
bool operator==(const Scene& a, const Scene& b);
bool operator!=(const Scene& a, const Scene& b);

// The SDK descriptors a scene implies. Camera: right-handed view, Vulkan clip (y down, z in
// [0, 1], or reversed), the full image as viewport.
ViewerDesc viewerDesc(const Camera& camera);
// The shadow map the baker renders for `light`, seen by `camera` (cascades are fitted to its
// frustum). Lights without a shadow (shadow.enabled false) get elementCount 0. Every element is
// `resolution`² texels. docs/conventions.md gives each layout's frames:
// - Directional Single: an orthographic element over ShadowSetup's box: the view looks along the
//   light from centre - direction·depthRange/2, its up vector is world +y (world +z when the light
//   is within about 8° of vertical), and its depth runs over [0, depthRange].
// - Directional CascadedAtlas / CascadedArray: `cascades` orthographic elements, element k
//   shadowing view depths [split_k, split_k+1) with split_k = λ·n·(f/n)^(k/N) + (1 − λ)·(n + (f −
//   n)·k/N) (n, f: the camera's zNear, zFar; splitNear of the first is 0, splitFar of the last
//   unbounded). Each box is square across the light, fitted to the corners of its frustum slice,
//   and reaches along the light at least depthRange/2 either side of the slice's centre. Atlas:
//   the elements side by side (texture N·resolution × resolution); array: layer k = element k.
// - Spot Single: a perspective element at the light's position looking along the spot axis (up
//   as for directional lights), square, half-angle atan(tan(acos(cosOuter))·(1 + 4/resolution))
//   (the cone plus two texels), planes LocalLight::zNear, zFar.
// - Omni Cube: 6 square 90° perspective faces +x, −x, +y, −y, +z, −z (layers 0..5), oriented as
//   Vulkan's cube maps sample them; planes zNear, zFar.
// - Omni DualParaboloid: 2 elements, world → the hemisphere's view space (the light at its
//   origin): element 0 the world axes (hemisphere world +z), element 1 rotated by π about world
//   +y (hemisphere world −z); side by side in one texture, element 0 on the left (2·resolution ×
//   resolution). Layered maps (array, cube) are baked as one image, the layers stacked top to
//   bottom.
ShadowMapDesc shadowMapDesc(const SceneLight& light, const Camera& camera);

// Nearest intersection of the ray origin + t·dir, t in (tMin, tMax), with any primitive. `dir`
// need not be unit length: t is in units of |dir|. Computed in double precision.
struct Hit {
    float t = 0.0f;
    Float3 normal; // unit, on the side the ray came from (surfaces are two-sided)
    Float3 albedo;
};
bool intersect(const Scene& scene, const Float3& origin, const Float3& dir, float tMin, float tMax,
               Hit* hit);
// True iff nothing blocks `point` from the light (directional: toward -direction, unbounded;
// local: up to the light's position). Ignores shadow maps: this is analytic visibility.
bool analyticallyLit(const Scene& scene, const SceneLight& light, const Float3& point);

// The leaves pattern at quad coordinates (a, b) in [0, 1]²: cell (floor(a·cells), floor(b·cells))
// holds one disc; its radius r (in cell widths) makes the disc's area inside the cell exactly
// `coverage`. For r <= 1/2 the centre is jittered by a hash of (seed, cell) within the cell so the
// disc stays inside it; above that the disc is centred and clipped by the cell's sides.
// Deterministic; O(1).
bool alphaQuadOpaque(const AlphaQuad& quad, float a, float b);

} // namespace tyndall::scene
