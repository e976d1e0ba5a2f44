#include "scaling_sweep.h"

#include <algorithm>
#include <cmath>

#include "aligned_table.h"
#include "json_array.h"

namespace tyndall::bench {
namespace {

using report::json::Value;

std::string fixed(double v, int decimals) {
    if (!std::isfinite(v)) return "n/a";
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return text;
}

Value number(double v) { return std::isfinite(v) ? Value::fromNumber(v) : Value::null(); }

} // namespace

const char* sweepAxisName(SweepAxis axis) {
    switch (axis) {
    case SweepAxis::Resolution: return "resolution";
    case SweepAxis::Shadow: return "shadow";
    case SweepAxis::Lights: return "lights";
    }
    return "resolution";
}

bool parseSweepAxis(const std::string& name, SweepAxis* axis) {
    for (SweepAxis a : {SweepAxis::Resolution, SweepAxis::Shadow, SweepAxis::Lights})
        if (name == sweepAxisName(a)) {
            *axis = a;
            return true;
        }
    return false;
}

PowerFit fitPowerLaw(const std::vector<double>& x, const std::vector<double>& y) {
    PowerFit fit{NAN, NAN};
    std::vector<double> lx, ly;
    for (size_t i = 0; i < x.size() && i < y.size(); ++i) {
        if (std::isnan(y[i])) continue; // not measured at this point
        if (!(x[i] > 0.0) || !(y[i] > 0.0) || !std::isfinite(x[i]) || !std::isfinite(y[i]))
            return fit;
        lx.push_back(std::log(x[i]));
        ly.push_back(std::log(y[i]));
    }
    const size_t n = lx.size();
    if (n < 2) return fit;
    double mx = 0.0, my = 0.0;
    for (size_t i = 0; i < n; ++i)
        mx += lx[i], my += ly[i];
    mx /= double(n), my /= double(n);
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (size_t i = 0; i < n; ++i) {
        sxx += (lx[i] - mx) * (lx[i] - mx);
        sxy += (lx[i] - mx) * (ly[i] - my);
        syy += (ly[i] - my) * (ly[i] - my);
    }
    if (!(sxx > 0.0)) return fit;
    fit.exponent = sxy / sxx;
    // Equal times everywhere lie on the line exactly (exponent 0).
    fit.r2 = syy > 0.0 ? (sxy * sxy) / (sxx * syy) : 1.0;
    return fit;
}

void fitSweep(SweepResult* sweep) {
    for (SweepSeries& s : sweep->series)
        s.fit = fitPowerLaw(sweep->x, s.hostMs);
}

void printSweeps(FILE* out, const std::vector<SweepResult>& sweeps, uint32_t repeat) {
    for (const SweepResult& sweep : sweeps) {
        std::fprintf(out, "\nSweep %s: %s (%s). Host ms, medians of %u interleaved frames; "
                          "exponent: least squares of log(host ms) on log(%s)\n",
                     sweepAxisName(sweep.axis), sweep.caseName.c_str(), sweep.scene.c_str(),
                     repeat, sweep.xName.c_str());
        std::vector<std::vector<std::string>> rows;
        std::vector<std::string> header = {"method"};
        header.insert(header.end(), sweep.points.begin(), sweep.points.end());
        header.push_back("exponent");
        header.push_back("r2");
        rows.push_back(header);
        for (const SweepSeries& s : sweep.series) {
            std::vector<std::string> r = {s.method};
            for (double ms : s.hostMs)
                r.push_back(fixed(ms, ms < 100.0 ? 2 : 0));
            r.push_back(fixed(s.fit.exponent, 2));
            r.push_back(fixed(s.fit.r2, 3));
            rows.push_back(r);
        }
        std::vector<std::string> ref = {"(reference pass)"};
        for (double ms : sweep.referenceHostMs)
            ref.push_back(fixed(ms, ms < 100.0 ? 2 : 0));
        const PowerFit refFit = fitPowerLaw(sweep.x, sweep.referenceHostMs);
        ref.push_back(fixed(refFit.exponent, 2));
        ref.push_back(fixed(refFit.r2, 3));
        rows.push_back(ref);
        printAligned(out, rows);
        for (const SweepSeries& s : sweep.series)
            std::fprintf(out, "exponent %s %s: %s (r2 %s)\n", sweepAxisName(sweep.axis),
                         s.method.c_str(), fixed(s.fit.exponent, 2).c_str(),
                         fixed(s.fit.r2, 3).c_str());
    }
}

Value sweepsJson(const std::vector<SweepResult>& sweeps) {
    Value all = Value::makeArray();
    for (const SweepResult& sweep : sweeps) {
        Value v = Value::makeObject();
        v.add("axis", Value::fromString(sweepAxisName(sweep.axis)));
        v.add("case", Value::fromString(sweep.caseName));
        v.add("scene", Value::fromString(sweep.scene));
        v.add("x", Value::fromString(sweep.xName));
        Value points = Value::makeArray();
        for (size_t i = 0; i < sweep.points.size(); ++i) {
            Value p = Value::makeObject();
            p.add("label", Value::fromString(sweep.points[i]));
            p.add("x", number(sweep.x[i]));
            p.add("referenceHostMs",
                  number(i < sweep.referenceHostMs.size() ? sweep.referenceHostMs[i] : NAN));
            points.array.push_back(p);
        }
        v.add("points", points);
        const auto series = [](const SweepSeries& s) {
            Value sv = Value::makeObject();
            sv.add("method", Value::fromString(s.method));
            sv.add("hostMs", arrayOf(s.hostMs, number));
            sv.add("exponent", number(s.fit.exponent));
            sv.add("r2", number(s.fit.r2));
            return sv;
        };
        v.add("series", arrayOf(sweep.series, series));
        all.array.push_back(v);
    }
    return all;
}

} // namespace tyndall::bench
