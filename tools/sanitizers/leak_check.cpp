// The sanitizer build's check of its own leak detection (docs/hardening.md, "Sanitizers"):
//   tyndall-leak-check driver   creates and destroys a headless Vulkan device with the
//                               validation layer, as every Vulkan test does (the layer's, driver's
//                               and loader's own leaks, hidden by lsan.supp): exits 0
//   tyndall-leak-check own      the same, and leaks 12345 bytes from this program: LeakSanitizer
//                               must report "Direct leak of 12345 byte(s)" and fail the process
// leak_check.cmake runs both under the test preset's options and expects exactly that.
#include <cstdio>
#include <cstring>
#include <string>

#include "tyndall/vulkan/headless.h"

namespace {

// A leak of our own, of a size nothing else allocates; the pointer is dropped so nothing can
// reach it at exit.
void leakOnPurpose() {
    char* volatile block = new char[12345];
    std::memset(block, 1, 12345);
    block = nullptr;
}

} // namespace

int main(int argc, char** argv) {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode != "driver" && mode != "own") {
        std::fprintf(stderr, "usage: tyndall-leak-check driver|own\n");
        return 2;
    }
    {
        tyndall::vk::headless::Device device;
        tyndall::vk::headless::DeviceOptions options;
        options.validation = true; // as the Vulkan tests: the layer leaks the most
        std::string error;
        if (!device.create(options, &error)) {
            std::fprintf(stderr, "tyndall-leak-check: Vulkan: %s\n", error.c_str());
            return 1;
        }
    }
    if (mode == "own") leakOnPurpose();
    std::printf("tyndall-leak-check: %s: done\n", mode.c_str());
    return 0;
}
