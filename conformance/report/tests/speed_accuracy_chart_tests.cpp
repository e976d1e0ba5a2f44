#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <regex>
#include <string>
#include <tuple>
#include <vector>

#include "sample_run.h"
#include "tyndall/report/speed_accuracy_chart.h"

using namespace tyndall::report;

namespace {

struct ChartPoint {
    std::string caseName, preset;
    double x = 0.0, y = 0.0;
};

std::vector<ChartPoint> points(const std::string& svg) {
    static const std::regex pattern(
        R"re(<g class="point" data-case="([^"]*)" data-preset="([^"]*)" [^>]*transform="translate\(([-0-9.]+) ([-0-9.]+)\)")re");
    std::vector<ChartPoint> found;
    for (std::sregex_iterator it(svg.begin(), svg.end(), pattern), end; it != end; ++it)
        found.push_back({(*it)[1], (*it)[2], std::stod((*it)[3]), std::stod((*it)[4])});
    return found;
}

// Decade -> position of the major ticks of one axis ("x-tick": x1, "y-tick": y1).
std::map<int, double> ticks(const std::string& svg, const std::string& axis) {
    const std::regex pattern("<line class=\"" + axis + "-tick\" data-decade=\"(-?[0-9]+)\" x1=\"" +
                             "([-0-9.]+)\" y1=\"([-0-9.]+)\"");
    std::map<int, double> found;
    for (std::sregex_iterator it(svg.begin(), svg.end(), pattern), end; it != end; ++it)
        found[std::stoi((*it)[1])] = std::stod((*it)[axis == "x" ? 2 : 3]);
    return found;
}

size_t count(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

} // namespace

TEST_CASE("chart: one point per result, on log axes with decade ticks") {
    RunResult run;
    run.backend = "vulkan";
    run.cases.push_back(sampleCase("a", "low", 1.0, 1e-3));
    run.cases.push_back(sampleCase("a", "high", 100.0, 1e-1));
    run.cases.push_back(sampleCase("b", "high", std::sqrt(10.0), 1e-2));
    run.cases.push_back(sampleCase("b", "low", 10.0, std::pow(10.0, -2.5)));
    const std::string svg = speedAccuracySvg(run);
    CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);

    const std::vector<ChartPoint> found = points(svg);
    REQUIRE(found.size() == 4);
    CHECK(found[0].caseName == "a");
    CHECK(found[1].preset == "high");

    // x: 1 .. 100 ms = decades 0 .. 2; y: SMAPE 1e-3 .. 1e-1 = decades -3 .. -1.
    const std::map<int, double> x = ticks(svg, "x"), y = ticks(svg, "y");
    REQUIRE(x.size() == 3);
    REQUIRE(y.size() == 3);
    CHECK(x.begin()->first == 0);
    CHECK(y.begin()->first == -3);
    const double xDecade = x.at(1) - x.at(0), yDecade = y.at(-2) - y.at(-3);
    CHECK(xDecade > 0.0);
    CHECK(yDecade < 0.0); // up the page
    CHECK(x.at(2) - x.at(1) == Approx(xDecade).margin(0.01));
    CHECK(y.at(-1) - y.at(-2) == Approx(yDecade).margin(0.01));
    // Known values land on their ticks, and in between at their log position.
    CHECK(found[0].x == Approx(x.at(0)).margin(0.01));
    CHECK(found[0].y == Approx(y.at(-3)).margin(0.01));
    CHECK(found[1].x == Approx(x.at(2)).margin(0.01));
    CHECK(found[1].y == Approx(y.at(-1)).margin(0.01));
    CHECK(found[2].x == Approx(x.at(0) + 0.5 * xDecade).margin(0.01));
    CHECK(found[2].y == Approx(y.at(-2)).margin(0.01));
    CHECK(found[3].x == Approx(x.at(1)).margin(0.01));
    CHECK(found[3].y == Approx(y.at(-3) + 0.5 * yDecade).margin(0.01));

    // Labels per decade; a legend entry per preset; the failed result is ringed.
    CHECK(svg.find(">0.001</text>") != std::string::npos);
    CHECK(svg.find(">100</text>") != std::string::npos);
    CHECK(svg.find(">low</text>") != std::string::npos);
    CHECK(svg.find(">high</text>") != std::string::npos);
    CHECK(svg.find("failed a tolerance") != std::string::npos);
    CHECK(svg.find("(ms, log scale)") != std::string::npos);
    CHECK(svg.find("SMAPE") != std::string::npos);
    CHECK(svg.find("Note:") == std::string::npos);
}

TEST_CASE("chart: each preset has its own marker") {
    RunResult run;
    const char* presets[] = {"low", "medium", "high", "ultra"};
    for (const char* preset : presets)
        run.cases.push_back(sampleCase("a", preset, 2.0, 0.002));
    const std::string svg = speedAccuracySvg(run);
    // One marker per point plus one per legend entry; colours differ between presets.
    CHECK(count(svg, "fill=\"#0072B2\"") == 2);
    CHECK(count(svg, "fill=\"#E69F00\"") == 2);
    CHECK(count(svg, "fill=\"#009E73\"") == 2);
    CHECK(count(svg, "fill=\"#CC79A7\"") == 2);
    CHECK(points(svg).size() == 4);
}

TEST_CASE("chart: degenerate ranges and values it cannot draw") {
    SECTION("equal values sit inside a two-decade axis") {
        RunResult run;
        run.cases.push_back(sampleCase("a", "low", 3.0, 0.004));
        run.cases.push_back(sampleCase("b", "low", 3.0, 0.004));
        const std::string svg = speedAccuracySvg(run);
        const std::map<int, double> x = ticks(svg, "x"), y = ticks(svg, "y");
        REQUIRE(x.size() == 3);
        REQUIRE(y.size() == 3);
        const std::vector<ChartPoint> found = points(svg);
        REQUIRE(found.size() == 2);
        CHECK(found[0].x > x.begin()->second);
        CHECK(found[0].x < x.rbegin()->second);
        CHECK(found[0].y < y.begin()->second);
        CHECK(found[0].y > y.rbegin()->second);
    }
    SECTION("zero and negative error are clamped to a floor, with a note") {
        RunResult run;
        run.cases.push_back(sampleCase("a", "low", 1.0, 0.03));
        run.cases.push_back(sampleCase("b", "low", 2.0, 0.0));
        run.cases.push_back(sampleCase("c", "low", 2.0, -1.0));
        const std::string svg = speedAccuracySvg(run);
        const std::vector<ChartPoint> found = points(svg);
        REQUIRE(found.size() == 3);
        const std::map<int, double> y = ticks(svg, "y");
        // Floor: one decade below the smallest positive SMAPE's decade, 10^-3.
        CHECK(found[1].y == Approx(y.at(-3)).margin(0.01));
        CHECK(found[2].y == Approx(y.at(-3)).margin(0.01));
        CHECK(svg.find("Note: 2 results with SMAPE ≤ 0 drawn hollow at the floor 0.001") !=
              std::string::npos);
    }
    SECTION("results without a time or with a NaN error are left out, with a note") {
        RunResult run;
        run.cases.push_back(sampleCase("a", "low", 1.0, 0.03));
        CaseResult cpuOnly = sampleCase("cpu", "low", 0.0, 0.02);
        cpuOnly.gpu.valid = false;
        cpuOnly.cpuMs = 5.0;
        run.cases.push_back(cpuOnly);
        CaseResult untimed = sampleCase("untimed", "low", 0.0, 0.02);
        untimed.cpuMs = 0.0;
        run.cases.push_back(untimed);
        run.cases.push_back(sampleCase("nan", "low", 1.0, std::nan("")));
        const std::string svg = speedAccuracySvg(run);
        const std::vector<ChartPoint> found = points(svg);
        REQUIRE(found.size() == 2);
        CHECK(found[1].caseName == "cpu");
        CHECK(found[1].x ==
              Approx(ticks(svg, "x").at(0) +
                     std::log10(5.0) * (ticks(svg, "x").at(1) - ticks(svg, "x").at(0)))
                  .margin(0.01));
        CHECK(svg.find("1 result uses CPU time") != std::string::npos);
        CHECK(svg.find("1 result not shown: no frame time") != std::string::npos);
        CHECK(svg.find("1 result not shown: SMAPE is NaN") != std::string::npos);
        CHECK(svg.find("total GPU time, CPU where none") != std::string::npos);
    }
    SECTION("an empty run still gives a chart") {
        const std::string svg = speedAccuracySvg(RunResult());
        CHECK(points(svg).empty());
        CHECK(svg.find("No case has both a frame time and a SMAPE") != std::string::npos);
        CHECK(svg.find("</svg>") != std::string::npos);
    }
}

TEST_CASE("chart: text is escaped") {
    RunResult run;
    run.device = "<GPU & \"co\">";
    run.cases.push_back(sampleCase("<script>alert(1)</script>", "p<1>", 1.0, 0.01));
    const std::string svg = speedAccuracySvg(run);
    CHECK(svg.find("<script>") == std::string::npos);
    CHECK(svg.find("&lt;script&gt;") != std::string::npos);
    CHECK(svg.find("&lt;GPU &amp; &quot;co&quot;&gt;") != std::string::npos);
    CHECK(svg.find("p&lt;1&gt;") != std::string::npos);
}

TEST_CASE("chart per case: a curve per method, the Pareto front marked, skips named") {
    RunResult run;
    run.backend = "vulkan";
    // Tyndall: low (10 ms, 1e-2) and high (40 ms, 1e-4); a march: 5 ms at 5e-2 (fastest, so on
    // the front), 20 ms at 2e-2 (beaten by low: slower and less accurate), 80 ms at 1e-4 (as
    // accurate as high, slower: beaten). Another case's result must not appear.
    run.cases.push_back(sampleCase("a", "low", 10.0, 1e-2));
    run.cases.push_back(sampleCase("a", "high", 40.0, 1e-4));
    for (auto [label, ms, smape] : {std::tuple{"march 8", 5.0, 5e-2},
                                    std::tuple{"march 64", 20.0, 2e-2},
                                    std::tuple{"march 1024", 80.0, 1e-4}}) {
        CaseResult c = sampleCase("a", label, ms, smape);
        c.method = "march";
        c.judged = false;
        run.cases.push_back(c);
    }
    CaseResult skipped = sampleCase("a", "froxel", 1.0, 1e-3);
    skipped.method = "froxel";
    skipped.skipReason = "light 0: omni lights are not implemented";
    run.cases.push_back(skipped);
    run.cases.push_back(sampleCase("b", "low", 1.0, 1e-3));

    const std::string svg = speedAccuracyCaseSvg(run, "a");
    static const std::regex pattern(
        R"re(<g class="point" data-method="([^"]*)" data-preset="([^"]*)" data-pareto="([01])")re");
    std::map<std::string, bool> front;
    for (std::sregex_iterator it(svg.begin(), svg.end(), pattern), end; it != end; ++it)
        front[(*it)[2]] = (*it)[3] == "1";
    REQUIRE(front.size() == 5);
    CHECK(front["march 8"]);
    CHECK(front["low"]);
    CHECK(front["high"]);
    CHECK_FALSE(front["march 64"]);
    CHECK_FALSE(front["march 1024"]);
    CHECK(count(svg, "class=\"method-curve\"") == 2);
    CHECK(count(svg, "class=\"pareto-front\"") == 1);
    CHECK(svg.find("froxel: skipped, light 0: omni lights are not implemented") !=
          std::string::npos);
    // The run's chart leaves the skipped result out and says so.
    CHECK(speedAccuracySvg(run).find("1 result not shown: skipped") != std::string::npos);
}
