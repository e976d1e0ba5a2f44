#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <zlib.h>

#include "test_files.h"
#include "tyndall/image/image.h"

using tyndall::image::Image;

namespace {

std::vector<unsigned char> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

uint32_t bigEndian(const std::vector<unsigned char>& bytes, size_t at) {
    return uint32_t(bytes[at]) << 24 | uint32_t(bytes[at + 1]) << 16 |
           uint32_t(bytes[at + 2]) << 8 | uint32_t(bytes[at + 3]);
}

struct Chunk {
    std::string type;
    std::vector<unsigned char> data;
    bool crcMatches = false;
};

std::vector<Chunk> chunks(const std::vector<unsigned char>& file) {
    std::vector<Chunk> result;
    for (size_t at = 8; at + 12 <= file.size();) {
        const uint32_t length = bigEndian(file, at);
        Chunk chunk;
        chunk.type.assign(file.begin() + std::ptrdiff_t(at + 4),
                          file.begin() + std::ptrdiff_t(at + 8));
        chunk.data.assign(file.begin() + std::ptrdiff_t(at + 8),
                          file.begin() + std::ptrdiff_t(at + 8 + length));
        const uLong crc = crc32(crc32(0L, Z_NULL, 0), &file[at + 4], uInt(length + 4));
        chunk.crcMatches = crc == bigEndian(file, at + 8 + length);
        result.push_back(chunk);
        at += 12 + length;
    }
    return result;
}

// The unfiltered scanlines of a written PNG (each row: filter byte, then samples).
std::vector<unsigned char> inflatedPixels(const std::vector<Chunk>& all, size_t expectedSize) {
    std::vector<unsigned char> compressed;
    for (const Chunk& chunk : all)
        if (chunk.type == "IDAT")
            compressed.insert(compressed.end(), chunk.data.begin(), chunk.data.end());
    std::vector<unsigned char> raw(expectedSize);
    uLongf size = uLongf(raw.size());
    REQUIRE(uncompress(raw.data(), &size, compressed.data(), uLong(compressed.size())) == Z_OK);
    REQUIRE(size == expectedSize);
    return raw;
}

const std::vector<unsigned char> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

} // namespace

TEST_CASE("writePng8 writes a valid PNG with the image's size and clamped samples") {
    Image image(5, 3, 3);
    image.at(0, 0, 0) = 0.5f;  // round(127.5) = 128
    image.at(1, 0, 1) = 2.0f;  // clamped to 255
    image.at(2, 0, 2) = -1.0f; // clamped to 0
    const std::string path = scratchPath("rgb.png");
    std::string error;
    REQUIRE(tyndall::image::writePng8(path, image, &error));

    const std::vector<unsigned char> file = readBytes(path);
    REQUIRE(file.size() > 8 + 25);
    CHECK(std::vector<unsigned char>(file.begin(), file.begin() + 8) == kSignature);
    const std::vector<Chunk> all = chunks(file);
    REQUIRE(!all.empty());
    CHECK(all.front().type == "IHDR");
    CHECK(all.back().type == "IEND");
    for (const Chunk& chunk : all)
        CHECK(chunk.crcMatches);
    const std::vector<unsigned char>& header = all.front().data;
    REQUIRE(header.size() == 13);
    CHECK(bigEndian(header, 0) == 5);
    CHECK(bigEndian(header, 4) == 3);
    CHECK(header[8] == 8); // bit depth
    CHECK(header[9] == 2); // colour type RGB

    const std::vector<unsigned char> raw = inflatedPixels(all, 3 * (1 + 5 * 3));
    CHECK(raw[0] == 0);       // filter None
    CHECK(raw[1] == 128);     // (0, 0) R
    CHECK(raw[1 + 4] == 255); // (1, 0) G
    CHECK(raw[1 + 8] == 0);   // (2, 0) B
}

TEST_CASE("writePngPreview applies exposure, x/(1+x) and the sRGB transfer") {
    Image image(2, 1, 1);
    image.at(0, 0) = 0.5f; // · exposure 2 = 1 → 0.5 → sRGB 0.73536 → 187.52 → 188
    image.at(1, 0) = std::nanf("");
    const std::string path = scratchPath("grey.png");
    std::string error;
    REQUIRE(tyndall::image::writePngPreview(path, image, 2.0f, &error));
    const std::vector<Chunk> all = chunks(readBytes(path));
    REQUIRE(all.front().type == "IHDR");
    CHECK(all.front().data[9] == 0); // grey
    const std::vector<unsigned char> raw = inflatedPixels(all, 1 + 2);
    const double expected = (1.055 * std::pow(0.5, 1.0 / 2.4) - 0.055) * 255.0;
    CHECK(raw[1] == std::lround(expected));
    CHECK(raw[2] == 0); // NaN shows black
}

TEST_CASE("PNG errors name the file") {
    std::string error;
    const std::string path = scratchPath("no_such_dir/x.png");
    CHECK_FALSE(tyndall::image::writePng8(path, Image(2, 2, 3), &error));
    CHECK(error.find(path) != std::string::npos);
    CHECK_FALSE(tyndall::image::writePng8(scratchPath("empty.png"), Image(), &error));
}

TEST_CASE("autoExposure maps the log-average luminance to 0.5") {
    // Half the pixels at 0.5, half at 8: the geometric mean is 2, so the exposure is 0.25.
    Image image(2, 1, 3);
    for (uint32_t c = 0; c < 3; ++c) image.at(0, 0, c) = 0.5f, image.at(1, 0, c) = 8.0f;
    CHECK(autoExposure(image) == Approx(0.25f).epsilon(1e-6));
    image.at(1, 0, 1) = std::numeric_limits<float>::quiet_NaN(); // non-finite pixels are skipped
    CHECK(autoExposure(image) == Approx(1.0f).epsilon(1e-6));    // 0.5 / 0.5
    CHECK(autoExposure(Image(4, 4, 3, 0.0f)) == 1.0f);           // black: no exposure to find
}
