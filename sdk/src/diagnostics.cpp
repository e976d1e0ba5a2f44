#include "diagnostics.h"

#include <cstdarg>
#include <cstdio>

namespace tyndall::detail {

void Diagnostics::report(Severity severity, const char* format, ...) const {
    if (!callback) return;
    char text[kMessageChars];
    va_list arguments;
    va_start(arguments, format);
    std::vsnprintf(text, sizeof text, format, arguments);
    va_end(arguments);
    callback(severity, text, userData);
}

} // namespace tyndall::detail
