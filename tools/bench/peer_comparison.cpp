#include "peer_comparison.h"

#include <algorithm>
#include <cmath>

#include "aligned_table.h"
#include "bench_results.h"
#include "json_array.h"

namespace tyndall::bench {
namespace {

using report::json::Value;

constexpr peers::PeerMethod kMethods[] = {peers::PeerMethod::RayMarch, peers::PeerMethod::Froxel};
// The goals of docs/benchmark.md: at equal or lower error Tyndall's High is at least 30 times
// faster than the ray march on the median case, and on every case some preset at a lower error
// than a 64-step march is at least 3 times faster than it.
constexpr double kMedianHighGoal = 30.0;
constexpr double kMarch64Goal = 3.0;
// "Equal" error: within 1 % of the preset's SMAPE, the figures agreeing to two digits. Where both
// sit at the reference's own rounding floor (half precision: a SMAPE of ~1e-4 on an unshadowed
// case) they differ in the fifth digit by chance, and neither is more accurate.
constexpr double kEqualError = 1.01;

std::string fixed(double v, int decimals) {
    if (!std::isfinite(v)) return "n/a";
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return text;
}

std::string percent(double v) {
    if (!std::isfinite(v)) return "n/a";
    char text[64];
    std::snprintf(text, sizeof text, v < 1e-4 ? "%.2e" : "%.4g", 100.0 * v);
    return text;
}

bool hasMethod(const CaseResult& c, peers::PeerMethod m) {
    for (const PeerResult& p : c.peers)
        if (p.setting.method == m) return true;
    return false;
}

const PeerResult* march64(const CaseResult& c) {
    for (const PeerResult& p : c.peers)
        if (p.setting.method == peers::PeerMethod::RayMarch && p.setting.steps == 64) return &p;
    return nullptr;
}

// The cheapest preset (host time) whose SMAPE is at most the 64-step march's (equal: within 1 %,
// as above; where the march is exact, unshadowed or without a medium, no preset can be lower),
// and march64 / it.
struct BelowMarch64 {
    const PresetResult* preset = nullptr;
    double ratio = NAN;
};
BelowMarch64 belowMarch64(const CaseResult& c) {
    BelowMarch64 b;
    const PeerResult* m = march64(c);
    if (!m) return b;
    for (const PresetResult& p : c.presets)
        if (p.error.smape <= m->error.smape * kEqualError &&
            (!b.preset || p.hostMs < b.preset->hostMs))
            b.preset = &p;
    if (b.preset) b.ratio = m->hostMs / b.preset->hostMs;
    return b;
}

} // namespace

PeerMatch matchPreset(const CaseResult& c, size_t preset, peers::PeerMethod method) {
    PeerMatch m;
    const PresetResult& p = c.presets[preset];
    for (const PeerResult& r : c.peers) {
        if (r.setting.method != method) continue;
        if (!m.finest || r.error.smape < m.finest->error.smape) m.finest = &r;
        if (r.error.smape <= p.error.smape * kEqualError &&
            (!m.match || r.hostMs < m.match->hostMs))
            m.match = &r;
    }
    const PeerResult* used = m.match ? m.match : m.finest;
    m.timeRatio = used && p.hostMs > 0.0 ? used->hostMs / p.hostMs : NAN;
    return m;
}

void printPeerTables(FILE* out, const BenchRun& run) {
    bool any = false;
    for (const CaseResult& c : run.cases)
        any = any || !c.peers.empty() || !c.peerSkips.empty();
    if (!any) return;

    std::fprintf(out, "\nPeer methods: host time of the method's passes (vkQueueSubmit to the "
                      "fence), medians of %u frames, interleaved with the presets' frames; host "
                      "ratio = host ms / one full-screen reference pass's host ms\n",
                 run.repeat);
    std::vector<std::vector<std::string>> rows = {
        {"case", "setting", "host ms", "host ratio", "SMAPE %", "p99 %", "NaN/Inf"}};
    std::vector<std::string> skips;
    for (const CaseResult& c : run.cases) {
        const std::string name =
            c.name + " " + std::to_string(c.width) + "x" + std::to_string(c.height);
        bool first = true;
        for (const PeerResult& p : c.peers) {
            rows.push_back({first ? name : "", p.label, fixed(p.hostMs, 2), fixed(p.hostRatio, 2),
                            percent(p.error.smape), percent(p.error.relErrorP99),
                            std::to_string(p.error.nonFiniteCount)});
            first = false;
        }
        for (const PeerSkip& s : c.peerSkips)
            skips.push_back(name + " " + s.method + ": skipped, " + s.reason);
    }
    printAligned(out, rows);
    for (const std::string& skip : skips)
        std::fprintf(out, "%s\n", skip.c_str());

    std::fprintf(out, "\nTyndall against the peers at equal or lower error: per preset, the "
                      "cheapest setting of each peer with SMAPE <= the preset's; equal: within "
                      "1 %% of it; time ratio = peer host ms / preset host ms (> 1: Tyndall "
                      "faster). '>=' where no "
                      "setting of the ladder reaches the preset's error: the finest one's ratio, "
                      "a lower bound\n");
    rows = {{"case", "preset", "host ms", "ratio to pass", "SMAPE %"}};
    for (peers::PeerMethod m : kMethods) {
        const std::string name = peers::methodName(m);
        rows[0].push_back(name + " at <= error");
        rows[0].push_back(name + " SMAPE %");
        rows[0].push_back(name + "/tyndall");
    }
    for (const CaseResult& c : run.cases) {
        if (c.peers.empty()) continue;
        const std::string name =
            c.name + " " + std::to_string(c.width) + "x" + std::to_string(c.height);
        for (size_t i = 0; i < c.presets.size(); ++i) {
            const PresetResult& p = c.presets[i];
            std::vector<std::string> r = {i == 0 ? name : "", toString(p.preset),
                                          fixed(p.hostMs, 2), fixed(p.hostRatio, 2),
                                          percent(p.error.smape)};
            for (peers::PeerMethod m : kMethods) {
                if (!hasMethod(c, m)) {
                    r.insert(r.end(), {"-", "-", "-"});
                    continue;
                }
                const PeerMatch match = matchPreset(c, i, m);
                if (match.match)
                    r.insert(r.end(), {match.match->label, percent(match.match->error.smape),
                                       fixed(match.timeRatio, 2)});
                else
                    r.insert(r.end(), {"none (" + match.finest->label + ")",
                                       percent(match.finest->error.smape),
                                       ">= " + fixed(match.timeRatio, 2)});
            }
            rows.push_back(r);
        }
    }
    printAligned(out, rows);

    // The goals.
    std::vector<std::pair<double, std::string>> highRatios; // march at <= High's error / High
    bool highBound = false;
    std::vector<std::string> march64Misses, peerWins;
    size_t march64Cases = 0;
    for (const CaseResult& c : run.cases) {
        for (size_t i = 0; i < c.presets.size(); ++i) {
            for (peers::PeerMethod m : kMethods) {
                if (!hasMethod(c, m)) continue;
                const PeerMatch match = matchPreset(c, i, m);
                if (match.match && match.timeRatio < 1.0)
                    peerWins.push_back(c.name + " " + toString(c.presets[i].preset) + ": " +
                                       match.match->label + " " + fixed(match.timeRatio, 2) +
                                       " of the time at SMAPE " +
                                       percent(match.match->error.smape) + " % <= " +
                                       percent(c.presets[i].error.smape) + " %");
                if (m == peers::PeerMethod::RayMarch &&
                    c.presets[i].preset == Quality::High) {
                    highRatios.push_back({match.timeRatio, c.name});
                    highBound = highBound || !match.match;
                }
            }
        }
        if (march64(c)) {
            ++march64Cases;
            const BelowMarch64 b = belowMarch64(c);
            if (!b.preset)
                march64Misses.push_back(c.name + ": no preset at or below march 64's SMAPE " +
                                        percent(march64(c)->error.smape) + " %");
            else if (!(b.ratio >= kMarch64Goal))
                march64Misses.push_back(c.name + ": march 64 time / " +
                                        std::string(toString(b.preset->preset)) + " time = " +
                                        fixed(b.ratio, 2));
        }
    }
    std::fprintf(out, "\nGoals (docs/benchmark.md), over the %zu case(s) with peers:\n",
                 size_t(std::count_if(run.cases.begin(), run.cases.end(),
                                      [](const CaseResult& c) { return !c.peers.empty(); })));
    if (highRatios.empty()) {
        std::fprintf(out, "  High >= %.0fx faster than the ray march at equal error on the "
                          "median case: not measured (needs High and march)\n",
                     kMedianHighGoal);
    } else {
        std::sort(highRatios.begin(), highRatios.end());
        const auto& median = highRatios[(highRatios.size() - 1) / 2];
        std::fprintf(out, "  High >= %.0fx faster than the ray march at equal error on the "
                          "median case: %s (median %s%.2fx, %s)\n",
                     kMedianHighGoal, median.first >= kMedianHighGoal ? "MET" : "NOT MET",
                     highBound ? ">= " : "", median.first, median.second.c_str());
    }
    if (march64Cases == 0) {
        std::fprintf(out, "  >= %.0fx faster than a 64-step march at equal or lower error on every "
                          "case: not measured (needs march 64)\n",
                     kMarch64Goal);
    } else {
        std::fprintf(out, "  >= %.0fx faster than a 64-step march at equal or lower error on every "
                          "case: %s\n",
                     kMarch64Goal, march64Misses.empty() ? "MET" : "NOT MET");
        for (const std::string& miss : march64Misses)
            std::fprintf(out, "    %s\n", miss.c_str());
    }
    std::fprintf(out, "  where a peer is faster at equal or lower error: %s\n",
                 peerWins.empty() ? "nowhere" : "");
    for (const std::string& win : peerWins)
        std::fprintf(out, "    %s\n", win.c_str());
}

Value peersJson(const CaseResult& c) {
    Value v = Value::makeObject();
    const auto setting = [](const PeerResult& p) {
        Value pv = Value::makeObject();
        pv.add("method", Value::fromString(peers::methodName(p.setting.method)));
        pv.add("setting", Value::fromString(p.label));
        pv.add("frames", Value::fromUnsigned(p.frames));
        pv.add("hostMs", Value::fromNumber(p.hostMs));
        pv.add("hostRatio", Value::fromNumber(p.hostRatio));
        Value err = Value::makeObject();
        err.add("smape", Value::fromNumber(p.error.smape));
        err.add("relErrorP99", Value::fromNumber(p.error.relErrorP99));
        err.add("relMse", Value::fromNumber(p.error.relMse));
        err.add("maxAbsError", Value::fromNumber(p.error.maxAbsError));
        err.add("nonFiniteCount", Value::fromUnsigned(p.error.nonFiniteCount));
        pv.add("inScatterError", err);
        return pv;
    };
    const auto skip = [](const PeerSkip& s) {
        Value sv = Value::makeObject();
        sv.add("method", Value::fromString(s.method));
        sv.add("reason", Value::fromString(s.reason));
        return sv;
    };
    v.add("settings", arrayOf(c.peers, setting));
    v.add("skipped", arrayOf(c.peerSkips, skip));
    Value matches = Value::makeArray();
    for (size_t i = 0; i < c.presets.size(); ++i)
        for (peers::PeerMethod m : kMethods) {
            if (!hasMethod(c, m)) continue;
            const PeerMatch match = matchPreset(c, i, m);
            Value mv = Value::makeObject();
            mv.add("preset", Value::fromString(toString(c.presets[i].preset)));
            mv.add("method", Value::fromString(peers::methodName(m)));
            mv.add("setting", match.match ? Value::fromString(match.match->label) : Value::null());
            mv.add("timeRatio", Value::fromNumber(match.match ? match.timeRatio : NAN));
            mv.add("finestTimeRatio", Value::fromNumber(match.match ? NAN : match.timeRatio));
            matches.array.push_back(mv);
        }
    v.add("atEqualOrLowerError", matches);
    return v;
}

} // namespace tyndall::bench
