#include "flip.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <sys/wait.h>
#include <unistd.h>

namespace tyndall::suite {
namespace {

namespace fs = std::filesystem;

// A shell word: single quotes, with each ' written as '\''.
std::string shellQuote(const std::string& text) {
    std::string out = "'";
    for (char c : text)
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// Runs `command`, returns its exit status (-1: could not run) and its standard output.
int capture(const std::string& command, std::string* output) {
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return -1;
    char buffer[256];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
        output->append(buffer, n);
    const int status = pclose(pipe);
    return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

bool flipAvailable(const std::string& script) {
    std::error_code ec;
    if (!fs::exists(script, ec)) return false;
    std::string output;
    return capture("python3 " + shellQuote(script) + " --check 2>/dev/null", &output) == 0;
}

bool hdrFlip(const std::string& script, const image::Image& reference, const image::Image& test,
             double* mean) {
    std::error_code ec;
    const fs::path dir = fs::temp_directory_path(ec) / ("tyndall-flip-" + std::to_string(getpid()));
    if (ec) return false;
    fs::create_directories(dir, ec);
    if (ec) return false;
    const std::string ref = (dir / "reference.exr").string(), tst = (dir / "test.exr").string();
    std::string error, output;
    bool ok = image::writeExr(ref, reference, image::ExrPixel::Float, &error) &&
              image::writeExr(tst, test, image::ExrPixel::Float, &error) &&
              capture("python3 " + shellQuote(script) + " " + shellQuote(ref) + " " +
                          shellQuote(tst) + " 2>/dev/null",
                      &output) == 0;
    if (ok) {
        char* end = nullptr;
        *mean = std::strtod(output.c_str(), &end);
        ok = end != output.c_str();
    }
    fs::remove_all(dir, ec);
    return ok;
}

} // namespace tyndall::suite
