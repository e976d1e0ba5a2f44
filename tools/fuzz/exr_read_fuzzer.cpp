// The EXR reader on arbitrary bytes, from memory (readExrFromMemory: the same reading as
// readExr, no file). Properties, besides the sanitizers' and "no exception escapes":
// - a refused buffer gets a message naming it;
// - an accepted image is consistent: width, height > 0, 1 to 4 channels, data of
//   width × height × channels floats.
//
// The target's operator new (allocation_limit.cpp) refuses requests above 16 MiB with
// std::bad_alloc: OpenEXR allocates sizes a header declares before reading the bytes they
// describe (docs/hardening.md, "Findings"), and a refusal lets the reader fail with a message
// and the run go on.
#include <cstddef>
#include <cstdint>
#include <string>

#include "allocation_limit.h"
#include "fuzz_check.h"
#include "tyndall/image/image.h"

using tyndall::fuzz::check;

namespace {
// 16 MiB: 1024 × 1024 RGBA floats, beyond any image a ≤ 4 KiB input can hold even compressed.
constexpr size_t kAllocationLimit = size_t(16) << 20;
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    tyndall::image::Image image;
    std::string error;
    bool read = false;
    {
        const tyndall::fuzz::AllocationLimit limit(kAllocationLimit);
        read = tyndall::image::readExrFromMemory(data, size, "fuzz.exr", &image, &error);
    }
    if (!read) {
        check(error.rfind("fuzz.exr: ", 0) == 0, "a read error starts with the buffer's name");
        return 0;
    }
    check(image.width > 0 && image.height > 0, "an accepted image is not empty");
    check(image.channels >= 1 && image.channels <= 4, "an accepted image has 1 to 4 channels");
    check(image.data.size() == size_t(image.width) * image.height * image.channels,
          "an accepted image holds width × height × channels samples");
    return 0;
}
