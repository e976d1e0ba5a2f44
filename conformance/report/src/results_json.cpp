#include "tyndall/report/results_json.h"

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <utility>

#include "file_io.h"
#include "json.h"

namespace tyndall::report {
namespace {

using json::Value;

Value stageTimesValue(const StageTimes& t) {
    Value v = Value::makeObject();
    v.add("beginMs", Value::fromNumber(t.beginMs));
    v.add("renderVolumeMs", Value::fromNumber(t.renderVolumeMs));
    v.add("filterCompositeMs", Value::fromNumber(t.filterCompositeMs));
    v.add("totalMs", Value::fromNumber(t.totalMs));
    v.add("valid", Value::fromBool(t.valid));
    return v;
}

Value temporalValue(const TemporalStability& t) {
    Value v = Value::makeObject();
    v.add("measured", Value::fromBool(t.measured));
    v.add("frames", Value::fromUnsigned(t.frames));
    v.add("filtered", Value::fromBool(t.filtered));
    v.add("meanChange", Value::fromNumber(t.meanChange));
    v.add("p99Change", Value::fromNumber(t.p99Change));
    v.add("truthMeanChange", Value::fromNumber(t.truthMeanChange));
    v.add("truthP99Change", Value::fromNumber(t.truthP99Change));
    return v;
}

Value tolerancesValue(const Tolerances& t) {
    Value v = Value::makeObject();
    v.add("smape", Value::fromNumber(t.smape));
    v.add("relMse", Value::fromNumber(t.relMse));
    v.add("p99RelativeError", Value::fromNumber(t.p99RelativeError));
    v.add("p50RelativeError", Value::fromNumber(t.p50RelativeError));
    v.add("maxAbsoluteError", Value::fromNumber(t.maxAbsoluteError));
    v.add("maxNanInf", Value::fromUnsigned(t.maxNanInf));
    v.add("temporalMeanChange", Value::fromNumber(t.temporalMeanChange));
    v.add("temporalP99Change", Value::fromNumber(t.temporalP99Change));
    return v;
}

Value caseValue(const CaseResult& c) {
    Value v = Value::makeObject();
    v.add("caseName", Value::fromString(c.caseName));
    v.add("note", Value::fromString(c.note));
    v.add("preset", Value::fromString(c.preset));
    v.add("backend", Value::fromString(c.backend));
    v.add("method", Value::fromString(c.method));
    v.add("judged", Value::fromBool(c.judged));
    v.add("skipReason", Value::fromString(c.skipReason));
    v.add("smape", Value::fromNumber(c.smape));
    v.add("relMse", Value::fromNumber(c.relMse));
    v.add("p99RelativeError", Value::fromNumber(c.p99RelativeError));
    v.add("p50RelativeError", Value::fromNumber(c.p50RelativeError));
    v.add("fractionOff", Value::fromNumber(c.fractionOff));
    v.add("maxAbsoluteError", Value::fromNumber(c.maxAbsoluteError));
    v.add("nanInfCount", Value::fromUnsigned(c.nanInfCount));
    v.add("hasFlip", Value::fromBool(c.hasFlip));
    v.add("flipMean", Value::fromNumber(c.flipMean));
    v.add("gpu", stageTimesValue(c.gpu));
    v.add("cpuMs", Value::fromNumber(c.cpuMs));
    v.add("temporal", temporalValue(c.temporal));
    v.add("tolerances", tolerancesValue(c.tolerances));
    v.add("passed", Value::fromBool(c.passed));
    Value& failures = v.add("failures", Value::makeArray());
    for (const std::string& failure : c.failures)
        failures.array.push_back(Value::fromString(failure));
    v.add("referenceImage", Value::fromString(c.referenceImage));
    v.add("resultImage", Value::fromString(c.resultImage));
    v.add("differenceImage", Value::fromString(c.differenceImage));
    return v;
}

// Reads the fields of one JSON object, checking that it has exactly the expected keys. Every
// error names the field's path and the place in the text.
class ObjectReader {
  public:
    ObjectReader(const Value& object, std::string path, std::string* error)
        : object_(object), path_(std::move(path)), error_(error) {}

    // Checks the value is an object with exactly these keys.
    bool expectKeys(std::initializer_list<const char*> keys) {
        if (object_.type != Value::Type::Object) return fail(object_, path_, "expected an object");
        for (const char* key : keys)
            if (!object_.find(key))
                return fail(object_, path_, "missing key \"" + std::string(key) + "\"");
        for (const auto& member : object_.object) {
            bool known = false;
            for (const char* key : keys)
                known = known || member.first == key;
            if (!known) return fail(member.second, path_, "unknown key \"" + member.first + "\"");
        }
        return true;
    }

    const Value& member(const char* key) const { return *object_.find(key); }
    std::string memberPath(const char* key) const {
        return path_.empty() ? std::string(key) : path_ + "." + key;
    }

    bool read(const char* key, std::string* out) {
        const Value& v = member(key);
        if (v.type != Value::Type::String) return fail(v, memberPath(key), "expected a string");
        *out = v.string;
        return true;
    }

    bool read(const char* key, bool* out) {
        const Value& v = member(key);
        if (v.type != Value::Type::Bool) return fail(v, memberPath(key), "expected true or false");
        *out = v.boolean;
        return true;
    }

    bool read(const char* key, double* out) {
        const Value& v = member(key);
        if (v.type == Value::Type::Null) {
            *out = std::numeric_limits<double>::quiet_NaN();
            return true;
        }
        if (v.type != Value::Type::Number)
            return fail(v, memberPath(key), "expected a number or null");
        *out = v.number;
        return true;
    }

    bool read(const char* key, uint64_t* out) { return readUnsigned(key, UINT64_MAX, out); }

    bool read(const char* key, uint32_t* out) {
        uint64_t wide = 0;
        if (!readUnsigned(key, UINT32_MAX, &wide)) return false;
        *out = uint32_t(wide);
        return true;
    }

    static bool fail(const Value& at, const std::string& path, const std::string& what,
                     std::string* error) {
        if (error)
            *error = "line " + std::to_string(at.line) + ", column " + std::to_string(at.column) +
                     ": " + (path.empty() ? what : path + ": " + what);
        return false;
    }

  private:
    const Value& object_;
    std::string path_;
    std::string* error_;

    bool fail(const Value& at, const std::string& path, const std::string& what) {
        return fail(at, path, what, error_);
    }

    bool readUnsigned(const char* key, uint64_t max, uint64_t* out) {
        const Value& v = member(key);
        const std::string what = "expected an integer in [0, " + std::to_string(max) + "]";
        if (v.type != Value::Type::Number) return fail(v, memberPath(key), what);
        // The token, not the double: integers beyond 2^53 must stay exact.
        uint64_t parsed = 0;
        for (const char c : v.numberToken) {
            if (c < '0' || c > '9') return fail(v, memberPath(key), what);
            const uint64_t digit = uint64_t(c - '0');
            if (parsed > (max - digit) / 10) return fail(v, memberPath(key), what);
            parsed = parsed * 10 + digit;
        }
        *out = parsed;
        return true;
    }
};

bool readStageTimes(const Value& v, const std::string& path, StageTimes* t, std::string* error) {
    ObjectReader r(v, path, error);
    return r.expectKeys({"beginMs", "renderVolumeMs", "filterCompositeMs", "totalMs", "valid"}) &&
           r.read("beginMs", &t->beginMs) && r.read("renderVolumeMs", &t->renderVolumeMs) &&
           r.read("filterCompositeMs", &t->filterCompositeMs) && r.read("totalMs", &t->totalMs) &&
           r.read("valid", &t->valid);
}

bool readTemporal(const Value& v, const std::string& path, TemporalStability* t,
                  std::string* error) {
    ObjectReader r(v, path, error);
    return r.expectKeys({"measured", "frames", "filtered", "meanChange", "p99Change",
                         "truthMeanChange", "truthP99Change"}) &&
           r.read("measured", &t->measured) && r.read("frames", &t->frames) &&
           r.read("filtered", &t->filtered) &&
           r.read("meanChange", &t->meanChange) && r.read("p99Change", &t->p99Change) &&
           r.read("truthMeanChange", &t->truthMeanChange) &&
           r.read("truthP99Change", &t->truthP99Change);
}

bool readTolerances(const Value& v, const std::string& path, Tolerances* t, std::string* error) {
    ObjectReader r(v, path, error);
    return r.expectKeys({"smape", "relMse", "p99RelativeError", "p50RelativeError",
                         "maxAbsoluteError", "maxNanInf", "temporalMeanChange",
                         "temporalP99Change"}) &&
           r.read("smape", &t->smape) && r.read("relMse", &t->relMse) &&
           r.read("p99RelativeError", &t->p99RelativeError) &&
           r.read("p50RelativeError", &t->p50RelativeError) &&
           r.read("maxAbsoluteError", &t->maxAbsoluteError) && r.read("maxNanInf", &t->maxNanInf) &&
           r.read("temporalMeanChange", &t->temporalMeanChange) &&
           r.read("temporalP99Change", &t->temporalP99Change);
}

bool readCase(const Value& v, const std::string& path, uint64_t version, CaseResult* c,
              std::string* error) {
    ObjectReader r(v, path, error);
    if (version >= 3) {
        if (!r.expectKeys({"caseName",       "note",           "preset",
                           "backend",        "method",         "judged",
                           "skipReason",     "smape",          "relMse",
                           "p99RelativeError", "p50RelativeError", "fractionOff",
                           "maxAbsoluteError", "nanInfCount",  "hasFlip",
                           "flipMean",       "gpu",            "cpuMs",
                           "temporal",       "tolerances",     "passed",
                           "failures",       "referenceImage", "resultImage",
                           "differenceImage"}) ||
            !(r.read("method", &c->method) && r.read("judged", &c->judged) &&
              r.read("skipReason", &c->skipReason)))
            return false;
    } else if (!r.expectKeys({"caseName",    "note",           "preset",           "backend",
                              "smape",       "relMse",         "p99RelativeError",
                              "p50RelativeError", "fractionOff", "maxAbsoluteError",
                              "nanInfCount", "hasFlip",        "flipMean",         "gpu",
                              "cpuMs",       "temporal",       "tolerances",       "passed",
                              "failures",    "referenceImage", "resultImage",
                              "differenceImage"})) {
        return false;
    }
    if (!(r.read("caseName", &c->caseName) && r.read("note", &c->note) &&
          r.read("preset", &c->preset) && r.read("backend", &c->backend) &&
          r.read("smape", &c->smape) && r.read("relMse", &c->relMse) &&
          r.read("p99RelativeError", &c->p99RelativeError) &&
          r.read("p50RelativeError", &c->p50RelativeError) &&
          r.read("fractionOff", &c->fractionOff) &&
          r.read("maxAbsoluteError", &c->maxAbsoluteError) &&
          r.read("nanInfCount", &c->nanInfCount) && r.read("hasFlip", &c->hasFlip) &&
          r.read("flipMean", &c->flipMean) &&
          readStageTimes(r.member("gpu"), r.memberPath("gpu"), &c->gpu, error) &&
          r.read("cpuMs", &c->cpuMs) &&
          readTemporal(r.member("temporal"), r.memberPath("temporal"), &c->temporal, error) &&
          readTolerances(r.member("tolerances"), r.memberPath("tolerances"), &c->tolerances,
                         error) &&
          r.read("passed", &c->passed) && r.read("referenceImage", &c->referenceImage) &&
          r.read("resultImage", &c->resultImage) && r.read("differenceImage", &c->differenceImage)))
        return false;
    const Value& failures = r.member("failures");
    const std::string failuresPath = r.memberPath("failures");
    if (failures.type != Value::Type::Array)
        return ObjectReader::fail(failures, failuresPath, "expected an array of strings", error);
    c->failures.clear();
    for (size_t i = 0; i < failures.array.size(); ++i) {
        const Value& failure = failures.array[i];
        if (failure.type != Value::Type::String)
            return ObjectReader::fail(failure, failuresPath + "[" + std::to_string(i) + "]",
                                      "expected a string", error);
        c->failures.push_back(failure.string);
    }
    return true;
}

} // namespace

std::string toJson(const RunResult& run) {
    Value root = Value::makeObject();
    root.add("format", Value::fromString(kResultsFormat));
    root.add("formatVersion", Value::fromUnsigned(kResultsFormatVersion));
    root.add("tyndallVersion", Value::fromString(run.tyndallVersion));
    root.add("backend", Value::fromString(run.backend));
    root.add("device", Value::fromString(run.device));
    root.add("startedAt", Value::fromString(run.startedAt));
    Value& cases = root.add("cases", Value::makeArray());
    for (const CaseResult& c : run.cases)
        cases.array.push_back(caseValue(c));
    return json::write(root);
}

bool fromJson(const std::string& text, RunResult* run, std::string* error) {
    Value root;
    if (!json::parse(text, &root, error)) return false;
    ObjectReader r(root, "", error);
    if (!r.expectKeys({"format", "formatVersion", "tyndallVersion", "backend", "device",
                       "startedAt", "cases"}))
        return false;
    std::string format;
    uint64_t version = 0;
    if (!r.read("format", &format)) return false;
    if (format != kResultsFormat)
        return ObjectReader::fail(r.member("format"), "format",
                                  "expected \"" + std::string(kResultsFormat) + "\"", error);
    if (!r.read("formatVersion", &version)) return false;
    if (version != 2 && version != uint64_t(kResultsFormatVersion))
        return ObjectReader::fail(r.member("formatVersion"), "formatVersion",
                                  "version " + std::to_string(version) +
                                      " is not supported (this reader knows versions 2 and " +
                                      std::to_string(kResultsFormatVersion) + ")",
                                  error);
    RunResult result;
    if (!(r.read("tyndallVersion", &result.tyndallVersion) && r.read("backend", &result.backend) &&
          r.read("device", &result.device) && r.read("startedAt", &result.startedAt)))
        return false;
    const Value& cases = r.member("cases");
    if (cases.type != Value::Type::Array)
        return ObjectReader::fail(cases, "cases", "expected an array of cases", error);
    result.cases.resize(cases.array.size());
    for (size_t i = 0; i < cases.array.size(); ++i)
        if (!readCase(cases.array[i], "cases[" + std::to_string(i) + "]", version,
                      &result.cases[i], error))
            return false;
    if (run) *run = std::move(result);
    return true;
}

bool writeResultsFile(const std::string& path, const RunResult& run, std::string* error) {
    return writeTextFile(path, toJson(run), error);
}

bool readResultsFile(const std::string& path, RunResult* run, std::string* error) {
    std::string text;
    if (!readTextFile(path, &text, error)) return false;
    std::string parseError;
    if (!fromJson(text, run, &parseError)) {
        if (error) *error = path + ": " + parseError;
        return false;
    }
    return true;
}

} // namespace tyndall::report
