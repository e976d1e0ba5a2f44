#include "json.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "utf8.h"

namespace tyndall::report::json {

Value Value::fromBool(bool b) {
    Value v;
    v.type = Type::Bool;
    v.boolean = b;
    return v;
}

Value Value::fromNumber(double d) {
    Value v;
    v.type = Type::Number;
    v.number = d;
    return v;
}

Value Value::fromUnsigned(uint64_t u) {
    Value v;
    v.type = Type::Number;
    v.number = double(u);
    v.numberToken = std::to_string(u);
    return v;
}

Value Value::fromString(std::string s) {
    Value v;
    v.type = Type::String;
    v.string = std::move(s);
    return v;
}

Value Value::makeArray() {
    Value v;
    v.type = Type::Array;
    return v;
}

Value Value::makeObject() {
    Value v;
    v.type = Type::Object;
    return v;
}

Value& Value::add(std::string key, Value value) {
    object.emplace_back(std::move(key), std::move(value));
    return object.back().second;
}

const Value* Value::find(const std::string& key) const {
    for (const auto& member : object)
        if (member.first == key) return &member.second;
    return nullptr;
}

namespace {

void appendUtf8(std::string& out, uint32_t code) {
    if (code < 0x80) {
        out += char(code);
    } else if (code < 0x800) {
        out += char(0xC0 | (code >> 6));
        out += char(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
        out += char(0xE0 | (code >> 12));
        out += char(0x80 | ((code >> 6) & 0x3F));
        out += char(0x80 | (code & 0x3F));
    } else {
        out += char(0xF0 | (code >> 18));
        out += char(0x80 | ((code >> 12) & 0x3F));
        out += char(0x80 | ((code >> 6) & 0x3F));
        out += char(0x80 | (code & 0x3F));
    }
}

class Parser {
  public:
    explicit Parser(const std::string& text) : text_(text) {}

    bool parseDocument(Value* value) {
        if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
        skipWhitespace();
        if (!parseValue(*value, 0)) return false;
        skipWhitespace();
        if (pos_ < text_.size()) return fail("unexpected " + describeHere() + " after the value");
        return true;
    }

    const std::string& error() const { return error_; }

  private:
    const std::string& text_;
    size_t pos_ = 0;
    int line_ = 1, column_ = 1;
    std::string error_;

    bool fail(const std::string& what) {
        error_ =
            "line " + std::to_string(line_) + ", column " + std::to_string(column_) + ": " + what;
        return false;
    }

    bool atEnd() const { return pos_ >= text_.size(); }
    char peek() const { return atEnd() ? '\0' : text_[pos_]; }

    // Moves past one byte, keeping line and column (in characters: UTF-8 continuation bytes
    // do not count).
    void advance() {
        const char c = text_[pos_++];
        if (c == '\n') {
            ++line_;
            column_ = 1;
        } else if ((uint8_t(c) & 0xC0) != 0x80) {
            ++column_;
        }
    }

    std::string describeHere() const {
        if (atEnd()) return "end of input";
        const uint8_t c = uint8_t(text_[pos_]);
        char text[32];
        if (c >= 0x20 && c < 0x7F)
            std::snprintf(text, sizeof text, "character '%c'", char(c));
        else
            std::snprintf(text, sizeof text, "byte 0x%02X", unsigned(c));
        return text;
    }

    void skipWhitespace() {
        while (!atEnd()) {
            const char c = peek();
            if (c != ' ' && c != '\t' && c != '\n' && c != '\r') break;
            advance();
        }
    }

    bool parseValue(Value& value, int depth) {
        value = Value();
        value.line = line_;
        value.column = column_;
        switch (peek()) {
        case '{':
            return parseObject(value, depth + 1);
        case '[':
            return parseArray(value, depth + 1);
        case '"':
            value.type = Value::Type::String;
            return parseString(value.string);
        default:
            break;
        }
        return parseScalar(value);
    }

    bool parseWord(const char* word) {
        for (const char* w = word; *w; ++w) {
            if (peek() != *w) return fail("invalid literal, expected '" + std::string(word) + "'");
            advance();
        }
        return true;
    }

    bool parseScalar(Value& value) {
        const char c = peek();
        if (c == 't' || c == 'f' || c == 'n') {
            const char* word = c == 't' ? "true" : c == 'f' ? "false" : "null";
            if (!parseWord(word)) return false;
            value.type = c == 'n' ? Value::Type::Null : Value::Type::Bool;
            value.boolean = c == 't';
            return true;
        }
        if (c == '-' || (c >= '0' && c <= '9')) return parseNumber(value);
        if (atEnd()) return fail("unexpected end of input, expected a value");
        return fail("unexpected " + describeHere() + ", expected a value");
    }

    bool parseNumber(Value& value) {
        const size_t start = pos_;
        const auto digit = [this] { return peek() >= '0' && peek() <= '9'; };
        if (peek() == '-') advance();
        if (peek() == '0') {
            advance();
            if (digit()) return fail("leading zeros are not allowed in a number");
        } else if (digit()) {
            while (digit())
                advance();
        } else {
            return fail("expected a digit after '-'");
        }
        if (peek() == '.') {
            advance();
            if (!digit()) return fail("expected a digit after the decimal point");
            while (digit())
                advance();
        }
        if (peek() == 'e' || peek() == 'E') {
            advance();
            if (peek() == '+' || peek() == '-') advance();
            if (!digit()) return fail("expected a digit in the exponent");
            while (digit())
                advance();
        }
        value.type = Value::Type::Number;
        value.numberToken = text_.substr(start, pos_ - start);
        const char* first = value.numberToken.data();
        const char* last = first + value.numberToken.size();
        const auto [end, status] = std::from_chars(first, last, value.number);
        if (status != std::errc() || end != last)
            return fail("number " + value.numberToken + " is out of the range of a double");
        return true;
    }

    bool parseHex4(uint32_t& code) {
        code = 0;
        for (int i = 0; i < 4; ++i) {
            const char c = peek();
            uint32_t nibble = 0;
            if (c >= '0' && c <= '9')
                nibble = uint32_t(c - '0');
            else if (c >= 'a' && c <= 'f')
                nibble = uint32_t(c - 'a' + 10);
            else if (c >= 'A' && c <= 'F')
                nibble = uint32_t(c - 'A' + 10);
            else
                return fail("expected 4 hexadecimal digits after \\u");
            code = code * 16 + nibble;
            advance();
        }
        return true;
    }

    bool parseEscape(std::string& out) {
        advance(); // the backslash
        const char c = peek();
        switch (c) {
        case '"':
            out += '"';
            break;
        case '\\':
            out += '\\';
            break;
        case '/':
            out += '/';
            break;
        case 'b':
            out += '\b';
            break;
        case 'f':
            out += '\f';
            break;
        case 'n':
            out += '\n';
            break;
        case 'r':
            out += '\r';
            break;
        case 't':
            out += '\t';
            break;
        case 'u': {
            advance();
            uint32_t code = 0;
            if (!parseHex4(code)) return false;
            if (code >= 0xDC00 && code <= 0xDFFF)
                return fail("\\u escape is a low surrogate without a high surrogate before it");
            if (code >= 0xD800 && code <= 0xDBFF) {
                if (peek() != '\\' || pos_ + 1 >= text_.size() || text_[pos_ + 1] != 'u')
                    return fail("high surrogate \\u escape not followed by a low surrogate");
                advance();
                advance();
                uint32_t low = 0;
                if (!parseHex4(low)) return false;
                if (low < 0xDC00 || low > 0xDFFF)
                    return fail("high surrogate \\u escape not followed by a low surrogate");
                code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
            }
            appendUtf8(out, code);
            return true;
        }
        default:
            return fail("invalid escape sequence in a string");
        }
        advance();
        return true;
    }

    bool parseString(std::string& out) {
        advance(); // the opening quote
        for (;;) {
            if (atEnd()) return fail("unterminated string");
            const uint8_t c = uint8_t(peek());
            if (c == '"') {
                advance();
                return true;
            }
            if (c == '\\') {
                if (!parseEscape(out)) return false;
                continue;
            }
            if (c < 0x20) return fail("unescaped control character in a string");
            const size_t length = utf8SequenceLength(text_, pos_);
            if (length == 0) return fail("invalid UTF-8 in a string");
            for (size_t i = 0; i < length; ++i) {
                out += peek();
                advance();
            }
        }
    }

    bool parseArray(Value& value, int depth) {
        if (depth > kMaxDepth) return fail("nesting deeper than " + std::to_string(kMaxDepth));
        value.type = Value::Type::Array;
        advance(); // '['
        skipWhitespace();
        if (peek() == ']') {
            advance();
            return true;
        }
        for (;;) {
            value.array.emplace_back();
            if (!parseValue(value.array.back(), depth)) return false;
            skipWhitespace();
            if (peek() == ',') {
                advance();
                skipWhitespace();
                if (peek() == ']') return fail("trailing comma in an array");
                continue;
            }
            if (peek() == ']') {
                advance();
                return true;
            }
            return fail("unexpected " + describeHere() + ", expected ',' or ']' in an array");
        }
    }

    bool parseObject(Value& value, int depth) {
        if (depth > kMaxDepth) return fail("nesting deeper than " + std::to_string(kMaxDepth));
        value.type = Value::Type::Object;
        advance(); // '{'
        skipWhitespace();
        if (peek() == '}') {
            advance();
            return true;
        }
        for (;;) {
            if (peek() != '"') {
                if (peek() == '}') return fail("trailing comma in an object");
                return fail("unexpected " + describeHere() + ", expected a string key");
            }
            const int keyLine = line_, keyColumn = column_;
            std::string key;
            if (!parseString(key)) return false;
            if (value.find(key)) {
                line_ = keyLine;
                column_ = keyColumn;
                return fail("duplicate key \"" + key + "\"");
            }
            skipWhitespace();
            if (peek() != ':')
                return fail("unexpected " + describeHere() + ", expected ':' after a key");
            advance();
            skipWhitespace();
            Value member;
            if (!parseValue(member, depth)) return false;
            value.object.emplace_back(std::move(key), std::move(member));
            skipWhitespace();
            if (peek() == ',') {
                advance();
                skipWhitespace();
                continue;
            }
            if (peek() == '}') {
                advance();
                return true;
            }
            return fail("unexpected " + describeHere() + ", expected ',' or '}' in an object");
        }
    }
};

void writeString(std::string& out, const std::string& s) {
    out += '"';
    for (size_t i = 0; i < s.size();) {
        const uint8_t c = uint8_t(s[i]);
        if (c < 0x80) {
            switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\b':
                out += "\\b";
                break;
            case '\f':
                out += "\\f";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\r':
                out += "\\r";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (c < 0x20 || c == 0x7F) {
                    char escape[8];
                    std::snprintf(escape, sizeof escape, "\\u%04X", unsigned(c));
                    out += escape;
                } else {
                    out += char(c);
                }
            }
            ++i;
            continue;
        }
        const size_t length = utf8SequenceLength(s, i);
        if (length == 0) {
            out += kReplacementCharacter; // for each byte that starts no valid sequence
            ++i;
        } else {
            out.append(s, i, length);
            i += length;
        }
    }
    out += '"';
}

void writeNumber(std::string& out, const Value& value) {
    if (!value.numberToken.empty()) {
        out += value.numberToken;
        return;
    }
    if (!std::isfinite(value.number)) {
        out += "null";
        return;
    }
    // Shortest round-trip form (at most 17 significant digits), independent of the locale.
    char text[32];
    const auto [end, status] = std::to_chars(text, text + sizeof text, value.number);
    out.append(text, status == std::errc() ? end : text);
}

void writeValue(std::string& out, const Value& value, int indent) {
    const auto newline = [&out](int level) {
        out += '\n';
        out.append(size_t(level) * 2, ' ');
    };
    switch (value.type) {
    case Value::Type::Null:
        out += "null";
        break;
    case Value::Type::Bool:
        out += value.boolean ? "true" : "false";
        break;
    case Value::Type::Number:
        writeNumber(out, value);
        break;
    case Value::Type::String:
        writeString(out, value.string);
        break;
    case Value::Type::Array:
        if (value.array.empty()) {
            out += "[]";
            break;
        }
        out += '[';
        for (size_t i = 0; i < value.array.size(); ++i) {
            if (i) out += ',';
            newline(indent + 1);
            writeValue(out, value.array[i], indent + 1);
        }
        newline(indent);
        out += ']';
        break;
    case Value::Type::Object:
        if (value.object.empty()) {
            out += "{}";
            break;
        }
        out += '{';
        for (size_t i = 0; i < value.object.size(); ++i) {
            if (i) out += ',';
            newline(indent + 1);
            writeString(out, value.object[i].first);
            out += ": ";
            writeValue(out, value.object[i].second, indent + 1);
        }
        newline(indent);
        out += '}';
        break;
    }
}

} // namespace

bool parse(const std::string& text, Value* value, std::string* error) {
    Parser parser(text);
    Value result;
    if (!parser.parseDocument(&result)) {
        if (error) *error = parser.error();
        return false;
    }
    if (value) *value = std::move(result);
    return true;
}

std::string write(const Value& value) {
    std::string out;
    writeValue(out, value, 0);
    out += '\n';
    return out;
}

} // namespace tyndall::report::json
