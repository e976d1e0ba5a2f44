// The benchmark's unit of cost (docs/benchmark.md): ONE full-screen pass at the frame's size — a
// full-screen triangle that reads the scene depth texture once per pixel and writes an RGBA16F
// target of the same size. The architecture's cost model (ARCHITECTURE.md §3) asks the fixed
// per-frame cost to be one or two such passes; measured in the same run as the frames, on the
// same device, it turns their times into ratios that compare across machines far better than
// milliseconds do.
//
// A tool's own Vulkan code, beside the headless device; not part of the backend or its API.
// Single-threaded. No call throws; failures return false and set *error.
#pragma once

#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

#include "tyndall/vulkan/headless.h"

namespace tyndall::bench {

class ReferencePass {
  public:
    ReferencePass() = default;
    ReferencePass(const ReferencePass&) = delete;
    ReferencePass& operator=(const ReferencePass&) = delete;
    ~ReferencePass() { destroy(); }

    // The pipeline, its RGBA16F target of `width × height` and two timestamps. `device` must
    // outlive the pass.
    bool create(vk::headless::Device& device, uint32_t width, uint32_t height, std::string* error);
    void destroy();

    // The depth the pass reads: a D32 image of the pass's size made by
    // vk::headless::createDepthImage, in DEPTH_STENCIL_READ_ONLY_OPTIMAL. Must not be called
    // while a recorded pass is executing (the descriptor is rewritten in place).
    bool setDepth(const vk::headless::DeviceImage& depth, std::string* error);

    // Records the pass, bracketed by its two timestamps, into `cmd` (outside any rendering). The
    // target's previous contents are discarded; the depth is only read.
    void record(VkCommandBuffer cmd);

    // Whether the queue writes timestamps; without them gpuMs() always fails.
    bool timestampsSupported() const { return timestampMask_ != 0; }
    // The GPU time of the last recorded pass, milliseconds, once its submission has completed.
    bool gpuMs(double* ms, std::string* error);

  private:
    vk::headless::Device* device_ = nullptr;
    uint32_t width_ = 0, height_ = 0;
    VkImage target_ = VK_NULL_HANDLE;
    VkDeviceMemory targetMemory_ = VK_NULL_HANDLE;
    VkImageView targetView_ = VK_NULL_HANDLE;
    VkSampler sampler_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkDescriptorPool descriptorPool_ = VK_NULL_HANDLE;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkQueryPool timestamps_ = VK_NULL_HANDLE;
    uint64_t timestampMask_ = 0; // the queue's valid timestamp bits; 0: no timestamps
    double timestampPeriodNs_ = 0.0;
    bool hasDepth_ = false;
};

} // namespace tyndall::bench
