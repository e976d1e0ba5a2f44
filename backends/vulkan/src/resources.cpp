// Creation and destruction of the backend's objects, in its two rooms (backend_state.h): the
// device-level objects every context shares (sampler, layouts, shader modules, pipelines) and one
// context's resources (targets, constant ring, tile buffer, timestamp pool).
#include <cstdarg>
#include <cstdio>
#include <initializer_list>
#include <new>

#include "backend_state.h"
#include "debug_labels.h"
#include "lights/directional.h"
#include "lights/local.h"
#include "lights/point_table.h"
#include "volume/light_volume.h"
#include "composite_frag.h"
#include "composite_outputs_frag.h"
#include "directional_factor_frag.h"
#include "distance_downsample_frag.h"
#include "fullscreen_vert.h"
#include "light_volume_classify_array_comp.h"
#include "light_volume_classify_comp.h"
#include "light_volume_refine_comp.h"
#include "light_volume_gate_comp.h"
#include "scattering_fallback_frag.h"
#include "scattering_negate_frag.h"
#include "local_factor_frag.h"
#include "local_scattering_frag.h"
#include "local_factor_table_frag.h"
#include "local_factor_falloff_frag.h"
#include "falloff_table_comp.h"
#include "point_table_comp.h"
#include "scattering_to_scene_depth_frag.h"
#include "scene_distance_copy_frag.h"
#include "shadow_volume_mesh_frag.h"
#include "shadow_volume_mesh_numerical_frag.h"
#include "shadow_volume_mesh_table_frag.h"
#include "shadow_volume_mesh_falloff_frag.h"
#include "shadow_volume_mesh_array_vert.h"
#include "shadow_volume_mesh_vert.h"
#include "temporal_filter_frag.h"

namespace tyndall::vk::detail {

void Common::report(Severity severity, const char* format, ...) const {
    if (!messageCallback) return;
    char text[kMessageChars];
    va_list arguments;
    va_start(arguments, format);
    std::vsnprintf(text, sizeof text, format, arguments);
    va_end(arguments);
    messageCallback(severity, text, messageUserData);
}

Status Common::fail(const char* call, const char* object, VkResult result) const {
    char what[kMessageChars];
    std::snprintf(what, sizeof what, "%s (%s)", call, object);
    return fail(what, result);
}

Status Common::fail(const char* what, VkResult result) const {
    report(Severity::Error, "vulkan backend: %s failed (VkResult %d)", what, int(result));
    return result == VK_ERROR_OUT_OF_HOST_MEMORY || result == VK_ERROR_OUT_OF_DEVICE_MEMORY
               ? Status::OutOfMemory
               : Status::BackendError;
}

namespace {

bool findMemoryType(const Common& c, uint32_t typeBits, VkMemoryPropertyFlags flags,
                    uint32_t* out) {
    for (uint32_t i = 0; i < c.memoryProperties.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) &&
            (c.memoryProperties.memoryTypes[i].propertyFlags & flags) == flags) {
            *out = i;
            return true;
        }
    return false;
}

} // namespace

Status allocateMemory(const Common& c, const VkMemoryRequirements& req,
                      VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred,
                      VkDeviceMemory* out) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = req.size;
    if (!findMemoryType(c, req.memoryTypeBits, required | preferred, &info.memoryTypeIndex) &&
        !findMemoryType(c, req.memoryTypeBits, required, &info.memoryTypeIndex)) {
        c.report(Severity::Error, "vulkan backend: no memory type fits a resource");
        return Status::Unsupported;
    }
    // Larger than one allocation or the heap may ever be: refused here, before the driver sees
    // an invalid request.
    const uint32_t heap = c.memoryProperties.memoryTypes[info.memoryTypeIndex].heapIndex;
    const VkDeviceSize heapSize = c.memoryProperties.memoryHeaps[heap].size;
    if (req.size > heapSize || (c.maxMemoryAllocationSize && req.size > c.maxMemoryAllocationSize)) {
        c.report(Severity::Error,
                 "vulkan backend: a resource of %llu bytes exceeds the device's "
                 "maxMemoryAllocationSize (%llu) or its memory heap (%llu): make "
                 "ContextDesc.framebufferWidth / framebufferHeight smaller",
                 (unsigned long long)req.size, (unsigned long long)c.maxMemoryAllocationSize,
                 (unsigned long long)heapSize);
        return Status::OutOfMemory;
    }
    const VkResult r = c.vk.vkAllocateMemory(c.info.device, &info, c.info.allocator, out);
    return r == VK_SUCCESS ? Status::Ok : c.fail("vkAllocateMemory", r);
}

Status createDeviceBuffer(const Common& c, VkDeviceSize size, VkBufferUsageFlags usage,
                          const char* what, VkBuffer* buffer, VkDeviceMemory* memory) {
    const Functions& vk = c.vk;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkResult r = vk.vkCreateBuffer(c.info.device, &info, c.info.allocator, buffer);
    if (r != VK_SUCCESS) return c.fail("vkCreateBuffer", what, r);
    nameObject(c, VK_OBJECT_TYPE_BUFFER, handleBits(*buffer), "%s", what);
    VkMemoryRequirements req;
    vk.vkGetBufferMemoryRequirements(c.info.device, *buffer, &req);
    if (Status s = allocateMemory(c, req, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, memory);
        s != Status::Ok)
        return s;
    nameObject(c, VK_OBJECT_TYPE_DEVICE_MEMORY, handleBits(*memory), "%s memory", what);
    r = vk.vkBindBufferMemory(c.info.device, *buffer, *memory, 0);
    return r == VK_SUCCESS ? Status::Ok
                           : c.fail("vkBindBufferMemory", what, r);
}

Status createShaderModule(const Common& c, const uint32_t* code, size_t bytes, const char* what,
                          VkShaderModule* out) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = bytes;
    info.pCode = code;
    const VkResult r = c.vk.vkCreateShaderModule(c.info.device, &info, c.info.allocator, out);
    if (r != VK_SUCCESS)
        return c.fail("vkCreateShaderModule", what, r);
    nameObject(c, VK_OBJECT_TYPE_SHADER_MODULE, handleBits(*out), "%s", what);
    return Status::Ok;
}

Status createPipeline(const Device& device, const PipelineDesc& d, const char* what,
                      VkPipeline* out) {
    VkPipelineShaderStageCreateInfo stages[2] = {
        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = d.vertex;
    stages[0].pName = "main";
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = d.fragment;
    stages[1].pName = "main";
    stages[1].pSpecializationInfo = d.fragmentSpecialization;

    VkPipelineVertexInputStateCreateInfo vertexInput{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkPipelineInputAssemblyStateCreateInfo assembly{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = d.topology;
    VkPipelineViewportStateCreateInfo viewport{
        VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    // No culling: the light volume needs the faces of both windings (front-facing ones add or
    // subtract by the sign its shaders derive, see shadow_volume_mesh.vert). Depth clamping keeps
    // the volume's faces between the eye and the near plane (their t is computed from the world
    // position, so the clamped depth is never used). The facing sign the backend pushes assumes
    // this frontFace.
    VkPipelineRasterizationStateCreateInfo raster{
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.depthClampEnable = d.depthClamp ? VK_TRUE : VK_FALSE;
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = d.samples;

    VkPipelineColorBlendAttachmentState attachment{};
    attachment.blendEnable = d.blend == Blend::None ? VK_FALSE : VK_TRUE;
    attachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    attachment.colorBlendOp = VK_BLEND_OP_ADD;
    attachment.alphaBlendOp = VK_BLEND_OP_ADD;
    if (d.blend == Blend::Additive) {
        attachment.srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
        attachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
        attachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        attachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    } else {
        // scene · out1 + out0; the scene's alpha is kept.
        attachment.srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
        attachment.dstColorBlendFactor = VK_BLEND_FACTOR_SRC1_COLOR;
        attachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
        attachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    }
    // Several attachments (WriteOutputs) share one state and one format: no independentBlend.
    VkPipelineColorBlendAttachmentState attachments[kMaxPipelineAttachments];
    VkFormat formats[kMaxPipelineAttachments];
    const uint32_t attachmentCount =
        d.attachmentCount < kMaxPipelineAttachments ? d.attachmentCount : kMaxPipelineAttachments;
    for (uint32_t i = 0; i < attachmentCount; ++i) attachments[i] = attachment, formats[i] = d.format;
    VkPipelineColorBlendStateCreateInfo blend{
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = attachmentCount;
    blend.pAttachments = attachments;

    const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;

    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = attachmentCount;
    rendering.pColorAttachmentFormats = formats;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = device.pipelineLayout;
    const VkResult r = device.vk.vkCreateGraphicsPipelines(device.info.device, VK_NULL_HANDLE, 1,
                                                           &info, device.info.allocator, out);
    if (r != VK_SUCCESS) return device.fail("vkCreateGraphicsPipelines", what, r);
    nameObject(device, VK_OBJECT_TYPE_PIPELINE, handleBits(*out), "%s", what);
    return Status::Ok;
}

// ---- Device-level objects -----------------------------------------------------------------------

namespace {

Status createLayouts(Device& d) {
    const Functions& vk = d.vk;
    // texelFetch ignores filtering; one point sampler serves every texture binding.
    VkSamplerCreateInfo sampler{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sampler.magFilter = VK_FILTER_NEAREST;
    sampler.minFilter = VK_FILTER_NEAREST;
    sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sampler.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler.maxLod = VK_LOD_CLAMP_NONE;
    VkResult r = vk.vkCreateSampler(d.info.device, &sampler, d.info.allocator, &d.pointSampler);
    if (r != VK_SUCCESS) return d.fail("vkCreateSampler", r);
    nameObject(d, VK_OBJECT_TYPE_SAMPLER, handleBits(d.pointSampler), "point sampler");
    // The point-light table is read between its nodes (bilinear at texel centres).
    sampler.magFilter = VK_FILTER_LINEAR;
    sampler.minFilter = VK_FILTER_LINEAR;
    r = vk.vkCreateSampler(d.info.device, &sampler, d.info.allocator, &d.linearSampler);
    if (r != VK_SUCCESS) return d.fail("vkCreateSampler", "linear sampler", r);
    nameObject(d, VK_OBJECT_TYPE_SAMPLER, handleBits(d.linearSampler), "linear sampler");

    // Bindings as in constants.glsl: 0-2 constant blocks, 3-7 textures, 8 the light volume's
    // tiles, 9 the light factor, 10 the point-light table (linear sampler), 11 a local light's
    // integral, 12 the point-light and falloff tables' storage view, 13 the falloff table (linear
    // sampler), 14 the fill fallback, 15 its distance.
    constexpr uint32_t kBindings = 16;
    VkDescriptorSetLayoutBinding bindings[kBindings];
    for (uint32_t i = 0; i < kBindings; ++i) {
        bindings[i] = {};
        bindings[i].binding = i;
        bindings[i].descriptorType = i < 3   ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                                     : i == 8 ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER
                                     : i == 12 ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE
                                              : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        bindings[i].descriptorCount = 1;
        bindings[i].stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT |
                                 VK_SHADER_STAGE_COMPUTE_BIT;
        bindings[i].pImmutableSamplers = i == 10 || i == 13            ? &d.linearSampler
                                         : i >= 3 && i != 8 && i != 12 ? &d.pointSampler
                                                                       : nullptr;
    }
    VkDescriptorSetLayoutCreateInfo set{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    set.bindingCount = kBindings;
    set.pBindings = bindings;
    r = vk.vkCreateDescriptorSetLayout(d.info.device, &set, d.info.allocator, &d.setLayout);
    if (r != VK_SUCCESS) return d.fail("vkCreateDescriptorSetLayout", r);
    nameObject(d, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, handleBits(d.setLayout),
               "descriptor-set layout (push descriptors)");

    // The light-volume mesh's vertex stage: eyeFacingIsFront, the draw and the level
    // (volume/light_volume.cpp, shadow_volume_mesh.vert), pushed before every draw of the mesh.
    const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, 3 * sizeof(uint32_t)};
    VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout.setLayoutCount = 1;
    layout.pSetLayouts = &d.setLayout;
    layout.pushConstantRangeCount = 1;
    layout.pPushConstantRanges = &push;
    r = vk.vkCreatePipelineLayout(d.info.device, &layout, d.info.allocator, &d.pipelineLayout);
    if (r != VK_SUCCESS) return d.fail("vkCreatePipelineLayout", r);
    nameObject(d, VK_OBJECT_TYPE_PIPELINE_LAYOUT, handleBits(d.pipelineLayout), "pipeline layout");
    return Status::Ok;
}

Status createModules(Device& d) {
    const struct {
        const uint32_t* code;
        size_t bytes;
        const char* name;
        VkShaderModule* module;
    } modules[] = {
        {fullscreen_vert, sizeof fullscreen_vert, "fullscreen.vert", &d.fullscreenVert},
        {scattering_to_scene_depth_frag, sizeof scattering_to_scene_depth_frag,
         "scattering_to_scene_depth.frag", &d.scatteringFrag},
        {shadow_volume_mesh_vert, sizeof shadow_volume_mesh_vert, "shadow_volume_mesh.vert",
         &d.volumeVert},
        {shadow_volume_mesh_frag, sizeof shadow_volume_mesh_frag, "shadow_volume_mesh.frag",
         &d.volumeFrag},
        {composite_frag, sizeof composite_frag, "composite.frag", &d.compositeFrag},
        {composite_outputs_frag, sizeof composite_outputs_frag, "composite_outputs.frag",
         &d.compositeOutputsFrag},
        {light_volume_classify_comp, sizeof light_volume_classify_comp,
         "light_volume_classify.comp", &d.classifyComp},
        {shadow_volume_mesh_array_vert, sizeof shadow_volume_mesh_array_vert,
         "shadow_volume_mesh.vert (shadow-map array)", &d.volumeArrayVert},
        {light_volume_classify_array_comp, sizeof light_volume_classify_array_comp,
         "light_volume_classify.comp (shadow-map array)", &d.classifyArrayComp},
        {light_volume_refine_comp, sizeof light_volume_refine_comp,
         "light_volume_classify.comp (refine pass)", &d.refineComp},
        {light_volume_gate_comp, sizeof light_volume_gate_comp,
         "light_volume_classify.comp (gate pass)", &d.gateComp},
        {scattering_negate_frag, sizeof scattering_negate_frag,
         "scattering_to_scene_depth.frag (negated)", &d.scatteringNegateFrag},
        {scattering_fallback_frag, sizeof scattering_fallback_frag,
         "scattering_to_scene_depth.frag (fill fallback)", &d.scatteringFallbackFrag},
        {directional_factor_frag, sizeof directional_factor_frag, "directional_factor.frag",
         &d.lightFactorFrag},
        {scene_distance_copy_frag, sizeof scene_distance_copy_frag, "scene_distance_copy.frag",
         &d.depthCopyFrag},
        {distance_downsample_frag, sizeof distance_downsample_frag, "distance_downsample.frag",
         &d.distanceDownsampleFrag},
        {temporal_filter_frag, sizeof temporal_filter_frag, "temporal_filter.frag",
         &d.temporalFrag},
        {local_factor_table_frag, sizeof local_factor_table_frag,
         "local_factor.frag (point table)", &d.localFactorFrag[0]},
        {local_factor_frag, sizeof local_factor_frag, "local_factor.frag (numerical)",
         &d.localFactorFrag[1]},
        {local_scattering_frag, sizeof local_scattering_frag, "local_scattering.frag",
         &d.localScatteringFrag},
        {shadow_volume_mesh_table_frag, sizeof shadow_volume_mesh_table_frag,
         "shadow_volume_mesh.frag (local light, point table)", &d.localVolumeFrag[0]},
        {shadow_volume_mesh_numerical_frag, sizeof shadow_volume_mesh_numerical_frag,
         "shadow_volume_mesh.frag (local light, numerical)", &d.localVolumeFrag[1]},
        {shadow_volume_mesh_falloff_frag, sizeof shadow_volume_mesh_falloff_frag,
         "shadow_volume_mesh.frag (local light, falloff table)", &d.localVolumeFrag[2]},
        {local_factor_falloff_frag, sizeof local_factor_falloff_frag,
         "local_factor.frag (falloff table)", &d.localFactorFrag[2]},
        {point_table_comp, sizeof point_table_comp, "point_table.comp", &d.pointTableComp},
        {falloff_table_comp, sizeof falloff_table_comp, "point_table.comp (falloff moments)",
         &d.falloffTableComp},
    };
    for (const auto& m : modules)
        if (Status s = createShaderModule(d, m.code, m.bytes, m.name, m.module); s != Status::Ok)
            return s;
    return Status::Ok;
}

constexpr VkPrimitiveTopology kList = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;

uint32_t sampleSlot(VkSampleCountFlagBits samples) {
    uint32_t slot = 0;
    while ((1u << slot) < uint32_t(samples)) ++slot;
    return slot;
}

uint32_t factorSlot(uint32_t factor) { return factor == 1 ? 0 : factor == 2 ? 1 : 2; }

const char* formatName(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R16G16B16A16_SFLOAT:
        return "R16G16B16A16_SFLOAT";
    case VK_FORMAT_R32G32B32A32_SFLOAT:
        return "R32G32B32A32_SFLOAT";
    case VK_FORMAT_B10G11R11_UFLOAT_PACK32:
        return "B10G11R11_UFLOAT_PACK32";
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32:
        return "A2B10G10R10_UNORM_PACK32";
    case VK_FORMAT_R8G8B8A8_UNORM:
        return "R8G8B8A8_UNORM";
    case VK_FORMAT_B8G8R8A8_UNORM:
        return "B8G8R8A8_UNORM";
    case VK_FORMAT_R8G8B8A8_SRGB:
        return "R8G8B8A8_SRGB";
    case VK_FORMAT_B8G8R8A8_SRGB:
        return "B8G8R8A8_SRGB";
    default:
        return nullptr;
    }
}

// The pipelines a context of this sample count and factor (and with separate outputs or not)
// records with, created once per device.
Status ensurePipelines(Device& d, VkSampleCountFlagBits samples, uint32_t factor,
                       uint32_t fallback, bool outputs) {
    AccumulationPipelines& a = d.accumulation[sampleSlot(samples)];
    char what[96];
    std::snprintf(what, sizeof what, "scattering pipeline (%ux)", uint32_t(samples));
    if (!a.scattering)
        if (Status s = createPipeline(d, {d.fullscreenVert, d.scatteringFrag, kAccumulationFormat,
                                          Blend::Additive, false, kList, samples},
                                      what, &a.scattering);
            s != Status::Ok)
            return s;
    if (fallback > 1 && samples == VK_SAMPLE_COUNT_1_BIT) {
        const struct {
            VkShaderModule fragment;
            VkPipeline* pipeline;
            const char* name;
        } scene[] = {{d.scatteringNegateFrag, &a.scatteringNegate, "scattering pipeline (negated)"},
                     {d.scatteringFallbackFrag, &a.scatteringFallback,
                      "scattering pipeline (fill fallback)"}};
        for (const auto& p : scene)
            if (!*p.pipeline)
                if (Status s = createPipeline(d, {d.fullscreenVert, p.fragment, kAccumulationFormat,
                                                  Blend::Additive, false, kList, samples},
                                              p.name, p.pipeline);
                    s != Status::Ok)
                    return s;
    }
    // shadow_volume_mesh.frag: constant_id 0 = the cascade slab (VolumeVariant).
    static const char* const kVariantNames[3] = {"", ", cascades", ", cascades, shadow-map array"};
    for (uint32_t variant = 0; variant < 3; ++variant) {
        const VkBool32 slab = variant != uint32_t(VolumeVariant::Single);
        const VkSpecializationMapEntry entry{0, 0, sizeof(VkBool32)};
        const VkSpecializationInfo specialization{1, &entry, sizeof slab, &slab};
        // constant_id 1 = kFallback: the fill fallback's twins.
        const VkBool32 twinConstants[2] = {slab, VK_TRUE};
        const VkSpecializationMapEntry twinEntries[2] = {{0, 0, sizeof(VkBool32)},
                                                         {1, sizeof(VkBool32), sizeof(VkBool32)}};
        const VkSpecializationInfo twin{2, twinEntries, sizeof twinConstants, twinConstants};
        const VkShaderModule vertex =
            variant == uint32_t(VolumeVariant::CascadedArray) ? d.volumeArrayVert : d.volumeVert;
        std::snprintf(what, sizeof what, "light-volume strip pipeline (%ux%s)", uint32_t(samples),
                      kVariantNames[variant]);
        if (!a.volume[variant])
            if (Status s = createPipeline(d,
                                          {vertex, d.volumeFrag, kAccumulationFormat,
                                           Blend::Additive, true,
                                           VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP, // per instance
                                           samples, &specialization},
                                          what, &a.volume[variant]);
                s != Status::Ok)
                return s;
        std::snprintf(what, sizeof what, "light-volume fan pipeline (%ux%s)", uint32_t(samples),
                      kVariantNames[variant]);
        if (!a.volumeFan[variant])
            if (Status s = createPipeline(d,
                                          {vertex, d.volumeFrag, kAccumulationFormat,
                                           Blend::Additive, true, kList, samples, &specialization},
                                          what, &a.volumeFan[variant]);
                s != Status::Ok)
                return s;
        if (fallback > 1 && samples == VK_SAMPLE_COUNT_1_BIT) {
            std::snprintf(what, sizeof what, "light-volume strip pipeline (fill fallback%s)",
                          kVariantNames[variant]);
            if (!a.volumeFallback[variant])
                if (Status s = createPipeline(d,
                                              {vertex, d.volumeFrag, kAccumulationFormat,
                                               Blend::Additive, true,
                                               VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP, samples,
                                               &twin},
                                              what, &a.volumeFallback[variant]);
                    s != Status::Ok)
                    return s;
            std::snprintf(what, sizeof what, "light-volume fan pipeline (fill fallback%s)",
                          kVariantNames[variant]);
            if (!a.volumeFanFallback[variant])
                if (Status s = createPipeline(d,
                                              {vertex, d.volumeFrag, kAccumulationFormat,
                                               Blend::Additive, true, kList, samples, &twin},
                                              what, &a.volumeFanFallback[variant]);
                    s != Status::Ok)
                    return s;
        }
    }
    // Local lights (lights/local.h): ScatteringToSceneDepth, the volume per solver and
    // shadow-map view type.
    std::snprintf(what, sizeof what, "local scattering pipeline (%ux)", uint32_t(samples));
    if (!a.localScattering)
        if (Status s = createPipeline(d, {d.fullscreenVert, d.localScatteringFrag,
                                          kAccumulationFormat, Blend::Additive, false, kList,
                                          samples},
                                      what, &a.localScattering);
            s != Status::Ok)
            return s;
    static const char* const kSolverNames[kLocalSolverSlots] = {"point table", "numerical",
                                                                "falloff table"};
    for (uint32_t solver = 0; solver < kLocalSolverSlots; ++solver) {
        for (uint32_t slot = 0; slot < 2; ++slot) {
            const VkShaderModule vertex = slot == 0 ? d.volumeVert : d.volumeArrayVert;
            const char* view = slot == 0 ? "2D" : "array";
            std::snprintf(what, sizeof what, "local light-volume strip pipeline (%ux, %s, %s)",
                          uint32_t(samples), kSolverNames[solver], view);
            if (!a.localVolume[solver][slot])
                if (Status s = createPipeline(d,
                                              {vertex, d.localVolumeFrag[solver],
                                               kAccumulationFormat, Blend::Additive, true,
                                               VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP, samples},
                                              what, &a.localVolume[solver][slot]);
                    s != Status::Ok)
                    return s;
            std::snprintf(what, sizeof what, "local light-volume fan pipeline (%ux, %s, %s)",
                          uint32_t(samples), kSolverNames[solver], view);
            if (!a.localVolumeFan[solver][slot])
                if (Status s = createPipeline(d,
                                              {vertex, d.localVolumeFrag[solver],
                                               kAccumulationFormat, Blend::Additive, true, kList,
                                               samples},
                                              what, &a.localVolumeFan[solver][slot]);
                    s != Status::Ok)
                    return s;
        }
    }
    // The depth copy: the plain copy at factor 1, the block's nearest or farthest texel otherwise.
    const bool blocks = factor > 1;
    if (!d.depthCopyPipelines[blocks])
        if (Status s = createPipeline(d,
                                      {d.fullscreenVert,
                                       blocks ? d.distanceDownsampleFrag : d.depthCopyFrag,
                                       kDistanceFormat, Blend::None, false, kList},
                                      blocks ? "depth copy pipeline (block minimum)"
                                             : "depth copy pipeline",
                                      &d.depthCopyPipelines[blocks]);
            s != Status::Ok)
            return s;
    // The fill fallback's distances: the block copy at f k (distance_downsample.frag, kFactor).
    if (fallback > 1) {
        const int32_t blockFactor = int32_t(factor * fallback);
        const uint32_t slot = blockFactor == 2 ? 0 : blockFactor == 4 ? 1 : blockFactor == 8 ? 2 : 3;
        const VkSpecializationMapEntry entry{0, 0, sizeof(int32_t)};
        const VkSpecializationInfo specialization{1, &entry, sizeof blockFactor, &blockFactor};
        std::snprintf(what, sizeof what, "fill fallback distance pipeline (%d x %d blocks)",
                      blockFactor, blockFactor);
        if (!d.fallbackDistancePipelines[slot])
            if (Status s = createPipeline(d,
                                          {d.fullscreenVert, d.distanceDownsampleFrag,
                                           kDistanceFormat, Blend::None, false, kList,
                                           VK_SAMPLE_COUNT_1_BIT, &specialization},
                                          what, &d.fallbackDistancePipelines[slot]);
                s != Status::Ok)
                return s;
    }
    // composite.frag and composite_outputs.frag: constant_id 0 = the accumulation factor, 1 = the
    // upsampling quality, 2 = the fill fallback's factor (0: none), so a CPU rasterizer that
    // shades every branch under a mask runs only the chosen upsampling, and the fallback's
    // reconstruction only in a frame that drew into it. Dual-source blending allows one
    // attachment only, so the outputs' two attachments are a pipeline of their own.
    static const char* const kQualityNames[kUpsampleQualities] = {"point", "bilinear",
                                                                  "bilateral"};
    const auto byQuality = [&](CompositePipelines& c, VkShaderModule fragment, VkFormat format,
                               Blend blend, uint32_t attachments, const char* kind,
                               uint32_t k) {
        for (uint32_t q = 0; q < kUpsampleQualities; ++q) {
            if (c.byQuality[q]) continue;
            const int32_t constants[3] = {int32_t(factor), int32_t(q), k > 1 ? int32_t(k) : 0};
            const VkSpecializationMapEntry entries[3] = {
                {0, 0, sizeof(int32_t)},
                {1, sizeof(int32_t), sizeof(int32_t)},
                {2, 2 * sizeof(int32_t), sizeof(int32_t)}};
            const VkSpecializationInfo specialization{3, entries, sizeof constants, constants};
            char fallbackName[32] = "";
            if (k > 1) std::snprintf(fallbackName, sizeof fallbackName, ", fill fallback %u", k);
            if (const char* name = formatName(format))
                std::snprintf(what, sizeof what, "%s pipeline (%s, factor %u, %s%s)", kind, name,
                              factor, kQualityNames[q], fallbackName);
            else
                std::snprintf(what, sizeof what, "%s pipeline (VkFormat %d, factor %u, %s%s)",
                              kind, int(format), factor, kQualityNames[q], fallbackName);
            if (Status s = createPipeline(d,
                                          {d.fullscreenVert, fragment, format, blend, false, kList,
                                           VK_SAMPLE_COUNT_1_BIT, &specialization, attachments},
                                          what, &c.byQuality[q]);
                s != Status::Ok)
                return s;
        }
        return Status::Ok;
    };
    const uint32_t fs = factorSlot(factor);
    // Slot 0 (no fallback) always, the context's fallback factor's too (a no-op when it is 1).
    for (uint32_t k : {1u, fallback}) {
        const uint32_t ks = factorSlot(k);
        for (uint32_t f = 0; f < d.sceneTargetFormatCount; ++f)
            if (Status s = byQuality(d.composite[f][fs][ks], d.compositeFrag,
                                     d.sceneTargetFormats[f], Blend::Composite, 1, "composite", k);
                s != Status::Ok)
                return s;
        if (outputs)
            if (Status s = byQuality(d.outputs[fs][ks], d.compositeOutputsFrag, kOutputFormat,
                                     Blend::None, 2, "outputs", k);
                s != Status::Ok)
                return s;
    }
    return Status::Ok;
}

} // namespace

Status createDeviceObjects(Device& d) {
    if (Status s = createLayouts(d); s != Status::Ok) return s;
    if (Status s = createModules(d); s != Status::Ok) return s;
    // The classification with the fill rules compiled in (constant_id 0, kFillRules).
    const VkBool32 fillRules = VK_TRUE;
    const VkSpecializationMapEntry rulesEntry{0, 0, sizeof fillRules};
    const VkSpecializationInfo rules{1, &rulesEntry, sizeof fillRules, &fillRules};
    const struct {
        VkShaderModule module;
        VkPipeline* pipeline;
        const char* name;
        const VkSpecializationInfo* specialization;
    } computes[] = {
        {d.classifyComp, &d.classifyPipelines[0], "tile classification pipeline", nullptr},
        {d.classifyComp, &d.classifyPipelines[1], "tile classification pipeline, fill rules",
         &rules},
        {d.classifyArrayComp, &d.classifyArrayPipelines[0],
         "tile classification pipeline, shadow-map array", nullptr},
        {d.classifyArrayComp, &d.classifyArrayPipelines[1],
         "tile classification pipeline, shadow-map array, fill rules", &rules},
        {d.refineComp, &d.refinePipeline, "tile classification refine pipeline", nullptr},
        {d.gateComp, &d.gatePipeline, "tile classification gate pipeline", nullptr},
        {d.pointTableComp, &d.pointTablePipeline, "point-light table pipeline", nullptr},
        {d.falloffTableComp, &d.falloffTablePipeline, "falloff table pipeline", nullptr},
    };
    for (const auto& c : computes) {
        VkComputePipelineCreateInfo classify{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        classify.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        classify.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
        classify.stage.module = c.module;
        classify.stage.pName = "main";
        classify.stage.pSpecializationInfo = c.specialization;
        classify.layout = d.pipelineLayout;
        const VkResult r = d.vk.vkCreateComputePipelines(d.info.device, VK_NULL_HANDLE, 1,
                                                         &classify, d.info.allocator, c.pipeline);
        if (r != VK_SUCCESS) return d.fail("vkCreateComputePipelines", c.name, r);
        nameObject(d, VK_OBJECT_TYPE_PIPELINE, handleBits(*c.pipeline), c.name);
    }
    // The light factor is single-sampled whatever the accumulation's samples (a per-pixel value).
    if (Status s = createPipeline(d, {d.fullscreenVert, d.lightFactorFrag, kAccumulationFormat,
                                      Blend::None, false, kList},
                                  "light factor pipeline", &d.lightFactorPipeline);
        s != Status::Ok)
        return s;
    // A local light's factor: its ray data and its integral, two attachments.
    static const char* const kFactorNames[kLocalSolverSlots] = {
        "local light factor pipeline (point table)", "local light factor pipeline (numerical)",
        "local light factor pipeline (falloff table)"};
    for (uint32_t solver = 0; solver < kLocalSolverSlots; ++solver) {
        PipelineDesc factor{d.fullscreenVert, d.localFactorFrag[solver], kAccumulationFormat,
                            Blend::None, false, kList};
        factor.attachmentCount = 2;
        if (Status s = createPipeline(d, factor, kFactorNames[solver],
                                      &d.localFactorPipelines[solver]);
            s != Status::Ok)
            return s;
    }
    return createPipeline(d, {d.fullscreenVert, d.temporalFrag, kAccumulationFormat, Blend::None,
                              false, kList},
                          "temporal filter pipeline", &d.temporalPipeline);
}

void destroyDeviceObjects(Device& d) {
    const Functions& vk = d.vk;
    const VkDevice device = d.info.device;
    const VkAllocationCallbacks* a = d.info.allocator;
    // Vulkan's destroy calls ignore null handles.
    for (auto& byFormat : d.composite)
        for (auto& byFactor : byFormat)
            for (CompositePipelines& c : byFactor)
                for (VkPipeline p : c.byQuality) vk.vkDestroyPipeline(device, p, a);
    for (auto& byFactor : d.outputs)
        for (CompositePipelines& c : byFactor)
            for (VkPipeline p : c.byQuality) vk.vkDestroyPipeline(device, p, a);
    for (const AccumulationPipelines& p : d.accumulation)
        for (VkPipeline pipeline :
             {p.scattering, p.volume[0], p.volume[1], p.volume[2], p.volumeFan[0], p.volumeFan[1],
              p.volumeFan[2], p.volumeFallback[0], p.volumeFallback[1], p.volumeFallback[2],
              p.volumeFanFallback[0], p.volumeFanFallback[1], p.volumeFanFallback[2],
              p.scatteringNegate, p.scatteringFallback})
            vk.vkDestroyPipeline(device, pipeline, a);
    for (const AccumulationPipelines& p : d.accumulation)
        for (uint32_t solver = 0; solver < kLocalSolverSlots; ++solver) {
            if (solver == 0) vk.vkDestroyPipeline(device, p.localScattering, a);
            for (uint32_t slot = 0; slot < 2; ++slot) {
                vk.vkDestroyPipeline(device, p.localVolume[solver][slot], a);
                vk.vkDestroyPipeline(device, p.localVolumeFan[solver][slot], a);
            }
        }
    for (VkPipeline p : d.fallbackDistancePipelines) vk.vkDestroyPipeline(device, p, a);
    for (VkPipeline p : {d.depthCopyPipelines[0], d.depthCopyPipelines[1], d.classifyPipelines[0],
                         d.classifyPipelines[1], d.classifyArrayPipelines[0],
                         d.classifyArrayPipelines[1], d.refinePipeline, d.gatePipeline,
                         d.lightFactorPipeline, d.localFactorPipelines[0],
                         d.localFactorPipelines[1], d.localFactorPipelines[2], d.temporalPipeline,
                         d.pointTablePipeline, d.falloffTablePipeline})
        vk.vkDestroyPipeline(device, p, a);
    for (VkShaderModule m : {d.fullscreenVert, d.scatteringFrag, d.volumeVert, d.volumeFrag,
                             d.compositeFrag, d.compositeOutputsFrag, d.classifyComp,
                             d.volumeArrayVert, d.classifyArrayComp, d.refineComp, d.gateComp,
                             d.scatteringNegateFrag, d.scatteringFallbackFrag,
                             d.lightFactorFrag, d.depthCopyFrag,
                             d.distanceDownsampleFrag, d.temporalFrag, d.localFactorFrag[0],
                             d.localFactorFrag[1], d.localFactorFrag[2], d.localScatteringFrag,
                             d.localVolumeFrag[0], d.localVolumeFrag[1], d.localVolumeFrag[2],
                             d.pointTableComp, d.falloffTableComp})
        vk.vkDestroyShaderModule(device, m, a);
    vk.vkDestroyPipelineLayout(device, d.pipelineLayout, a);
    vk.vkDestroyDescriptorSetLayout(device, d.setLayout, a);
    vk.vkDestroySampler(device, d.pointSampler, a);
    vk.vkDestroySampler(device, d.linearSampler, a);
}

// ---- One context's resources --------------------------------------------------------------------

namespace {

// Queries must be reset once before any vkGetQueryPoolResults; doing it here with a one-time
// submission keeps readTimings free of special cases (and needs no hostQueryReset feature).
Status createQueryPool(View& v, uint32_t framesInFlight) {
    const Functions& vk = v.vk;
    const VkDevice device = v.info.device;
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = kTimestampSlots * framesInFlight;
    VkResult r = vk.vkCreateQueryPool(device, &info, v.info.allocator, &v.queryPool);
    if (r != VK_SUCCESS) return v.fail("vkCreateQueryPool", r);
    nameObject(v, VK_OBJECT_TYPE_QUERY_POOL, handleBits(v.queryPool), "timestamps");

    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    poolInfo.queueFamilyIndex = v.info.queueFamily;
    VkCommandPool pool = VK_NULL_HANDLE;
    r = vk.vkCreateCommandPool(device, &poolInfo, v.info.allocator, &pool);
    if (r != VK_SUCCESS) return v.fail("vkCreateCommandPool", r);
    nameObject(v, VK_OBJECT_TYPE_COMMAND_POOL, handleBits(pool), "query pool reset");
    VkFence fence = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    const char* step = "vkAllocateCommandBuffers";
    r = vk.vkAllocateCommandBuffers(device, &alloc, &cmd);
    if (r == VK_SUCCESS) {
        nameObject(v, VK_OBJECT_TYPE_COMMAND_BUFFER, handleBits(cmd), "query pool reset");
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        step = "vkBeginCommandBuffer";
        r = vk.vkBeginCommandBuffer(cmd, &begin);
    }
    if (r == VK_SUCCESS) {
        vk.vkCmdResetQueryPool(cmd, v.queryPool, 0, info.queryCount);
        step = "vkEndCommandBuffer";
        r = vk.vkEndCommandBuffer(cmd);
    }
    if (r == VK_SUCCESS) {
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        step = "vkCreateFence";
        r = vk.vkCreateFence(device, &fenceInfo, v.info.allocator, &fence);
        if (r == VK_SUCCESS)
            nameObject(v, VK_OBJECT_TYPE_FENCE, handleBits(fence), "query pool reset");
    }
    if (r == VK_SUCCESS) {
        VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &cmd;
        step = "vkQueueSubmit (query pool reset)";
        r = vk.vkQueueSubmit(v.info.queue, 1, &submit, fence);
    }
    if (r == VK_SUCCESS) {
        step = "vkWaitForFences (query pool reset)";
        r = vk.vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX);
    }
    if (fence) vk.vkDestroyFence(device, fence, v.info.allocator);
    vk.vkDestroyCommandPool(device, pool, v.info.allocator); // frees cmd
    return r == VK_SUCCESS ? Status::Ok : v.fail(step, r);
}

// framesInFlight slots of (view, composite, maxLights × kMaxShadowElements light) blocks, mapped
// for the context's life.
Status createConstantRing(View& v, uint32_t maxLights) {
    ConstantRing& ring = v.constants;
    ring.maxLights = maxLights;
    ring.frameBytes = kViewBlockBytes + kCompositeBlockBytes +
                     VkDeviceSize(maxLights) * kMaxShadowElements * kLightBlockBytes;
    const VkDeviceSize size = ring.frameBytes * v.info.framesInFlight;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkResult r = v.vk.vkCreateBuffer(v.info.device, &info, v.info.allocator, &ring.buffer);
    if (r != VK_SUCCESS) return v.fail("vkCreateBuffer (constant ring)", r);
    nameObject(v, VK_OBJECT_TYPE_BUFFER, handleBits(ring.buffer), "constant ring");
    VkMemoryRequirements req;
    v.vk.vkGetBufferMemoryRequirements(v.info.device, ring.buffer, &req);
    // Coherent: host writes need no flush and are visible to the GPU at submission.
    if (Status s = allocateMemory(
            v, req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
            VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, &ring.memory);
        s != Status::Ok)
        return s;
    nameObject(v, VK_OBJECT_TYPE_DEVICE_MEMORY, handleBits(ring.memory), "constant ring memory");
    r = v.vk.vkBindBufferMemory(v.info.device, ring.buffer, ring.memory, 0);
    if (r != VK_SUCCESS) return v.fail("vkBindBufferMemory (constant ring)", r);
    void* mapped = nullptr;
    r = v.vk.vkMapMemory(v.info.device, ring.memory, 0, VK_WHOLE_SIZE, 0, &mapped);
    if (r != VK_SUCCESS) return v.fail("vkMapMemory (constant ring)", r);
    ring.mapped = static_cast<unsigned char*>(mapped);
    return Status::Ok;
}

Status checkSize(View& v, const BackendResourceDesc& desc) {
    if (desc.framebufferWidth == 0 || desc.framebufferHeight == 0) {
        v.report(Severity::Error, "vulkan backend: framebuffer size must be > 0");
        return Status::InvalidArgument;
    }
    const uint32_t limit = v.device->maxImageDimension2D;
    if (desc.framebufferWidth > limit || desc.framebufferHeight > limit) {
        v.report(Severity::Error,
                 "vulkan backend: ContextDesc.framebufferWidth x framebufferHeight = %u x %u "
                 "exceeds the device's maxImageDimension2D = %u",
                 desc.framebufferWidth, desc.framebufferHeight, limit);
        return Status::Unsupported;
    }
    if (desc.maxLightsPerFrame == 0) {
        v.report(Severity::Error, "vulkan backend: maxLightsPerFrame must be > 0");
        return Status::InvalidArgument;
    }
    return Status::Ok;
}

Status create(View& v, const BackendResourceDesc& desc) {
    if (Status s = checkSize(v, desc); s != Status::Ok) return s;
    if (Status s = checkLowResolution(v, desc); s != Status::Ok) return s;
    v.framebufferWidth = desc.framebufferWidth;
    v.framebufferHeight = desc.framebufferHeight;

    Device& d = *v.device;
    if (Status s = ensurePipelines(d, v.low.samples, v.low.factor, v.low.fallbackFactor,
                                   desc.separateOutputs);
        s != Status::Ok)
        return s;
    ViewPipelines& p = v.pipelines;
    p.layout = d.pipelineLayout;
    p.accumulation = d.accumulation[sampleSlot(v.low.samples)];
    for (uint32_t rule = 0; rule < 2; ++rule) {
        p.classify[rule] = d.classifyPipelines[rule];
        p.classifyArray[rule] = d.classifyArrayPipelines[rule];
    }
    p.refine = d.refinePipeline;
    p.gate = d.gatePipeline;
    p.lightFactor = d.lightFactorPipeline;
    for (uint32_t solver = 0; solver < kLocalSolverSlots; ++solver)
        p.localFactor[solver] = d.localFactorPipelines[solver];
    p.depthCopy = d.depthCopyPipelines[v.low.factor > 1];
    if (v.low.fallbackFactor > 1) {
        const uint32_t blockFactor = v.low.factor * v.low.fallbackFactor;
        p.fallbackDistance = d.fallbackDistancePipelines[blockFactor == 2   ? 0
                                                         : blockFactor == 4 ? 1
                                                         : blockFactor == 8 ? 2
                                                                            : 3];
    }
    p.temporal = d.temporalPipeline;
    p.pointTable = d.pointTablePipeline;
    p.falloffTable = d.falloffTablePipeline;
    const uint32_t fs = factorSlot(v.low.factor), ks = factorSlot(v.low.fallbackFactor);
    for (uint32_t f = 0; f < d.sceneTargetFormatCount; ++f) {
        p.composite[f] = &d.composite[f][fs][0];
        p.compositeFallback[f] = ks ? &d.composite[f][fs][ks] : nullptr;
    }
    p.outputs = desc.separateOutputs ? &d.outputs[fs][0] : nullptr;
    p.outputsFallback = desc.separateOutputs && ks ? &d.outputs[fs][ks] : nullptr;
    v.compositeFormatCount = d.sceneTargetFormatCount;

    // The targets' images, then one allocation for all of them and their views.
    if (Status s = createTarget(v, v.low.width, v.low.height, kAccumulationFormat,
                                VK_SAMPLE_COUNT_1_BIT, "accumulation", &v.accumulationTarget);
        s != Status::Ok)
        return s;
    if (Status s = createDirectionalSolver(v); s != Status::Ok) return s;
    if (Status s = createLocalSolver(v); s != Status::Ok) return s;
    if (Status s = createPointTable(v); s != Status::Ok) return s;
    if (Status s = createFalloffTable(v); s != Status::Ok) return s;
    if (Status s = createLowResolution(v); s != Status::Ok) return s;
    if (desc.separateOutputs)
        if (Status s = createOutputs(v); s != Status::Ok) return s;
    if (Status s = bindTargets(v); s != Status::Ok) return s;
    v.accumulation = v.accumulationTarget.image;
    v.accumulationView = v.accumulationTarget.view;
    finishLowResolution(v);
    if (desc.separateOutputs) finishOutputs(v);
    if (Status s = createConstantRing(v, desc.maxLightsPerFrame); s != Status::Ok) return s;
    if (Status s = createLightVolume(v); s != Status::Ok) return s;
    if (d.timestampsSupported)
        if (Status s = createQueryPool(v, v.info.framesInFlight); s != Status::Ok) return s;
    return Status::Ok;
}

void destroy(View& v) {
    const Functions& vk = v.vk;
    const VkDevice device = v.info.device;
    const VkAllocationCallbacks* a = v.info.allocator;
    // Vulkan's destroy calls ignore null handles.
    destroyLowResolution(v);
    destroyOutputs(v);
    destroyLightVolume(v);
    destroyDirectionalSolver(v);
    destroyLocalSolver(v);
    destroyPointTable(v);
    destroyFalloffTable(v);
    vk.vkDestroyQueryPool(device, v.queryPool, a);
    vk.vkDestroyBuffer(device, v.constants.buffer, a);
    vk.vkFreeMemory(device, v.constants.memory, a); // unmaps
    destroyTarget(v, v.accumulationTarget);
    vk.vkFreeMemory(device, v.targetMemory, a);
}

} // namespace

Status createResources(void* userData, const BackendResourceDesc& desc, void** outResources) {
    Device& d = *static_cast<Device*>(userData);
    if (!outResources) return Status::InvalidArgument;
    *outResources = nullptr;
    HostMemory host;
    host.tyndall = desc.allocator;
    View* v = host.create<View>();
    if (!v) {
        if (desc.messageCallback)
            desc.messageCallback(Severity::Error, "vulkan backend: host allocation failed",
                                 desc.messageUserData);
        return Status::OutOfMemory;
    }
    static_cast<Common&>(*v) = static_cast<const Common&>(d);
    v->host = host;
    v->messageCallback = desc.messageCallback;
    v->messageUserData = desc.messageUserData;
    v->device = &d;
    v->contextNumber = ++d.viewsCreated;
    const Status status = create(*v, desc);
    if (status != Status::Ok) {
        destroy(*v); // releases a partial creation
        host.destroy(v);
        return status;
    }
    ++d.viewCount;
    *outResources = v;
    return Status::Ok;
}

Status getOutputs(void*, void* resources, TextureHandle* inScatter, TextureHandle* transmittance) {
    if (!resources || !inScatter || !transmittance) return Status::InvalidArgument;
    const View& v = *static_cast<const View*>(resources);
    if (!v.inScatter.image) {
        v.report(Severity::Error, "vulkan backend: getOutputs: the context's resources were "
                                  "created without separateOutputs");
        return Status::InvalidState;
    }
    *inScatter = &v.inScatterTexture;
    *transmittance = &v.transmittanceTexture;
    return Status::Ok;
}

void destroyResources(void* userData, void* resources) {
    Device& d = *static_cast<Device*>(userData);
    if (!resources) return;
    View* v = static_cast<View*>(resources);
    destroy(*v);
    const HostMemory host = v->host;
    host.destroy(v);
    --d.viewCount;
}

} // namespace tyndall::vk::detail
