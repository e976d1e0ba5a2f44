#include "shadows.h"

namespace engine {

tyndall::vk::Texture ShadowMap::texture() const {
    tyndall::vk::Texture t;
    t.image = image.image;
    t.view = image.view;
    t.format = image.format;
    t.layout = VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
    t.width = image.width;
    t.height = image.height;
    t.layers = image.layers;
    return t;
}

bool createShadowMap(Gpu& gpu, const tyndall::scene::SceneLight& light, ShadowMap* map,
                     std::string* error) {
    const tyndall::scene::ShadowSetup& s = light.shadow;
    uint32_t layers = 1;
    if (s.layout == tyndall::ShadowMapLayout::CascadedArray) layers = s.cascades;
    if (s.layout == tyndall::ShadowMapLayout::Cube) layers = 6;
    return createImage(gpu, s.resolution, s.resolution, layers, VK_FORMAT_D32_SFLOAT,
                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                           VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                       &map->image, error);
}

void destroyShadowMap(Gpu& gpu, ShadowMap* map) { destroyImage(gpu, &map->image); }

void recordShadowMap(Gpu& gpu, VkCommandBuffer cmd, const ShadowMap& map, VkPipeline pipeline,
                     VkPipelineLayout layout, const SceneMeshes& meshes, VkSampler sampler) {
    constexpr VkPipelineStageFlags2 kReaders =
        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT;
    constexpr VkPipelineStageFlags2 kTests = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                                             VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    imageBarrier(cmd, map.image, kReaders, 0, kTests,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                 VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    VkDescriptorImageInfo leaves{sampler, meshes.leaves.view,
                                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstBinding = 0;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    write.pImageInfo = &leaves;
    gpu.cmdPushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &write);
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &meshes.vertices.buffer, &offset);
    vkCmdBindIndexBuffer(cmd, meshes.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    for (uint32_t e = 0; e < map.desc.elementCount; ++e) {
        const tyndall::ShadowMapElement& el = map.desc.elements[e];
        VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        depth.imageView = map.image.layerViews[el.arrayLayer];
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        depth.clearValue.depthStencil = {1.0f, 0};
        VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
        info.renderArea = {{int32_t(el.offsetX), int32_t(el.offsetY)}, {el.width, el.height}};
        info.layerCount = 1;
        info.pDepthAttachment = &depth;
        vkCmdBeginRendering(cmd, &info);
        VkViewport viewport{float(el.offsetX), float(el.offsetY), float(el.width),
                            float(el.height), 0.0f, 1.0f};
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &info.renderArea);
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT, 0, 64, el.viewProjection.m);
        vkCmdDrawIndexed(cmd, meshes.shared.count, 1, meshes.shared.first, 0, 0);
        if (meshes.shadowOnly.count)
            vkCmdDrawIndexed(cmd, meshes.shadowOnly.count, 1, meshes.shadowOnly.first, 0, 0);
        vkCmdEndRendering(cmd);
    }
    imageBarrier(cmd, map.image, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                 VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                 VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
}

} // namespace engine
