#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "test_files.h"
#include "tyndall/image/image.h"

using tyndall::image::ExrPixel;
using tyndall::image::Image;

namespace {

// Values spanning the normal half range (about 6.1e-5 to 65504), with fractions that are not
// representable in half so rounding really happens.
Image testImage(uint32_t channels) {
    Image image(7, 5, channels);
    for (size_t i = 0; i < image.data.size(); ++i) {
        const double exponent = -13.0 + 28.0 * double(i) / double(image.data.size());
        image.data[i] = float(std::pow(2.0, exponent) * (1.0 + 0.3183 * double(i % 3)));
    }
    return image;
}

} // namespace

TEST_CASE("EXR float round trip is exact for every channel layout") {
    for (uint32_t channels = 1; channels <= 4; ++channels) {
        const Image image = testImage(channels);
        const std::string path = scratchPath("float_" + std::to_string(channels) + ".exr");
        std::string error;
        REQUIRE(writeExr(path, image, ExrPixel::Float, &error));
        Image back;
        REQUIRE(readExr(path, &back, &error));
        CHECK(back.width == image.width);
        CHECK(back.height == image.height);
        CHECK(back.channels == channels);
        CHECK(back.data == image.data);
    }
}

TEST_CASE("EXR half round trip is within half rounding") {
    const Image image = testImage(3);
    const std::string path = scratchPath("half.exr");
    std::string error;
    REQUIRE(writeExr(path, image, ExrPixel::Half, &error));
    Image back;
    REQUIRE(readExr(path, &back, &error));
    REQUIRE(back.data.size() == image.data.size());
    // Round to nearest with an 11-bit significand: |half(x) - x| <= 2^-11 · |x| for normal halves.
    const double bound = std::ldexp(1.0, -11);
    for (size_t i = 0; i < image.data.size(); ++i) {
        const double x = image.data[i];
        CHECK(std::fabs(double(back.data[i]) - x) <= bound * std::fabs(x));
    }
}

TEST_CASE("EXR errors name the file and nothing throws") {
    std::string error;
    Image back;
    const std::string missing = scratchPath("does_not_exist.exr");
    CHECK_FALSE(readExr(missing, &back, &error));
    CHECK(error.find(missing) != std::string::npos);

    const std::string badDir = scratchPath("no_such_dir/out.exr");
    CHECK_FALSE(writeExr(badDir, testImage(1), ExrPixel::Float, &error));
    CHECK(error.find(badDir) != std::string::npos);

    CHECK_FALSE(writeExr(scratchPath("five.exr"), Image(2, 2, 5), ExrPixel::Float, &error));
    CHECK(error.find("channels") != std::string::npos);
}

TEST_CASE("EXR read from memory equals the file's read, and a cut buffer fails by name") {
    const Image image = testImage(4);
    const std::string path = scratchPath("memory.exr");
    std::string error;
    REQUIRE(writeExr(path, image, ExrPixel::Float, &error));
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    REQUIRE(!bytes.empty());

    Image back;
    REQUIRE(tyndall::image::readExrFromMemory(bytes.data(), bytes.size(), "in-memory.exr", &back,
                                              &error));
    CHECK(back.width == image.width);
    CHECK(back.height == image.height);
    CHECK(back.channels == 4);
    CHECK(back.data == image.data);

    // Every cut of the file (header, offset table, pixel data) fails with the name, never throws.
    for (size_t cut : {size_t(0), size_t(3), size_t(40), bytes.size() / 2, bytes.size() - 1}) {
        error.clear();
        Image partial;
        CHECK_FALSE(tyndall::image::readExrFromMemory(bytes.data(), cut, "cut.exr", &partial,
                                                      &error));
        CHECK(error.rfind("cut.exr: ", 0) == 0);
    }
}
