// Where the core's messages go: the context's callback, or nowhere. Messages are formatted
// printf-style into a buffer on the stack, and only when reported: the core never allocates host
// memory for a message, and a call that reports nothing formats nothing.
#pragma once

#include <cstddef>

#include "tyndall/status.h"

#if defined(__GNUC__) || defined(__clang__)
#define TYNDALL_CORE_PRINTF(formatIndex, firstArgument)                                            \
    __attribute__((format(printf, formatIndex, firstArgument)))
#else
#define TYNDALL_CORE_PRINTF(formatIndex, firstArgument)
#endif

namespace tyndall::detail {

constexpr size_t kMessageChars = 1024; // a longer message is cut

struct Diagnostics {
    MessageCallback callback = nullptr;
    void* userData = nullptr;

    void report(Severity severity, const char* format, ...) const TYNDALL_CORE_PRINTF(3, 4);
};

} // namespace tyndall::detail
