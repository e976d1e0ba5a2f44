// Placeholder until the point-light table's compute pass lands.
#pragma once

#include "backend_state.h"

namespace tyndall::vk::detail {
Status createPointTable(View& v);
void destroyPointTable(View& v);
void recordPointTable(View& v, VkCommandBuffer cmd);
} // namespace tyndall::vk::detail
