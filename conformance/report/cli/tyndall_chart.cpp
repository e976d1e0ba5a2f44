// tyndall-chart: the speed-vs-accuracy chart (SVG) and optionally the HTML report of a results
// file written by the conformance runner.
//
//   tyndall-chart results.json -o chart.svg [--html report.html]
//
// Exit status: 0 written, 1 a file could not be read or written, 2 wrong usage.
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include "tyndall/report/html_report.h"
#include "tyndall/report/results_json.h"
#include "tyndall/report/speed_accuracy_chart.h"

namespace {

namespace fs = std::filesystem;
using namespace tyndall::report;

constexpr const char* kUsage =
    "usage: tyndall-chart RESULTS.json [-o CHART.svg] [--html REPORT.html]\n"
    "  Reads the results file of a conformance run and writes the speed-vs-accuracy chart\n"
    "  and/or the self-contained HTML report (at least one of -o and --html).\n";

int usage(const std::string& problem) {
    std::fprintf(stderr, "tyndall-chart: %s\n%s", problem.c_str(), kUsage);
    return 2;
}

// Image paths in the results are relative to the JSON file's folder; the report resolves them
// against its own folder, so rebase them when the two differ.
void rebaseImagePaths(RunResult& run, const fs::path& jsonFolder, const fs::path& htmlFolder) {
    std::error_code ec;
    const fs::path from = fs::absolute(jsonFolder, ec);
    const fs::path to = fs::absolute(htmlFolder, ec);
    if (ec || from.lexically_normal() == to.lexically_normal()) return;
    const auto rebase = [&](std::string& file) {
        if (file.empty() || fs::path(file).is_absolute()) return;
        const fs::path target = (from / file).lexically_normal();
        const fs::path relative = target.lexically_relative(to.lexically_normal());
        file = relative.empty() ? target.string() : relative.string();
    };
    for (CaseResult& c : run.cases) {
        rebase(c.referenceImage);
        rebase(c.resultImage);
        rebase(c.differenceImage);
    }
}

fs::path folderOf(const std::string& path) {
    const fs::path folder = fs::path(path).parent_path();
    return folder.empty() ? fs::path(".") : folder;
}

} // namespace

int main(int argc, char** argv) {
    std::string input, svgPath, htmlPath;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "-h" || arg == "--help") {
            std::fputs(kUsage, stdout);
            return 0;
        }
        if (arg == "-o" || arg == "--html") {
            if (i + 1 >= argc) return usage(arg + " needs a file name");
            (arg == "-o" ? svgPath : htmlPath) = argv[++i];
        } else if (!arg.empty() && arg[0] == '-') {
            return usage("unknown option " + arg);
        } else if (input.empty()) {
            input = arg;
        } else {
            return usage("more than one results file given (" + input + ", " + arg + ")");
        }
    }
    if (input.empty()) return usage("no results file given");
    if (svgPath.empty() && htmlPath.empty()) return usage("nothing to write: give -o or --html");

    RunResult run;
    std::string error;
    if (!readResultsFile(input, &run, &error)) {
        std::fprintf(stderr, "tyndall-chart: %s\n", error.c_str());
        return 1;
    }
    if (!svgPath.empty() && !writeSpeedAccuracySvg(svgPath, run, &error)) {
        std::fprintf(stderr, "tyndall-chart: %s\n", error.c_str());
        return 1;
    }
    if (!htmlPath.empty()) {
        rebaseImagePaths(run, folderOf(input), folderOf(htmlPath));
        if (!writeHtmlReport(htmlPath, run, speedAccuracySvg(run), &error)) {
            std::fprintf(stderr, "tyndall-chart: %s\n", error.c_str());
            return 1;
        }
    }
    return 0;
}
