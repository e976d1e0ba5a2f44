#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "json.h"

namespace json = tyndall::report::json;

namespace {

// The error of parsing `text`, or "" if it parses.
std::string parseError(const std::string& text) {
    json::Value value;
    std::string error;
    return json::parse(text, &value, &error) ? std::string() : error;
}

} // namespace

TEST_CASE("json: malformed documents are rejected with the line and column") {
    CHECK(parseError("{\n  \"a\": 1,\n  \"b\": tru\n}") ==
          "line 3, column 11: invalid literal, expected 'true'");
    CHECK(parseError("{\"a\": 1,}") == "line 1, column 9: trailing comma in an object");
    CHECK(parseError("[1, 2,]") == "line 1, column 7: trailing comma in an array");
    CHECK(parseError("{\"a\" 1}") ==
          "line 1, column 6: unexpected character '1', expected ':' after a key");
    CHECK(parseError("[1 2]") ==
          "line 1, column 4: unexpected character '2', expected ',' or ']' in an array");
    CHECK(parseError("{\"a\": 1} x") ==
          "line 1, column 10: unexpected character 'x' after the value");
    CHECK(parseError("") == "line 1, column 1: unexpected end of input, expected a value");
    CHECK(parseError("[\n\"abc") == "line 2, column 5: unterminated string");
    // Columns count characters, not bytes: "é" is two bytes.
    CHECK(parseError("[\"é\", ?]") ==
          "line 1, column 7: unexpected character '?', expected a value");
}

TEST_CASE("json: extensions and invalid text are rejected") {
    CHECK(parseError("[01]") == "line 1, column 3: leading zeros are not allowed in a number");
    CHECK(parseError("[1.]").find("expected a digit after the decimal point") != std::string::npos);
    CHECK(parseError("[NaN]").find("expected a value") != std::string::npos);
    CHECK(parseError("[Infinity]").find("expected a value") != std::string::npos);
    CHECK(parseError("[1e999]").find("out of the range of a double") != std::string::npos);
    CHECK(parseError("// c\n[]").find("expected a value") != std::string::npos);
    CHECK(parseError("[\"a\tb\"]").find("unescaped control character") != std::string::npos);
    CHECK(parseError("[\"\\x\"]").find("invalid escape sequence") != std::string::npos);
    CHECK(parseError("[\"\\ud800\"]").find("not followed by a low surrogate") != std::string::npos);
    CHECK(parseError("[\"\\udc00\"]").find("low surrogate") != std::string::npos);
    CHECK(parseError("[\"\xC3\x28\"]").find("invalid UTF-8") != std::string::npos);
    CHECK(parseError("[\"\xED\xA0\x80\"]").find("invalid UTF-8") != std::string::npos);
    CHECK(parseError("{\"a\": 1, \"a\": 2}") == "line 1, column 10: duplicate key \"a\"");
    std::string deep(json::kMaxDepth + 1, '[');
    deep += std::string(json::kMaxDepth + 1, ']');
    CHECK(parseError(deep).find("nesting deeper than") != std::string::npos);
    CHECK(parseError(std::string(json::kMaxDepth, '[') + std::string(json::kMaxDepth, ']')) == "");
}

TEST_CASE("json: escapes, surrogate pairs and numbers are read exactly") {
    json::Value v;
    REQUIRE(json::parse("\xEF\xBB\xBF [\"\\\"\\\\\\/\\b\\f\\n\\r\\t\\u00e9\\ud83d\\ude00\\u0000\", "
                        "-0.5e-3, 18446744073709551615, true, false, null]",
                        &v, nullptr));
    REQUIRE(v.type == json::Value::Type::Array);
    REQUIRE(v.array.size() == 6);
    CHECK(v.array[0].string == std::string("\"\\/\b\f\n\r\t\xC3\xA9\xF0\x9F\x98\x80\0", 15));
    CHECK(v.array[1].number == -0.5e-3);
    CHECK(v.array[2].numberToken == "18446744073709551615");
    CHECK(v.array[3].boolean);
    CHECK_FALSE(v.array[4].boolean);
    CHECK(v.array[5].type == json::Value::Type::Null);
}

TEST_CASE("json: the writer escapes strings and writes non-finite numbers as null") {
    json::Value v = json::Value::makeObject();
    v.add("s", json::Value::fromString(std::string("q\"b\\c\x01\x7F\n\xFF", 9)));
    v.add("nan", json::Value::fromNumber(std::nan("")));
    v.add("inf", json::Value::fromNumber(-INFINITY));
    v.add("tenth", json::Value::fromNumber(0.1));
    v.add("list", json::Value::makeArray());
    CHECK(json::write(v) == "{\n"
                            "  \"s\": \"q\\\"b\\\\c\\u0001\\u007F\\n\xEF\xBF\xBD\",\n"
                            "  \"nan\": null,\n"
                            "  \"inf\": null,\n"
                            "  \"tenth\": 0.1,\n"
                            "  \"list\": []\n"
                            "}\n");
    json::Value back;
    REQUIRE(json::parse(json::write(v), &back, nullptr));
}
