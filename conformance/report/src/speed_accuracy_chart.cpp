#include "tyndall/report/speed_accuracy_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "file_io.h"
#include "markup.h"
#include "number_text.h"

namespace tyndall::report {
namespace {

// Layout, SVG user units (= CSS pixels). The legend sits right of the plot so it never covers a
// point; notes go under the x-axis title.
constexpr double kPi = 3.14159265358979323846;
constexpr double kPlotLeft = 84.0;
constexpr double kPlotTop = 74.0;
constexpr double kPlotWidth = 560.0;
constexpr double kPlotHeight = 380.0;
constexpr double kLegendLeft = kPlotLeft + kPlotWidth + 28.0;
constexpr double kWidth = kLegendLeft + 200.0;
constexpr double kNotesTop = kPlotTop + kPlotHeight + 66.0;
constexpr double kNoteHeight = 17.0;
constexpr double kMarkerRadius = 5.5;
constexpr size_t kLegendNameLength = 24; // characters, longer preset names are cut with "…"

constexpr const char* kFont = "font-family=\"Helvetica, Arial, sans-serif\"";

// Okabe–Ito colours (distinguishable with the common colour-vision deficiencies), yellow
// dropped for its poor contrast on white.
constexpr const char* kColours[] = {"#0072B2", "#E69F00", "#009E73", "#CC79A7",
                                    "#56B4E9", "#D55E00", "#000000"};
constexpr size_t kColourCount = sizeof kColours / sizeof kColours[0];
enum class Shape { Circle, Square, TriangleUp, Diamond, TriangleDown, Pentagon, Plus };
constexpr size_t kShapeCount = 7;

std::string px(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", v);
    return text;
}

// A decade-aligned log10 axis from 10^lo to 10^hi mapped onto [from, to] (SVG units; `to` may be
// below `from`, as for the y axis).
struct LogAxis {
    int lo = 0, hi = 1;
    double from = 0.0, to = 1.0;

    double position(double value) const {
        return from + (std::log10(value) - lo) / double(hi - lo) * (to - from);
    }
};

// The smallest decade range holding [minValue, maxValue] (> 0, finite). Equal ends get a range
// two decades wide around them, so a lone value is neither on the frame nor at a loose end.
void fitDecades(double minValue, double maxValue, LogAxis* axis) {
    if (minValue == maxValue) {
        axis->lo = int(std::lround(std::log10(minValue))) - 1;
        axis->hi = axis->lo + 2;
        return;
    }
    axis->lo = int(std::floor(std::log10(minValue)));
    axis->hi = std::max(int(std::ceil(std::log10(maxValue))), axis->lo + 1);
}

// digit · 10^k written out in decimal, exactly ("0.002", "500").
std::string decimal(int digit, int k) {
    if (k >= 0) return std::to_string(digit) + std::string(size_t(k), '0');
    return "0." + std::string(size_t(-k - 1), '0') + std::to_string(digit);
}

// Decimal for 10^-3 .. 10^4 ("0.001", "100"), else 10 with a superscript exponent. The exponent
// is a text of its own placed by estimated glyph widths rather than a shifted <tspan>: simple
// SVG renderers place shifted spans badly. anchor: "middle" (x axis) or "end" (y axis).
std::string decadeLabel(int k, double x, double y, bool middle) {
    const auto label = [](double lx, double ly, double size, const char* anchor,
                          const std::string& content) {
        return "<text x=\"" + px(lx) + "\" y=\"" + px(ly) + "\" text-anchor=\"" + anchor +
               "\" font-size=\"" + px(size) + "\" fill=\"#333333\">" + content + "</text>\n";
    };
    if (k >= -3 && k <= 4) return label(x, y, 12.0, middle ? "middle" : "end", decimal(1, k));
    const std::string exponent = k < 0 ? "\xE2\x88\x92" + std::to_string(-k) : std::to_string(k);
    const double baseWidth = 13.4; // "10" at 12 units
    const double exponentWidth = 5.4 * double(exponent.size() - (k < 0 ? 2 : 0));
    const double right = middle ? x + (baseWidth + exponentWidth) / 2.0 : x;
    return label(right - exponentWidth, y, 12.0, "end", "10") +
           label(right, y - 6.0, 9.0, "end", exponent);
}

// Labels for 2 and 5 between decades, in grey, when the axis spans so few decades that the
// decade labels alone would leave it hard to read.
std::string minorLabel(int digit, int k, double x, double y, bool middle) {
    return "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\" text-anchor=\"" +
           (middle ? "middle" : "end") + "\" font-size=\"10.5\" fill=\"#8c8c8c\">" +
           decimal(digit, k) + "</text>\n";
}

// The marker's outline centred on the origin, as an SVG element without a closing tag's end.
std::string markerShape(Shape shape, double r, const std::string& paint) {
    const auto polygon = [&](const std::vector<std::pair<double, double>>& points) {
        std::string d = "<path d=\"";
        for (size_t i = 0; i < points.size(); ++i)
            d += (i ? " L" : "M") + px(points[i].first * r) + " " + px(points[i].second * r);
        return d + " Z\" " + paint + "/>";
    };
    switch (shape) {
    case Shape::Circle:
        return "<circle r=\"" + px(r) + "\" " + paint + "/>";
    case Shape::Square:
        return polygon({{-0.9, -0.9}, {0.9, -0.9}, {0.9, 0.9}, {-0.9, 0.9}});
    case Shape::TriangleUp:
        return polygon({{0.0, -1.25}, {1.1, 0.7}, {-1.1, 0.7}});
    case Shape::Diamond:
        return polygon({{0.0, -1.25}, {1.25, 0.0}, {0.0, 1.25}, {-1.25, 0.0}});
    case Shape::TriangleDown:
        return polygon({{0.0, 1.25}, {1.1, -0.7}, {-1.1, -0.7}});
    case Shape::Pentagon: {
        std::vector<std::pair<double, double>> points;
        for (int i = 0; i < 5; ++i) {
            const double a = -kPi / 2.0 + 2.0 * kPi * i / 5.0;
            points.emplace_back(1.15 * std::cos(a), 1.15 * std::sin(a));
        }
        return polygon(points);
    }
    case Shape::Plus:
        return polygon({{-0.4, -1.2},
                        {0.4, -1.2},
                        {0.4, -0.4},
                        {1.2, -0.4},
                        {1.2, 0.4},
                        {0.4, 0.4},
                        {0.4, 1.2},
                        {-0.4, 1.2},
                        {-0.4, 0.4},
                        {-1.2, 0.4},
                        {-1.2, -0.4},
                        {-0.4, -0.4}});
    }
    return "";
}

struct Style {
    const char* colour;
    Shape shape;
};

// Colours cycle first; past every colour the shapes shift so no two presets share both.
Style presetStyle(size_t index) {
    return {kColours[index % kColourCount], Shape((index + index / kColourCount) % kShapeCount)};
}

std::string cutName(const std::string& name) {
    // Counted in characters, cut only between UTF-8 sequences.
    size_t characters = 0;
    for (size_t i = 0; i < name.size(); ++i) {
        if ((uint8_t(name[i]) & 0xC0) == 0x80) continue;
        if (++characters > kLegendNameLength) return name.substr(0, i) + "\xE2\x80\xA6";
    }
    return name;
}

// A result as drawn, in either chart: `series` is its preset's (overall chart) or method's (case
// chart) index in order of first appearance, which picks its colour and shape.
struct Point {
    const CaseResult* result;
    double ms;
    double smape; // as drawn: clamped to the floor
    bool clamped;
    bool cpuTime;
    size_t series;
    bool pareto = false; // case chart only
};

// One decade below the smallest positive SMAPE (infinity: none), the floor a SMAPE <= 0 is
// drawn at; 1e-6 when there is none.
double smapeFloor(double minPositiveSmape) {
    return std::isfinite(minPositiveSmape)
               ? std::pow(10.0, std::floor(std::log10(minPositiveSmape)) - 1.0)
               : 1e-6;
}

// The frame time drawn for a result: gpu.totalMs when measured, else cpuMs (*cpuTime = true).
// false when neither is > 0 and finite.
bool frameTime(const CaseResult& c, double* ms, bool* cpuTime) {
    const bool gpuTime = c.gpu.valid && std::isfinite(c.gpu.totalMs) && c.gpu.totalMs > 0.0;
    const bool cpu = std::isfinite(c.cpuMs) && c.cpuMs > 0.0;
    if (!gpuTime && !cpu) return false;
    *ms = gpuTime ? c.gpu.totalMs : c.cpuMs;
    *cpuTime = !gpuTime;
    return true;
}

// The index of `name` in *names, appended when it is new.
size_t seriesIndex(std::vector<std::string>* names, const std::string& name) {
    const size_t index = size_t(std::find(names->begin(), names->end(), name) - names->begin());
    if (index == names->size()) names->push_back(name);
    return index;
}

// A result with a frame time and a SMAPE that is not NaN, as drawn: a SMAPE <= 0 at the floor,
// hollow; SMAPE is at most 1 by its definition, an infinite one is drawn there.
Point makePoint(const CaseResult& c, double ms, bool cpuTime, double floorSmape, size_t series) {
    const bool clamped = !(c.smape > 0.0);
    return {&c, ms, clamped ? floorSmape : std::min(c.smape, 1.0), clamped, cpuTime, series};
}

// Axes fitted to the points, mapped onto the plot; with no point an empty frame that still reads
// as the chart (0.1 .. 100 ms, SMAPE 1e-5 .. 0.1).
void fitAxes(const std::vector<Point>& points, LogAxis* x, LogAxis* y) {
    if (points.empty()) {
        x->lo = -1, x->hi = 2;
        y->lo = -5, y->hi = -1;
    } else {
        double minMs = points[0].ms, maxMs = points[0].ms;
        double minSmape = points[0].smape, maxSmape = points[0].smape;
        for (const Point& p : points) {
            minMs = std::min(minMs, p.ms), maxMs = std::max(maxMs, p.ms);
            minSmape = std::min(minSmape, p.smape), maxSmape = std::max(maxSmape, p.smape);
        }
        fitDecades(minMs, maxMs, x);
        fitDecades(minSmape, maxSmape, y);
    }
    x->from = kPlotLeft, x->to = kPlotLeft + kPlotWidth;
    y->from = kPlotTop + kPlotHeight, y->to = kPlotTop;
}

size_t cpuTimeCount(const std::vector<Point>& points) {
    size_t count = 0;
    for (const Point& p : points)
        count += p.cpuTime;
    return count;
}

std::string plural(size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

// The plot's frame, grid, decade ticks and labels.
std::string gridSvg(const LogAxis& x, const LogAxis& y) {
    std::string svg;
    svg += "<rect x=\"" + px(kPlotLeft) + "\" y=\"" + px(kPlotTop) + "\" width=\"" +
           px(kPlotWidth) + "\" height=\"" + px(kPlotHeight) +
           "\" fill=\"#fbfbfb\" stroke=\"#999999\" stroke-width=\"1\"/>\n";
    // At most about 10 decade labels, however wide the range.
    const auto labelStep = [](const LogAxis& axis) { return (axis.hi - axis.lo + 9) / 10; };
    const auto minorTicks = [](const LogAxis& axis) { return axis.hi - axis.lo <= 6; };
    // Only where every label of the axis is decimal: "0.0002" next to a 10^-4 would mix styles.
    const auto minorLabels = [](const LogAxis& axis) {
        return axis.hi - axis.lo <= 2 && axis.lo >= -3 && axis.hi <= 4;
    };
    for (int k = x.lo; k <= x.hi; ++k) {
        const double px0 = x.position(std::pow(10.0, k));
        if (minorTicks(x) && k < x.hi)
            for (int m = 2; m <= 9; ++m) {
                const double pm = x.position(m * std::pow(10.0, k));
                if (minorLabels(x) && (m == 2 || m == 5))
                    svg += minorLabel(m, k, pm, kPlotTop + kPlotHeight + 19.0, true);
                svg += "<line x1=\"" + px(pm) + "\" y1=\"" + px(kPlotTop) + "\" x2=\"" + px(pm) +
                       "\" y2=\"" + px(kPlotTop + kPlotHeight) +
                       "\" stroke=\"#ececec\" stroke-width=\"1\"/>\n";
            }
        svg += "<line class=\"x-tick\" data-decade=\"" + std::to_string(k) + "\" x1=\"" + px(px0) +
               "\" y1=\"" + px(kPlotTop) + "\" x2=\"" + px(px0) + "\" y2=\"" +
               px(kPlotTop + kPlotHeight + 5.0) + "\" stroke=\"#cfcfcf\" stroke-width=\"1\"/>\n";
        if ((k - x.lo) % labelStep(x) == 0)
            svg += decadeLabel(k, px0, kPlotTop + kPlotHeight + 20.0, true);
    }
    for (int k = y.lo; k <= y.hi; ++k) {
        const double py0 = y.position(std::pow(10.0, k));
        if (minorTicks(y) && k < y.hi)
            for (int m = 2; m <= 9; ++m) {
                const double pm = y.position(m * std::pow(10.0, k));
                if (minorLabels(y) && (m == 2 || m == 5))
                    svg += minorLabel(m, k, kPlotLeft - 9.0, pm + 3.5, false);
                svg += "<line x1=\"" + px(kPlotLeft) + "\" y1=\"" + px(pm) + "\" x2=\"" +
                       px(kPlotLeft + kPlotWidth) + "\" y2=\"" + px(pm) +
                       "\" stroke=\"#ececec\" stroke-width=\"1\"/>\n";
            }
        svg += "<line class=\"y-tick\" data-decade=\"" + std::to_string(k) + "\" x1=\"" +
               px(kPlotLeft - 5.0) + "\" y1=\"" + px(py0) + "\" x2=\"" +
               px(kPlotLeft + kPlotWidth) + "\" y2=\"" + px(py0) +
               "\" stroke=\"#cfcfcf\" stroke-width=\"1\"/>\n";
        if ((k - y.lo) % labelStep(y) == 0)
            svg += decadeLabel(k, kPlotLeft - 9.0, py0 + 4.0, false);
    }
    svg += "<rect x=\"" + px(kPlotLeft) + "\" y=\"" + px(kPlotTop) + "\" width=\"" +
           px(kPlotWidth) + "\" height=\"" + px(kPlotHeight) +
           "\" fill=\"none\" stroke=\"#888888\" stroke-width=\"1\"/>\n";

    return svg;
}

// The document's opening tag and its white background.
std::string documentStart(double height) {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(kWidth) + "\" height=\"" +
           px(height) + "\" viewBox=\"0 0 " + px(kWidth) + " " + px(height) + "\" " + kFont +
           ">\n" + "<rect x=\"0\" y=\"0\" width=\"" + px(kWidth) + "\" height=\"" + px(height) +
           "\" fill=\"#ffffff\"/>\n";
}

// Tall enough for the notes under the plot and for `legendRows` legend rows beside it.
double chartHeight(size_t legendRows, size_t noteCount) {
    const double legendBottom = kPlotTop + 26.0 + 20.0 * double(legendRows);
    return std::max(kNotesTop + kNoteHeight * double(noteCount) + 8.0, legendBottom + 16.0);
}

// The note for results timed on the CPU among others timed on the GPU.
void addCpuTimeNote(size_t cpuCount, size_t pointCount, std::vector<std::string>* notes) {
    if (cpuCount && cpuCount < pointCount)
        notes->push_back(plural(cpuCount, "result uses", "results use") +
                         " CPU time: the backend gave no GPU timing for it.");
}

// The axis titles, with units; the time's source as the points have it.
std::string axisTitlesSvg(size_t cpuCount, size_t pointCount) {
    const char* timeSource = cpuCount == 0            ? "total GPU time"
                             : cpuCount == pointCount ? "CPU time"
                                                      : "total GPU time, CPU where none";
    return "<text x=\"" + px(kPlotLeft + kPlotWidth / 2.0) + "\" y=\"" +
           px(kPlotTop + kPlotHeight + 44.0) +
           "\" text-anchor=\"middle\" font-size=\"13.5\" fill=\"#222222\">Frame time, " +
           timeSource + " (ms, log scale)</text>\n" +
           "<text x=\"0\" y=\"0\" transform=\"translate(" + px(26.0) + " " +
           px(kPlotTop + kPlotHeight / 2.0) +
           ") rotate(-90)\" text-anchor=\"middle\" font-size=\"13.5\" fill=\"#222222\">Error, "
           "SMAPE (unitless, log scale)</text>\n";
}

// A point's marker inside its <g>, and the group's end: a hollow one when its SMAPE was clamped.
std::string pointMarkerEnd(const Style& style, bool clamped) {
    const std::string paint =
        clamped ? std::string("fill=\"#ffffff\" stroke=\"") + style.colour +
                      "\" stroke-width=\"1.8\""
                : std::string("fill=\"") + style.colour +
                      "\" fill-opacity=\"0.9\" stroke=\"#ffffff\" stroke-width=\"0.8\"";
    return markerShape(style.shape, kMarkerRadius, paint) + "</g>\n";
}

// An open ring around a marker: a failed result (overall chart), a point on the Pareto front
// (case chart).
struct Ring {
    double scale; // of kMarkerRadius
    const char* stroke;
    const char* strokeWidth;
};
constexpr Ring kFailedRing = {1.9, "#d00000", "1.6"};
constexpr Ring kParetoRing = {1.7, "#111111", "1.4"};

// `centre`: empty (the origin of the enclosing group) or "cx=\"..\" cy=\"..\" ".
std::string ringSvg(const Ring& ring, const std::string& centre) {
    return "<circle " + centre + "r=\"" + px(kMarkerRadius * ring.scale) +
           "\" fill=\"none\" stroke=\"" + ring.stroke + "\" stroke-width=\"" + ring.strokeWidth +
           "\"/>";
}

// The legend right of the plot: a bold title, a marker and label per series in the colours of
// presetStyle, then, when `ringLabel` is not null, the ring and what it marks.
std::string legendSvg(const char* title, const std::vector<std::string>& labels, const Ring& ring,
                      const char* ringLabel) {
    std::string svg;
    double ly = kPlotTop + 8.0;
    svg += "<text x=\"" + px(kLegendLeft) + "\" y=\"" + px(ly) +
           "\" font-size=\"13\" font-weight=\"bold\" fill=\"#222222\">" + title + "</text>\n";
    ly += 22.0;
    for (size_t i = 0; i < labels.size(); ++i, ly += 20.0) {
        const Style style = presetStyle(i);
        svg += "<g transform=\"translate(" + px(kLegendLeft + 8.0) + " " + px(ly - 4.0) + ")\">" +
               markerShape(style.shape, kMarkerRadius,
                           std::string("fill=\"") + style.colour + "\" stroke=\"#ffffff\"") +
               "</g>";
        svg += "<text x=\"" + px(kLegendLeft + 22.0) + "\" y=\"" + px(ly) +
               "\" font-size=\"12.5\" fill=\"#222222\">" + escapeMarkup(labels[i]) + "</text>\n";
    }
    if (ringLabel) {
        ly += 6.0;
        svg += ringSvg(ring, "cx=\"" + px(kLegendLeft + 8.0) + "\" cy=\"" + px(ly - 4.0) + "\" ");
        svg += "<text x=\"" + px(kLegendLeft + 22.0) + "\" y=\"" + px(ly) +
               "\" font-size=\"12.5\" fill=\"#222222\">" + ringLabel + "</text>\n";
    }
    return svg;
}

// The notes under the x-axis title, one line each.
std::string notesSvg(const std::vector<std::string>& notes) {
    std::string svg;
    double ny = kNotesTop;
    for (const std::string& note : notes) {
        svg += "<text x=\"" + px(kPlotLeft) + "\" y=\"" + px(ny) +
               "\" font-size=\"12\" font-style=\"italic\" fill=\"#8a4b00\">Note: " +
               escapeMarkup(note) + "</text>\n";
        ny += kNoteHeight;
    }
    return svg;
}

} // namespace

std::string speedAccuracySvg(const RunResult& run) {
    std::vector<std::string> presets;
    std::vector<Point> points;
    size_t noTime = 0, nanError = 0;
    double minPositiveSmape = std::numeric_limits<double>::infinity();
    for (const CaseResult& c : run.cases) {
        if (std::isfinite(c.smape) && c.smape > 0.0)
            minPositiveSmape = std::min(minPositiveSmape, c.smape);
    }
    const double floorSmape = smapeFloor(minPositiveSmape);
    size_t skipped = 0;
    for (const CaseResult& c : run.cases) {
        if (!c.skipReason.empty()) {
            ++skipped;
            continue;
        }
        double ms = 0.0;
        bool cpuTime = false;
        if (!frameTime(c, &ms, &cpuTime)) {
            ++noTime;
            continue;
        }
        if (std::isnan(c.smape)) {
            ++nanError;
            continue;
        }
        points.push_back(makePoint(c, ms, cpuTime, floorSmape, seriesIndex(&presets, c.preset)));
    }

    LogAxis x, y;
    fitAxes(points, &x, &y);

    size_t clampedCount = 0, failedCount = 0;
    for (const Point& p : points) {
        clampedCount += p.clamped;
        failedCount += !p.result->passed;
    }
    const size_t cpuCount = cpuTimeCount(points);
    std::vector<std::string> notes;
    if (points.empty()) notes.push_back("No case has both a frame time and a SMAPE to show.");
    if (clampedCount)
        notes.push_back(plural(clampedCount, "result", "results") +
                        " with SMAPE ≤ 0 drawn hollow at the floor " + numberText(floorSmape, 3) +
                        " (a log scale has no zero).");
    addCpuTimeNote(cpuCount, points.size(), &notes);
    if (noTime)
        notes.push_back(plural(noTime, "result", "results") +
                        " not shown: no frame time (GPU or CPU) was measured.");
    if (nanError)
        notes.push_back(plural(nanError, "result", "results") + " not shown: SMAPE is NaN.");
    if (skipped)
        notes.push_back(plural(skipped, "result", "results") +
                        " not shown: skipped (the method cannot render the case).");

    // The legend: the presets and the failed ring.
    std::string svg = documentStart(chartHeight(presets.size() + 2, notes.size()));

    // Title and what the run was.
    svg += "<text x=\"" + px(kPlotLeft) +
           "\" y=\"30\" font-size=\"19\" font-weight=\"bold\" "
           "fill=\"#111111\">Speed vs. accuracy</text>\n";
    // Its own element, right-aligned: simple renderers misplace a <tspan> after bold text.
    svg += "<text x=\"" + px(kPlotLeft + kPlotWidth) +
           "\" y=\"30\" text-anchor=\"end\" font-size=\"12.5\" font-style=\"italic\" "
           "fill=\"#666666\">lower left is better: faster and more accurate</text>\n";
    size_t failedResults = 0;
    for (const CaseResult& c : run.cases)
        failedResults += !c.passed;
    // Two lines: a device name alone can fill the chart's width.
    std::string machine = run.backend.empty() ? "backend ?" : run.backend;
    if (!run.device.empty()) machine += " on " + run.device;
    std::string summary;
    if (!run.tyndallVersion.empty()) summary += "Tyndall " + run.tyndallVersion + " · ";
    if (!run.startedAt.empty()) summary += run.startedAt + " · ";
    summary += plural(run.cases.size(), "result", "results") + ", " +
               std::to_string(failedResults) + " failed";
    svg += "<text x=\"" + px(kPlotLeft) + "\" y=\"48\" font-size=\"11.5\" fill=\"#555555\">" +
           escapeMarkup(machine) + "</text>\n";
    svg += "<text x=\"" + px(kPlotLeft) + "\" y=\"63\" font-size=\"11.5\" fill=\"#555555\">" +
           escapeMarkup(summary) + "</text>\n";

    svg += gridSvg(x, y);
    svg += axisTitlesSvg(cpuCount, points.size());

    // Points, in the order of the results: the ring of a failed one is open, hiding nothing.
    for (const Point& p : points) {
        const CaseResult& c = *p.result;
        const std::string tooltip = c.caseName + " (" + c.preset + "): " + numberText(p.ms) +
                                    " ms " + (p.cpuTime ? "CPU" : "GPU") + ", SMAPE " +
                                    numberText(c.smape) + (c.passed ? ", passed" : ", FAILED");
        svg += "<g class=\"point\" data-case=\"" + escapeMarkup(c.caseName) + "\" data-preset=\"" +
               escapeMarkup(c.preset) + "\" data-ms=\"" + numberText(p.ms, 17) +
               "\" data-smape=\"" + numberText(c.smape, 17) + "\" transform=\"translate(" +
               px(x.position(p.ms)) + " " + px(y.position(p.smape)) + ")\"><title>" +
               escapeMarkup(tooltip) + "</title>";
        if (!c.passed) svg += ringSvg(kFailedRing, "");
        svg += pointMarkerEnd(presetStyle(p.series), p.clamped);
    }

    std::vector<std::string> labels;
    for (const std::string& preset : presets)
        labels.push_back(preset.empty() ? "(no preset)" : cutName(preset));
    svg += legendSvg("Preset", labels, kFailedRing, failedCount ? "failed a tolerance" : nullptr);
    svg += notesSvg(notes);
    svg += "</svg>\n";
    return svg;
}

std::string speedAccuracyCaseSvg(const RunResult& run, const std::string& caseName) {
    std::vector<std::string> methods;
    std::vector<Point> points;
    std::vector<std::string> skips;
    double minPositiveSmape = std::numeric_limits<double>::infinity();
    for (const CaseResult& c : run.cases)
        if (c.caseName == caseName && c.skipReason.empty() && std::isfinite(c.smape) &&
            c.smape > 0.0)
            minPositiveSmape = std::min(minPositiveSmape, c.smape);
    const double floorSmape = smapeFloor(minPositiveSmape);
    size_t unusable = 0;
    for (const CaseResult& c : run.cases) {
        if (c.caseName != caseName) continue;
        if (!c.skipReason.empty()) {
            skips.push_back(c.method + ": skipped, " + c.skipReason);
            continue;
        }
        double ms = 0.0;
        bool cpuTime = false;
        if (!frameTime(c, &ms, &cpuTime) || std::isnan(c.smape)) {
            ++unusable;
            continue;
        }
        points.push_back(makePoint(c, ms, cpuTime, floorSmape, seriesIndex(&methods, c.method)));
    }
    // The Pareto front: no other point at least as good in both and better in one.
    for (Point& p : points) {
        p.pareto = true;
        for (const Point& q : points)
            if (&q != &p && q.ms <= p.ms && q.smape <= p.smape &&
                (q.ms < p.ms || q.smape < p.smape))
                p.pareto = false;
    }

    LogAxis x, y;
    fitAxes(points, &x, &y);

    std::vector<std::string> notes;
    const size_t cpuCount = cpuTimeCount(points);
    if (points.empty()) notes.push_back("No result of this case has a frame time and a SMAPE.");
    addCpuTimeNote(cpuCount, points.size(), &notes);
    if (unusable)
        notes.push_back(plural(unusable, "result", "results") +
                        " not shown: no frame time or a NaN SMAPE.");
    for (const std::string& skip : skips)
        notes.push_back(skip);

    // The legend: the methods and the Pareto ring, a row to spare.
    std::string svg = documentStart(chartHeight(methods.size() + 3, notes.size()));
    svg += "<text x=\"" + px(kPlotLeft) +
           "\" y=\"30\" font-size=\"19\" font-weight=\"bold\" fill=\"#111111\">" +
           escapeMarkup(caseName) + ": speed vs. accuracy per method</text>\n";
    svg += "<text x=\"" + px(kPlotLeft) +
           "\" y=\"52\" font-size=\"11.5\" fill=\"#555555\">lower left is better; grey "
           "staircase: the Pareto front (no result faster and more accurate)</text>\n";
    svg += gridSvg(x, y);
    svg += axisTitlesSvg(cpuCount, points.size());

    // The front as a staircase: sorted by time, each point's error holds until the next one.
    std::vector<const Point*> front;
    for (const Point& p : points)
        if (p.pareto) front.push_back(&p);
    std::sort(front.begin(), front.end(),
              [](const Point* a, const Point* b) { return a->ms < b->ms; });
    if (!front.empty()) {
        std::string d = "M" + px(x.position(front[0]->ms)) + " " + px(y.position(front[0]->smape));
        for (size_t i = 1; i < front.size(); ++i)
            d += " L" + px(x.position(front[i]->ms)) + " " + px(y.position(front[i - 1]->smape)) +
                 " L" + px(x.position(front[i]->ms)) + " " + px(y.position(front[i]->smape));
        d += " L" + px(kPlotLeft + kPlotWidth) + " " + px(y.position(front.back()->smape));
        svg += "<path class=\"pareto-front\" d=\"" + d +
               "\" fill=\"none\" stroke=\"#bdbdbd\" stroke-width=\"7\" "
               "stroke-linejoin=\"round\" stroke-opacity=\"0.8\"/>\n";
    }
    // One line per method through its points in result order.
    for (size_t m = 0; m < methods.size(); ++m) {
        std::string d;
        for (const Point& p : points)
            if (p.series == m)
                d += (d.empty() ? "M" : " L") + px(x.position(p.ms)) + " " +
                     px(y.position(p.smape));
        svg += "<path class=\"method-curve\" data-method=\"" + escapeMarkup(methods[m]) +
               "\" d=\"" + d + "\" fill=\"none\" stroke=\"" + presetStyle(m).colour +
               "\" stroke-width=\"1.6\"/>\n";
    }
    for (const Point& p : points) {
        const CaseResult& c = *p.result;
        const std::string tooltip = c.preset + " (" + c.method + "): " + numberText(p.ms) + " ms " +
                                    (p.cpuTime ? "CPU" : "GPU") + ", SMAPE " +
                                    numberText(c.smape) + (p.pareto ? ", on the Pareto front" : "");
        svg += "<g class=\"point\" data-method=\"" + escapeMarkup(c.method) + "\" data-preset=\"" +
               escapeMarkup(c.preset) + "\" data-pareto=\"" + (p.pareto ? "1" : "0") +
               "\" data-ms=\"" + numberText(p.ms, 17) + "\" data-smape=\"" +
               numberText(c.smape, 17) + "\" transform=\"translate(" + px(x.position(p.ms)) + " " +
               px(y.position(p.smape)) + ")\"><title>" + escapeMarkup(tooltip) + "</title>";
        if (p.pareto) svg += ringSvg(kParetoRing, "");
        svg += pointMarkerEnd(presetStyle(p.series), p.clamped);
    }

    std::vector<std::string> labels;
    for (const std::string& method : methods)
        labels.push_back(cutName(method));
    svg += legendSvg("Method", labels, kParetoRing,
                     front.empty() ? nullptr : "on the Pareto front");
    svg += notesSvg(notes);
    svg += "</svg>\n";
    return svg;
}

bool writeSpeedAccuracySvg(const std::string& path, const RunResult& run, std::string* error) {
    return writeTextFile(path, speedAccuracySvg(run), error);
}

} // namespace tyndall::report
