#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "tyndall/image/temporal_stability.h"

using tyndall::image::computeTemporalStability;
using tyndall::image::displayValue;
using tyndall::image::Image;
using tyndall::image::TemporalStability;

namespace {
// sRGB encoding of a tone-mapped value t, written out independently of displayValue.
double srgb(double t) { return t <= 0.0031308 ? 12.92 * t : 1.055 * std::pow(t, 1 / 2.4) - 0.055; }
} // namespace

TEST_CASE("displayValue is the preview's exposure, x / (1 + x) tone curve and sRGB encoding") {
    CHECK(displayValue(1.0f, 1.0f) == Approx(srgb(0.5)).epsilon(1e-6)); // 0.7354
    CHECK(displayValue(0.5f, 2.0f) == Approx(srgb(0.5)).epsilon(1e-6)); // exposure scales first
    CHECK(displayValue(3.0f, 1.0f) == Approx(srgb(0.75)).epsilon(1e-6));
    CHECK(displayValue(-1.0f, 1.0f) == 0.0f);
    CHECK(displayValue(std::nanf(""), 1.0f) == 0.0f);
    CHECK(displayValue(INFINITY, 1.0f) == 1.0f);
}

TEST_CASE("temporal stability of identical frames is exactly 0") {
    Image frame(5, 3, 3);
    for (size_t i = 0; i < frame.data.size(); ++i)
        frame.data[i] = float(i) * 0.37f;
    const std::vector<Image> frames(6, frame);
    TemporalStability s;
    std::string error;
    REQUIRE(computeTemporalStability(frames, {}, 0.5f, &s, &error));
    CHECK(s.meanChange == 0.0);
    CHECK(s.p99Change == 0.0);
    CHECK(s.sampleCount == 5 * 5 * 3 * 3);
    CHECK(s.nonFiniteCount == 0);
}

TEST_CASE("temporal stability of an alternating pattern is its change on the display") {
    // Frames A B A B: a checkerboard of 1 and 3 (A) and 3 and 1 (B), exposure 1: every sample
    // changes between srgb(1/2) and srgb(3/4) on the display, 0.1454 (37 8-bit steps), in every
    // pair, so mean and 99th percentile are both that.
    Image a(4, 2, 1), b(4, 2, 1);
    for (uint32_t y = 0; y < 2; ++y)
        for (uint32_t x = 0; x < 4; ++x) {
            const bool even = (x + y) % 2 == 0;
            a.at(x, y) = even ? 1.0f : 3.0f;
            b.at(x, y) = even ? 3.0f : 1.0f;
        }
    const double step = srgb(0.75) - srgb(0.5);
    TemporalStability s;
    REQUIRE(computeTemporalStability({a, b, a, b}, {}, 1.0f, &s, nullptr));
    CHECK(s.sampleCount == 24);
    CHECK(s.meanChange == Approx(step).epsilon(1e-6));
    CHECK(s.p99Change == Approx(step).epsilon(1e-6));
}

TEST_CASE("a silhouette pixel flipping between black and lit counts at most one display range") {
    // The case the relative measure got wrong: one pixel of 100 jumps between 1e-6 and 1 (a
    // relative change of 10^6); on the display it changes by srgb(1/2) - srgb(~1e-6) < 0.74, and
    // the frame's mean by a hundredth of that.
    Image a(10, 10, 1, 0.2f), b = a;
    a.at(3, 3) = 1e-6f;
    b.at(3, 3) = 1.0f;
    TemporalStability s;
    REQUIRE(computeTemporalStability({a, b}, {}, 1.0f, &s, nullptr));
    CHECK(s.meanChange == Approx((srgb(0.5) - srgb(1e-6 / (1 + 1e-6))) / 100.0).epsilon(1e-5));
}

TEST_CASE("the background under the frames masks their change") {
    // The same change of the in-scatter (0.1 -> 0.2) shows less over a bright scene (x / (1 + x)
    // flattens) than over a black one.
    Image a(2, 2, 3, 0.1f), b(2, 2, 3, 0.2f), bright(2, 2, 3, 4.0f);
    TemporalStability overBlack, overBright;
    REQUIRE(computeTemporalStability({a, b}, {}, 1.0f, &overBlack, nullptr));
    REQUIRE(computeTemporalStability({a, b}, {bright, bright}, 1.0f, &overBright, nullptr));
    CHECK(overBlack.meanChange == Approx(srgb(0.2 / 1.2) - srgb(0.1 / 1.1)).epsilon(1e-5));
    CHECK(overBright.meanChange == Approx(srgb(4.2 / 5.2) - srgb(4.1 / 5.1)).epsilon(1e-4));
    CHECK(overBright.meanChange < overBlack.meanChange / 4);
}

TEST_CASE("temporal stability skips non-finite samples and rejects bad input") {
    Image a(2, 1, 1, 1.0f), b(2, 1, 1, 3.0f);
    b.data[1] = std::nanf("");
    TemporalStability s;
    std::string error;
    REQUIRE(computeTemporalStability({a, b}, {}, 1.0f, &s, &error));
    CHECK(s.sampleCount == 1);
    CHECK(s.nonFiniteCount == 1);
    CHECK(s.meanChange == Approx(srgb(0.75) - srgb(0.5)).epsilon(1e-6));

    CHECK_FALSE(computeTemporalStability({a}, {}, 1.0f, &s, &error));
    CHECK(error.find("at least 2 frames") != std::string::npos);
    CHECK_FALSE(computeTemporalStability({a, Image(2, 1, 3)}, {}, 1.0f, &s, &error));
    CHECK(error.find("frame 1 is 2x1x3 but frame 0 is 2x1x1") != std::string::npos);
    CHECK_FALSE(computeTemporalStability({a, b}, {a}, 1.0f, &s, &error));
    CHECK(error.find("1 backgrounds for 2 frames") != std::string::npos);
    CHECK_FALSE(computeTemporalStability({a, b}, {a, Image(1, 1, 1)}, 1.0f, &s, &error));
    CHECK(error.find("background 1 is 1x1x1") != std::string::npos);
    CHECK_FALSE(computeTemporalStability({a, b}, {}, 0.0f, &s, &error));
    CHECK(error.find("exposure") != std::string::npos);
    CHECK_FALSE(computeTemporalStability({a, b}, {}, 1.0f, nullptr, &error));
}
