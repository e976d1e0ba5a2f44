#pragma once

#include <cstdint>

// Bump MAJOR on any change to a descriptor's layout or to the backend interface; MINOR for
// additions that keep both. Context creation rejects a library or backend of another MAJOR.
#define TYNDALL_VERSION_MAJOR 0
#define TYNDALL_VERSION_MINOR 1
#define TYNDALL_VERSION_PATCH 0
#define TYNDALL_MAKE_VERSION(major, minor, patch)                                                  \
    ((uint32_t(major) << 22) | (uint32_t(minor) << 12) | uint32_t(patch))
#define TYNDALL_VERSION                                                                            \
    TYNDALL_MAKE_VERSION(TYNDALL_VERSION_MAJOR, TYNDALL_VERSION_MINOR, TYNDALL_VERSION_PATCH)

namespace tyndall {
// The version the library was built as; compare with TYNDALL_VERSION from the headers you use.
uint32_t libraryVersion();
} // namespace tyndall
