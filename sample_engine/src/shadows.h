// The engine's shadow maps, rendered by the engine itself with depth-only passes (the same
// vertex shader and leaf alpha test as its depth pre-pass), in layouts Tyndall reads as they
// are (docs/conventions.md "Shadow-map layouts"): the sun in 4 cascades, either the layers of a
// 2D-array texture (CascadedArray) or side by side in one 2D texture (CascadedAtlas); each omni
// lamp in a cube map's six layers (Cube, a 2D-array view) or in two paraboloid hemispheres side by
// side in one 2D texture (DualParaboloid); the spot in one perspective map (Single). Standard
// depth: 0 at each element's near plane, cleared to 1. The matrices are the engine's (below);
// Tyndall reads whatever frames the descriptor states.
#pragma once

#include <string>
#include <vector>

#include "device.h"
#include "scene_meshes.h"
#include "tyndall/scene/scene.h"
#include "tyndall/shadow_map.h"
#include "tyndall/vulkan/backend_vulkan.h"

namespace engine {

// One light's map: the engine's image and what Tyndall is told about it.
struct ShadowMap {
    Image image; // D32_SFLOAT, `layers` layers; view: 2D (1 layer) or 2D array
    // A 2D-array view of every layer (also of a 1-layer atlas or paraboloid texture): what the
    // forward pass samples, so one sampler2DArray reads every layout.
    VkImageView arrayView = VK_NULL_HANDLE;
    // DualParaboloid: the light's zNear, zFar (the stored depth's range; the desc's matrices are
    // view spaces and do not hold it).
    float zNear = 0.0f, zFar = 1.0f;
    tyndall::ShadowMapDesc desc;
    tyndall::vk::Texture texture() const; // as handed to renderVolume (DEPTH_READ_ONLY_OPTIMAL)
};

// The engine's own shadow frames (what it renders with and hands to Tyndall as ShadowMapDesc).
// Sun: `cascades` orthographic elements of `resolution`² texels, one per layer (`layout`
// CascadedArray) or element k at texel column k·resolution of one 2D texture (CascadedAtlas),
// element k shadowing the view depths [split_k, split_k+1) of the practical split scheme
// (weight `lambda` on the logarithmic split) over [zNear, zFar], the first from 0, the last
// unbounded. Each element bounds its frustum slice by a sphere (so its size does not change as
// the camera turns) and snaps its centre to whole texels across the light (so its texels do not
// crawl as the camera moves): stable cascades. Along the light it reaches `depthRange`/2 either
// side of the slice's centre, or the sphere's radius if larger (casters outside the slice).
tyndall::ShadowMapDesc sunCascades(const tyndall::scene::Camera& camera,
                                   const tyndall::Float3& direction, uint32_t resolution,
                                   uint32_t cascades, float lambda, float depthRange,
                                   tyndall::ShadowMapLayout layout);
// Omni: the six 90° faces +x, -x, +y, -y, +z, -z (layers 0-5), oriented as docs/conventions.md
// states (as Vulkan samples cube maps), planes zNear, zFar of the light.
tyndall::ShadowMapDesc cubeFaces(const tyndall::LocalLight& light, uint32_t resolution);
// Omni as DualParaboloid: two `resolution`² hemispheres side by side (element 0 left, element 1 at
// column `resolution`), each matrix world -> the hemisphere's view space (docs/conventions.md):
// element 0 the world axes at the light (its z >= 0 half), element 1 those rotated by pi about
// world +y. The stored depth is (|v| - zNear) / (zFar - zNear).
tyndall::ShadowMapDesc paraboloidHemispheres(const tyndall::LocalLight& light, uint32_t resolution);
// Spot: one square perspective element from the light along its axis (up world +y, or +z when
// the axis is within 8° of vertical), half-angle atan(tan(acos(cosOuter)) · (1 + 4/resolution))
// (the cone and two texels), planes zNear, zFar.
tyndall::ShadowMapDesc spotFrustum(const tyndall::LightDesc& light, uint32_t resolution);

// Creates the map for `light` at its ShadowSetup's layout and resolution (CascadedArray: layers =
// cascades; Cube: 6 layers; CascadedAtlas: cascades elements side by side; DualParaboloid: 2).
bool createShadowMap(Gpu& gpu, const tyndall::scene::SceneLight& light, ShadowMap* map,
                     std::string* error);
void destroyShadowMap(Gpu& gpu, ShadowMap* map);

// Records the depth-only passes of every element of `map.desc` (its matrices set by the caller
// for this frame): with `pipeline` and the meshes' shared and shadowOnly ranges, or for a
// DualParaboloid map with `paraboloidPipeline` (shaders/paraboloid.vert) and their tessellated
// copy (SceneMeshes::paraboloid), bracketed by the barriers that discard last frame's content
// (after its reads by the forward pass's fragment shader, Tyndall's vertex and compute shaders and
// any readback copy) and make this frame's depth visible to those reads in DEPTH_READ_ONLY_OPTIMAL.
void recordShadowMap(Gpu& gpu, VkCommandBuffer cmd, const ShadowMap& map, VkPipeline pipeline,
                     VkPipeline paraboloidPipeline, VkPipelineLayout layout,
                     const SceneMeshes& meshes, VkSampler sampler);

} // namespace engine
