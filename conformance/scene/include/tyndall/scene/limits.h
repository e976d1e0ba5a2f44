// The resources a scene may demand (docs/scene-format.md, "Limits"). A scene is data that anyone
// can hand the suite, so what it costs to bake, integrate and hold in memory is bounded before
// any of it is allocated: the parser refuses a scene past any limit, naming the line that crossed
// it, and the case loader checks every stored image against the sizes the scene implies.
#pragma once

#include <cstdint>
#include <string>

#include "tyndall/scene/scene.h"

namespace tyndall::scene {

// Camera image: each side in [1, kMaxImageSide] (ContextDesc's framebuffer limit), and at most
// kMaxImagePixels pixels: 2^23, which holds 3840 × 2160.
constexpr uint32_t kMaxImageSide = 16384;
constexpr uint64_t kMaxImagePixels = uint64_t(1) << 23;
// Texels per side of one shadow-map element, [2, kMaxShadowResolution].
constexpr uint32_t kMaxShadowResolution = 8192;
// Shadow-map texels of all the scene's lights together (every element of every map): 2^27, which
// holds a 4096² cube map (6 · 4096² ≈ 1.0 · 10^8) beside a 4096² sun, or two 8192² suns.
constexpr uint64_t kMaxShadowTexels = uint64_t(1) << 27;
// Lights per scene: ContextDesc::maxLightsPerFrame's default, what one frame renders by default.
constexpr uint32_t kMaxLights = 64;
// Planes, boxes, spheres and quads together: every ray of the baker and of the ground truth tests
// each one (there is no acceleration structure), so their cost is pixels × primitives.
constexpr uint32_t kMaxPrimitives = 4096;
// Bytes the suite holds for one case (sceneBytes): at most 1.5 GiB. The pixel and texel limits
// alone allow 0.69 + 1 GiB; this bounds the two together (a 3840 × 2160 camera with a 4096² cube
// map and a 2048² sun fits).
constexpr uint64_t kMaxSceneBytes = uint64_t(3) << 29;
// Host bytes per camera pixel and per shadow texel that sceneBytes counts: the inputs (depth 1,
// colour 3 floats), the references (in-scatter, transmittance, composite: 9 floats) and a
// backend's result of the same three (9 floats); a shadow texel is held as the loaded map and
// the backend's upload copy (2 floats).
constexpr uint64_t kBytesPerPixel = 22 * sizeof(float);
constexpr uint64_t kBytesPerShadowTexel = 2 * sizeof(float);

// Texels of `light`'s shadow map, every element (0 without one); layouts as shadowMapDesc.
uint64_t shadowTexels(const SceneLight& light);
// kBytesPerPixel · pixels + kBytesPerShadowTexel · every light's shadowTexels.
uint64_t sceneBytes(const Scene& scene);

// Checks a scene built or changed in code (e.g. a tool's size override) against every limit
// above; the parser applies the same checks with line numbers. On failure sets *error to what
// was exceeded, with the figures. Never throws.
bool checkSceneLimits(const Scene& scene, std::string* error);

} // namespace tyndall::scene
