#include "point_table.h"
namespace tyndall::vk::detail {
Status createPointTable(View&) { return Status::Ok; }
void destroyPointTable(View&) {}
void recordPointTable(View&, VkCommandBuffer) {}
} // namespace tyndall::vk::detail
