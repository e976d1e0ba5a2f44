// Where the core's messages go: the context's callback, or nowhere.
#pragma once

#include <string>

#include "tyndall/status.h"

namespace tyndall::detail {

struct Diagnostics {
    MessageCallback callback = nullptr;
    void* userData = nullptr;

    void report(Severity severity, const std::string& text) const {
        if (callback) callback(severity, text.c_str(), userData);
    }
};

} // namespace tyndall::detail
