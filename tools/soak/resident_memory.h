// The process's resident set size, from /proc/self/statm (Linux): the memory a leak of any kind,
// host or driver, eventually shows in.
#pragma once

#include <cstdint>

namespace tyndall::soak {

// Bytes resident now; 0 when /proc/self/statm cannot be read.
uint64_t residentBytes();

} // namespace tyndall::soak
