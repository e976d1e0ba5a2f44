// The fuzz targets' oracle: a property that must hold for every input. A violation prints what
// failed and aborts, so libFuzzer records the input as a crash (like a sanitizer report).
#pragma once

#include <cstdio>
#include <cstdlib>

namespace tyndall::fuzz {

inline void check(bool condition, const char* what) {
    if (condition) return;
    std::fprintf(stderr, "fuzz property violated: %s\n", what);
    std::abort();
}

} // namespace tyndall::fuzz
