// A small, strict JSON (RFC 8259) document model, reader and writer: just what the results file
// needs, with no third-party dependency.
//
// Reader: UTF-8 text, one value, nothing but whitespace around it (a leading byte order mark is
// skipped); no comments, trailing commas, NaN/Infinity literals, leading zeros, unescaped control
// characters, invalid UTF-8, lone surrogates or duplicate object keys; nesting depth at most
// kMaxDepth. Numbers must fit a double. Errors say "line L, column C: what" (1-based, columns in
// characters).
// Writer: two-space indentation, object members in insertion order; strings escaped (", \,
// control characters), invalid UTF-8 replaced by U+FFFD so the output is always valid JSON;
// numbers in the shortest form that reads back as the same double; NaN and ±Inf as null.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tyndall::report::json {

constexpr int kMaxDepth = 64;

struct Value {
    enum class Type { Null, Bool, Number, String, Array, Object };

    Type type = Type::Null;
    bool boolean = false;
    double number = 0.0;
    std::string numberToken; // the number as read (exact integers beyond 2^53); empty if built
    std::string string;
    std::vector<Value> array;
    std::vector<std::pair<std::string, Value>> object; // in order; keys unique
    int line = 0, column = 0; // where the reader found it (1-based); 0 for built values

    static Value null() { return Value(); }
    static Value fromBool(bool b);
    static Value fromNumber(double d); // NaN and ±Inf are written as null
    static Value fromUnsigned(uint64_t u);
    static Value fromString(std::string s);
    static Value makeArray();
    static Value makeObject();

    // Appends a member to an object; the caller keeps keys unique.
    Value& add(std::string key, Value value);
    // The member of an object with this key, or nullptr.
    const Value* find(const std::string& key) const;
};

bool parse(const std::string& text, Value* value, std::string* error);
std::string write(const Value& value);

} // namespace tyndall::report::json
