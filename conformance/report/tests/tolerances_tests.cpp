#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "sample_run.h"

using namespace tyndall::report;

TEST_CASE("checkTolerances: within every bound passes") {
    CaseResult c = sampleCase("a", "high", 1.0, 0.005);
    c.tolerances = {0.01, 0.01, 0.05, 0.05, 0.5, 0, 0.01, 0.1};
    c.temporal = {true, 8, 0.01, 0.02};
    c.failures = {"stale"};
    c.passed = false;
    checkTolerances(c);
    CHECK(c.passed);
    CHECK(c.failures.empty());
}

TEST_CASE("checkTolerances: each metric out of bounds gets its own exact message") {
    CaseResult c = sampleCase("a", "high", 1.0, 0.0132);
    c.relMse = 0.25;
    c.p99RelativeError = 0.5;
    c.p50RelativeError = 0.03;
    c.maxAbsoluteError = 2.0;
    c.nanInfCount = 3;
    c.temporal = {true, 8, 0.02, 0.3};
    c.tolerances = {0.01, 0.1, 0.05, 0.02, 1.5, 0, 0.01, 0.1};
    checkTolerances(c);
    CHECK_FALSE(c.passed);
    CHECK(c.failures ==
          std::vector<std::string>{"SMAPE 0.0132 > 0.01", "relMSE 0.25 > 0.1",
                                   "p99 relative error 0.5 > 0.05",
                                   "median relative error 0.03 > 0.02", "max absolute error 2 > 1.5",
                                   "NaN/Inf count 3 > 0", "temporal mean change 0.02 > 0.01",
                                   "temporal p99 change 0.3 > 0.1"});
}

TEST_CASE("checkTolerances: unchecked bounds, NaN, unmeasured temporal and close values") {
    CaseResult c = sampleCase("a", "high", 1.0, 0.5);
    c.relMse = std::numeric_limits<double>::quiet_NaN();
    c.p99RelativeError = 0.010000001;
    c.nanInfCount = 1000;
    c.tolerances = Tolerances(); // nothing checked but NaN/Inf
    c.tolerances.maxNanInf = kNanInfNotChecked;
    checkTolerances(c);
    CHECK(c.passed);

    c.tolerances.relMse = 0.1;
    c.tolerances.p99RelativeError = 0.01;
    c.tolerances.temporalMeanChange = 0.05;
    c.tolerances.smape = std::numeric_limits<double>::quiet_NaN(); // not checked either
    checkTolerances(c);
    CHECK_FALSE(c.passed);
    CHECK(c.failures == std::vector<std::string>{
                            "relMSE NaN, bound 0.1",
                            "p99 relative error 0.010000001 > 0.01", // digits until they differ
                            "temporal mean change not measured, bound 0.05"});

    c.relMse = 0.1; // equal to the bound: within
    c.p99RelativeError = 0.01;
    c.tolerances.temporalMeanChange = -1.0;
    checkTolerances(c);
    CHECK(c.passed);
}
