// Triangle meshes of the analytic town: the scene description (tyndall::scene, the same file the
// conformance suite renders) turned into the vertex and index buffers an engine draws, plus the
// engine's own props (lamp posts and their glowing heads). Foliage quads carry a layer of one
// alpha texture baked from the scene's leaf pattern.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "device.h"
#include "tyndall/scene/scene.h"

namespace engine {

struct Vertex {
    float position[3];
    float normal[3];
    float albedo[3];
    float uv[2];
    float material; // kOpaque, kEmissive, or k >= 0: alpha layer k (foliage)
};
constexpr float kOpaque = -1.0f;
constexpr float kEmissive = -2.0f;

// Index ranges: the camera draws `shared` and `cameraOnly`, shadow passes `shared` and
// `shadowOnly` (scene boxes marked shadow-only; lamp heads do not cast, or each lamp would sit
// inside its own shadow).
struct DrawRange {
    uint32_t first = 0, count = 0;
};

struct SceneMeshes {
    Buffer vertices, indices;
    DrawRange shared, shadowOnly, cameraOnly;
    // Every caster of `shared` and `shadowOnly` again, finely tessellated, for the paraboloid
    // shadow pass alone (its mapping is per vertex; see buildSceneMeshes).
    DrawRange paraboloid;
    Image leaves; // R8_UNORM 2D array, one layer per alpha quad (1 when there is none)
};

// A lamp post the engine adds to the scene: a post up to the lamp, a glowing head around it.
struct Prop {
    float base[3];
    float height;
    float glow[3]; // the head's radiance
};

constexpr uint32_t kLeafTextureSize = 512;

bool buildSceneMeshes(Gpu& gpu, const tyndall::scene::Scene& scene, const std::vector<Prop>& props,
                      SceneMeshes* meshes, std::string* error);
void destroySceneMeshes(Gpu& gpu, SceneMeshes* meshes);

// Binds the meshes' vertex buffer (binding 0) and index buffer for DrawRange draws.
void bindSceneMeshes(VkCommandBuffer cmd, const SceneMeshes& meshes);
// Pushes the leaves' alpha texture, sampled with `sampler`, as binding 0 of `layout`'s
// push-descriptor set 0 (graphics): what the depth-only passes alpha-test foliage with.
void pushLeaves(Gpu& gpu, VkCommandBuffer cmd, VkPipelineLayout layout, const SceneMeshes& meshes,
                VkSampler sampler);

} // namespace engine
