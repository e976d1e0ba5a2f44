#include <catch2/catch.hpp>

#include <cmath>

#include "tyndall/image/magnified_difference.h"

using tyndall::image::Image;
using tyndall::image::magnifiedDifference;

TEST_CASE("magnified difference of identical images is black") {
    Image a(3, 2, 4);
    for (size_t i = 0; i < a.data.size(); ++i)
        a.data[i] = float(i) * 0.1f;
    const Image d = magnifiedDifference(a, a, 10.0);
    REQUIRE(d.width == 3);
    REQUIRE(d.height == 2);
    REQUIRE(d.channels == 3);
    for (const float v : d.data)
        CHECK(v == 0.0f);
}

TEST_CASE("magnified difference follows the black-red-yellow-white ramp") {
    // Relative errors (eps = 1e-6, reference 1): 0.01, 0.05, 0.3 with scale 5 give
    // t = 0.05, 0.25, 1 (1.5 clamped); a NaN test sample is magenta.
    Image ref(4, 1, 1, 1.0f), test(4, 1, 1);
    test.data = {1.01f, 1.05f, 1.3f, std::nanf("")};
    const Image d = magnifiedDifference(test, ref, 5.0, 1e-6);
    REQUIRE(d.channels == 3);
    CHECK(d.at(0, 0, 0) == Approx(0.15).epsilon(1e-4)); // dark red
    CHECK(d.at(0, 0, 1) == 0.0f);
    CHECK(d.at(1, 0, 0) == Approx(0.75).epsilon(1e-4));
    CHECK(d.at(1, 0, 1) == 0.0f);
    CHECK(d.at(2, 0, 0) == 1.0f); // white
    CHECK(d.at(2, 0, 1) == 1.0f);
    CHECK(d.at(2, 0, 2) == 1.0f);
    CHECK(d.at(3, 0, 0) == 1.0f); // magenta
    CHECK(d.at(3, 0, 1) == 0.0f);
    CHECK(d.at(3, 0, 2) == 1.0f);
}

TEST_CASE("magnified difference of mismatched images or a bad scale is empty") {
    CHECK(magnifiedDifference(Image(2, 2, 3), Image(2, 2, 1), 1.0).width == 0);
    CHECK(magnifiedDifference(Image(2, 2, 3), Image(2, 2, 3), 0.0).data.empty());
    CHECK(magnifiedDifference(Image(2, 2, 3), Image(2, 2, 3), 1.0, -1.0).data.empty());
}
