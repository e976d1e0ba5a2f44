// A file is data: its header cannot make a read allocate what the limits do not allow. The files
// here claim huge data windows in a header of a few hundred bytes; an allocation guard (this test
// program's operator new) records the largest request and refuses any above 64 MiB, so a read
// that trusted the header fails the test instead of exhausting the machine. Under AddressSanitizer
// the guard is left out (the sanitizer owns operator new, and a replacement of only some of its
// forms mismatches allocations with frees); the messages are checked either way.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <new>
#include <string>

#include "test_files.h"
#include "tyndall/image/image.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TYNDALL_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define TYNDALL_TEST_ASAN 1
#endif

namespace {

std::atomic<size_t> gLargestRequest{0};
#ifndef TYNDALL_TEST_ASAN
constexpr bool kGuarded = true;
constexpr size_t kRefusedAbove = size_t(64) << 20;

void* guardedAllocate(size_t size) {
    size_t seen = gLargestRequest.load();
    while (size > seen && !gLargestRequest.compare_exchange_weak(seen, size)) {
    }
    if (size > kRefusedAbove) throw std::bad_alloc();
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}

} // namespace

void* operator new(size_t size) { return guardedAllocate(size); }
void* operator new[](size_t size) { return guardedAllocate(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }
#else
constexpr bool kGuarded = false;
} // namespace
#endif

using tyndall::image::ExrLimits;
using tyndall::image::ExrPixel;
using tyndall::image::Image;

namespace {

// A valid small EXR whose dataWindow attribute is rewritten to (0, 0) - (maxX, maxY): the header
// claims the size, the file holds a few lines.
std::string fileClaiming(const std::string& name, int32_t maxX, int32_t maxY, uint32_t channels) {
    const std::string path = scratchPath(name);
    std::string error;
    REQUIRE(writeExr(path, Image(16, 16, channels, 0.5f), ExrPixel::Half, &error));
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    const std::string key = std::string("dataWindow\0box2i\0", 17);
    const size_t at = bytes.find(key);
    REQUIRE(at != std::string::npos);
    const size_t box = at + key.size() + 4; // after the attribute's size
    const int32_t values[4] = {0, 0, maxX, maxY};
    for (int i = 0; i < 4; ++i)
        for (int b = 0; b < 4; ++b)
            bytes[box + 4 * i + b] = char((uint32_t(values[i]) >> (8 * b)) & 0xff);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
    return path;
}

} // namespace

TEST_CASE("a header claiming 65535 x 65535 is refused before anything is allocated for it") {
    // A shadow map's size: 1 channel, 4.3 · 10^9 samples (17 GB as floats). And an RGB reference.
    for (uint32_t channels : {1u, 3u}) {
        const std::string path = fileClaiming("huge_" + std::to_string(channels) + ".exr", 65534,
                                              65534, channels);
        gLargestRequest = 0;
        Image image;
        std::string error;
        CHECK_FALSE(readExr(path, &image, &error));
        INFO(error);
        CHECK(error.find(path) != std::string::npos);
        CHECK(error.find("65535 x 65535") != std::string::npos);
        if (kGuarded) CHECK(gLargestRequest.load() < size_t(1) << 20);
        CHECK(image.data.empty());
    }
}

TEST_CASE("a header claiming 2^31 lines is refused before OpenEXR sizes its tables from it") {
    const std::string path = fileClaiming("tall.exr", 15, 2147483646, 1);
    gLargestRequest = 0;
    Image image;
    std::string error;
    CHECK_FALSE(readExr(path, &image, &error));
    INFO(error);
    CHECK(error.find("exceeds the limit") != std::string::npos);
    if (kGuarded) CHECK(gLargestRequest.load() < size_t(1) << 20);
}

TEST_CASE("the expected size is checked against the header before the pixels are read") {
    const std::string path = scratchPath("expected.exr");
    std::string error;
    REQUIRE(writeExr(path, Image(16, 8, 3, 0.25f), ExrPixel::Half, &error));
    Image image;
    CHECK(readExr(path, &image, tyndall::image::expectedExr(16, 8, 3), &error));
    CHECK(image.width == 16);
    // A file that claims more than the caller expects (a case's 320 x 180) is refused by size,
    // whatever the general limits allow.
    const std::string big = fileClaiming("bigger.exr", 4095, 4095, 3);
    gLargestRequest = 0;
    CHECK_FALSE(readExr(big, &image, tyndall::image::expectedExr(320, 180, 3), &error));
    CHECK(error.find("data window 4096 x 4096, expected 320 x 180") != std::string::npos);
    if (kGuarded) CHECK(gLargestRequest.load() < size_t(1) << 20);
    CHECK_FALSE(readExr(path, &image, tyndall::image::expectedExr(16, 8, 1), &error));
    CHECK(error.find("3 channel(s), expected 1") != std::string::npos);
    // Explicit limits: sides and samples. The samples are the file's: every channel is decoded.
    ExrLimits small;
    small.maxSamples = 16 * 8 * 2; // two channels' worth of a three-channel file
    CHECK_FALSE(readExr(path, &image, small, &error));
    CHECK(error.find("with 3 channel(s) has more than the 256 samples") != std::string::npos);
    small.maxSamples = 16 * 8 * 3;
    CHECK(readExr(path, &image, small, &error));
    small.maxWidth = 15;
    CHECK_FALSE(readExr(path, &image, small, &error));
    CHECK(error.find("exceeds the limit of 15 x 65536") != std::string::npos);
}

TEST_CASE("truncated and foreign files fail with a message, never a crash") {
    const std::string path = scratchPath("valid.exr");
    std::string error;
    REQUIRE(writeExr(path, Image(16, 16, 1, 0.5f), ExrPixel::Float, &error));
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (size_t cut : {size_t(0), size_t(3), size_t(8), size_t(40), bytes.size() / 2,
                       bytes.size() - 1}) {
        const std::string cutPath = scratchPath("cut.exr");
        {
            std::ofstream out(cutPath, std::ios::binary | std::ios::trunc);
            out << bytes.substr(0, cut);
        }
        Image image;
        INFO("cut at " << cut);
        CHECK_FALSE(readExr(cutPath, &image, &error));
        CHECK(error.find(cutPath) != std::string::npos);
    }
}
