#include "tyndall/report/html_report.h"

#include <algorithm>
#include <vector>

#include <filesystem>
#include <system_error>

#include "bounds.h"
#include "file_io.h"
#include "markup.h"
#include "number_text.h"
#include "tyndall/report/speed_accuracy_chart.h"

namespace tyndall::report {
namespace {

// Inline so the file stays self-contained; colours pass/fail both by hue and by word.
constexpr const char* kStyle = R"(
body { font-family: system-ui, -apple-system, "Segoe UI", Helvetica, Arial, sans-serif;
       margin: 24px auto; max-width: 1200px; padding: 0 16px; color: #1f2328; line-height: 1.4; }
h1 { font-size: 24px; margin: 0 0 8px; }
h2 { font-size: 19px; margin: 28px 0 8px; border-bottom: 1px solid #d0d7de; padding-bottom: 4px; }
h3 { font-size: 14px; margin: 12px 0 4px; }
table { border-collapse: collapse; margin: 4px 0 12px; font-size: 13px; }
th, td { border: 1px solid #d0d7de; padding: 3px 8px; text-align: left; vertical-align: top; }
th { background: #f6f8fa; font-weight: 600; }
td.number { text-align: right; font-variant-numeric: tabular-nums; }
.pass { background: #dafbe1; color: #116329; font-weight: 600; }
.fail { background: #ffebe9; color: #a40e26; font-weight: 600; }
.unchecked { color: #6e7781; }
.verdict { display: inline-block; padding: 6px 12px; border-radius: 6px; font-size: 16px; }
.badge { display: inline-block; padding: 1px 8px; border-radius: 10px; font-size: 13px;
         vertical-align: middle; }
.preset { color: #57606a; font-weight: normal; }
.note { color: #57606a; font-style: italic; margin: 0 0 8px; }
.failures { color: #a40e26; margin: 4px 0 8px; }
.tables { display: flex; flex-wrap: wrap; gap: 0 24px; }
.chart svg { max-width: 100%; height: auto; border: 1px solid #d0d7de; }
.images { display: flex; flex-wrap: wrap; gap: 12px; }
figure { margin: 0; flex: 1 1 300px; max-width: 400px; }
figure img { width: 100%; image-rendering: pixelated; border: 1px solid #d0d7de; }
figcaption { font-size: 12px; color: #57606a; }
.missing { border: 1px dashed #bf8700; background: #fff8c5; color: #7d4e00; padding: 16px;
           font-size: 13px; word-break: break-all; }
)";

std::string text(const std::string& s) {
    return escapeMarkup(s);
}

std::string number(double v) {
    return numberText(v, 4);
}

std::string boundText(double bound) {
    return bound >= 0.0 ? number(bound) : "not checked";
}

std::string statusCell(BoundStatus status) {
    switch (status) {
    case BoundStatus::NotChecked:
        return "<td class=\"unchecked\">—</td>";
    case BoundStatus::Within:
        return "<td class=\"pass\">pass</td>";
    case BoundStatus::Exceeded:
        return "<td class=\"fail\">FAIL</td>";
    }
    return "<td></td>";
}

std::string row(const std::string& name, const std::string& value, const std::string& bound,
                BoundStatus status) {
    return "<tr><th>" + text(name) + "</th><td class=\"number\">" + text(value) +
           "</td><td class=\"number\">" + text(bound) + "</td>" + statusCell(status) + "</tr>\n";
}

std::string fact(const std::string& name, const std::string& value) {
    return "<tr><th>" + text(name) + "</th><td>" + text(value.empty() ? "—" : value) +
           "</td></tr>\n";
}

std::string timeRow(const std::string& name, double ms) {
    return "<tr><th>" + text(name) + "</th><td class=\"number\">" + text(number(ms)) +
           "</td></tr>\n";
}

// The PNG file as an <img>, or a visible note saying why there is none.
std::string figure(const std::filesystem::path& folder, const std::string& file,
                   const std::string& caption) {
    std::string body;
    if (file.empty()) {
        body = "<div class=\"missing\">No image was recorded.</div>";
    } else {
        const std::filesystem::path resolved = folder / std::filesystem::path(file);
        std::string bytes, error;
        static const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);
        if (!readTextFile(resolved.string(), &bytes, &error)) {
            body = "<div class=\"missing\">" + text(caption) +
                   " image not available: " + text(error) + "</div>";
        } else if (bytes.compare(0, kPngSignature.size(), kPngSignature) != 0) {
            body = "<div class=\"missing\">" + text(caption) + " image " + text(file) +
                   " is not a PNG file.</div>";
        } else {
            body = "<img alt=\"" + text(caption) + "\" src=\"data:image/png;base64," +
                   base64(bytes) + "\">";
        }
    }
    return "<figure>" + body + "<figcaption>" + text(caption) +
           (file.empty() ? "" : " — " + text(file)) + "</figcaption></figure>\n";
}

std::string caseAnchor(size_t index) {
    return "result-" + std::to_string(index + 1);
}

std::string frameTimeText(const CaseResult& c) {
    if (c.gpu.valid) return number(c.gpu.totalMs) + " GPU";
    if (c.cpuMs > 0.0) return number(c.cpuMs) + " CPU";
    return "—";
}

// The verdict of a result: a skipped one has none, a peer's (not judged) is a measurement that
// fails only on a render problem or NaN/Inf.
std::string verdictWord(const CaseResult& c) {
    if (!c.skipReason.empty()) return "skipped";
    if (!c.passed) return "FAIL";
    return c.judged ? "pass" : "measured";
}

std::string verdictCell(const CaseResult& c) {
    if (!c.skipReason.empty()) return "<td class=\"unchecked\">skipped</td>";
    return std::string("<td class=\"") + (c.passed ? "pass" : "fail") + "\">" + verdictWord(c) +
           "</td>";
}

std::string caseSection(const std::filesystem::path& folder, const CaseResult& c, size_t index) {
    const Tolerances& t = c.tolerances;
    std::string out = "<section class=\"case\" id=\"" + caseAnchor(index) + "\">\n<h2>" +
                      text(c.caseName) + " <span class=\"preset\">· " + text(c.preset) + " · " +
                      text(c.method) + " · " + text(c.backend) + "</span> <span class=\"badge " +
                      (!c.skipReason.empty() ? "unchecked\">SKIPPED"
                       : c.passed            ? (c.judged ? "pass\">PASS" : "pass\">MEASURED")
                                             : "fail\">FAIL") +
                      "</span></h2>\n";
    if (!c.note.empty()) out += "<p class=\"note\">" + text(c.note) + "</p>\n";
    if (!c.skipReason.empty())
        return out + "<p class=\"note\">Not rendered: " + text(c.skipReason) + "</p>\n</section>\n";
    if (!c.judged)
        out += "<p class=\"note\">A peer method's measurement: the same references and metrics, "
               "not judged against the case's tolerances (only NaN/Inf and render problems fail "
               "it).</p>\n";
    if (!c.failures.empty()) {
        out += "<ul class=\"failures\">\n";
        for (const std::string& failure : c.failures)
            out += "<li>" + text(failure) + "</li>\n";
        out += "</ul>\n";
    }

    out += "<div class=\"tables\">\n<div><h3>Accuracy</h3><table>\n"
           "<tr><th>Metric</th><th>Value</th><th>Tolerance</th><th>Result</th></tr>\n";
    out += row("SMAPE", number(c.smape), boundText(t.smape), boundStatus(c.smape, t.smape));
    out += row("relMSE", number(c.relMse), boundText(t.relMse), boundStatus(c.relMse, t.relMse));
    out += row("p99 relative error", number(c.p99RelativeError), boundText(t.p99RelativeError),
               boundStatus(c.p99RelativeError, t.p99RelativeError));
    out += row("median relative error", number(c.p50RelativeError),
               boundText(t.p50RelativeError),
               boundStatus(c.p50RelativeError, t.p50RelativeError));
    out += row("samples off by more than 1 %", number(c.fractionOff), "not checked",
               BoundStatus::NotChecked);
    out += row("max absolute error", number(c.maxAbsoluteError), boundText(t.maxAbsoluteError),
               boundStatus(c.maxAbsoluteError, t.maxAbsoluteError));
    out += row("NaN/Inf count", std::to_string(c.nanInfCount),
               t.maxNanInf == kNanInfNotChecked ? "not checked" : std::to_string(t.maxNanInf),
               countBoundStatus(c.nanInfCount, t.maxNanInf, kNanInfNotChecked));
    out += row("HDR-FLIP mean", c.hasFlip ? number(c.flipMean) : "not available", "not checked",
               BoundStatus::NotChecked);
    out += "</table></div>\n";

    out += "<div><h3>Temporal stability</h3><table>\n"
           "<tr><th>Metric</th><th>Value</th><th>Tolerance</th><th>Result</th></tr>\n";
    const TemporalStability& s = c.temporal;
    const std::string notMeasured = "not measured";
    out += row("frames compared", s.measured ? std::to_string(s.frames) : notMeasured, "",
               BoundStatus::NotChecked);
    out += row("temporal filter", s.measured ? (s.filtered ? "on" : "off") : notMeasured, "",
               BoundStatus::NotChecked);
    out += row("mean change on the display", s.measured ? number(s.meanChange) : notMeasured,
               boundText(t.temporalMeanChange),
               temporalBoundStatus(s.measured, s.meanChange, t.temporalMeanChange));
    out += row("p99 change on the display", s.measured ? number(s.p99Change) : notMeasured,
               boundText(t.temporalP99Change),
               temporalBoundStatus(s.measured, s.p99Change, t.temporalP99Change));
    out += row("truth's own mean change", s.measured ? number(s.truthMeanChange) : notMeasured,
               "", BoundStatus::NotChecked);
    out += row("truth's own p99 change", s.measured ? number(s.truthP99Change) : notMeasured, "",
               BoundStatus::NotChecked);
    out += "</table></div>\n";

    out += "<div><h3>Frame time (ms)</h3><table>\n";
    if (c.gpu.valid) {
        out += timeRow("GPU: begin", c.gpu.beginMs);
        out += timeRow("GPU: render volume", c.gpu.renderVolumeMs);
        out += timeRow("GPU: filter & composite", c.gpu.filterCompositeMs);
        out += timeRow("GPU: total", c.gpu.totalMs);
    } else {
        out += "<tr><th>GPU</th><td class=\"unchecked\">no GPU timing</td></tr>\n";
    }
    out += c.cpuMs > 0.0 ? timeRow("CPU", c.cpuMs)
                         : "<tr><th>CPU</th><td class=\"unchecked\">not measured</td></tr>\n";
    out += "</table></div>\n</div>\n";

    out += "<div class=\"images\">\n";
    out += figure(folder, c.referenceImage, "Reference");
    out += figure(folder, c.resultImage, "Result");
    out += figure(folder, c.differenceImage, "Difference (magnified)");
    out += "</div>\n</section>\n";
    return out;
}

// The chart without an XML declaration, which may not appear inside HTML.
std::string inlineSvg(const std::string& svg) {
    const size_t start = svg.find_first_not_of(" \t\r\n");
    if (start == std::string::npos) return "";
    if (svg.compare(start, 5, "<?xml") == 0) {
        const size_t end = svg.find("?>", start);
        return end == std::string::npos ? "" : svg.substr(end + 2);
    }
    return svg.substr(start);
}

} // namespace

bool writeHtmlReport(const std::string& path, const RunResult& run, const std::string& svgChart,
                     std::string* error) {
    std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (folder.empty()) folder = ".";

    size_t passed = 0, skipped = 0;
    for (const CaseResult& c : run.cases) {
        skipped += !c.skipReason.empty();
        passed += c.passed && c.skipReason.empty();
    }
    const size_t rendered = run.cases.size() - skipped;
    const size_t failed = rendered - passed;
    const std::string verdict =
        rendered == 0 ? "No results"
        : failed == 0 ? "All " + std::to_string(rendered) + " results passed"
                      : std::to_string(failed) + " of " + std::to_string(rendered) +
                            " results failed";

    std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
    html += "<title>Tyndall conformance: " + text(run.backend) + " — " + text(verdict) +
            "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
    html += "<h1>Tyndall conformance report</h1>\n";
    html += std::string("<p class=\"verdict ") + (failed == 0 && passed > 0 ? "pass" : "fail") +
            "\">" + text(verdict) + "</p>\n";
    html += "<table>\n" + fact("Backend", run.backend) + fact("Device", run.device) +
            fact("Tyndall version", run.tyndallVersion) + fact("Started", run.startedAt) +
            fact("Passed", std::to_string(passed)) + fact("Failed", std::to_string(failed)) +
            (skipped ? fact("Skipped", std::to_string(skipped)) : std::string()) + "</table>\n";

    html +=
        "<h2>Speed vs. accuracy</h2>\n<div class=\"chart\">\n" + inlineSvg(svgChart) + "</div>\n";

    // With peer methods in the run, one chart per case: a curve per method, the Pareto front.
    const bool peers = std::any_of(run.cases.begin(), run.cases.end(), [](const CaseResult& c) {
        return c.method != kTyndallMethod;
    });
    if (peers) {
        std::vector<std::string> names;
        for (const CaseResult& c : run.cases)
            if (std::find(names.begin(), names.end(), c.caseName) == names.end())
                names.push_back(c.caseName);
        html += "<h2>Speed vs. accuracy per case and method</h2>\n<p class=\"note\">Tyndall's "
                "presets and the peer methods' settings on the same inputs and references; peer "
                "times are their passes' host time from submission to the fence.</p>\n";
        for (const std::string& name : names)
            html += "<div class=\"chart\">\n" + inlineSvg(speedAccuracyCaseSvg(run, name)) +
                    "</div>\n";
    }

    html += "<h2>Results</h2>\n<table>\n<tr><th>Case</th><th>Preset</th><th>Method</th>"
            "<th>Backend</th>"
            "<th>Result</th><th>SMAPE</th><th>p99 relative error</th><th>Frame time (ms)</th>"
            "<th>What it stresses</th></tr>\n";
    for (size_t i = 0; i < run.cases.size(); ++i) {
        const CaseResult& c = run.cases[i];
        html += "<tr><td><a href=\"#" + caseAnchor(i) + "\">" + text(c.caseName) + "</a></td><td>" +
                text(c.preset) + "</td><td>" + text(c.method) + "</td><td>" + text(c.backend) +
                "</td>" + verdictCell(c) +
                "<td class=\"number\">" + text(number(c.smape)) + "</td><td class=\"number\">" +
                text(number(c.p99RelativeError)) + "</td><td class=\"number\">" +
                text(frameTimeText(c)) + "</td><td>" + text(c.note) + "</td></tr>\n";
    }
    html += "</table>\n";

    for (size_t i = 0; i < run.cases.size(); ++i)
        html += caseSection(folder, run.cases[i], i);
    html += "</body>\n</html>\n";
    return writeTextFile(path, html, error);
}

} // namespace tyndall::report
