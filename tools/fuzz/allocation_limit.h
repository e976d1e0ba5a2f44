// While an AllocationLimit is alive, global operator new refuses requests above its limit with
// std::bad_alloc (allocation_limit.cpp), as a machine without that much memory would; outside
// one, allocation is unlimited (libFuzzer's own start-up needs more). One thread.
#pragma once

#include <cstddef>

namespace tyndall::fuzz {

extern size_t activeAllocationLimit; // 0: unlimited

class AllocationLimit {
  public:
    explicit AllocationLimit(size_t bytes) : previous_(activeAllocationLimit) {
        activeAllocationLimit = bytes;
    }
    ~AllocationLimit() { activeAllocationLimit = previous_; }
    AllocationLimit(const AllocationLimit&) = delete;
    AllocationLimit& operator=(const AllocationLimit&) = delete;

  private:
    size_t previous_;
};

} // namespace tyndall::fuzz
