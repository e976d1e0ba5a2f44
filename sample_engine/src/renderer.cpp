#include "renderer.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "camera_path.h"
#include "engine_depth_frag.h"
#include "engine_exposure_comp.h"
#include "engine_forward_frag.h"
#include "engine_fullscreen_vert.h"
#include "engine_halo_frag.h"
#include "engine_halo_vert.h"
#include "engine_paraboloid_vert.h"
#include "engine_scene_vert.h"
#include "engine_sky_frag.h"
#include "engine_sky_vert.h"
#include "engine_taa_frag.h"
#include "engine_tonemap_frag.h"

namespace engine {
namespace {

using tyndall::Float3;
using tyndall::Float4x4;

// std140 mirror of shaders/common.glsl's Frame block.
struct LampConstants {
    float positionRange[4];
    float intensity[4];
    float faces[6][16];
    float shadow[4];
};
struct FrameConstants {
    float viewProjection[16];
    float inverseViewProjection[16];
    float eye[4];
    float viewAxis[4];
    float sunDirection[4];
    float sunIrradiance[4];
    float ambient[4];
    float skyHorizon[4];
    float skyZenith[4];
    float cascadeSplits[4];
    float cascades[4][16];
    float cascadeRects[4][4];
    float cascadeLayers[4];
    LampConstants lamps[kLampCount];
    float spotPositionRange[4];
    float spotIntensity[4];
    float spotDirectionCos[4];
    float spotMatrix[16];
    float cameraRight[4];
    float cameraUp[4];
    float extinction[4];
};
constexpr VkDeviceSize kConstantsStride = (sizeof(FrameConstants) + 255) & ~VkDeviceSize(255);

bool fail(std::string* error, const std::string& text) {
    if (error) *error = text;
    return false;
}

void set4(float* out, const Float3& v, float w) {
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
    out[3] = w;
}

glm::mat4 toGlm(const Float4x4& m) {
    return glm::make_mat4(m.m);
}

void onTyndallMessage(tyndall::Severity severity, const char* message, void*) {
    if (severity == tyndall::Severity::Warning || severity == tyndall::Severity::Error)
        std::fprintf(stderr, "[tyndall] %s\n", message);
}

// The engine's lamps and spot, placed along the street (the scene file holds only the sun).
void addLamps(Renderer* r, std::vector<Prop>* props) {
    const float posts[kLampCount][3] = {{-5.0f, 0.0f, -12.0f}, {5.5f, 0.0f, -4.0f}};
    for (uint32_t i = 0; i < kLampCount; ++i) {
        tyndall::scene::SceneLight& l = r->lampLights[i];
        l.light.type = tyndall::LightType::Omni;
        l.light.intensity = {90.0f, 62.0f, 30.0f};
        l.light.local.position = {posts[i][0], 3.6f, posts[i][2]};
        l.light.local.zNear = 0.05f;
        l.light.local.zFar = 25.0f;
        l.shadow.layout = lampShadowLayout(r->settings.lampLayout, i);
        l.shadow.resolution = r->settings.lampShadowSize;
        props->push_back({{posts[i][0], 0.0f, posts[i][2]}, 3.6f, {40.0f, 30.0f, 16.0f}});
    }
    // The spot hangs from the wire's height over the street (its head glows, its post is the
    // only one without a lamp) and lights a cone onto the road in front of the tree.
    tyndall::scene::SceneLight& s = r->spotLight;
    s.light.type = tyndall::LightType::Spot;
    s.light.intensity = {220.0f, 240.0f, 300.0f};
    s.light.local.position = {-3.5f, 5.5f, -6.0f};
    s.light.local.zNear = 0.1f;
    s.light.local.zFar = 20.0f;
    s.light.spot.direction = {0.25f, -1.0f, -0.55f};
    s.light.spot.cosOuter = 0.85f;
    s.light.spot.falloff = tyndall::SpotFalloffMode::Fixed;
    s.shadow.layout = tyndall::ShadowMapLayout::Single;
    s.shadow.resolution = r->settings.spotShadowSize;
    props->push_back({{-3.5f, 0.0f, -6.0f}, 5.5f, {50.0f, 55.0f, 70.0f}});
}

tyndall::MediumDesc mediumFor(const tyndall::scene::Scene& scene, MediumKind kind) {
    tyndall::MediumDesc m = scene.medium; // Dusty: the scene file's
    if (kind == MediumKind::Clear) {
        m = {};
        m.absorption = {1e-4f, 1e-4f, 1e-4f};
        m.phaseTermCount = 2;
        m.phaseTerms[0] = {tyndall::PhaseFunction::Rayleigh,
                           {tyndall::kRayleighSeaLevel.x * 10, tyndall::kRayleighSeaLevel.y * 10,
                            tyndall::kRayleighSeaLevel.z * 10},
                           0.0f};
        m.phaseTerms[1] = {tyndall::PhaseFunction::HenyeyGreenstein, {1e-3f, 1e-3f, 1e-3f}, 0.8f};
    } else if (kind == MediumKind::Foggy) {
        m.absorption = {0.004f, 0.004f, 0.005f};
        m.phaseTermCount = 1;
        m.phaseTerms[0] = {
            tyndall::PhaseFunction::HenyeyGreenstein, {0.045f, 0.045f, 0.046f}, 0.5f};
    }
    return m;
}

struct PipelineSpec {
    VkShaderModule vertex = VK_NULL_HANDLE, fragment = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    bool vertexInput = true;
    bool depthClamp = false;
    bool depthTest = true, depthWrite = true;
    VkCompareOp compare = VK_COMPARE_OP_LESS;
    VkFormat color = VK_FORMAT_UNDEFINED; // none: depth-only
    VkFormat depth = VK_FORMAT_D32_SFLOAT;
    bool additive = false; // colour += source (the transparent pass)
};

VkPipeline createGraphics(Gpu& gpu, const PipelineSpec& s) {
    VkPipelineShaderStageCreateInfo stages[2] = {
        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = s.vertex;
    stages[0].pName = "main";
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = s.fragment;
    stages[1].pName = "main";
    VkVertexInputBindingDescription binding{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    VkVertexInputAttributeDescription attributes[5] = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
        {2, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, albedo)},
        {3, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)},
        {4, 0, VK_FORMAT_R32_SFLOAT, offsetof(Vertex, material)}};
    VkPipelineVertexInputStateCreateInfo vertexInput{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    if (s.vertexInput) {
        vertexInput.vertexBindingDescriptionCount = 1;
        vertexInput.pVertexBindingDescriptions = &binding;
        vertexInput.vertexAttributeDescriptionCount = 5;
        vertexInput.pVertexAttributeDescriptions = attributes;
    }
    VkPipelineInputAssemblyStateCreateInfo assembly{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{
        VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.depthClampEnable = s.depthClamp ? VK_TRUE : VK_FALSE;
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE; // foliage is two-sided; the rest is cheap enough
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{
        VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = s.depthTest ? VK_TRUE : VK_FALSE;
    depth.depthWriteEnable = s.depthWrite ? VK_TRUE : VK_FALSE;
    depth.depthCompareOp = s.compare;
    VkPipelineColorBlendAttachmentState blendAttachment{};
    blendAttachment.colorWriteMask = 0xF;
    if (s.additive) {
        blendAttachment.blendEnable = VK_TRUE;
        blendAttachment.srcColorBlendFactor = blendAttachment.dstColorBlendFactor =
            VK_BLEND_FACTOR_ONE;
        blendAttachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
        blendAttachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    }
    VkPipelineColorBlendStateCreateInfo blend{
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = s.color != VK_FORMAT_UNDEFINED ? 1 : 0;
    blend.pAttachments = &blendAttachment;
    const VkDynamicState dynamic[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamicState{
        VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamicState.dynamicStateCount = 2;
    dynamicState.pDynamicStates = dynamic;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = s.color != VK_FORMAT_UNDEFINED ? 1 : 0;
    rendering.pColorAttachmentFormats = &s.color;
    rendering.depthAttachmentFormat = s.depth;
    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamicState;
    info.layout = s.layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    vkCreateGraphicsPipelines(gpu.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    return pipeline;
}

VkDescriptorSetLayout createSetLayout(Gpu& gpu,
                                      const std::vector<VkDescriptorSetLayoutBinding>& b) {
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    info.bindingCount = uint32_t(b.size());
    info.pBindings = b.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    vkCreateDescriptorSetLayout(gpu.device, &info, nullptr, &layout);
    return layout;
}

VkPipelineLayout createLayout(Gpu& gpu, VkDescriptorSetLayout set, VkShaderStageFlags pushStages,
                              uint32_t pushBytes) {
    VkPushConstantRange range{pushStages, 0, pushBytes};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = 1;
    info.pSetLayouts = &set;
    info.pushConstantRangeCount = pushBytes ? 1 : 0;
    info.pPushConstantRanges = &range;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    vkCreatePipelineLayout(gpu.device, &info, nullptr, &layout);
    return layout;
}

bool createTargets(Renderer* r, std::string* error) {
    Gpu& gpu = *r->gpu;
    r->historyValid = false;
    for (Image& h : r->history)
        if (!createImage(gpu, r->settings.width, r->settings.height, 1, kHdrFormat,
                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT, &h,
                         error))
            return false;
    return createImage(gpu, r->settings.width, r->settings.height, 1, VK_FORMAT_D32_SFLOAT,
                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                           VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                       &r->depth, error) &&
           createImage(gpu, r->settings.width, r->settings.height, 1, kHdrFormat,
                       VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                           VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                       &r->hdr, error);
}

bool createTyndallContext(Renderer* r, std::string* error) {
    tyndall::ContextDesc desc =
        tyndall::presetContext(r->settings.quality, r->settings.width, r->settings.height);
    desc.backend = r->backend;
    desc.temporalFilter = r->settings.temporalFilter;
    desc.separateOutputs = r->settings.separateOutputs;
    desc.messageCallback = onTyndallMessage;
    if (tyndall::createContext(desc, &r->context) != tyndall::Status::Ok)
        return fail(error, "tyndall::createContext failed (see the message above)");
    r->havePrevious = false; // a new context has no history
    return true;
}

// Halton (2, 3) sub-pixel jitter in [-0.5, 0.5), 8 frames long.
float halton(uint32_t index, uint32_t base) {
    float f = 1.0f, result = 0.0f;
    for (uint32_t i = index; i > 0; i /= base) {
        f /= float(base);
        result += f * float(i % base);
    }
    return result;
}

} // namespace

const char* toString(MediumKind medium) {
    switch (medium) {
    case MediumKind::Clear:
        return "clear";
    case MediumKind::Dusty:
        return "dusty";
    case MediumKind::Foggy:
        return "foggy";
    }
    return "?";
}

const char* toString(LampLayout layout) {
    switch (layout) {
    case LampLayout::Cube:
        return "cube";
    case LampLayout::Paraboloid:
        return "paraboloid";
    case LampLayout::Mixed:
        return "mixed";
    }
    return "?";
}

tyndall::ShadowMapLayout lampShadowLayout(LampLayout layout, uint32_t lamp) {
    const bool paraboloid =
        layout == LampLayout::Paraboloid || (layout == LampLayout::Mixed && lamp == 1);
    return paraboloid ? tyndall::ShadowMapLayout::DualParaboloid : tyndall::ShadowMapLayout::Cube;
}

bool createRenderer(Gpu& gpu, const tyndall::scene::Scene& scene, const RendererSettings& settings,
                    Renderer* r, std::string* error) {
    r->gpu = &gpu;
    r->scene = scene;
    r->settings = settings;
    if (scene.lights.empty() || scene.lights[0].light.type != tyndall::LightType::Directional)
        return fail(error, "the scene's first light must be the sun (directional)");
    r->sunLight = scene.lights[0];
    r->sunLight.shadow.layout = settings.sunLayout;
    r->sunLight.shadow.cascades = 4;
    r->sunLight.shadow.splitLambda = 0.8f;
    r->sunLight.shadow.resolution = settings.sunShadowSize;
    std::vector<Prop> props;
    addLamps(r, &props);
    // The engine's dressing: a trunk under each alpha-tested crown (the scene file has the crown
    // alone), casting its shadow like any box.
    for (const tyndall::scene::AlphaQuad& q : scene.quads) {
        const float x = q.origin.x + 0.5f * (q.edgeU.x + q.edgeV.x);
        const float z = q.origin.z + 0.5f * (q.edgeU.z + q.edgeV.z);
        tyndall::scene::Box trunk;
        trunk.min = {x - 0.18f, 0.0f, z - 0.18f};
        trunk.max = {x + 0.18f, q.origin.y + 0.45f * (q.edgeV.y + q.edgeU.y), z + 0.18f};
        trunk.albedo = {0.22f, 0.16f, 0.1f};
        r->scene.boxes.push_back(trunk);
    }
    if (!buildSceneMeshes(gpu, r->scene, props, &r->meshes, error)) return false;
    if (!createShadowMap(gpu, r->sunLight, &r->sun, error) ||
        !createShadowMap(gpu, r->spotLight, &r->spot, error))
        return false;
    for (uint32_t i = 0; i < kLampCount; ++i)
        if (!createShadowMap(gpu, r->lampLights[i], &r->lamps[i], error)) return false;
    if (!createTargets(r, error)) return false;
    if (!createBuffer(gpu, kConstantsStride * kFramesInFlight, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                      true, &r->constants, error) ||
        !createBuffer(gpu, 16,
                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                          VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                      false, &r->exposure, error) ||
        !createBuffer(gpu, 16 * kFramesInFlight, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true,
                      &r->exposureReadback, error))
        return false;

    VkSamplerCreateInfo samplerInfo{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    samplerInfo.magFilter = samplerInfo.minFilter = VK_FILTER_NEAREST;
    samplerInfo.addressModeU = samplerInfo.addressModeV = samplerInfo.addressModeW =
        VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    samplerInfo.maxLod = 0.0f;
    vkCreateSampler(gpu.device, &samplerInfo, nullptr, &r->sampler);
    samplerInfo.magFilter = samplerInfo.minFilter = VK_FILTER_LINEAR;
    vkCreateSampler(gpu.device, &samplerInfo, nullptr, &r->linearSampler);

    const VkShaderStageFlags frag = VK_SHADER_STAGE_FRAGMENT_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    r->depthSet = createSetLayout(gpu, {{0, sampled, 1, frag, nullptr}});
    r->forwardSet = createSetLayout(
        gpu, {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | frag, nullptr},
              {1, sampled, 1, frag, nullptr},
              {2, sampled, 1, frag, nullptr},
              {3, sampled, 1, frag, nullptr},
              {4, sampled, 1, frag, nullptr}});
    r->exposureSet = createSetLayout(
        gpu, {{0, sampled, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
              {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}});
    r->tonemapSet =
        createSetLayout(gpu, {{0, sampled, 1, frag, nullptr},
                              {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, frag, nullptr}});
    r->taaSet = createSetLayout(gpu, {{0, sampled, 1, frag, nullptr},
                                      {1, sampled, 1, frag, nullptr},
                                      {2, sampled, 1, frag, nullptr}});
    r->taaLayout = createLayout(gpu, r->taaSet, frag, 80);
    // 64 bytes of matrix, then the paraboloid pass's planes (shaders/paraboloid.vert).
    r->depthLayout = createLayout(gpu, r->depthSet, VK_SHADER_STAGE_VERTEX_BIT, 80);
    r->forwardLayout = createLayout(gpu, r->forwardSet, VK_SHADER_STAGE_VERTEX_BIT, 64);
    r->exposureLayout = createLayout(gpu, r->exposureSet, VK_SHADER_STAGE_COMPUTE_BIT, 16);
    r->tonemapLayout = createLayout(gpu, r->tonemapSet, 0, 0);

    VkShaderModule sceneVert = createShader(gpu, engine_scene_vert, sizeof(engine_scene_vert));
    VkShaderModule depthFrag = createShader(gpu, engine_depth_frag, sizeof(engine_depth_frag));
    VkShaderModule forwardFrag =
        createShader(gpu, engine_forward_frag, sizeof(engine_forward_frag));
    VkShaderModule skyVert = createShader(gpu, engine_sky_vert, sizeof(engine_sky_vert));
    VkShaderModule skyFrag = createShader(gpu, engine_sky_frag, sizeof(engine_sky_frag));
    VkShaderModule fullVert =
        createShader(gpu, engine_fullscreen_vert, sizeof(engine_fullscreen_vert));
    VkShaderModule toneFrag = createShader(gpu, engine_tonemap_frag, sizeof(engine_tonemap_frag));
    VkShaderModule exposureComp =
        createShader(gpu, engine_exposure_comp, sizeof(engine_exposure_comp));
    VkShaderModule taaFrag = createShader(gpu, engine_taa_frag, sizeof(engine_taa_frag));
    VkShaderModule haloVert = createShader(gpu, engine_halo_vert, sizeof(engine_halo_vert));
    VkShaderModule haloFrag = createShader(gpu, engine_halo_frag, sizeof(engine_halo_frag));

    PipelineSpec spec;
    spec.vertex = sceneVert;
    spec.fragment = depthFrag;
    spec.layout = r->depthLayout;
    r->prepassPipeline = createGraphics(gpu, spec);
    // Shadow passes clamp depth: casters between the light and an element's near plane still
    // shadow what lies behind them.
    spec.depthClamp = true;
    r->shadowPipeline = createGraphics(gpu, spec);
    spec.depthClamp = false;
    // The paraboloid pass does not: its depth is a distance, and what lies nearer than zNear or
    // beyond zFar must be clipped, not flattened onto the planes.
    VkShaderModule paraboloidVert =
        createShader(gpu, engine_paraboloid_vert, sizeof(engine_paraboloid_vert));
    spec.vertex = paraboloidVert;
    r->paraboloidPipeline = createGraphics(gpu, spec);
    spec.vertex = sceneVert;
    spec.fragment = forwardFrag;
    spec.layout = r->forwardLayout;
    spec.depthWrite = false;
    spec.compare = VK_COMPARE_OP_EQUAL;
    spec.color = kHdrFormat;
    r->forwardPipeline = createGraphics(gpu, spec);
    spec.vertex = skyVert;
    spec.fragment = skyFrag;
    spec.vertexInput = false;
    r->skyPipeline = createGraphics(gpu, spec);
    spec.vertex = haloVert;
    spec.fragment = haloFrag;
    spec.compare = VK_COMPARE_OP_LESS_OR_EQUAL;
    spec.additive = true;
    r->haloPipeline = createGraphics(gpu, spec);
    spec.additive = false;
    spec.vertex = fullVert;
    spec.fragment = toneFrag;
    spec.layout = r->tonemapLayout;
    spec.depthTest = false;
    spec.depth = VK_FORMAT_UNDEFINED;
    spec.color = settings.displayFormat;
    r->tonemapPipeline = createGraphics(gpu, spec);
    spec.fragment = taaFrag;
    spec.layout = r->taaLayout;
    spec.color = kHdrFormat;
    r->taaPipeline = createGraphics(gpu, spec);
    VkComputePipelineCreateInfo compute{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    compute.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    compute.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    compute.stage.module = exposureComp;
    compute.stage.pName = "main";
    compute.layout = r->exposureLayout;
    vkCreateComputePipelines(gpu.device, VK_NULL_HANDLE, 1, &compute, nullptr,
                             &r->exposurePipeline);
    for (VkShaderModule m : {sceneVert, paraboloidVert, depthFrag, forwardFrag, skyVert, skyFrag,
                             fullVert, toneFrag, exposureComp, taaFrag, haloVert, haloFrag})
        vkDestroyShaderModule(gpu.device, m, nullptr);
    if (!r->prepassPipeline || !r->shadowPipeline || !r->paraboloidPipeline ||
        !r->forwardPipeline || !r->skyPipeline || !r->tonemapPipeline || !r->exposurePipeline ||
        !r->taaPipeline || !r->haloPipeline || !r->sampler || !r->linearSampler)
        return fail(error, "creating the engine's pipelines or samplers failed");

    // Tyndall's backend adopts the engine's device, queue and HDR format.
    tyndall::vk::InitInfo info;
    info.instance = gpu.instance;
    info.physicalDevice = gpu.physicalDevice;
    info.device = gpu.device;
    info.queue = gpu.queue;
    info.queueFamily = gpu.queueFamily;
    info.framesInFlight = kFramesInFlight;
    info.enabledFeatures = &gpu.features2;
    const VkFormat hdrFormat = kHdrFormat;
    info.sceneTargetFormats = &hdrFormat;
    info.sceneTargetFormatCount = 1;
    info.debugUtils = gpu.debugUtils;
    info.messageCallback = onTyndallMessage;
    if (tyndall::vk::createBackend(info, &r->backend) != tyndall::Status::Ok)
        return fail(error, "tyndall::vk::createBackend failed (see the message above)");
    if (gpu.timestampBits > 0) {
        VkQueryPoolCreateInfo pool{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        pool.queryType = VK_QUERY_TYPE_TIMESTAMP;
        pool.queryCount = kTimestamps * kFramesInFlight;
        if (vkCreateQueryPool(gpu.device, &pool, nullptr, &r->timestamps) != VK_SUCCESS)
            r->timestamps = VK_NULL_HANDLE; // no engine timings then, nothing else changes
    }
    return createTyndallContext(r, error);
}

void destroyRenderer(Renderer* r) {
    if (!r->gpu) return;
    Gpu& gpu = *r->gpu;
    vkDeviceWaitIdle(gpu.device);
    tyndall::destroyContext(r->context);
    r->context = nullptr;
    tyndall::vk::destroyBackend(&r->backend);
    for (VkPipeline p :
         {r->prepassPipeline, r->shadowPipeline, r->paraboloidPipeline, r->forwardPipeline,
          r->skyPipeline, r->exposurePipeline, r->tonemapPipeline, r->taaPipeline, r->haloPipeline})
        if (p) vkDestroyPipeline(gpu.device, p, nullptr);
    for (VkPipelineLayout l :
         {r->depthLayout, r->forwardLayout, r->exposureLayout, r->tonemapLayout, r->taaLayout})
        if (l) vkDestroyPipelineLayout(gpu.device, l, nullptr);
    for (VkDescriptorSetLayout l :
         {r->depthSet, r->forwardSet, r->exposureSet, r->tonemapSet, r->taaSet})
        if (l) vkDestroyDescriptorSetLayout(gpu.device, l, nullptr);
    if (r->timestamps) vkDestroyQueryPool(gpu.device, r->timestamps, nullptr);
    if (r->sampler) vkDestroySampler(gpu.device, r->sampler, nullptr);
    if (r->linearSampler) vkDestroySampler(gpu.device, r->linearSampler, nullptr);
    for (Image& h : r->history)
        destroyImage(gpu, &h);
    destroyBuffer(gpu, &r->constants);
    destroyBuffer(gpu, &r->exposure);
    destroyBuffer(gpu, &r->exposureReadback);
    destroyImage(gpu, &r->depth);
    destroyImage(gpu, &r->hdr);
    destroyShadowMap(gpu, &r->sun);
    destroyShadowMap(gpu, &r->spot);
    for (ShadowMap& m : r->lamps)
        destroyShadowMap(gpu, &m);
    destroySceneMeshes(gpu, &r->meshes);
    r->gpu = nullptr;
}

EngineTimings engineTimings(const Renderer& r, uint32_t slot) {
    EngineTimings t;
    uint64_t stamps[kTimestamps];
    if (!r.timestamps || vkGetQueryPoolResults(r.gpu->device, r.timestamps, slot * kTimestamps,
                                               kTimestamps, sizeof stamps, stamps, sizeof(uint64_t),
                                               VK_QUERY_RESULT_64_BIT) != VK_SUCCESS)
        return t;
    const double ms = double(r.gpu->properties.limits.timestampPeriod) * 1e-6;
    t.valid = true;
    t.shadowsMs = double(stamps[1] - stamps[0]) * ms;
    t.sceneMs = double(stamps[2] - stamps[1]) * ms;
    t.tyndallMs = double(stamps[3] - stamps[2]) * ms;
    t.postMs = double(stamps[4] - stamps[3]) * ms;
    return t;
}

float frameLuminance(const Renderer& r, uint32_t slot) {
    float state[2];
    std::memcpy(state, static_cast<const char*>(r.exposureReadback.mapped) + slot * 16, 8);
    return std::exp(state[1]);
}

bool resizeRenderer(Renderer* r, uint32_t width, uint32_t height, std::string* error) {
    vkDeviceWaitIdle(r->gpu->device);
    tyndall::destroyContext(r->context);
    r->context = nullptr;
    destroyImage(*r->gpu, &r->depth);
    destroyImage(*r->gpu, &r->hdr);
    for (Image& h : r->history)
        destroyImage(*r->gpu, &h);
    r->settings.width = width;
    r->settings.height = height;
    r->exposureReset = true;
    return createTargets(r, error) && createTyndallContext(r, error);
}

bool setShadowLayouts(Renderer* r, tyndall::ShadowMapLayout sunLayout, LampLayout lampLayout,
                      std::string* error) {
    Gpu& gpu = *r->gpu;
    vkDeviceWaitIdle(gpu.device);
    r->settings.sunLayout = sunLayout;
    r->settings.lampLayout = lampLayout;
    if (r->sunLight.shadow.layout != sunLayout) {
        destroyShadowMap(gpu, &r->sun);
        r->sunLight.shadow.layout = sunLayout;
        if (!createShadowMap(gpu, r->sunLight, &r->sun, error)) return false;
    }
    for (uint32_t i = 0; i < kLampCount; ++i) {
        const tyndall::ShadowMapLayout layout = lampShadowLayout(lampLayout, i);
        if (r->lampLights[i].shadow.layout == layout) continue;
        destroyShadowMap(gpu, &r->lamps[i]);
        r->lampLights[i].shadow.layout = layout;
        if (!createShadowMap(gpu, r->lampLights[i], &r->lamps[i], error)) return false;
        r->freshShadowMaps = true;
    }
    return true;
}

bool setQuality(Renderer* r, tyndall::Quality quality, std::string* error) {
    vkDeviceWaitIdle(r->gpu->device);
    tyndall::destroyContext(r->context);
    r->context = nullptr;
    r->settings.quality = quality;
    return createTyndallContext(r, error);
}

bool recordFrame(Renderer* r, VkCommandBuffer cmd, uint32_t slot, const FrameInput& input,
                 const DisplayTarget& display, std::string* error) {
    Gpu& gpu = *r->gpu;
    const uint32_t width = r->settings.width, height = r->settings.height;

    // ---- This frame's camera, sun, lights and medium ----
    tyndall::scene::Camera camera = cameraAt(r->scene.camera, input.time);
    camera.width = width;
    camera.height = height;
    const tyndall::ViewerDesc unjittered = tyndall::scene::viewerDesc(camera);
    // The cascades are fitted to the unjittered frustum: the jitter must not move the sun's maps.
    const tyndall::scene::Camera steady = camera;
    if (r->settings.taa) {
        // The engine's TAA sequence; Tyndall is told, so it removes it from its accumulation.
        camera.jitterX = halton(uint32_t(r->frameNumber % 8) + 1, 2) - 0.5f;
        camera.jitterY = halton(uint32_t(r->frameNumber % 8) + 1, 3) - 0.5f;
    }
    tyndall::ViewerDesc viewer = tyndall::scene::viewerDesc(camera);
    viewer.jitterX = camera.jitterX;
    viewer.jitterY = camera.jitterY;
    viewer.previousViewProjection =
        r->havePrevious ? r->previousViewProjection : unjittered.viewProjection;
    viewer.resetHistory = input.resetHistory || !r->havePrevious;
    r->viewer = viewer;

    const tyndall::LightDesc& sunset = r->scene.lights[0].light;
    const Sun sun = sunAt(sunset.directional.direction, sunset.intensity, r->scene.sky,
                          r->scene.ambient, input.time);
    r->sunLight.light.directional.direction = sun.direction;
    r->sunLight.light.intensity = sun.irradiance;
    r->sunDesc = r->sunLight.light;
    r->sun.desc = sunCascades(steady, sun.direction, r->sunLight.shadow.resolution,
                              r->sunLight.shadow.cascades, r->sunLight.shadow.splitLambda,
                              r->sunLight.shadow.depthRange, r->sunLight.shadow.layout);
    for (uint32_t i = 0; i < kLampCount; ++i) {
        const tyndall::scene::SceneLight& lamp = r->lampLights[i];
        r->lamps[i].desc = lamp.shadow.layout == tyndall::ShadowMapLayout::DualParaboloid
                               ? paraboloidHemispheres(lamp.light.local, lamp.shadow.resolution)
                               : cubeFaces(lamp.light.local, lamp.shadow.resolution);
        r->lamps[i].zNear = lamp.light.local.zNear;
        r->lamps[i].zFar = lamp.light.local.zFar;
        r->lampDescs[i] = r->lampLights[i].light;
    }
    r->spot.desc = spotFrustum(r->spotLight.light, r->spotLight.shadow.resolution);
    r->spotDesc = r->spotLight.light;
    r->lampsOn = input.lampsOn;
    r->medium = mediumFor(r->scene, input.medium);

    // ---- Per-frame constants (this slot was last read by frame N - kFramesInFlight) ----
    FrameConstants fc{};
    const glm::mat4 vp = toGlm(viewer.viewProjection);
    std::memcpy(fc.viewProjection, viewer.viewProjection.m, 64);
    std::memcpy(fc.inverseViewProjection, glm::value_ptr(glm::inverse(vp)), 64);
    set4(fc.eye, viewer.eyePosition, 1.0f);
    const glm::vec3 axis = glm::normalize(glm::vec3(vp[0][3], vp[1][3], vp[2][3]));
    set4(fc.viewAxis, {axis.x, axis.y, axis.z}, 0.0f);
    set4(fc.sunDirection, sun.direction, 0.0f);
    set4(fc.sunIrradiance, sun.irradiance, 0.0f);
    set4(fc.ambient, sun.ambient, 0.0f);
    set4(fc.skyHorizon, sun.skyHorizon, 0.0f);
    set4(fc.skyZenith, sun.skyZenith, 0.0f);
    for (uint32_t k = 0; k < 4; ++k) {
        const uint32_t e = std::min(k, r->sun.desc.elementCount - 1);
        fc.cascadeSplits[k] =
            k < r->sun.desc.elementCount ? r->sun.desc.elements[k].splitFar : 3e38f;
        std::memcpy(fc.cascades[k], r->sun.desc.elements[e].viewProjection.m, 64);
        const tyndall::ShadowMapElement& el = r->sun.desc.elements[e];
        const float rect[4] = {float(el.offsetX), float(el.offsetY), float(el.width),
                               float(el.height)};
        std::memcpy(fc.cascadeRects[k], rect, sizeof rect);
        fc.cascadeLayers[k] = float(el.arrayLayer);
    }
    for (uint32_t i = 0; i < kLampCount; ++i) {
        const tyndall::LocalLight& l = r->lampLights[i].light.local;
        set4(fc.lamps[i].positionRange, l.position, l.zFar);
        set4(fc.lamps[i].intensity, r->lampLights[i].light.intensity, input.lampsOn ? 1.0f : 0.0f);
        for (uint32_t f = 0; f < r->lamps[i].desc.elementCount; ++f)
            std::memcpy(fc.lamps[i].faces[f], r->lamps[i].desc.elements[f].viewProjection.m, 64);
        fc.lamps[i].shadow[0] =
            r->lamps[i].desc.layout == tyndall::ShadowMapLayout::DualParaboloid ? 1.0f : 0.0f;
        fc.lamps[i].shadow[1] = l.zNear;
        fc.lamps[i].shadow[2] = l.zFar;
        fc.lamps[i].shadow[3] = float(r->lamps[i].desc.elements[0].width);
    }
    {
        const tyndall::LightDesc& s = r->spotLight.light;
        set4(fc.spotPositionRange, s.local.position, s.local.zFar);
        set4(fc.spotIntensity, s.intensity, input.lampsOn ? 1.0f : 0.0f);
        const glm::vec3 d =
            glm::normalize(glm::vec3(s.spot.direction.x, s.spot.direction.y, s.spot.direction.z));
        set4(fc.spotDirectionCos, {d.x, d.y, d.z}, s.spot.cosOuter);
        std::memcpy(fc.spotMatrix, r->spot.desc.elements[0].viewProjection.m, 64);
    }
    {
        const glm::vec3 eye(camera.eye.x, camera.eye.y, camera.eye.z);
        const glm::vec3 forward =
            glm::normalize(glm::vec3(camera.target.x, camera.target.y, camera.target.z) - eye);
        const glm::vec3 right =
            glm::normalize(glm::cross(forward, glm::vec3(camera.up.x, camera.up.y, camera.up.z)));
        const glm::vec3 up = glm::cross(right, forward);
        set4(fc.cameraRight, {right.x, right.y, right.z}, 0.0f);
        set4(fc.cameraUp, {up.x, up.y, up.z}, 0.0f);
        Float3 sigmaT = r->medium.absorption;
        for (uint32_t i = 0; i < r->medium.phaseTermCount; ++i) {
            sigmaT.x += r->medium.phaseTerms[i].density.x;
            sigmaT.y += r->medium.phaseTerms[i].density.y;
            sigmaT.z += r->medium.phaseTerms[i].density.z;
        }
        set4(fc.extinction, sigmaT, 0.0f);
    }
    std::memcpy(static_cast<char*>(r->constants.mapped) + slot * kConstantsStride, &fc, sizeof fc);

    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkBeginCommandBuffer(cmd, &begin);
    if (r->frameNumber == 0) vkCmdFillBuffer(cmd, r->exposure.buffer, 0, 16, 0);
    // Stamps at ALL_COMMANDS: each is taken once all earlier work has finished, so consecutive
    // stamps bracket exactly the stage between them.
    auto stamp = [&](uint32_t k) {
        if (r->timestamps)
            vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, r->timestamps,
                                 slot * kTimestamps + k);
    };
    if (r->timestamps) vkCmdResetQueryPool(cmd, r->timestamps, slot * kTimestamps, kTimestamps);
    stamp(0);

    // ---- 1. Shadow maps (the engine's own depth-only passes) ----
    auto shadowPass = [&](const ShadowMap& m) {
        recordShadowMap(gpu, cmd, m, r->shadowPipeline, r->paraboloidPipeline, r->depthLayout,
                        r->meshes, r->sampler);
    };
    shadowPass(r->sun);
    // Lamps off: the maps are not rendered, unless never rendered yet (the forward pass binds
    // them, so they need a defined layout).
    if (input.lampsOn || r->freshShadowMaps) {
        for (ShadowMap& m : r->lamps)
            shadowPass(m);
        shadowPass(r->spot);
    }
    r->freshShadowMaps = false;

    stamp(1);
    const VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, {width, height}};
    constexpr VkPipelineStageFlags2 kTests =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;

    // ---- 2. Depth pre-pass (last frame's readers: tests, Tyndall's fragment reads, copies) ----
    imageBarrier(cmd, r->depth,
                 kTests | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                 kTests,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                 VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    {
        const VkRenderingAttachmentInfo d = clearedDepth(r->depth.view);
        beginRendering(cmd, scissor, viewport, nullptr, &d);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r->prepassPipeline);
        pushLeaves(gpu, cmd, r->depthLayout, r->meshes, r->sampler);
        vkCmdPushConstants(cmd, r->depthLayout, VK_SHADER_STAGE_VERTEX_BIT, 0, 64,
                           viewer.viewProjection.m);
        bindSceneMeshes(cmd, r->meshes);
        vkCmdDrawIndexed(cmd, r->meshes.shared.count, 1, r->meshes.shared.first, 0, 0);
        vkCmdDrawIndexed(cmd, r->meshes.cameraOnly.count, 1, r->meshes.cameraOnly.first, 0, 0);
        vkCmdEndRendering(cmd);
    }
    // Read-only from here on: the forward pass's EQUAL test and Tyndall's fragment shaders.
    imageBarrier(cmd, r->depth, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                 kTests | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                 VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);

    // ---- 3. Lit forward pass and sky into the HDR target ----
    imageBarrier(cmd, r->hdr,
                 VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                     VK_PIPELINE_STAGE_2_COPY_BIT,
                 0, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    {
        const VkRenderingAttachmentInfo c =
            colorAttachment(r->hdr.view, VK_ATTACHMENT_LOAD_OP_CLEAR);
        const VkRenderingAttachmentInfo d = readOnlyDepth(r->depth.view);
        beginRendering(cmd, scissor, viewport, &c, &d);
        VkDescriptorBufferInfo ubo{r->constants.buffer, slot * kConstantsStride,
                                   sizeof(FrameConstants)};
        VkDescriptorImageInfo maps[4] = {
            {r->sampler, r->sun.arrayView, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL},
            {r->sampler, r->lamps[0].arrayView, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL},
            {r->sampler, r->lamps[1].arrayView, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL},
            {r->sampler, r->spot.image.view, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL}};
        const VkWriteDescriptorSet w[5] = {bufferWrite(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, &ubo),
                                           imageWrite(1, &maps[0]), imageWrite(2, &maps[1]),
                                           imageWrite(3, &maps[2]), imageWrite(4, &maps[3])};
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r->forwardPipeline);
        gpu.cmdPushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r->forwardLayout, 0, 5, w);
        vkCmdPushConstants(cmd, r->forwardLayout, VK_SHADER_STAGE_VERTEX_BIT, 0, 64,
                           viewer.viewProjection.m);
        bindSceneMeshes(cmd, r->meshes);
        vkCmdDrawIndexed(cmd, r->meshes.shared.count, 1, r->meshes.shared.first, 0, 0);
        vkCmdDrawIndexed(cmd, r->meshes.cameraOnly.count, 1, r->meshes.cameraOnly.first, 0, 0);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r->skyPipeline);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        vkCmdEndRendering(cmd);
    }
    // Tyndall blends onto the lit scene (COLOR_ATTACHMENT_OUTPUT reads and writes).
    imageBarrier(
        cmd, r->hdr, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
        VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
        VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
        VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);

    stamp(2);
    // ---- 4. Tyndall: after the opaque lighting, before transparents and post ----
    const tyndall::vk::Texture depthTexture{
        r->depth.image, r->depth.view, r->depth.format, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL,
        width,          height};
    const tyndall::vk::Texture hdrTexture{r->hdr.image,  r->hdr.view,
                                          r->hdr.format, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                          width,         height};
    const tyndall::Quality q = r->settings.quality;
    const tyndall::VolumeDesc volume = tyndall::presetVolume(q);
    tyndall::PostprocessDesc post = tyndall::presetPostprocess(q);
    auto call = [&](tyndall::Status s, const char* what) {
        if (s != tyndall::Status::Ok && r->lastStatus == tyndall::Status::Ok) {
            r->lastStatus = s;
            if (error) *error = std::string(what) + " failed (see the message above)";
        }
        return s == tyndall::Status::Ok;
    };
    r->lastStatus = tyndall::Status::Ok;
    bool ok = call(tyndall::beginAccumulation(r->context, cmd, &depthTexture, viewer, r->medium),
                   "tyndall::beginAccumulation");
    const tyndall::vk::Texture sunTexture = r->sun.texture();
    ok = ok &&
         call(tyndall::renderVolume(r->context, cmd, &sunTexture, r->sun.desc, r->sunDesc, volume),
              "tyndall::renderVolume (sun)");
    if (input.lampsOn) {
        for (uint32_t i = 0; i < kLampCount; ++i) {
            const tyndall::vk::Texture t = r->lamps[i].texture();
            ok = ok && call(tyndall::renderVolume(r->context, cmd, &t, r->lamps[i].desc,
                                                  r->lampDescs[i], volume),
                            "tyndall::renderVolume (lamp)");
        }
        const tyndall::vk::Texture t = r->spot.texture();
        ok = ok &&
             call(tyndall::renderVolume(r->context, cmd, &t, r->spot.desc, r->spotDesc, volume),
                  "tyndall::renderVolume (spot)");
    }
    ok = ok && call(tyndall::endAccumulation(r->context, cmd), "tyndall::endAccumulation");
    ok = ok && call(tyndall::applyLighting(r->context, cmd, &hdrTexture, &depthTexture, post),
                    "tyndall::applyLighting");

    // ---- 4b. Transparent surfaces: after the scattering, before post (the lamps' halos) ----
    if (input.lampsOn) {
        // After Tyndall's composite wrote the target (its blend and ours both read and write it).
        imageBarrier(
            cmd, r->hdr, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
            VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
        const VkRenderingAttachmentInfo c =
            colorAttachment(r->hdr.view, VK_ATTACHMENT_LOAD_OP_LOAD);
        const VkRenderingAttachmentInfo d = readOnlyDepth(r->depth.view);
        beginRendering(cmd, scissor, viewport, &c, &d);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r->haloPipeline);
        VkDescriptorBufferInfo ubo{r->constants.buffer, slot * kConstantsStride,
                                   sizeof(FrameConstants)};
        const VkWriteDescriptorSet hw = bufferWrite(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, &ubo);
        gpu.cmdPushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r->forwardLayout, 0, 1, &hw);
        vkCmdDraw(cmd, 6 * (kLampCount + 1), 1, 0, 0);
        vkCmdEndRendering(cmd);
    }

    stamp(3);
    // ---- 5. Post: TAA, eye adaptation on the final HDR, tone mapping into the display ----
    imageBarrier(cmd, r->hdr, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                 VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    // ---- 5a. TAA resolve into this frame's history image ----
    const Image* resolved = &r->hdr;
    if (r->settings.taa) {
        const Image& out = r->history[r->frameNumber % 2];
        const Image& in = r->history[(r->frameNumber + 1) % 2];
        if (!r->historyValid) // never written (or a new size): a defined layout, not read
            imageBarrier(cmd, in, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                         VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                         VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        // Last read two frames ago by the exposure (compute) and tone mapping (fragment).
        imageBarrier(
            cmd, out,
            VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, 0,
            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
            VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
        const VkRenderingAttachmentInfo c =
            colorAttachment(out.view, VK_ATTACHMENT_LOAD_OP_DONT_CARE);
        beginRendering(cmd, scissor, viewport, &c, nullptr);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r->taaPipeline);
        VkDescriptorImageInfo images[3] = {
            {r->sampler, r->hdr.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
            {r->sampler, r->depth.view, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL},
            {r->linearSampler, in.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
        const VkWriteDescriptorSet tw[3] = {imageWrite(0, &images[0]), imageWrite(1, &images[1]),
                                            imageWrite(2, &images[2])};
        gpu.cmdPushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r->taaLayout, 0, 3, tw);
        struct {
            float reprojection[16];
            float params[4];
        } taa{};
        // Unjittered both ways (the motion of the camera alone): the history lives on the pixel
        // grid, and the jitter must not shift it by up to half a pixel each frame (a blur).
        const glm::mat4 reprojection =
            toGlm(viewer.previousViewProjection) * glm::inverse(toGlm(unjittered.viewProjection));
        std::memcpy(taa.reprojection, glm::value_ptr(reprojection), 64);
        const bool valid = r->historyValid && !viewer.resetHistory;
        taa.params[0] = 0.85f;
        taa.params[1] = valid ? 1.0f : 0.0f;
        vkCmdPushConstants(cmd, r->taaLayout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, 80, &taa);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        vkCmdEndRendering(cmd);
        imageBarrier(cmd, out, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                         VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        r->historyValid = true;
        resolved = &out;
    }

    // ---- 5b. Eye adaptation and tone mapping of the resolved frame ----
    memoryBarrier(cmd,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                      VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    VkDescriptorImageInfo hdrInfo{r->sampler, resolved->view,
                                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkDescriptorBufferInfo exposureInfo{r->exposure.buffer, 0, 16};
    const VkWriteDescriptorSet w[2] = {
        imageWrite(0, &hdrInfo), bufferWrite(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &exposureInfo)};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, r->exposurePipeline);
    gpu.cmdPushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, r->exposureLayout, 0, 2, w);
    struct {
        float dt, rate, key;
        uint32_t reset;
    } push{input.dt, 1.5f, 0.18f, (r->exposureReset || input.resetHistory) ? 1u : 0u};
    vkCmdPushConstants(cmd, r->exposureLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, 16, &push);
    vkCmdDispatch(cmd, 1, 1, 1);
    r->exposureReset = false;
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
    const VkBufferCopy stateCopy{0, slot * 16u, 16};
    vkCmdCopyBuffer(cmd, r->exposure.buffer, r->exposureReadback.buffer, 1, &stateCopy);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);

    // The display image: discarded (after the acquire semaphore's COLOR_ATTACHMENT_OUTPUT wait,
    // or after last frame's readback copy).
    imageBarrier(cmd, display.image, VK_IMAGE_ASPECT_COLOR_BIT, 1,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    {
        const VkRenderingAttachmentInfo c =
            colorAttachment(display.view, VK_ATTACHMENT_LOAD_OP_DONT_CARE);
        beginRendering(cmd, scissor, viewport, &c, nullptr);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r->tonemapPipeline);
        gpu.cmdPushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r->tonemapLayout, 0, 2, w);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        vkCmdEndRendering(cmd);
    }
    const bool present = display.finalLayout == VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    imageBarrier(cmd, display.image, VK_IMAGE_ASPECT_COLOR_BIT, 1,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                 present ? VK_PIPELINE_STAGE_2_NONE : VK_PIPELINE_STAGE_2_COPY_BIT,
                 present ? 0 : VK_ACCESS_2_TRANSFER_READ_BIT,
                 VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, display.finalLayout);

    stamp(4);
    r->previousViewProjection = unjittered.viewProjection;
    r->havePrevious = true;
    ++r->frameNumber;
    return ok;
}

} // namespace engine
