// createResources / destroyResources: the accumulation target, the constant buffer, the sampler,
// the push-descriptor layout, the pipelines and the timestamp pool of one context.
#include <string>

#include "backend_state.h"
#include "lights/directional.h"
#include "volume/light_volume.h"
#include "composite_frag.h"
#include "fullscreen_vert.h"
#include "scattering_to_scene_depth_frag.h"
#include "shadow_volume_mesh_frag.h"
#include "shadow_volume_mesh_vert.h"

namespace tyndall::vk::detail {

Status createDeviceBuffer(Backend& b, VkDeviceSize size, VkBufferUsageFlags usage, const char* what,
                          VkBuffer* buffer, VkDeviceMemory* memory) {
    const Functions& vk = b.vk;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkResult r = vk.vkCreateBuffer(b.info.device, &info, b.info.allocator, buffer);
    if (r != VK_SUCCESS) return b.fail((std::string("vkCreateBuffer (") + what + ")").c_str(), r);
    VkMemoryRequirements req;
    vk.vkGetBufferMemoryRequirements(b.info.device, *buffer, &req);
    if (Status s = allocateDeviceMemory(b, req, memory); s != Status::Ok) return s;
    r = vk.vkBindBufferMemory(b.info.device, *buffer, *memory, 0);
    return r == VK_SUCCESS ? Status::Ok
                           : b.fail((std::string("vkBindBufferMemory (") + what + ")").c_str(), r);
}

Status createShaderModule(Backend& b, const uint32_t* code, size_t bytes, VkShaderModule* out) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = bytes;
    info.pCode = code;
    const VkResult r = b.vk.vkCreateShaderModule(b.info.device, &info, b.info.allocator, out);
    return r == VK_SUCCESS ? Status::Ok : b.fail("vkCreateShaderModule", r);
}

namespace {

bool findMemoryType(const Backend& b, uint32_t typeBits, VkMemoryPropertyFlags flags,
                    uint32_t* out) {
    for (uint32_t i = 0; i < b.memoryProperties.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) &&
            (b.memoryProperties.memoryTypes[i].propertyFlags & flags) == flags) {
            *out = i;
            return true;
        }
    return false;
}

} // namespace

Status allocateDeviceMemory(Backend& b, const VkMemoryRequirements& req, VkDeviceMemory* out) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = req.size;
    if (!findMemoryType(b, req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                        &info.memoryTypeIndex) &&
        !findMemoryType(b, req.memoryTypeBits, 0, &info.memoryTypeIndex)) {
        b.report(Severity::Error, "vulkan backend: no memory type fits a device-local resource");
        return Status::Unsupported;
    }
    const VkResult r = b.vk.vkAllocateMemory(b.info.device, &info, b.info.allocator, out);
    return r == VK_SUCCESS ? Status::Ok : b.fail("vkAllocateMemory", r);
}

namespace {

Status createAccumulation(Backend& b, uint32_t width, uint32_t height) {
    // Handles of a partial creation are kept too: destroyResources releases them.
    Target t;
    const Status s = createTarget(b, width, height, kAccumulationFormat, VK_SAMPLE_COUNT_1_BIT,
                                  "accumulation", &t);
    b.accumulation = t.image;
    b.accumulationMemory = t.memory;
    b.accumulationView = t.view;
    return s;
}

Status createConstantBuffer(Backend& b) {
    return createDeviceBuffer(b, kConstantBufferSize,
                              VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              "constants", &b.constants, &b.constantsMemory);
}

Status createLayouts(Backend& b) {
    const Functions& vk = b.vk;
    // texelFetch ignores filtering; one point sampler serves every texture binding.
    VkSamplerCreateInfo sampler{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sampler.magFilter = VK_FILTER_NEAREST;
    sampler.minFilter = VK_FILTER_NEAREST;
    sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sampler.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler.maxLod = VK_LOD_CLAMP_NONE;
    VkResult r = vk.vkCreateSampler(b.info.device, &sampler, b.info.allocator, &b.pointSampler);
    if (r != VK_SUCCESS) return b.fail("vkCreateSampler", r);

    // Bindings as in constants.glsl: 0-2 constant blocks, 3-7 textures, 8 the light volume's
    // tiles, 9 the directional light factor.
    VkDescriptorSetLayoutBinding bindings[10];
    for (uint32_t i = 0; i < 10; ++i) {
        bindings[i] = {};
        bindings[i].binding = i;
        bindings[i].descriptorType = i < 3   ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                                     : i == 8 ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER
                                              : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        bindings[i].descriptorCount = 1;
        bindings[i].stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT |
                                 VK_SHADER_STAGE_COMPUTE_BIT;
        bindings[i].pImmutableSamplers = i >= 3 && i != 8 ? &b.pointSampler : nullptr;
    }
    VkDescriptorSetLayoutCreateInfo set{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    set.bindingCount = 10;
    set.pBindings = bindings;
    r = vk.vkCreateDescriptorSetLayout(b.info.device, &set, b.info.allocator, &b.setLayout);
    if (r != VK_SUCCESS) return b.fail("vkCreateDescriptorSetLayout", r);

    // The light-volume mesh's vertex stage: eyeFacingIsFront, the draw and the level
    // (volume/light_volume.cpp, shadow_volume_mesh.vert), pushed before every draw of the mesh.
    const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, 3 * sizeof(uint32_t)};
    VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout.setLayoutCount = 1;
    layout.pSetLayouts = &b.setLayout;
    layout.pushConstantRangeCount = 1;
    layout.pPushConstantRanges = &push;
    r = vk.vkCreatePipelineLayout(b.info.device, &layout, b.info.allocator, &b.pipelineLayout);
    return r == VK_SUCCESS ? Status::Ok : b.fail("vkCreatePipelineLayout", r);
}

Status createModules(Backend& b) {
    const struct {
        const uint32_t* code;
        size_t bytes;
        VkShaderModule* module;
    } modules[] = {
        {fullscreen_vert, sizeof fullscreen_vert, &b.fullscreenVert},
        {scattering_to_scene_depth_frag, sizeof scattering_to_scene_depth_frag, &b.scatteringFrag},
        {shadow_volume_mesh_vert, sizeof shadow_volume_mesh_vert, &b.volumeVert},
        {shadow_volume_mesh_frag, sizeof shadow_volume_mesh_frag, &b.volumeFrag},
        {composite_frag, sizeof composite_frag, &b.compositeFrag},
    };
    for (const auto& m : modules)
        if (Status s = createShaderModule(b, m.code, m.bytes, m.module); s != Status::Ok) return s;
    return Status::Ok;
}

} // namespace

Status createPipeline(Backend& b, const PipelineDesc& d, VkPipeline* out) {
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
    VkPipelineColorBlendStateCreateInfo blend{
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = 1;
    blend.pAttachments = &attachment;

    const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;

    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &d.format;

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
    info.layout = b.pipelineLayout;
    const VkResult r = b.vk.vkCreateGraphicsPipelines(b.info.device, VK_NULL_HANDLE, 1, &info,
                                                      b.info.allocator, out);
    return r == VK_SUCCESS ? Status::Ok : b.fail("vkCreateGraphicsPipelines", r);
}

namespace {

// Queries must be reset once before any vkGetQueryPoolResults; doing it here with a one-time
// submission keeps readTimings free of special cases (and needs no hostQueryReset feature).
Status createQueryPool(Backend& b, uint32_t framesInFlight) {
    const Functions& vk = b.vk;
    const VkDevice device = b.info.device;
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = kTimestampSlots * framesInFlight;
    VkResult r = vk.vkCreateQueryPool(device, &info, b.info.allocator, &b.queryPool);
    if (r != VK_SUCCESS) return b.fail("vkCreateQueryPool", r);

    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    poolInfo.queueFamilyIndex = b.info.queueFamily;
    VkCommandPool pool = VK_NULL_HANDLE;
    r = vk.vkCreateCommandPool(device, &poolInfo, b.info.allocator, &pool);
    if (r != VK_SUCCESS) return b.fail("vkCreateCommandPool", r);
    VkFence fence = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    const char* step = "vkAllocateCommandBuffers";
    r = vk.vkAllocateCommandBuffers(device, &alloc, &cmd);
    if (r == VK_SUCCESS) {
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        step = "vkBeginCommandBuffer";
        r = vk.vkBeginCommandBuffer(cmd, &begin);
    }
    if (r == VK_SUCCESS) {
        vk.vkCmdResetQueryPool(cmd, b.queryPool, 0, info.queryCount);
        step = "vkEndCommandBuffer";
        r = vk.vkEndCommandBuffer(cmd);
    }
    if (r == VK_SUCCESS) {
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        step = "vkCreateFence";
        r = vk.vkCreateFence(device, &fenceInfo, b.info.allocator, &fence);
    }
    if (r == VK_SUCCESS) {
        VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &cmd;
        step = "vkQueueSubmit (query pool reset)";
        r = vk.vkQueueSubmit(b.info.queue, 1, &submit, fence);
    }
    if (r == VK_SUCCESS) {
        step = "vkWaitForFences (query pool reset)";
        r = vk.vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX);
    }
    if (fence) vk.vkDestroyFence(device, fence, b.info.allocator);
    vk.vkDestroyCommandPool(device, pool, b.info.allocator); // frees cmd
    return r == VK_SUCCESS ? Status::Ok : b.fail(step, r);
}

Status create(Backend& b, const BackendResourceDesc& desc) {
    if (desc.framebufferWidth == 0 || desc.framebufferHeight == 0) {
        b.report(Severity::Error, "vulkan backend: framebuffer size must be > 0");
        return Status::InvalidArgument;
    }
    if (Status s = checkLowResolution(b, desc); s != Status::Ok) return s;
    b.framebufferWidth = desc.framebufferWidth;
    b.framebufferHeight = desc.framebufferHeight;

    if (Status s = createAccumulation(b, desc.accumulationWidth, desc.accumulationHeight);
        s != Status::Ok)
        return s;
    if (Status s = createConstantBuffer(b); s != Status::Ok) return s;
    if (Status s = createLayouts(b); s != Status::Ok) return s;
    if (Status s = createModules(b); s != Status::Ok) return s;
    if (Status s = createPipeline(b,
                                  {b.fullscreenVert, b.scatteringFrag, kAccumulationFormat,
                                   Blend::Additive, false, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST,
                                   b.low.samples},
                                  &b.scatteringPipeline);
        s != Status::Ok)
        return s;
    if (Status s = createPipeline(
            b,
            {b.volumeVert, b.volumeFrag, kAccumulationFormat, Blend::Additive, true,
             VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP, // a strip per instance, no restart
             b.low.samples},
            &b.volumePipeline);
        s != Status::Ok)
        return s;
    if (Status s = createPipeline(b,
                                  {b.volumeVert, b.volumeFrag, kAccumulationFormat, Blend::Additive,
                                   true, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST, b.low.samples},
                                  &b.volumeFanPipeline);
        s != Status::Ok)
        return s;
    if (Status s = createLightVolume(b); s != Status::Ok) return s;
    if (Status s = createDirectionalSolver(b); s != Status::Ok) return s;
    if (Status s = createLowResolution(b); s != Status::Ok) return s;
    if (b.timestampsSupported)
        if (Status s = createQueryPool(b, b.info.framesInFlight); s != Status::Ok) return s;
    return Status::Ok;
}

} // namespace

Status compositePipeline(Backend& b, VkFormat format, UpsampleQuality quality, VkPipeline* out) {
    uint32_t formats = 0;
    for (uint32_t i = 0; i < b.compositePipelineCount; ++i) {
        const CompositePipeline& p = b.compositePipelines[i];
        if (p.format == format && p.quality == quality) {
            *out = p.pipeline;
            return Status::Ok;
        }
        bool seen = false;
        for (uint32_t k = 0; k < i; ++k) seen = seen || b.compositePipelines[k].format == p.format;
        formats += seen ? 0 : 1;
    }
    bool knownFormat = false;
    for (uint32_t i = 0; i < b.compositePipelineCount; ++i)
        knownFormat = knownFormat || b.compositePipelines[i].format == format;
    if (!knownFormat && formats == kMaxCompositeFormats) {
        b.report(Severity::Error, "vulkan backend: more than " +
                                      std::to_string(kMaxCompositeFormats) +
                                      " scene-target formats used with one context");
        return Status::Unsupported;
    }
    VkFormatProperties properties;
    b.vk.vkGetPhysicalDeviceFormatProperties(b.info.physicalDevice, format, &properties);
    if (!(properties.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT)) {
        b.report(Severity::Error, "vulkan backend: the scene target's format (VkFormat " +
                                      std::to_string(int(format)) +
                                      ") does not support blended colour attachments");
        return Status::Unsupported;
    }
    // composite.frag: constant_id 0 = the accumulation factor, 1 = the upsampling quality.
    const int32_t constants[2] = {int32_t(b.low.factor), int32_t(quality)};
    const VkSpecializationMapEntry entries[2] = {{0, 0, sizeof(int32_t)},
                                                 {1, sizeof(int32_t), sizeof(int32_t)}};
    const VkSpecializationInfo specialization{2, entries, sizeof constants, constants};
    VkPipeline pipeline = VK_NULL_HANDLE;
    if (Status s = createPipeline(b,
                                  {b.fullscreenVert, b.compositeFrag, format, Blend::Composite,
                                   false, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST,
                                   VK_SAMPLE_COUNT_1_BIT, &specialization},
                                  &pipeline);
        s != Status::Ok)
        return s;
    b.compositePipelines[b.compositePipelineCount++] = {format, quality, pipeline};
    *out = pipeline;
    return Status::Ok;
}

Status createResources(void* userData, const BackendResourceDesc& desc) {
    Backend& b = *static_cast<Backend*>(userData);
    if (b.resourcesCreated) {
        if (desc.messageCallback)
            desc.messageCallback(Severity::Error,
                                 "vulkan backend: one backend serves one context at a time; "
                                 "create another backend for another context",
                                 desc.messageUserData);
        return Status::InvalidState;
    }
    b.messageCallback = desc.messageCallback;
    b.messageUserData = desc.messageUserData;
    b.resourcesCreated = true; // so that destroyResources releases a partial creation
    const Status status = create(b, desc);
    if (status != Status::Ok) destroyResources(&b);
    return status;
}

void destroyResources(void* userData) {
    Backend& b = *static_cast<Backend*>(userData);
    if (!b.resourcesCreated) return;
    const Functions& vk = b.vk;
    const VkDevice device = b.info.device;
    const VkAllocationCallbacks* a = b.info.allocator;
    // Vulkan's destroy calls ignore null handles.
    destroyLowResolution(b);
    for (uint32_t i = 0; i < b.compositePipelineCount; ++i)
        vk.vkDestroyPipeline(device, b.compositePipelines[i].pipeline, a);
    destroyLightVolume(b);
    destroyDirectionalSolver(b);
    vk.vkDestroyPipeline(device, b.volumeFanPipeline, a);
    vk.vkDestroyPipeline(device, b.volumePipeline, a);
    vk.vkDestroyPipeline(device, b.scatteringPipeline, a);
    for (VkShaderModule m :
         {b.fullscreenVert, b.scatteringFrag, b.volumeVert, b.volumeFrag, b.compositeFrag})
        vk.vkDestroyShaderModule(device, m, a);
    vk.vkDestroyPipelineLayout(device, b.pipelineLayout, a);
    vk.vkDestroyDescriptorSetLayout(device, b.setLayout, a);
    vk.vkDestroySampler(device, b.pointSampler, a);
    vk.vkDestroyQueryPool(device, b.queryPool, a);
    vk.vkDestroyBuffer(device, b.constants, a);
    vk.vkFreeMemory(device, b.constantsMemory, a);
    vk.vkDestroyImageView(device, b.accumulationView, a);
    vk.vkDestroyImage(device, b.accumulation, a);
    vk.vkFreeMemory(device, b.accumulationMemory, a);

    // Back to the state createBackend left: device facts stay, context objects go.
    Backend fresh;
    fresh.info = b.info;
    fresh.vk = b.vk;
    fresh.memoryProperties = b.memoryProperties;
    fresh.timestampsSupported = b.timestampsSupported;
    fresh.timestampMask = b.timestampMask;
    fresh.timestampPeriodNs = b.timestampPeriodNs;
    b = fresh;
}

} // namespace tyndall::vk::detail
