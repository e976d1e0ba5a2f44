// The line-based statement text shared by scene files (docs/scene-format.md) and case manifests
// (docs/conformance.md): one statement per line, `keyword [word] key value… key value…`. `#`
// starts a comment that runs to the end of the line, blank lines are skipped and tokens are
// separated by blanks: spaces, tabs and carriage returns (so CRLF line endings read as LF ones,
// and a `\r` is never part of a token or of free text's ends). Statement reads the words and
// keys common to both formats and writes every message as `<file>:<line>: <keyword>: <what>`;
// each format derives its own value readers from it, so the two formats cannot drift apart.
#pragma once

#include <cstddef>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace tyndall::scene {

// `'text'`: how messages quote a token or a field name.
std::string quoted(const std::string& text);

// The characters that separate tokens and are trimmed from free text: space, tab, CR.
constexpr const char* kBlanks = " \t\r";
bool isBlank(char ch);

// The tokens of one line whose comment is already removed, split at blanks.
std::vector<std::string> splitTokens(const std::string& line);

// One statement: its tokens, where it came from, and the keys read so far. Every reader returns
// false after writing the message to the error string given at construction (when not null), so
// callers can `return st.fail(...)`.
class Statement {
  public:
    // `tokens` is not empty (tokens[0] is the keyword); `text` is the line without its comment
    // and line ending.
    Statement(const std::string& source, size_t line, std::string text,
              std::vector<std::string> tokens, std::string* error);

    const std::string& keyword() const { return tokens_[0]; }
    size_t line() const { return line_; }
    // Every token of the statement, the keyword first.
    const std::vector<std::string>& tokens() const { return tokens_; }
    bool atEnd() const { return next_ >= tokens_.size(); }
    // The text after the keyword, leading and trailing blanks removed: free text such as a
    // scene's name or a manifest's note, which may hold any number of blanks.
    std::string restOfLine() const;

    // "<file>:<line>: <keyword>: <what>".
    bool fail(const std::string& what) const;
    // fail("field '<key>' <what>").
    bool fieldFail(const std::string& key, const std::string& what) const;
    // "<file>:<line>: unknown keyword '<keyword>'": the keyword is not one of the format's.
    bool unknownKeyword() const;

    // A word that is not a key (the phase function of `phase`, the preset of `tolerance`);
    // `what` names it in the message when the line ends.
    bool positional(const std::string& what, std::string* word);
    // The next key; fails when the statement already had it. Requires !atEnd().
    bool nextKey(std::string* key);
    // The value of `key` as it is written.
    bool value(const std::string& key, std::string* out);

    bool has(const std::string& key) const { return seen_.count(key) != 0; }
    // Fails unless `key` was read.
    bool require(const char* key) const;
    bool unknownField(const std::string& key) const;

  protected:
    // The next token, for the value readers of derived classes. Requires !atEnd().
    const std::string& take() { return tokens_[next_++]; }

  private:
    std::string source_;
    size_t line_;
    std::string text_;
    std::vector<std::string> tokens_;
    size_t next_ = 1;
    std::set<std::string> seen_;
    std::string* error_;
};

// Calls `statement` for each statement of `text` in order and stops at the first call that
// returns false. `sourceName` (the file) starts every message; `error` goes to each Statement.
// True when every call returned true.
bool forEachStatement(const std::string& text, const std::string& sourceName,
                      const std::function<bool(Statement&)>& statement, std::string* error);

} // namespace tyndall::scene
