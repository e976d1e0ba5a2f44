#include "point_table.h"

#include "debug_labels.h"
#include "pipeline/recording.h"

namespace tyndall::vk::detail {

Status createPointTable(View& v) {
    // Float: G's nodes are differenced by every lookup pair (G(β1) − G(β0)); half's 2^-11 would
    // be the whole error budget of a short ray segment. createTarget adds colour-attachment
    // usage, which RGBA32F supports on every device the backend accepts (kAccumulationFormat).
    return createTarget(v, kPointTableDirections, kPointTableDistances, kPointTableFormat,
                        VK_SAMPLE_COUNT_1_BIT, "point-light table", &v.pointTable,
                        VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
}

void destroyPointTable(View& v) { destroyTarget(v, v.pointTable); }

Status createFalloffTable(View& v) {
    return createTarget(v, kPointTableDirections, kPointTableDistances * kFalloffMoments,
                        kPointTableFormat, VK_SAMPLE_COUNT_1_BIT, "falloff table", &v.falloffTable,
                        VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
}

void destroyFalloffTable(View& v) { destroyTarget(v, v.falloffTable); }

namespace {

void recordTable(View& v, VkCommandBuffer cmd, const Target& table, VkPipeline pipeline,
                 const char* label) {
    const LabelRegion region(v.vk, cmd, kLabelScattering, "%s", label);
    // Rewritten whole: the previous contents are discarded (UNDEFINED) after the fragment
    // shaders that sampled them. The previous fill's writes are ordered too: its own barrier
    // ends in FRAGMENT_SHADER, which this one waits for.
    const VkImageMemoryBarrier2 discard = imageBarrier(
        table.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
        VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
        VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL);
    pipelineBarrier(v.vk, cmd, nullptr, 0, &discard, 1);
    v.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    Descriptors d;
    d.view(v);
    d.storageImage(kBindingPointTableStore, table.view);
    d.push(v, cmd, VK_PIPELINE_BIND_POINT_COMPUTE);
    // One workgroup of kPointTableDirections invocations per distance row (each fills the row of
    // every moment block).
    v.vk.vkCmdDispatch(cmd, kPointTableDistances, 1, 1);
    const VkImageMemoryBarrier2 readable = imageBarrier(
        table.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
        VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL,
        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    pipelineBarrier(v.vk, cmd, nullptr, 0, &readable, 1);
}

} // namespace

void recordPointTable(View& v, VkCommandBuffer cmd) {
    recordTable(v, cmd, v.pointTable, v.pipelines.pointTable, "Tyndall: point-light table");
}

void recordFalloffTable(View& v, VkCommandBuffer cmd) {
    recordTable(v, cmd, v.falloffTable, v.pipelines.falloffTable, "Tyndall: falloff table");
}

} // namespace tyndall::vk::detail
