#include "preset_frames.h"

#include <chrono>

#include "tyndall/vulkan/backend_vulkan.h"

namespace tyndall::bench {
namespace {

bool fail(std::string* error, const std::string& text, VkResult r = VK_SUCCESS) {
    if (error)
        *error =
            r == VK_SUCCESS ? text : text + " failed (VkResult " + std::to_string(int(r)) + ")";
    return false;
}

// The statistics the query asks for. Results come back in the order of the bits.
constexpr VkQueryPipelineStatisticFlags kStatistics =
    VK_QUERY_PIPELINE_STATISTIC_VERTEX_SHADER_INVOCATIONS_BIT |
    VK_QUERY_PIPELINE_STATISTIC_CLIPPING_INVOCATIONS_BIT |
    VK_QUERY_PIPELINE_STATISTIC_CLIPPING_PRIMITIVES_BIT |
    VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT;

} // namespace


void PresetFrames::onMessage(Severity severity, const char* text, void* user) {
    if (severity == Severity::Warning || severity == Severity::Error)
        static_cast<PresetFrames*>(user)->messages_.emplace_back(text);
}

bool PresetFrames::create(vk::headless::Device& device, Quality quality, uint32_t width,
                          uint32_t height, std::string* error, DownsampleMode fillFallback,
                          float fillBudget) {
    destroy();
    device_ = &device;
    quality_ = quality;
    const std::string preset = std::string(toString(quality)) + ": ";
    vk::InitInfo info = device.initInfo();
    info.messageCallback = &PresetFrames::onMessage;
    info.messageUserData = this;
    // One frame in flight: every frame is waited for before the next is recorded.
    info.framesInFlight = 1;
    Status status = vk::createBackend(info, &backend_);
    if (status != Status::Ok)
        return fail(error, preset + "createBackend: " + toString(status) +
                               (messages_.empty() ? "" : ": " + messages_.back()));
    ContextDesc desc = presetContext(quality, width, height);
    if (fillBudget > 0.0f) desc.fillFallback = fillFallback;
    desc.backend = backend_;
    desc.messageCallback = &PresetFrames::onMessage;
    desc.messageUserData = this;
    status = createContext(desc, &context_);
    if (status != Status::Ok) {
        const std::string text = preset + "createContext: " + toString(status) +
                                 (messages_.empty() ? "" : ": " + messages_.back());
        destroy();
        return fail(error, text);
    }
    volume_ = presetVolume(quality);
    if (fillBudget > 0.0f) volume_.fillBudget = fillBudget;
    postprocess_ = presetPostprocess(quality);

    const VkPhysicalDeviceFeatures2* enabled = info.enabledFeatures;
    if (enabled && enabled->features.pipelineStatisticsQuery) {
        VkQueryPoolCreateInfo queryInfo{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        queryInfo.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
        queryInfo.queryCount = 1;
        queryInfo.pipelineStatistics = kStatistics;
        const VkResult r = vkCreateQueryPool(device.device, &queryInfo, nullptr, &statistics_);
        if (r != VK_SUCCESS) {
            destroy();
            return fail(error, preset + "vkCreateQueryPool (pipeline statistics)", r);
        }
    }
    return true;
}

void PresetFrames::destroy() {
    if (device_ && device_->device) {
        vkDeviceWaitIdle(device_->device);
        vkDestroyQueryPool(device_->device, statistics_, nullptr);
    }
    statistics_ = VK_NULL_HANDLE;
    destroyContext(context_);
    context_ = nullptr;
    vk::destroyBackend(&backend_);
}

void PresetFrames::record(VkCommandBuffer cmd, const BenchFrame& frame,
                          const vk::headless::DeviceImage& target) {
    status_ = Status::Ok;
    failedCall_.clear();
    if (!context_) {
        status_ = Status::InvalidState;
        failedCall_ = "record (not created)";
        return;
    }
    messages_.clear();
    auto check = [&](Status s, const char* call) {
        if (status_ == Status::Ok && s != Status::Ok) status_ = s, failedCall_ = call;
    };
    // Reset outside any rendering, before the frame: the query must be reset before its begin.
    if (statistics_) vkCmdResetQueryPool(cmd, statistics_, 0, 1);
    check(beginAccumulation(context_, cmd, &frame.depth->texture, frame.viewer, frame.medium),
          "beginAccumulation");
    if (statistics_) vkCmdBeginQuery(cmd, statistics_, 0, 0);
    for (const BenchLight& light : frame.lights)
        if (status_ == Status::Ok)
            check(renderVolume(context_, cmd, light.shadowMap ? &light.shadowMap->texture : nullptr,
                               light.shadowDesc, light.light, volume_),
                  "renderVolume");
    // A failed call leaves the frame open; closing it keeps the context usable.
    check(endAccumulation(context_, cmd), "endAccumulation");
    if (statistics_) vkCmdEndQuery(cmd, statistics_, 0);
    check(applyLighting(context_, cmd, &target.texture, &frame.depth->texture, postprocess_),
          "applyLighting");
}

bool PresetFrames::finishFrame(FrameTimings* timings, PipelineCounts* counts, std::string* error) {
    const std::string preset = std::string(toString(quality_)) + ": ";
    if (status_ != Status::Ok)
        return fail(error, preset + failedCall_ + ": " + toString(status_) +
                               (messages_.empty() ? "" : ": " + messages_.front()));
    *timings = FrameTimings{};
    const Status status = getFrameTimings(context_, timings);
    if (status != Status::Ok && status != Status::Unsupported)
        return fail(error, preset + "getFrameTimings: " + toString(status));
    *counts = PipelineCounts{};
    if (!statistics_) return true;
    uint64_t values[4] = {};
    const VkResult r = vkGetQueryPoolResults(device_->device, statistics_, 0, 1, sizeof values,
                                             values, sizeof values,
                                             VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
    if (r != VK_SUCCESS) return fail(error, preset + "vkGetQueryPoolResults (statistics)", r);
    counts->valid = true;
    counts->vertexInvocations = values[0];
    counts->clippingInvocations = values[1];
    counts->clippingPrimitives = values[2];
    counts->fragmentInvocations = values[3];
    return true;
}

} // namespace tyndall::bench
