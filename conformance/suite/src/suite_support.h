// Small helpers shared by the blesser, the case loader and the runner of tyndall_suite (internal, not installed).
#pragma once

#include <string>

namespace tyndall::suite {

// Writes `text` to `*error` when `error` is not null; returns false so callers can
// `return fail(error, ...)`.
bool fail(std::string* error, const std::string& text);

// The current UTC time as YYYY-MM-DDTHH:MM:SSZ, the form of a manifest's `blessed` time and of a
// run's start time.
std::string utcNow();

} // namespace tyndall::suite
