#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "tyndall/image/temporal_stability.h"

using tyndall::image::computeTemporalStability;
using tyndall::image::Image;
using tyndall::image::TemporalStability;

TEST_CASE("temporal stability of identical frames is exactly 0") {
    Image frame(5, 3, 3);
    for (size_t i = 0; i < frame.data.size(); ++i)
        frame.data[i] = float(i) * 0.37f;
    const std::vector<Image> frames(6, frame);
    TemporalStability s;
    std::string error;
    REQUIRE(computeTemporalStability(frames, 1e-3, &s, &error));
    CHECK(s.meanChange == 0.0);
    CHECK(s.p99Change == 0.0);
    CHECK(s.sampleCount == 5 * 5 * 3 * 3);
    CHECK(s.nonFiniteCount == 0);
}

TEST_CASE("temporal stability of an alternating pattern") {
    // Frames A B A B: each sample alternates between 1 and 3 (A) and 3 and 1 (B) in a
    // checkerboard, so every pair changes by 2 from either 1 or 3. With eps = 1:
    //   from 1: |3 - 1| / (1 + 1) = 1;  from 3: |1 - 3| / (3 + 1) = 0.5.
    // Each pair has as many samples starting at 1 as at 3 (4 x 2 pixels, 1 channel), so
    // the mean is 0.75 and the 99th percentile 1 (rank 0.99 · 23 = 22.77 of 24 values, the
    // top 12 of them 1).
    Image a(4, 2, 1), b(4, 2, 1);
    for (uint32_t y = 0; y < 2; ++y)
        for (uint32_t x = 0; x < 4; ++x) {
            const bool even = (x + y) % 2 == 0;
            a.at(x, y) = even ? 1.0f : 3.0f;
            b.at(x, y) = even ? 3.0f : 1.0f;
        }
    TemporalStability s;
    REQUIRE(computeTemporalStability({a, b, a, b}, 1.0, &s, nullptr));
    CHECK(s.sampleCount == 24);
    CHECK(s.meanChange == 0.75);
    CHECK(s.p99Change == 1.0);
}

TEST_CASE("temporal stability skips non-finite samples and rejects bad input") {
    Image a(2, 1, 1, 1.0f), b(2, 1, 1, 2.0f);
    b.data[1] = std::nanf("");
    TemporalStability s;
    std::string error;
    REQUIRE(computeTemporalStability({a, b}, 1.0, &s, &error));
    CHECK(s.sampleCount == 1);
    CHECK(s.nonFiniteCount == 1);
    CHECK(s.meanChange == 0.5);

    CHECK_FALSE(computeTemporalStability({a}, 1.0, &s, &error));
    CHECK(error.find("at least 2 frames") != std::string::npos);
    CHECK_FALSE(computeTemporalStability({a, Image(2, 1, 3)}, 1.0, &s, &error));
    CHECK(error.find("frame 1 is 2x1x3 but frame 0 is 2x1x1") != std::string::npos);
    CHECK_FALSE(computeTemporalStability({a, b}, 0.0, &s, &error));
    CHECK_FALSE(computeTemporalStability({a, b}, 1.0, nullptr, &error));
}
