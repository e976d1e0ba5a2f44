#include "utf8.h"

#include <cstdint>

namespace tyndall::report {

size_t utf8SequenceLength(const std::string& text, size_t i) {
    const auto byte = [&](size_t k) { return k < text.size() ? uint8_t(text[k]) : uint8_t(0); };
    const auto in = [&](size_t k, uint8_t low, uint8_t high) {
        return byte(k) >= low && byte(k) <= high;
    };
    const uint8_t b0 = byte(i);
    if (b0 < 0x80) return i < text.size() ? 1 : 0;
    if (b0 >= 0xC2 && b0 <= 0xDF) return in(i + 1, 0x80, 0xBF) ? 2 : 0;
    if (b0 >= 0xE0 && b0 <= 0xEF) {
        // E0 needs A0.. (else overlong), ED at most 9F (else a surrogate).
        const bool second = in(i + 1, b0 == 0xE0 ? 0xA0 : 0x80, b0 == 0xED ? 0x9F : 0xBF);
        return second && in(i + 2, 0x80, 0xBF) ? 3 : 0;
    }
    if (b0 >= 0xF0 && b0 <= 0xF4) {
        // F0 needs 90.. (else overlong), F4 at most 8F (else above U+10FFFF).
        const bool second = in(i + 1, b0 == 0xF0 ? 0x90 : 0x80, b0 == 0xF4 ? 0x8F : 0xBF);
        return second && in(i + 2, 0x80, 0xBF) && in(i + 3, 0x80, 0xBF) ? 4 : 0;
    }
    return 0;
}

} // namespace tyndall::report
