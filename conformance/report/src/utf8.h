// UTF-8 validation shared by the JSON reader/writer and the markup escaping.
#pragma once

#include <cstddef>
#include <string>

namespace tyndall::report {

// The length of the well-formed UTF-8 sequence starting at text[i] (1 to 4), or 0 if there is
// none: no overlong forms, no UTF-16 surrogates, nothing above U+10FFFF (RFC 3629).
size_t utf8SequenceLength(const std::string& text, size_t i);

// U+FFFD REPLACEMENT CHARACTER, the stand-in for bytes that are not valid UTF-8.
constexpr const char* kReplacementCharacter = "\xEF\xBF\xBD";

} // namespace tyndall::report
