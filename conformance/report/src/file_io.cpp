#include "file_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace tyndall::report {
namespace {

bool fail(const std::string& path, const std::string& what, std::string* error) {
    if (error) *error = path + ": " + what;
    return false;
}

} // namespace

bool readTextFile(const std::string& path, std::string* bytes, std::string* error) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) return fail(path, std::string("cannot open: ") + std::strerror(errno), error);
    std::string result;
    char buffer[1 << 16];
    size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, file)) > 0)
        result.append(buffer, got);
    const bool readError = std::ferror(file) != 0;
    std::fclose(file);
    if (readError) return fail(path, "read error", error);
    *bytes = std::move(result);
    return true;
}

bool writeTextFile(const std::string& path, const std::string& bytes, std::string* error) {
    const std::string temporary = path + ".tmp";
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (!file) return fail(path, std::string("cannot create: ") + std::strerror(errno), error);
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
    const int writeErrno = errno;
    const bool closed = std::fclose(file) == 0;
    if (!written || !closed) {
        std::remove(temporary.c_str());
        return fail(path, std::string("write error: ") + std::strerror(writeErrno), error);
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const int renameErrno = errno;
        std::remove(temporary.c_str());
        return fail(path, std::string("cannot replace: ") + std::strerror(renameErrno), error);
    }
    return true;
}

} // namespace tyndall::report
