// Whole-file reads and writes with errors that name the file.
#pragma once

#include <string>

namespace tyndall::report {

// Reads the file's bytes. On failure returns false and sets *error ("path: why").
bool readTextFile(const std::string& path, std::string* bytes, std::string* error);

// Writes the bytes to a temporary file next to `path` and renames it over `path`, so a reader
// never sees a half-written file and a failed write leaves any old file in place. On failure
// returns false and sets *error ("path: why").
bool writeTextFile(const std::string& path, const std::string& bytes, std::string* error);

} // namespace tyndall::report
