// The GPU constant blocks: the one definition of GpuViewConstants, GpuLightConstants and
// GpuCompositeConstants, read by C++ and by GLSL alike. The core fills them; a backend uploads
// them verbatim; the Vulkan backend's shaders include this file (through
// backends/vulkan/shaders/constants.glsl) and see ViewConstants, LightConstants and
// CompositeConstants with the same members in the same order, so the two sides cannot disagree.
//
// Laid out for std140 with vec4 and mat4 members only: no padding anywhere, so the C++ layout is
// the std140 one. Declare members only with the macros below (a bare float or vec3 would pad
// differently in GLSL; the size checks at the end would catch it). Matrices column-major.
//
// Positions and matrices are in the camera-relative frame: world − eye, rebased by the core in
// double precision. fp32 shader arithmetic then keeps millimetres 10 km from the world origin,
// where world coordinates alone would leave it a millimetre ulp before any subtraction.
//
// An include guard rather than #pragma once: GLSL compilers need not know the pragma.
#ifndef TYNDALL_GPU_CONSTANTS_H
#define TYNDALL_GPU_CONSTANTS_H

#ifdef __cplusplus
#define TYNDALL_GPU_STRUCT(cppName, glslName) struct cppName
#define TYNDALL_VEC4(name) float name[4]
#define TYNDALL_MAT4(name) float name[16]
#define TYNDALL_VEC4_ARRAY(name, count) float name[count][4]
namespace tyndall {
#else
#define TYNDALL_GPU_STRUCT(cppName, glslName) struct glslName
#define TYNDALL_VEC4(name) vec4 name
#define TYNDALL_MAT4(name) mat4 name
#define TYNDALL_VEC4_ARRAY(name, count) vec4 name[count]
#endif

// Per frame: the viewer and the medium. GLSL: ViewConstants view.
TYNDALL_GPU_STRUCT(GpuViewConstants, ViewConstants) {
    TYNDALL_MAT4(viewProjection);           // camera-relative world → clip
    TYNDALL_MAT4(inverseViewProjection);    // clip → camera-relative world
    TYNDALL_VEC4(eyePosition);              // the eye in the camera-relative frame: always 0
    TYNDALL_VEC4(viewport);                 // x, y, width, height in pixels of the scene target
    // zNear, zFar (metres), reversed (1: depth 1 at the near plane, else 0), sky depth: the depth
    // of view depth zFar (ViewerDesc::depthConvention). A backend clamps every scene depth to the
    // sky depth before un-projecting it (min, or max when reversed): sky pixels and anything
    // beyond integrate to that plane, and an infinite far plane (w = 0) is never un-projected.
    TYNDALL_VEC4(depthParams);
    TYNDALL_VEC4(extinction);               // σt per channel, m⁻¹, w = 0
    TYNDALL_VEC4_ARRAY(phaseScattering, 4); // per term: σs rgb (m⁻¹), w = PhaseFunction as float
    TYNDALL_VEC4_ARRAY(phaseParams, 4);     // per phase term: x = g (Henyey-Greenstein), yzw = 0
    TYNDALL_VEC4(mediumParams);             // x = phaseTermCount, yzw = 0
    // The low-resolution pipeline (sdk/src/pipeline/). Accumulation pixel (i, j) covers the
    // framebuffer pixels [f i, f i + f) x [f j, f j + f) and is shaded for the view ray through
    // the framebuffer position f (i + 0.5 + jitterX, j + 0.5 + jitterY).
    // x = f, the downsample factor (1, 2 or 4), y = 1 / f, zw = this frame's jitter of the
    // accumulation samples in accumulation pixels, each in [-0.5, 0.5) (0 without the temporal
    // filter).
    TYNDALL_VEC4(accumulation);
    // xy = the engine's own jitter (ViewerDesc::jitterX/Y) in framebuffer pixels, already removed
    // from viewProjection: its depth texel (x, y) is un-projected at (x + 0.5, y + 0.5) - xy.
    // zw = 0.
    TYNDALL_VEC4(engineJitter);
};

// Per light (one renderVolume call). GLSL: LightConstants light.
TYNDALL_GPU_STRUCT(GpuLightConstants, LightConstants) {
    TYNDALL_VEC4(intensity);                   // rgb (see LightDesc::intensity), w = LightType
    TYNDALL_VEC4(direction);                   // normalized propagation direction, w = 0
                                               // (spot lights: the spot axis; omni: 0)
    TYNDALL_VEC4(position);                    // local lights: xyz camera-relative metres, w = zFar
                                               // (directional: 0)
    TYNDALL_MAT4(shadowViewProjection);        // camera-relative world → clip of the shadow element
    TYNDALL_MAT4(shadowInverseViewProjection); // clip → camera-relative world of the shadow element
    // x = depth bias, y = orientation (+1 or -1: sign that makes the generated mesh's
    // normals point out of the shadowed region), z = reversed shadow depth (0 or 1), w = 0
    TYNDALL_VEC4(shadowParams);
    // Texel rectangle of the element: x = offsetX, y = offsetY, z = width, w = height
    TYNDALL_VEC4(shadowRect);
    // Grid of the volume mesh (MeshPlan): x = cells along u, y = cells along v, z / w = texels per
    // interior cell as the fraction strideNumerator / strideDenominator
    TYNDALL_VEC4(meshParams);
    // Tile classification (VolumeMesh::TiledHeightfield): x = target screen length of a cell,
    // pixels of the scene target (0: no view-dependent coarsening), y = flatTolerance (shadow
    // depth units), z = 1 when a grid stride of 2 texels or more takes tent-filtered depths
    // (VolumeDesc::prefilterShadowMap), w = a DualParaboloid element's far vertices' distance in
    // units of zFar (> 1: its far quads, chords of a sphere, keep zFar from the light), else 0
    TYNDALL_VEC4(meshLod);
    // The view-depth range this pass's element shadows (ShadowMapElement::splitNear/splitFar;
    // cascades): x = splitNear, y = splitFar, metres along viewAxis (3e38: unbounded); the other
    // layouts [0, 3e38). A mesh face at ray distance t adds ±(F(min(t, d, b)) − F(min(t, d, a)))
    // with a = x / c, b = y / c, c = dot(ray direction, viewAxis): only the ray's part inside the
    // slab. z = the element's array layer (CascadedArray; else 0), w = 0.
    TYNDALL_VEC4(shadowSplit);
    // xyz = the viewer's forward axis in the camera-relative frame (unit; the direction clip w
    // grows in), w = 0. A point p's view depth is dot(p, viewAxis.xyz).
    TYNDALL_VEC4(viewAxis);
    // Local lights (Spot, Omni; zero for directional lights). x = LocalLight::zNear, y = zFar
    // (metres: the light's range, nothing beyond is lit), z = the element's mapping: 0 projective
    // (shadowViewProjection a projection from the light's position; a spot's frustum also clips
    // its lit interval), 1 dual paraboloid (shadowViewProjection maps to the hemisphere's view
    // space, looking down +z; clip x, y are the paraboloid coordinates and depth
    // (distance - zNear) / (zFar - zNear)), 2 unshadowed (no shadow map), w = the solver:
    // LightSolver as float (1 point table, 2 numerical, 3 falloff table; 0 analytic, the
    // directional light's).
    TYNDALL_VEC4(localParams);
    // x = SpotLight::cosOuter (omni lights: -2, no cone), y = SpotFalloffMode, z = falloffPower
    // (1 unless the falloff is Variable), w = AttenuationMode, each as float.
    TYNDALL_VEC4(spotParams);
    // xyz = LocalLight::attenuationFactors a0, a1, a2; w = the numerical solver's Simpson panels
    // over a ray's lit interval (even, VolumeDesc::integrationPanels).
    TYNDALL_VEC4(attenuation);
    // The part of space this element shadows, a half space in the camera-relative frame: points p
    // with dot(xyz, p) + w >= 0. Dual paraboloid: hemisphere 0 is z >= 0 of element 0's view
    // space, hemisphere 1 the rest (the canonical split, docs/conventions.md); every other layout
    // (0, 0, 0, 1), all of space.
    TYNDALL_VEC4(elementPlane);
    // Twisted tiles and the fill bound (VolumeMesh::TiledHeightfield): x = VolumeDesc::
    // twistTolerance where it applies (a half-texel grid on a projective element; else 0:
    // midpoints wherever the grid has them), y = VolumeDesc::twistFillBudget in views
    // (kUnlimitedFillBudget for none), z = VolumeDesc::fillBudget in views for a directional light
    // with a Single shadow map in a context with a fill fallback (else kUnlimitedFillBudget), w =
    // the fallback's factor k
    // (BackendResourceDesc::fillFallbackFactor: 1, 2 or 4).
    TYNDALL_VEC4(meshRefine);
};

// Filter and composite. GLSL: CompositeConstants composite.
TYNDALL_GPU_STRUCT(GpuCompositeConstants, CompositeConstants) {
    TYNDALL_VEC4(fogLight);     // rgb ambient radiance for fog (0 when fog is off), w = 0
    TYNDALL_VEC4(blend);        // x = blendFactor, y = temporalFactor, z = filterThreshold, w = 0
    TYNDALL_VEC4(accumulation); // accumulation size: width, height, 1/width, 1/height
    // x = UpsampleQuality as float (0 point, 1 bilinear, 2 bilateral), y = the downsample factor
    // f, z = the bilateral weight's relative distance scale (a low-resolution sample whose
    // distance differs from the pixel's by z · its distance weighs e^-1 of its bilinear weight),
    // w = 0.
    TYNDALL_VEC4(upsample);
    // Temporal filter: the previous frame's unjittered world → clip, rebased to this frame's
    // camera-relative frame (takes positions relative to this frame's eye).
    TYNDALL_MAT4(previousViewProjection);
    // xyz = the previous frame's eye relative to this frame's eye, metres; w = 1 when the history
    // holds the previous frame (0: first frame, camera cut, resetHistory).
    TYNDALL_VEC4(history);
    // The previous frame's viewport (x, y, width, height, pixels of the scene target): the
    // history's pixels, which dynamic resolution may have laid out at another size.
    TYNDALL_VEC4(previousViewport);
};

#ifdef __cplusplus
// The std140 sizes (the sum of the members: no padding). A member declared other than through
// the macros above, or a macro that expands wrongly, changes one of them.
static_assert(sizeof(GpuViewConstants) == 368,
              "GpuViewConstants: std140 vec4 / mat4 members only");
static_assert(sizeof(GpuLightConstants) == 352,
              "GpuLightConstants: std140 vec4 / mat4 members only");
static_assert(sizeof(GpuCompositeConstants) == 160,
              "GpuCompositeConstants: std140 vec4 / mat4 members only");
} // namespace tyndall
#endif

#undef TYNDALL_GPU_STRUCT
#undef TYNDALL_VEC4
#undef TYNDALL_MAT4
#undef TYNDALL_VEC4_ARRAY

#endif // TYNDALL_GPU_CONSTANTS_H
