// readTimings: the newest frame of the timestamp ring whose four slots are all available, read
// without waiting.
#include <algorithm>

#include "backend_state.h"

namespace tyndall::vk::detail {

Status readTimings(void*, void* resources, FrameTimings* outTimings) {
    if (!outTimings || !resources) return Status::InvalidArgument;
    View& v = *static_cast<View*>(resources);
    *outTimings = FrameTimings{};
    if (!v.device->timestampsSupported || !v.queryPool) return Status::Unsupported;

    // Ring entries, newest first; only frames that recorded all four slots qualify.
    uint32_t order[kMaxFramesInFlight];
    const uint32_t n = v.info.framesInFlight;
    for (uint32_t i = 0; i < n; ++i)
        order[i] = i;
    std::sort(order, order + n,
              [&](uint32_t x, uint32_t y) { return v.frames[x].serial > v.frames[y].serial; });
    constexpr uint32_t kAllSlots = (1u << kTimestampSlots) - 1;
    for (uint32_t i = 0; i < n; ++i) {
        const TimestampFrame& frame = v.frames[order[i]];
        if (frame.serial == 0 || frame.writtenSlots != kAllSlots) continue;
        uint64_t results[kTimestampSlots][2]; // value, availability
        const VkResult r = v.vk.vkGetQueryPoolResults(
            v.info.device, v.queryPool, order[i] * kTimestampSlots, kTimestampSlots, sizeof results,
            results, sizeof results[0],
            VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT);
        if (r != VK_SUCCESS && r != VK_NOT_READY) return v.fail("vkGetQueryPoolResults", r);
        bool available = true;
        for (const auto& slot : results)
            available = available && slot[1] != 0;
        if (!available) continue;
        // Differences modulo the counter's valid bits, so a wrap between slots is harmless.
        const auto ms = [&](uint32_t from, uint32_t to) {
            const uint64_t ticks = (results[to][0] - results[from][0]) & v.device->timestampMask;
            return double(ticks) * v.device->timestampPeriodNs * 1e-6;
        };
        outTimings->valid = true;
        outTimings->beginMs = ms(0, 1);
        outTimings->renderVolumeMs = ms(1, 2);
        outTimings->filterCompositeMs = ms(2, 3);
        outTimings->totalMs = ms(0, 3);
        return Status::Ok;
    }
    return Status::Ok;
}

} // namespace tyndall::vk::detail
