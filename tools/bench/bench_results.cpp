#include "bench_results.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "json.h" // conformance/report's writer (see tools/CMakeLists.txt)

namespace tyndall::bench {
namespace {

using report::json::Value;

// NaN ranks above everything: a case without a figure must not pass for the best one.
bool lessNanLast(double a, double b) {
    if (std::isnan(a)) return false;
    if (std::isnan(b)) return true;
    return a < b;
}

void rankCases(std::vector<CaseFigure> figures, CaseFigure* median, CaseFigure* worst) {
    if (figures.empty()) return;
    std::stable_sort(figures.begin(), figures.end(), [](const CaseFigure& a, const CaseFigure& b) {
        return lessNanLast(a.value, b.value);
    });
    *median = figures[(figures.size() - 1) / 2];
    *worst = figures.back();
}

std::string fixed(double v, int decimals) {
    if (!std::isfinite(v)) return "n/a";
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return text;
}

std::string count(bool valid, uint64_t v) {
    return valid ? std::to_string(v) : "n/a";
}

// One aligned row: the first column left-aligned to `nameWidth`, the rest right-aligned.
void row(FILE* out, size_t nameWidth, const std::vector<std::string>& cells,
         const std::vector<int>& widths) {
    std::fprintf(out, "%-*s", int(nameWidth), cells[0].c_str());
    for (size_t i = 1; i < cells.size(); ++i)
        std::fprintf(out, " %*s", widths[i], cells[i].c_str());
    std::fputc('\n', out);
}

Value number(double v) {
    return Value::fromNumber(v); // NaN and ±Inf are written as null
}

Value figure(const CaseFigure& f) {
    Value v = Value::makeObject();
    v.add("case", Value::fromString(f.name));
    v.add("value", number(f.value));
    return v;
}

} // namespace

std::vector<PresetSummary> summarize(const BenchRun& run) {
    std::vector<Quality> order;
    for (const CaseResult& c : run.cases)
        for (const PresetResult& p : c.presets)
            if (std::find(order.begin(), order.end(), p.preset) == order.end())
                order.push_back(p.preset);
    std::vector<PresetSummary> summary;
    for (Quality q : order) {
        PresetSummary s;
        s.preset = q;
        std::vector<CaseFigure> ratios, smapes, p99s;
        for (const CaseResult& c : run.cases)
            for (const PresetResult& p : c.presets)
                if (p.preset == q) {
                    ratios.push_back({c.name, p.ratio});
                    smapes.push_back({c.name, p.error.smape});
                    p99s.push_back({c.name, p.error.relErrorP99});
                }
        s.cases = uint32_t(ratios.size());
        rankCases(ratios, &s.medianRatio, &s.worstRatio);
        rankCases(smapes, &s.medianSmape, &s.worstSmape);
        rankCases(p99s, &s.medianP99, &s.worstP99);
        summary.push_back(s);
    }
    return summary;
}

void printTable(FILE* out, const BenchRun& run, const std::vector<PresetSummary>& summary) {
    size_t nameWidth = 4;
    for (const CaseResult& c : run.cases)
        nameWidth = std::max(nameWidth, c.name.size() + 1 + std::to_string(c.width).size() + 1 +
                                            std::to_string(c.height).size());
    const std::vector<std::string> header = {
        "case",     "preset",  "begin ms", "volume ms", "f&c ms", "total ms",
        "host ms",  "ratio",   "host ratio", "clip in", "clip out", "VS inv",
        "FS inv",   "FS/px",   "SMAPE %",  "p99 %"};
    std::vector<int> widths(header.size());
    for (size_t i = 0; i < header.size(); ++i)
        widths[i] = std::max(int(header[i].size()), i == 1 ? 9 : i >= 8 && i <= 12 ? 9 : 7);
    std::fprintf(out, "\nGPU stage and host times: medians of %u frames (after %u warm-up), "
                      "ratio = total / one full-screen reference pass\n",
                 run.repeat, run.warmup);
    std::fprintf(out, "host load average (1 min): %s before, %s after\n",
                 fixed(run.loadBefore, 2).c_str(), fixed(run.loadAfter, 2).c_str());
    row(out, nameWidth, header, widths);
    for (const CaseResult& c : run.cases) {
        const std::string name =
            c.name + " " + std::to_string(c.width) + "x" + std::to_string(c.height);
        const double refMs = c.referenceGpuValid ? c.referenceMs : NAN;
        row(out, nameWidth,
            {name, "reference", "-", "-", "-", fixed(refMs, 2), fixed(c.referenceHostMs, 2),
             fixed(c.referenceGpuValid ? 1.0 : NAN, 2), "1.00", "-", "-", "-", "-", "-", "-", "-"},
            widths);
        for (const PresetResult& p : c.presets) {
            const bool gpu = p.gpuValid;
            const double pixels = double(c.width) * double(c.height);
            row(out, nameWidth,
                {"", toString(p.preset), fixed(gpu ? p.beginMs : NAN, 2),
                 fixed(gpu ? p.renderVolumeMs : NAN, 2), fixed(gpu ? p.filterCompositeMs : NAN, 2),
                 fixed(gpu ? p.totalMs : NAN, 2), fixed(p.hostMs, 2), fixed(p.ratio, 2),
                 fixed(p.hostRatio, 2), count(p.counts.valid, p.counts.clippingInvocations),
                 count(p.counts.valid, p.counts.clippingPrimitives),
                 count(p.counts.valid, p.counts.vertexInvocations),
                 count(p.counts.valid, p.counts.fragmentInvocations),
                 fixed(p.counts.valid ? double(p.counts.fragmentInvocations) / pixels : NAN, 2),
                 fixed(100.0 * p.error.smape, 3), fixed(100.0 * p.error.relErrorP99, 2)},
                widths);
        }
    }

    if (summary.empty()) return;
    std::fprintf(out, "\nSummary per preset over the cases (median: the case at rank (n-1)/2; "
                      "worst: the largest)\n");
    const std::vector<std::string> sumHeader = {"preset", "cases", "median ratio", "worst ratio",
                                                "median SMAPE %", "worst SMAPE %",
                                                "median p99 %", "worst p99 %"};
    auto cell = [](const CaseFigure& f, double scale, int decimals) {
        return fixed(scale * f.value, decimals) + " (" + f.name + ")";
    };
    std::vector<std::vector<std::string>> rows;
    for (const PresetSummary& s : summary)
        rows.push_back({toString(s.preset), std::to_string(s.cases), cell(s.medianRatio, 1.0, 2),
                        cell(s.worstRatio, 1.0, 2), cell(s.medianSmape, 100.0, 3),
                        cell(s.worstSmape, 100.0, 3), cell(s.medianP99, 100.0, 2),
                        cell(s.worstP99, 100.0, 2)});
    std::vector<int> sumWidths(sumHeader.size());
    for (size_t i = 0; i < sumHeader.size(); ++i) {
        sumWidths[i] = int(sumHeader[i].size());
        for (const auto& r : rows)
            sumWidths[i] = std::max(sumWidths[i], int(r[i].size()));
    }
    row(out, size_t(sumWidths[0]), sumHeader, sumWidths);
    for (const auto& r : rows)
        row(out, size_t(sumWidths[0]), r, sumWidths);
}

bool writeJson(const std::string& path, const BenchRun& run,
               const std::vector<PresetSummary>& summary, std::string* error) {
    Value doc = Value::makeObject();
    doc.add("format", Value::fromString("tyndall-bench"));
    doc.add("formatVersion", Value::fromUnsigned(1));
    doc.add("command", Value::fromString(run.command));
    doc.add("device", Value::fromString(run.device));
    doc.add("size", Value::fromString(run.size));
    doc.add("repeat", Value::fromUnsigned(run.repeat));
    doc.add("warmup", Value::fromUnsigned(run.warmup));
    doc.add("pipelineStatistics", Value::fromBool(run.statistics));
    doc.add("loadAverageBefore", number(run.loadBefore));
    doc.add("loadAverageAfter", number(run.loadAfter));
    Value cases = Value::makeArray();
    for (const CaseResult& c : run.cases) {
        Value cv = Value::makeObject();
        cv.add("name", Value::fromString(c.name));
        cv.add("width", Value::fromUnsigned(c.width));
        cv.add("height", Value::fromUnsigned(c.height));
        cv.add("truthSource", Value::fromString(c.truthSource));
        cv.add("truthSeconds", number(c.truthSeconds));
        cv.add("eps", number(c.eps));
        Value ref = Value::makeObject();
        ref.add("gpuMs", number(c.referenceGpuValid ? c.referenceMs : NAN));
        ref.add("hostMs", number(c.referenceHostMs));
        cv.add("reference", ref);
        Value presets = Value::makeArray();
        for (const PresetResult& p : c.presets) {
            Value pv = Value::makeObject();
            pv.add("preset", Value::fromString(toString(p.preset)));
            pv.add("frames", Value::fromUnsigned(p.frames));
            pv.add("beginMs", number(p.gpuValid ? p.beginMs : NAN));
            pv.add("renderVolumeMs", number(p.gpuValid ? p.renderVolumeMs : NAN));
            pv.add("filterCompositeMs", number(p.gpuValid ? p.filterCompositeMs : NAN));
            pv.add("totalMs", number(p.gpuValid ? p.totalMs : NAN));
            pv.add("hostMs", number(p.hostMs));
            pv.add("ratio", number(p.ratio));
            pv.add("hostRatio", number(p.hostRatio));
            Value counts = Value::makeObject();
            if (p.counts.valid) {
                const PipelineCounts& n = p.counts;
                counts.add("vertexShaderInvocations", Value::fromUnsigned(n.vertexInvocations));
                counts.add("clippingInvocations", Value::fromUnsigned(n.clippingInvocations));
                counts.add("clippingPrimitives", Value::fromUnsigned(n.clippingPrimitives));
                counts.add("fragmentShaderInvocations", Value::fromUnsigned(n.fragmentInvocations));
            }
            pv.add("pipelineStatistics", p.counts.valid ? counts : Value::null());
            Value err = Value::makeObject();
            err.add("smape", number(p.error.smape));
            err.add("relErrorP99", number(p.error.relErrorP99));
            err.add("relMse", number(p.error.relMse));
            err.add("maxAbsError", number(p.error.maxAbsError));
            err.add("nonFiniteCount", Value::fromUnsigned(p.error.nonFiniteCount));
            pv.add("inScatterError", err);
            presets.array.push_back(pv);
        }
        cv.add("presets", presets);
        if (!c.peers.empty() || !c.peerSkips.empty()) cv.add("peers", peersJson(c));
        cases.array.push_back(cv);
    }
    doc.add("cases", cases);
    Value sums = Value::makeArray();
    for (const PresetSummary& s : summary) {
        Value sv = Value::makeObject();
        sv.add("preset", Value::fromString(toString(s.preset)));
        sv.add("cases", Value::fromUnsigned(s.cases));
        sv.add("medianRatio", figure(s.medianRatio));
        sv.add("worstRatio", figure(s.worstRatio));
        sv.add("medianSmape", figure(s.medianSmape));
        sv.add("worstSmape", figure(s.worstSmape));
        sv.add("medianRelErrorP99", figure(s.medianP99));
        sv.add("worstRelErrorP99", figure(s.worstP99));
        sums.array.push_back(sv);
    }
    doc.add("summary", sums);
    if (!run.sweeps.empty()) doc.add("sweeps", sweepsJson(run.sweeps));

    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file << report::json::write(doc) << '\n';
    file.close();
    if (!file) {
        if (error) *error = "cannot write '" + path + "'";
        return false;
    }
    return true;
}

} // namespace tyndall::bench
