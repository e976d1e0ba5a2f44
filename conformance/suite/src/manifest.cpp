// The manifest parser and writer. Statements are validated field by field as they are read, so
// every message names the line and the field (docs/conformance.md lists the statements).
#include "tyndall/suite/manifest.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "tyndall/scene/statement.h"

namespace tyndall::suite {
namespace {

using scene::quoted;
using scene::Statement;

std::string formatDouble(double value) {
    char buffer[64];
    const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

// A manifest statement: the shared Statement with the readers of bounds and counts.
class ManifestStatement : public Statement {
  public:
    explicit ManifestStatement(Statement&& statement) : Statement(std::move(statement)) {}

    // A finite double >= 0, or `off` (stored as -1: not checked) when `allowOff`.
    bool bound(const std::string& key, double* out, bool allowOff) {
        std::string token;
        if (!value(key, &token)) return false;
        if (allowOff && token == "off") return *out = -1.0, true;
        double v = 0.0;
        const char* end = token.data() + token.size();
        const std::from_chars_result result = std::from_chars(token.data(), end, v);
        if (result.ec != std::errc() || result.ptr != end || !std::isfinite(v))
            return fieldFail(key, "needs a finite number" +
                                      std::string(allowOff ? " or 'off'" : "") + ", got " +
                                      quoted(token));
        if (v < 0.0) return fieldFail(key, "must be >= 0, got " + quoted(token));
        *out = v;
        return true;
    }
    // bound() within [lo, hi] (docs/conformance.md says why each field has its range).
    bool boundIn(const std::string& key, double* out, bool allowOff, double lo, double hi,
                 const char* why) {
        if (!bound(key, out, allowOff)) return false;
        if (*out < 0.0) return true; // off
        if (*out >= lo && *out <= hi) return true;
        return fieldFail(key, "must lie in [" + formatDouble(lo) + ", " + formatDouble(hi) +
                                  "] (" + why + "), got " + formatDouble(*out));
    }
    bool count(const std::string& key, uint64_t* out, bool allowOff) {
        std::string token;
        if (!value(key, &token)) return false;
        if (allowOff && token == "off") return *out = report::kNanInfNotChecked, true;
        uint64_t v = 0;
        const char* end = token.data() + token.size();
        const std::from_chars_result result = std::from_chars(token.data(), end, v);
        if (result.ec != std::errc() || result.ptr != end)
            return fieldFail(key, "needs a non-negative integer" +
                                      std::string(allowOff ? " or 'off'" : "") + ", got " +
                                      quoted(token));
        *out = v;
        return true;
    }
};

bool parseTolerance(ManifestStatement& st, Manifest* manifest) {
    std::string name;
    if (!st.positional("preset (low, medium, high or ultra)", &name)) return false;
    PresetTolerances t;
    if (!parsePresetName(name, &t.preset))
        return st.fail("unknown preset " + quoted(name) + " (low, medium, high or ultra)");
    if (tolerancesFor(*manifest, t.preset))
        return st.fail("preset " + quoted(name) + " given twice");
    while (!st.atEnd()) {
        std::string key;
        if (!st.nextKey(&key)) return false;
        bool ok = true;
        if (key == "smape")
            ok = st.boundIn(key, &t.bounds.smape, true, 0.0, kMaxSmapeBound,
                            "above 1/3 a SMAPE bound says nothing: use off");
        else if (key == "p99")
            ok = st.boundIn(key, &t.bounds.p99RelativeError, true, 0.0, kMaxRelativeBound,
                            "a relative error of 1 is a factor 2: use off");
        else if (key == "p50")
            ok = st.boundIn(key, &t.bounds.p50RelativeError, true, 0.0, kMaxRelativeBound,
                            "a relative error of 1 is a factor 2: use off");
        else if (key == "relmse")
            ok = st.boundIn(key, &t.bounds.relMse, true, 0.0, kMaxRelativeBound,
                            "a relative error of 1 is a factor 2: use off");
        else if (key == "max_abs")
            ok = st.boundIn(key, &t.bounds.maxAbsoluteError, true, 0.0, kMaxHalf,
                            "no half reference exceeds 65504");
        else if (key == "nan_inf") {
            ok = st.count(key, &t.bounds.maxNanInf, true);
            if (ok && t.bounds.maxNanInf != report::kNanInfNotChecked &&
                t.bounds.maxNanInf > kMaxNanInfBound)
                return st.fieldFail(key, "must be at most " + std::to_string(kMaxNanInfBound) +
                                             " (the samples of the largest frame), got " +
                                             std::to_string(t.bounds.maxNanInf));
        } else if (key == "transmittance_max_abs")
            ok = st.boundIn(key, &t.transmittanceMaxAbs, true, 0.0, kMaxTransmittanceBound,
                            "T is in [0, 1]: an error of 0.1 is a tenth of the scene's light");
        else if (key == "temporal_mean_excess")
            ok = st.boundIn(key, &t.bounds.temporalMeanChange, true, 0.0, kMaxTemporalBound,
                            "a tenth of the display range is a flicker any viewer sees");
        else if (key == "temporal_p99_excess")
            ok = st.boundIn(key, &t.bounds.temporalP99Change, true, 0.0, kMaxTemporalBound,
                            "a tenth of the display range is a flicker any viewer sees");
        else
            return st.unknownField(key);
        if (!ok) return false;
    }
    manifest->tolerances.push_back(t);
    return true;
}

bool isIsoTime(const std::string& s) {
    // YYYY-MM-DDTHH:MM:SSZ
    if (s.size() != 20) return false;
    for (size_t i = 0; i < s.size(); ++i) {
        const char c = s[i];
        const bool digit = c >= '0' && c <= '9';
        if (i == 4 || i == 7) {
            if (c != '-') return false;
        } else if (i == 10) {
            if (c != 'T') return false;
        } else if (i == 13 || i == 16) {
            if (c != ':') return false;
        } else if (i == 19) {
            if (c != 'Z') return false;
        } else if (!digit)
            return false;
    }
    return true;
}

bool parseProvenance(ManifestStatement& st, Provenance* p) {
    while (!st.atEnd()) {
        std::string key, token;
        if (!st.nextKey(&key)) return false;
        bool ok = true;
        if (key == "integrator")
            ok = st.value(key, &p->integratorVersion);
        else if (key == "relative_tolerance")
            // The run integrates the jittered frames' truth at this tolerance: 0 or 1e-300 would
            // never finish, 1 would be no truth.
            ok = st.boundIn(key, &p->relativeTolerance, false, kMinRelativeTolerance,
                            kMaxRelativeTolerance, "what the ground truth can be asked for");
        else if (key == "max_relative_error_bound")
            ok = st.bound(key, &p->maxRelativeErrorBound, false);
        else if (key == "seconds")
            ok = st.bound(key, &p->seconds, false);
        else if (key == "scene_fnv1a") {
            if (!st.value(key, &token)) return false;
            const char* end = token.data() + token.size();
            const std::from_chars_result r = std::from_chars(token.data(), end, p->sceneHash, 16);
            if (token.size() != 16 || r.ec != std::errc() || r.ptr != end)
                return st.fieldFail(key, "needs 16 hexadecimal digits, got " + quoted(token));
        } else if (key == "blessed") {
            if (!st.value(key, &p->blessedAt)) return false;
            if (!isIsoTime(p->blessedAt))
                return st.fieldFail(key, "needs a UTC time YYYY-MM-DDTHH:MM:SSZ, got " +
                                             quoted(p->blessedAt));
        } else if (key == "reference") {
            if (!st.value(key, &p->referencePixel)) return false;
            if (p->referencePixel != "half" && p->referencePixel != "float")
                return st.fieldFail(key,
                                    "must be 'half' or 'float', got " + quoted(p->referencePixel));
        } else {
            return st.unknownField(key);
        }
        if (!ok) return false;
    }
    for (const char* key : {"integrator", "relative_tolerance", "max_relative_error_bound",
                            "seconds", "scene_fnv1a", "blessed", "reference"})
        if (!st.require(key)) return false;
    p->present = true;
    return true;
}

std::string formatBound(double v) {
    return v < 0.0 || std::isnan(v) ? "off" : formatDouble(v);
}

std::string formatMetric(const Manifest& m) {
    return "metric eps " + formatDouble(m.eps) + "\n";
}

std::string formatProvenance(const Provenance& p) {
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(p.sceneHash));
    return "provenance integrator " + p.integratorVersion + " relative_tolerance " +
           formatDouble(p.relativeTolerance) + " max_relative_error_bound " +
           formatDouble(p.maxRelativeErrorBound) + " seconds " + formatDouble(p.seconds) +
           " scene_fnv1a " + hash + " blessed " + p.blessedAt + " reference " + p.referencePixel +
           "\n";
}

bool sameBound(double a, double b) {
    return (a < 0.0 || std::isnan(a)) ? (b < 0.0 || std::isnan(b)) : a == b;
}

} // namespace

const char* presetName(Quality preset) {
    switch (preset) {
    case Quality::Low:
        return "low";
    case Quality::Medium:
        return "medium";
    case Quality::High:
        return "high";
    case Quality::Ultra:
        return "ultra";
    }
    return "unknown";
}

bool parsePresetName(const std::string& name, Quality* preset) {
    for (Quality q : {Quality::Low, Quality::Medium, Quality::High, Quality::Ultra})
        if (name == presetName(q)) return *preset = q, true;
    return false;
}

uint64_t fnv1a64(const std::string& bytes) {
    uint64_t hash = 0xcbf29ce484222325ull;
    for (unsigned char c : bytes) {
        hash ^= c;
        hash *= 0x100000001b3ull;
    }
    return hash;
}

const PresetTolerances* tolerancesFor(const Manifest& manifest, Quality preset) {
    for (const PresetTolerances& t : manifest.tolerances)
        if (t.preset == preset) return &t;
    return nullptr;
}

bool hasTag(const Manifest& manifest, const std::string& tag) {
    for (const std::string& t : manifest.tags)
        if (t == tag) return true;
    return false;
}

bool parseManifest(const std::string& text, const std::string& sourceName, Manifest* out,
                   std::string* error) {
    Manifest manifest;
    std::set<std::string> once;
    const bool parsed = scene::forEachStatement(
        text, sourceName,
        [&](Statement& statement) {
            ManifestStatement st(std::move(statement));
            const std::string& keyword = st.keyword();
            const bool single = keyword == "note" || keyword == "tags" || keyword == "metric" ||
                                keyword == "expected" || keyword == "provenance";
            if (single && !once.insert(keyword).second)
                return st.fail("given twice (at most once)");
            if (keyword == "note") {
                manifest.note = st.restOfLine();
                return !manifest.note.empty() || st.fail("missing the text");
            }
            if (keyword == "rationale") {
                manifest.rationale.push_back(st.restOfLine());
                return true;
            }
            if (keyword == "expected") {
                std::string what;
                if (!st.positional("'hard'", &what)) return false;
                if (what != "hard")
                    return st.fail("unknown expectation " + quoted(what) + " (hard)");
                if (!st.atEnd()) return st.fail("nothing may follow 'hard'");
                manifest.expectedHard = true;
                return true;
            }
            if (keyword == "tags") {
                manifest.tags.assign(st.tokens().begin() + 1, st.tokens().end());
                const std::set<std::string> unique(manifest.tags.begin(), manifest.tags.end());
                return unique.size() == manifest.tags.size() || st.fail("a tag is given twice");
            }
            if (keyword == "metric") {
                while (!st.atEnd()) {
                    std::string key;
                    if (!st.nextKey(&key)) return false;
                    if (key != "eps") return st.unknownField(key);
                    if (!st.boundIn(key, &manifest.eps, false, kMinEps, kMaxHalf,
                                    "bless's floor for a black reference up to the largest "
                                    "half"))
                        return false;
                }
                return st.require("eps");
            }
            if (keyword == "tolerance") return parseTolerance(st, &manifest);
            if (keyword == "provenance") return parseProvenance(st, &manifest.provenance);
            return st.unknownKeyword();
        },
        error);
    if (!parsed) return false;
    if (manifest.note.empty()) {
        if (error) *error = sourceName + ": missing 'note' (what the case stresses)";
        return false;
    }
    *out = manifest;
    return true;
}

bool loadManifest(const std::string& path, Manifest* manifest, std::string* error) {
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        if (error) *error = path + ": cannot open the manifest";
        return false;
    }
    std::ostringstream text;
    text << file.rdbuf();
    return parseManifest(text.str(), path, manifest, error);
}

std::string formatManifest(const Manifest& m) {
    std::string out = "note " + m.note + "\n";
    for (const std::string& r : m.rationale)
        out += "rationale " + r + "\n";
    if (m.expectedHard) out += "expected hard\n";
    if (!m.tags.empty()) {
        out += "tags";
        for (const std::string& t : m.tags)
            out += " " + t;
        out += "\n";
    }
    if (m.eps > 0.0) out += formatMetric(m);
    for (const PresetTolerances& t : m.tolerances)
        out += formatTolerance(t);
    if (m.provenance.present) out += formatProvenance(m.provenance);
    return out;
}

std::string formatTolerance(const PresetTolerances& t) {
    const report::Tolerances& b = t.bounds;
    return std::string("tolerance ") + presetName(t.preset) + " smape " + formatBound(b.smape) +
               " p99 " + formatBound(b.p99RelativeError) + " p50 " +
               formatBound(b.p50RelativeError) + " relmse " + formatBound(b.relMse) +
               " max_abs " + formatBound(b.maxAbsoluteError) + " nan_inf " +
               (b.maxNanInf == report::kNanInfNotChecked ? "off" : std::to_string(b.maxNanInf)) +
               " transmittance_max_abs " + formatBound(t.transmittanceMaxAbs) +
               " temporal_mean_excess " + formatBound(b.temporalMeanChange) +
               " temporal_p99_excess " + formatBound(b.temporalP99Change) + "\n";
}

bool operator==(const Manifest& a, const Manifest& b) {
    if (a.note != b.note || a.rationale != b.rationale || a.expectedHard != b.expectedHard ||
        a.tags != b.tags || a.eps != b.eps || a.tolerances.size() != b.tolerances.size())
        return false;
    for (size_t i = 0; i < a.tolerances.size(); ++i) {
        const PresetTolerances &x = a.tolerances[i], &y = b.tolerances[i];
        const report::Tolerances &p = x.bounds, &q = y.bounds;
        if (x.preset != y.preset || !sameBound(p.smape, q.smape) ||
            !sameBound(p.p99RelativeError, q.p99RelativeError) ||
            !sameBound(p.p50RelativeError, q.p50RelativeError) || !sameBound(p.relMse, q.relMse) ||
            !sameBound(p.maxAbsoluteError, q.maxAbsoluteError) || p.maxNanInf != q.maxNanInf ||
            !sameBound(x.transmittanceMaxAbs, y.transmittanceMaxAbs) ||
            !sameBound(p.temporalMeanChange, q.temporalMeanChange) ||
            !sameBound(p.temporalP99Change, q.temporalP99Change))
            return false;
    }
    const Provenance &p = a.provenance, &q = b.provenance;
    if (p.present != q.present) return false;
    return !p.present || (p.integratorVersion == q.integratorVersion &&
                          p.relativeTolerance == q.relativeTolerance &&
                          p.maxRelativeErrorBound == q.maxRelativeErrorBound &&
                          p.seconds == q.seconds && p.sceneHash == q.sceneHash &&
                          p.blessedAt == q.blessedAt && p.referencePixel == q.referencePixel);
}

bool operator!=(const Manifest& a, const Manifest& b) {
    return !(a == b);
}

std::string replaceBlessedLines(const std::string& text, const Manifest& blessed) {
    std::istringstream stream(text);
    std::string line, out;
    bool metricDone = false, provenanceDone = false;
    while (std::getline(stream, line)) {
        const std::vector<std::string> tokens = scene::splitTokens(line.substr(0, line.find('#')));
        if (!tokens.empty() && tokens[0] == "metric") {
            // As formatManifest: an unset eps (0) has no line; `metric eps 0` would not parse.
            if (blessed.eps > 0.0) out += formatMetric(blessed);
            metricDone = true;
        } else if (!tokens.empty() && tokens[0] == "provenance") {
            out += formatProvenance(blessed.provenance);
            provenanceDone = true;
        } else {
            out += line + "\n";
        }
    }
    if (!metricDone && blessed.eps > 0.0) out += formatMetric(blessed);
    if (!provenanceDone && blessed.provenance.present) out += formatProvenance(blessed.provenance);
    return out;
}

} // namespace tyndall::suite
