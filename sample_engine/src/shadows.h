// The engine's shadow maps, rendered by the engine itself with depth-only passes (the same
// vertex shader and leaf alpha test as its depth pre-pass), in layouts Tyndall reads as they
// are (docs/conventions.md "Shadow-map layouts"): the sun in 4 cascades of a 2D-array texture
// (CascadedArray), each omni lamp in a cube map's six layers (Cube, a 2D-array view), the spot in
// one perspective map (Single). Standard depth: 0 at each element's near plane, cleared to 1.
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
    Image image;          // D32_SFLOAT, `layers` layers; view: 2D (1 layer) or 2D array
    tyndall::ShadowMapDesc desc;
    tyndall::vk::Texture texture() const; // as handed to renderVolume (DEPTH_READ_ONLY_OPTIMAL)
};

// Creates the map for `light` at its ShadowSetup's resolution (cascades: layers = cascades).
bool createShadowMap(Gpu& gpu, const tyndall::scene::SceneLight& light, ShadowMap* map,
                     std::string* error);
void destroyShadowMap(Gpu& gpu, ShadowMap* map);

// Records the depth-only passes of every element of `map.desc` (its matrices set by the caller
// for this frame), bracketed by the barriers that discard last frame's content (after its reads
// by the forward pass's fragment shader, Tyndall's vertex and compute shaders and any readback
// copy) and make this frame's depth visible to those reads in DEPTH_READ_ONLY_OPTIMAL.
void recordShadowMap(Gpu& gpu, VkCommandBuffer cmd, const ShadowMap& map, VkPipeline pipeline,
                     VkPipelineLayout layout, const SceneMeshes& meshes, VkSampler sampler);

} // namespace engine
