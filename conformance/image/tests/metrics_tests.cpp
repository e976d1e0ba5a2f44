#include <catch2/catch.hpp>

#include <cmath>

#include "tyndall/image/metrics.h"

using tyndall::image::Image;
using tyndall::image::Metrics;

TEST_CASE("metrics of a known image pair") {
    // Per sample (x, y), eps = 1:
    //   (1, 1): every error 0
    //   (2, 1): smape 1/4, relMse 1/2, rel 1/2
    //   (0, 1): smape 1/2, relMse 1/2, rel 1/2
    //   (NaN, 3): counted as non-finite only
    Image test(4, 1, 1), ref(4, 1, 1);
    test.data = {1.0f, 2.0f, 0.0f, std::nanf("")};
    ref.data = {1.0f, 1.0f, 1.0f, 3.0f};
    Metrics m;
    std::string error;
    REQUIRE(computeMetrics(test, ref, 1.0, &m, &error));
    CHECK(m.sampleCount == 3);
    CHECK(m.nonFiniteCount == 1);
    CHECK(m.smape == Approx(0.75 / 3.0).epsilon(1e-15));
    CHECK(m.relMse == Approx(1.0 / 3.0).epsilon(1e-15));
    CHECK(m.relErrorP99 == 0.5); // ranks 1.98 lies between two samples of 0.5
    CHECK(m.relErrorP50 == 0.5); // the median of {0, 1/2, 1/2}
    CHECK(m.fractionOff == Approx(2.0 / 3.0).epsilon(1e-15)); // two of three above 1 %
    CHECK(m.maxAbsError == 1.0);
}

TEST_CASE("the median and the off fraction tell errors on a few samples from a scale error") {
    // 100 samples of 1 (eps 1e-3): the first 30 wrong by a factor 2, the rest exact; then all of
    // them 10 % too bright. The median is 0 for the first (fewer than half are off) and 10 % for
    // the second, whatever the mean says.
    Image ref(100, 1, 1, 1.0f), local = ref, bright = ref;
    for (uint32_t x = 0; x < 30; ++x)
        local.at(x, 0) = 2.0f;
    for (float& v : bright.data)
        v *= 1.1f;
    Metrics m;
    REQUIRE(computeMetrics(local, ref, 1e-3, &m, nullptr));
    CHECK(m.relErrorP50 == 0.0);
    CHECK(m.fractionOff == Approx(0.3).epsilon(1e-12));
    REQUIRE(computeMetrics(bright, ref, 1e-3, &m, nullptr));
    CHECK(m.relErrorP50 == Approx(0.1 / 1.001).epsilon(1e-6));
    CHECK(m.fractionOff == 1.0);
}

TEST_CASE("identical images have zero error") {
    Image a(3, 2, 3, 0.25f);
    Metrics m;
    REQUIRE(computeMetrics(a, a, 1e-3, &m, nullptr));
    CHECK(m.smape == 0.0);
    CHECK(m.relMse == 0.0);
    CHECK(m.relErrorP99 == 0.0);
    CHECK(m.relErrorP50 == 0.0);
    CHECK(m.fractionOff == 0.0);
    CHECK(m.maxAbsError == 0.0);
    CHECK(m.sampleCount == 18);
}

TEST_CASE("metrics reject mismatched images, a non-finite reference and a bad eps") {
    Metrics m;
    std::string error;
    CHECK_FALSE(computeMetrics(Image(2, 2, 3), Image(2, 2, 1), 1.0, &m, &error));
    CHECK(error.find("2x2x3") != std::string::npos);
    Image ref(1, 1, 1, std::nanf(""));
    CHECK_FALSE(computeMetrics(Image(1, 1, 1), ref, 1.0, &m, &error));
    CHECK_FALSE(computeMetrics(Image(1, 1, 1), Image(1, 1, 1), 0.0, &m, &error));
}

TEST_CASE("percentile interpolates between the closest ranks") {
    const std::vector<double> values = {4.0, 1.0, 3.0, 2.0};
    CHECK(tyndall::image::percentile(values, 0.0) == 1.0);
    CHECK(tyndall::image::percentile(values, 100.0) == 4.0);
    CHECK(tyndall::image::percentile(values, 50.0) == 2.5);  // rank 1.5
    CHECK(tyndall::image::percentile(values, 25.0) == 1.75); // rank 0.75
    CHECK(std::isnan(tyndall::image::percentile({}, 50.0)));
}
