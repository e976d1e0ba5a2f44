// Quality presets: functions returning filled descriptors. Start from one and change fields.
#pragma once

#include "tyndall/context.h"

namespace tyndall {

enum class Quality : uint32_t { Low, Medium, High, Ultra };

const char* toString(Quality quality);

// Accumulation resolution, MSAA and temporal filtering for the quality (backend, callbacks and
// allocator are left empty for the engine to fill).
ContextDesc presetContext(Quality quality, uint32_t framebufferWidth, uint32_t framebufferHeight);
VolumeDesc presetVolume(Quality quality);
PostprocessDesc presetPostprocess(Quality quality);

} // namespace tyndall
