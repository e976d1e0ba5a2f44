// Text inside HTML and SVG (XML) documents: escaping, and base64 for data: URIs.
#pragma once

#include <string>

namespace tyndall::report {

// Escapes & < > " ' so the text is safe both as element content and inside a quoted attribute,
// in HTML and in XML. Control characters other than tab, LF and CR (not allowed in XML 1.0) and
// invalid UTF-8 bytes become U+FFFD.
std::string escapeMarkup(const std::string& text);

// Standard base64 (RFC 4648, with '=' padding, no line breaks).
std::string base64(const std::string& bytes);

} // namespace tyndall::report
