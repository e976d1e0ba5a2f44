#include "suite_support.h"

#include <ctime>

namespace tyndall::suite {

bool fail(std::string* error, const std::string& text) {
    if (error) *error = text;
    return false;
}

std::string utcNow() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return text;
}

} // namespace tyndall::suite
