#include "tyndall/scene/statement.h"

#include <sstream>
#include <utility>

namespace tyndall::scene {

std::string quoted(const std::string& text) {
    return "'" + text + "'";
}

bool isBlank(char ch) {
    return ch == ' ' || ch == '\t' || ch == '\r';
}

std::vector<std::string> splitTokens(const std::string& line) {
    std::vector<std::string> tokens;
    std::string token;
    for (char ch : line) {
        if (isBlank(ch)) {
            if (!token.empty()) tokens.push_back(token), token.clear();
        } else {
            token += ch;
        }
    }
    if (!token.empty()) tokens.push_back(token);
    return tokens;
}

Statement::Statement(const std::string& source, size_t line, std::string text,
                     std::vector<std::string> tokens, std::string* error)
    : source_(source), line_(line), text_(std::move(text)), tokens_(std::move(tokens)),
      error_(error) {}

std::string Statement::restOfLine() const {
    // Only blanks come before the keyword, so its first occurrence is the keyword itself.
    const size_t start = text_.find(keyword()) + keyword().size();
    const size_t first = text_.find_first_not_of(kBlanks, start);
    if (first == std::string::npos) return "";
    const size_t last = text_.find_last_not_of(kBlanks);
    return text_.substr(first, last - first + 1);
}

bool Statement::fail(const std::string& what) const {
    if (error_) *error_ = source_ + ":" + std::to_string(line_) + ": " + keyword() + ": " + what;
    return false;
}

bool Statement::fieldFail(const std::string& key, const std::string& what) const {
    return fail("field " + quoted(key) + " " + what);
}

bool Statement::unknownKeyword() const {
    if (error_)
        *error_ = source_ + ":" + std::to_string(line_) + ": unknown keyword " + quoted(keyword());
    return false;
}

bool Statement::positional(const std::string& what, std::string* word) {
    if (atEnd()) return fail("missing " + what);
    *word = take();
    return true;
}

bool Statement::nextKey(std::string* key) {
    *key = take();
    if (!seen_.insert(*key).second) return fieldFail(*key, "given twice");
    return true;
}

bool Statement::value(const std::string& key, std::string* out) {
    if (atEnd()) return fieldFail(key, "needs a value, the line ends");
    *out = take();
    return true;
}

bool Statement::require(const char* key) const {
    return has(key) || fail("missing field " + quoted(key));
}

bool Statement::unknownField(const std::string& key) const {
    return fail("unknown field " + quoted(key));
}

bool forEachStatement(const std::string& text, const std::string& sourceName,
                      const std::function<bool(Statement&)>& statement, std::string* error) {
    std::istringstream in(text);
    size_t lineNumber = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        // The comment goes first: a `\r` before a `#` is then trailing and a blank like the line
        // ending's, so free text reads the same whatever line endings the file has.
        const size_t hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::vector<std::string> tokens = splitTokens(line);
        if (tokens.empty()) continue;
        Statement st(sourceName, lineNumber, std::move(line), std::move(tokens), error);
        if (!statement(st)) return false;
    }
    return true;
}

} // namespace tyndall::scene
