#include "tyndall/suite/runner.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <system_error>

#include "flip.h"
#include "suite_support.h"
#include "tyndall/image/magnified_difference.h"
#include "tyndall/image/metrics.h"
#include "tyndall/image/temporal_stability.h"
#include "tyndall/report/html_report.h"
#include "tyndall/report/results_json.h"
#include "tyndall/report/speed_accuracy_chart.h"
#include "tyndall/scene/baker.h"
#include "tyndall/suite/bless.h"
#include "tyndall/suite/case_checks.h"
#include "tyndall/suite/case_data.h"
#include "tyndall/version.h"

namespace tyndall::suite {
namespace {

namespace fs = std::filesystem;

// The magnifiedDifference scale of the report's difference images: 10 % relative error is white.
constexpr double kDifferenceScale = 10.0;
// Defaults of RunOptions::temporalFrames.
constexpr uint32_t kFastTemporalFrames = 4, kFullTemporalFrames = 8;

double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

double maxAbsDifference(const image::Image& a, const image::Image& b, uint64_t* nonFinite) {
    double worst = 0.0;
    for (size_t i = 0; i < a.data.size() && i < b.data.size(); ++i) {
        const double d = std::fabs(double(a.data[i]) - double(b.data[i]));
        if (!std::isfinite(d))
            ++*nonFinite;
        else if (d > worst)
            worst = d;
    }
    return worst;
}

// One jittered frame of a case: its viewer and the inputs re-baked under the jitter (shadow maps
// do not depend on the camera: the stored ones are used).
struct JitteredFrame {
    ViewerDesc viewer; // the jittered camera's (jitter inside its matrices, jitterX/Y 0)
    float jitterX = 0.0f, jitterY = 0.0f; // scene::Camera::jitterX/Y, pixels
    image::Image depth, colour;
};

// What every preset of a case shares: the jittered inputs, what the in-scatter of each measured
// frame is added to on the display, and the truth's own temporal change.
struct TemporalTruth {
    bool ready = false;
    std::vector<JitteredFrame> frames; // warm-up frames first
    // Per measured frame, the re-baked scene colour times the truth's transmittance: with the
    // in-scatter added it is the composite a viewer sees. The truth's T serves for the backend's
    // frames too (they render the in-scatter only); T is checked per frame to 1e-3 and does not
    // depend on the light volume, so the temporal change measured is the in-scatter's.
    std::vector<image::Image> backgrounds;
    image::TemporalStability truth;
};

bool prepareTemporal(const CaseData& c, uint32_t warmup, uint32_t measured, unsigned threads,
                     float exposure, TemporalTruth* out, std::string* error) {
    scene::Scene jittered = c.scene;
    // The camera alone is re-baked: a light without a shadow setup bakes no map.
    for (scene::SceneLight& light : jittered.lights)
        light.shadow.enabled = false;
    std::vector<image::Image> truthFrames;
    truth::Options options;
    options.relativeTolerance = c.manifest.provenance.relativeTolerance;
    options.threads = threads;
    for (uint32_t k = 0; k < warmup + measured; ++k) {
        jittered.camera.jitterX = float(halton(k + 1, 2) - 0.5);
        jittered.camera.jitterY = float(halton(k + 1, 3) - 0.5);
        scene::BakedScene baked = scene::bake(jittered, threads);
        JitteredFrame frame{baked.viewer, jittered.camera.jitterX, jittered.camera.jitterY,
                            std::move(baked.depth), std::move(baked.colour)};
        if (k >= warmup) {
            truth::Result result;
            if (!integrateTruth(c.scene, frame.viewer, frame.depth, c.shadowMaps, c.shadowDescs,
                                options, &result, error))
                return fail(error, c.name + ": ground truth of a jittered frame: " + *error);
            image::Image background = frame.colour;
            for (size_t i = 0; i < background.data.size(); ++i)
                background.data[i] *= result.transmittance.data[i];
            out->backgrounds.push_back(std::move(background));
            truthFrames.push_back(std::move(result.inScatter));
        }
        out->frames.push_back(std::move(frame));
    }
    if (!image::computeTemporalStability(truthFrames, out->backgrounds, exposure, &out->truth,
                                         error))
        return false;
    out->ready = true;
    return true;
}

SuiteFrame frameOf(const CaseData& c, const ViewerDesc& viewer, const image::Image& depth,
                   const image::Image& colour) {
    SuiteFrame frame;
    frame.viewer = viewer;
    frame.medium = c.scene.medium;
    frame.depth = &depth;
    frame.colour = &colour;
    for (size_t i = 0; i < c.scene.lights.size(); ++i) {
        SuiteLight light;
        light.light = c.scene.lights[i].light;
        light.shadowDesc = c.shadowDescs[i];
        if (c.shadowDescs[i].elementCount > 0) light.shadowMap = &c.shadowMaps[i];
        frame.lights.push_back(light);
    }
    return frame;
}

double previewExposure(const image::Image& referenceComposite) {
    double sum = 0.0;
    for (float v : referenceComposite.data)
        sum += double(v);
    const double mean = sum / double(std::max<size_t>(1, referenceComposite.data.size()));
    // The tone curve x / (1 + x) puts the mean at 0.375, mid-grey after the sRGB transfer.
    return mean > 0.0 && std::isfinite(mean) ? 0.6 / mean : 1.0;
}

std::string percent(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g%%", 100.0 * v);
    return text;
}

// What an engine with TAA passes with the temporal filter on, for jittered frame j of a static
// camera: the jittered matrices it rendered its depth with (the baker's), the jitter itself in
// the SDK's terms (scene::Camera and ViewerDesc agree: the image moves by +jitter pixels, an NDC
// offset of 2 · jitter / size; beginAccumulation takes it out of the matrices), and the previous
// frame's unjittered view-projection, which for a static camera is this frame's unjittered one.
ViewerDesc filteredViewer(const JitteredFrame& j, const Float4x4& unjitteredViewProjection,
                          bool first) {
    ViewerDesc viewer = j.viewer;
    viewer.jitterX = j.jitterX;
    viewer.jitterY = j.jitterY;
    viewer.previousViewProjection = unjitteredViewProjection;
    viewer.resetHistory = first;
    return viewer;
}

// A label as a file name part: "march 64" -> "march-64".
std::string fileLabel(const std::string& label) {
    std::string out;
    for (char ch : label)
        out += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-') ? ch : '-';
    return out;
}

// The in-scatter's metrics against the case's reference and the frame's times, into *r. false:
// the images cannot be compared, and *error says why.
bool measure(const SuiteOutputs& out, const CaseData& c, report::CaseResult* r,
             std::string* error) {
    image::Metrics m;
    if (!image::computeMetrics(out.inScatter, c.inScatter, c.manifest.eps, &m, error))
        return false;
    r->smape = m.smape;
    r->relMse = m.relMse;
    r->p99RelativeError = m.relErrorP99;
    r->p50RelativeError = m.relErrorP50;
    r->fractionOff = m.fractionOff;
    r->maxAbsoluteError = m.maxAbsError;
    r->nanInfCount = m.nonFiniteCount;
    r->gpu = out.gpu;
    r->cpuMs = out.cpuMs;
    return true;
}

// A result's images in the case's folder, each name starting with `prefix`: the composite's
// preview, the magnified difference, the in-scatter (and, with `transmittance`, the
// transmittance) as EXR; *r names the previews relative to the output folder.
bool writeResultImages(const SuiteOutputs& out, const CaseData& c, const fs::path& caseOut,
                       const std::string& prefix, double exposure, bool transmittance,
                       report::CaseResult* r, std::string* error) {
    const image::Image difference =
        image::magnifiedDifference(out.inScatter, c.inScatter, kDifferenceScale, c.manifest.eps);
    if (!image::writePngPreview((caseOut / (prefix + "result.png")).string(), out.composite,
                                float(exposure), error) ||
        !image::writePng8((caseOut / (prefix + "difference.png")).string(), difference, error) ||
        !image::writeExr((caseOut / (prefix + "inscatter.exr")).string(), out.inScatter,
                         image::ExrPixel::Float, error) ||
        (transmittance &&
         !image::writeExr((caseOut / (prefix + "transmittance.exr")).string(), out.transmittance,
                          image::ExrPixel::Float, error)))
        return false;
    r->referenceImage = c.name + "/reference.png";
    r->resultImage = c.name + "/" + prefix + "result.png";
    r->differenceImage = c.name + "/" + prefix + "difference.png";
    return true;
}

// One case through one peer method at each of its settings: the same inputs, references and
// metrics as the presets, images under the setting's label, no tolerances but the NaN/Inf count
// (a measurement, not a verdict). A case the method cannot render is one skipped result.
bool runPeer(PeerBackend& peer, SuiteBackend& backend, const CaseData& c,
             const RunOptions& options, const fs::path& caseOut, double exposure, size_t total,
             size_t* index, report::RunResult* result, RunSummary* summary, std::string* error) {
    const SuiteFrame frame = frameOf(c, scene::viewerDesc(c.scene.camera), c.depth, c.colour);
    const std::vector<std::string> settings = peer.settings(options.full);
    const std::string reason = peer.unsupportedReason(frame);
    const auto base = [&](const std::string& label) {
        report::CaseResult r;
        r.caseName = c.name;
        r.note = (c.manifest.expectedHard ? "expected hard: " : "") + c.manifest.note;
        r.preset = label;
        r.backend = backend.name();
        r.method = peer.method();
        r.judged = false;
        r.tolerances = report::Tolerances{}; // the NaN/Inf count alone
        return r;
    };
    if (!reason.empty()) {
        report::CaseResult r = base(peer.method());
        r.skipReason = reason;
        r.passed = true;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        r.smape = r.relMse = r.p99RelativeError = r.p50RelativeError = r.fractionOff =
            r.maxAbsoluteError = nan;
        *index += settings.size();
        ++summary->skippedResults;
        summary->skipped.push_back(c.name + " " + peer.method() + ": " + reason);
        if (options.progress) {
            std::fprintf(options.progress, "[%zu/%zu] %s %s: skipped (%s)\n", *index, total,
                         c.name.c_str(), peer.method().c_str(), reason.c_str());
            std::fflush(options.progress);
        }
        result->cases.push_back(std::move(r));
        return true;
    }
    for (const std::string& setting : settings) {
        const auto start = std::chrono::steady_clock::now();
        ++*index;
        report::CaseResult r = base(setting);
        SuiteOutputs out;
        if (!peer.render(frame, setting, &out, error))
            return fail(error, c.name + " " + setting + ": " + *error);
        const uint32_t w = c.scene.camera.width, h = c.scene.camera.height;
        if (out.inScatter.width != w || out.inScatter.height != h || out.inScatter.channels != 3 ||
            out.composite.width != w || out.composite.height != h || out.composite.channels != 3)
            return fail(error, c.name + " " + setting +
                                   ": outputs are not 3-channel images of the frame's size");
        if (!measure(out, c, &r, error)) return fail(error, c.name + ": " + *error);
        if (!options.outDir.empty() &&
            !writeResultImages(out, c, caseOut, peer.method() + "-" + fileLabel(setting) + "-",
                               exposure, false, &r, error))
            return false;
        report::checkTolerances(r);
        for (const std::string& problem : peer.takeProblems())
            r.failures.push_back(peer.method() + ": " + problem);
        for (const std::string& problem : backend.takeProblems())
            r.failures.push_back(backend.name() + ": " + problem);
        r.passed = r.failures.empty();
        (r.passed ? summary->passed : summary->failed)++;
        if (options.progress) {
            std::fprintf(options.progress,
                         "[%zu/%zu] %s %s: %s  SMAPE %s  p99 %s  p50 %s  off %s  (measured, not "
                         "judged)  %.2f ms  (%.1f s)\n",
                         *index, total, c.name.c_str(), setting.c_str(),
                         r.passed ? "ok" : "FAIL", percent(r.smape).c_str(),
                         percent(r.p99RelativeError).c_str(), percent(r.p50RelativeError).c_str(),
                         percent(r.fractionOff).c_str(), r.gpu.totalMs, seconds(start));
            for (const std::string& f : r.failures)
                std::fprintf(options.progress, "    %s\n", f.c_str());
            std::fflush(options.progress);
        }
        result->cases.push_back(std::move(r));
    }
    return true;
}

} // namespace

uint32_t filterWarmupFrames(float temporalFactor) {
    const double a = double(temporalFactor);
    if (!(a > 0.0)) return 0;
    if (!(a < 1.0)) return 0; // invalid (the SDK rejects it); nothing converges
    return uint32_t(std::ceil(std::log(kFilterSettledWeight) / std::log(a)));
}

double halton(uint32_t index, uint32_t base) {
    double result = 0.0, f = 1.0;
    for (uint32_t i = index; i > 0; i /= base) {
        f /= double(base);
        result += f * double(i % base);
    }
    return result;
}

bool runSuite(SuiteBackend& backend, const RunOptions& options, report::RunResult* run,
              RunSummary* summary, std::string* error) {
    const auto runStart = std::chrono::steady_clock::now();
    *summary = RunSummary{};
    std::vector<std::string> all;
    if (!listCases(options.casesDir, &all, error)) return false;
    for (const std::string& name : options.caseNames)
        if (std::find(all.begin(), all.end(), name) == all.end())
            return fail(error, (fs::path(options.casesDir) / name).string() +
                                   ": no such case (tyndall-conformance list shows them)");

    // Selection: named cases, else all; then the tags. Manifests are read here so a broken one
    // stops the run before anything renders.
    std::vector<std::string> selected;
    uint32_t notTagged = 0;
    for (const std::string& name : all) {
        if (!options.caseNames.empty() &&
            std::find(options.caseNames.begin(), options.caseNames.end(), name) ==
                options.caseNames.end())
            continue;
        Manifest manifest;
        if (!loadManifest((fs::path(options.casesDir) / name / kManifestFile).string(), &manifest,
                          error))
            return false;
        bool tagged = options.tags.empty();
        for (const std::string& tag : options.tags)
            tagged = tagged || hasTag(manifest, tag);
        if (!tagged) {
            ++notTagged;
            continue;
        }
        selected.push_back(name);
    }
    std::vector<Quality> presets = options.presets;
    if (presets.empty()) {
        if (options.full)
            presets = {Quality::Low, Quality::Medium, Quality::High, Quality::Ultra};
        else
            presets = {Quality::Ultra};
    }
    const uint32_t temporalFrames =
        options.temporalFrames >= 0 ? uint32_t(options.temporalFrames)
                                    : (options.full ? kFullTemporalFrames : kFastTemporalFrames);
    if (!options.full) {
        if (options.presets.empty() && options.tyndall)
            summary->skipped.push_back("presets low, medium, high (only ultra without --full)");
        for (const PeerBackend* peer : options.peers)
            if (!peer->settings(false).empty() &&
                peer->settings(true).size() > peer->settings(false).size())
                summary->skipped.push_back(peer->method() + " settings other than " +
                                           peer->settings(false).front() +
                                           " (its ladder with --full)");
        if (options.temporalFrames < 0 && options.tyndall)
            summary->skipped.push_back("temporal stability over " +
                                       std::to_string(kFullTemporalFrames) + " frames (" +
                                       std::to_string(kFastTemporalFrames) + " without --full)");
    }
    if (notTagged > 0)
        summary->skipped.push_back(std::to_string(notTagged) + " case(s) without the tag(s)");

    const std::string flipScript =
        !options.flipScript.empty()
            ? options.flipScript
            : (fs::path(options.casesDir) / ".." / ".." / "tools" / "hdr_flip.py").string();
    summary->flipAvailable = flipAvailable(flipScript);

    std::error_code ec;
    if (!options.outDir.empty()) {
        fs::create_directories(options.outDir, ec);
        if (ec) return fail(error, options.outDir + ": " + ec.message());
    }
    report::RunResult result;
    result.tyndallVersion = std::to_string(TYNDALL_VERSION_MAJOR) + "." +
                            std::to_string(TYNDALL_VERSION_MINOR) + "." +
                            std::to_string(TYNDALL_VERSION_PATCH);
    result.backend = backend.name();
    result.device = backend.device();
    result.startedAt = utcNow();

    if (!options.tyndall) presets.clear();
    size_t peerSettings = 0;
    for (const PeerBackend* peer : options.peers)
        peerSettings += peer->settings(options.full).size();
    const size_t total = selected.size() * (presets.size() + peerSettings);
    size_t index = 0;
    for (const std::string& name : selected) {
        CaseData c;
        if (!loadCase(options.casesDir, name, &c, error)) return false;
        const fs::path caseOut = fs::path(options.outDir) / name;
        const double exposure = previewExposure(c.composite);
        if (!options.outDir.empty()) {
            fs::create_directories(caseOut, ec);
            if (ec) return fail(error, caseOut.string() + ": " + ec.message());
            if (!image::writePngPreview((caseOut / "reference.png").string(), c.composite,
                                        float(exposure), error))
                return false;
        }
        TemporalTruth temporal;
        for (Quality preset : presets) {
            const auto caseStart = std::chrono::steady_clock::now();
            ++index;
            report::CaseResult r;
            r.caseName = name;
            r.note = (c.manifest.expectedHard ? "expected hard: " : "") + c.manifest.note;
            r.preset = presetName(preset);
            r.backend = backend.name();
            const PresetTolerances* given = tolerancesFor(c.manifest, preset);
            PresetTolerances t = given ? *given : PresetTolerances{};
            std::vector<std::string> extraFailures;

            const uint32_t w = c.scene.camera.width, h = c.scene.camera.height;
            if (!backend.beginSequence(w, h, preset, false, error))
                return fail(error, name + " " + r.preset + ": " + backend.name() + ": " + *error);
            SuiteOutputs out;
            const SuiteFrame frame =
                frameOf(c, scene::viewerDesc(c.scene.camera), c.depth, c.colour);
            if (!backend.renderFrame(frame, &out, error)) {
                backend.endSequence();
                return fail(error, name + " " + r.preset + ": " + backend.name() + ": " + *error);
            }
            const bool sized = out.inScatter.width == w && out.inScatter.height == h &&
                               out.inScatter.channels == 3 && out.transmittance.width == w &&
                               out.transmittance.height == h && out.transmittance.channels == 3 &&
                               out.composite.width == w && out.composite.height == h &&
                               out.composite.channels == 3;
            if (!sized) {
                backend.endSequence();
                return fail(error, name + " " + r.preset + ": " + backend.name() +
                                       ": outputs are not 3-channel images of the frame's size");
            }

            // Temporal stability: warm-up frames, then jittered frames of the static scene.
            std::vector<image::Image> frames;
            if (temporalFrames >= 2) {
                if (!temporal.ready &&
                    !prepareTemporal(c, options.warmupFrames, temporalFrames, options.threads,
                                     float(exposure), &temporal, error)) {
                    backend.endSequence();
                    return false;
                }
                // Without the filter each frame is independent: the prepared frames once, the
                // last temporalFrames measured. With it, a sequence of its own (the accuracy frame
                // above stays the preset's unfiltered result) replays the prepared jitter
                // sequence, periodic like an engine's TAA jitter, until at least
                // filterWarmupFrames frames precede the measured ones (the last pass's).
                size_t passes = 1;
                if (options.temporalFilter) {
                    backend.endSequence();
                    for (const std::string& problem : backend.takeProblems())
                        extraFailures.push_back(backend.name() + ": " + problem);
                    if (!backend.beginSequence(w, h, preset, true, error))
                        return fail(error, name + " " + r.preset + ": " + backend.name() +
                                               " (temporal filter): " + *error);
                    const size_t settle =
                        filterWarmupFrames(presetPostprocess(preset).temporalFactor);
                    const size_t before = options.warmupFrames, period = temporal.frames.size();
                    if (settle > before) passes += (settle - before + period - 1) / period;
                }
                const Float4x4 unjittered = scene::viewerDesc(c.scene.camera).viewProjection;
                for (size_t n = 0; n < passes * temporal.frames.size(); ++n) {
                    const size_t k = n % temporal.frames.size();
                    const JitteredFrame& j = temporal.frames[k];
                    SuiteOutputs jitteredOut;
                    SuiteFrame jitteredFrame =
                        frameOf(c,
                                options.temporalFilter ? filteredViewer(j, unjittered, n == 0)
                                                       : j.viewer,
                                j.depth, j.colour);
                    jitteredFrame.inScatterOnly = true;
                    if (!backend.renderFrame(jitteredFrame, &jitteredOut, error)) {
                        backend.endSequence();
                        return fail(error, name + " " + r.preset + ": jittered frame: " + *error);
                    }
                    if (jitteredOut.inScatter.width != w || jitteredOut.inScatter.height != h ||
                        jitteredOut.inScatter.channels != 3) {
                        backend.endSequence();
                        return fail(error, name + " " + r.preset + ": " + backend.name() +
                                               ": a jittered frame's in-scatter is not a 3-channel "
                                               "image of the frame's size");
                    }
                    if (n / temporal.frames.size() == passes - 1 && k >= options.warmupFrames)
                        frames.push_back(std::move(jitteredOut.inScatter));
                }
            }
            backend.endSequence();
            for (const std::string& problem : backend.takeProblems())
                extraFailures.push_back(backend.name() + ": " + problem);

            if (!measure(out, c, &r, error)) return fail(error, name + ": " + *error);

            uint64_t transmittanceNonFinite = 0;
            const double tMax =
                maxAbsDifference(out.transmittance, c.transmittance, &transmittanceNonFinite);
            if (t.transmittanceMaxAbs >= 0.0 &&
                (tMax > t.transmittanceMaxAbs || transmittanceNonFinite > 0)) {
                char text[160];
                std::snprintf(text, sizeof text,
                              "transmittance max abs error %.6g > %.6g (%llu non-finite)", tMax,
                              t.transmittanceMaxAbs,
                              static_cast<unsigned long long>(transmittanceNonFinite));
                extraFailures.push_back(text);
            }

            // The composite the viewer sees, against the reference composite: its bound follows
            // from the in-scatter's and the transmittance's (case_checks.h).
            image::Metrics compositeMetrics;
            if (!image::computeMetrics(out.composite, c.composite, c.manifest.eps,
                                       &compositeMetrics, error))
                return fail(error, name + ": composite: " + *error);
            const double compositeBound = compositeSmapeBound(
                c.colour, c.composite, c.manifest.eps, t.bounds.smape, t.transmittanceMaxAbs);
            if (t.bounds.maxNanInf != report::kNanInfNotChecked &&
                compositeMetrics.nonFiniteCount > t.bounds.maxNanInf)
                extraFailures.push_back("composite: " +
                                        std::to_string(compositeMetrics.nonFiniteCount) +
                                        " NaN/Inf samples > " +
                                        std::to_string(t.bounds.maxNanInf));
            if (compositeBound >= 0.0 && !(compositeMetrics.smape <= compositeBound)) {
                char text[200];
                std::snprintf(text, sizeof text,
                              "composite SMAPE %.4g > %.4g (the in-scatter's bound %.4g plus the "
                              "transmittance's share)",
                              compositeMetrics.smape, compositeBound, t.bounds.smape);
                extraFailures.push_back(text);
            }

            if (!frames.empty()) {
                image::TemporalStability s;
                if (!image::computeTemporalStability(frames, temporal.backgrounds, float(exposure),
                                                     &s, error))
                    return fail(error, name + ": " + *error);
                r.temporal.measured = true;
                r.temporal.frames = uint32_t(frames.size());
                r.temporal.filtered = options.temporalFilter;
                r.temporal.meanChange = s.meanChange;
                r.temporal.p99Change = s.p99Change;
                r.temporal.truthMeanChange = temporal.truth.meanChange;
                r.temporal.truthP99Change = temporal.truth.p99Change;
                // The manifest bounds the flicker beyond the truth's own change under the jitter.
                if (t.bounds.temporalMeanChange >= 0.0)
                    t.bounds.temporalMeanChange += temporal.truth.meanChange;
                if (t.bounds.temporalP99Change >= 0.0)
                    t.bounds.temporalP99Change += temporal.truth.p99Change;
            } else {
                t.bounds.temporalMeanChange = t.bounds.temporalP99Change = -1.0;
            }
            r.tolerances = t.bounds;

            if (!options.outDir.empty() &&
                !writeResultImages(out, c, caseOut, r.preset + "-", exposure, true, &r, error))
                return false;
            if (summary->flipAvailable) {
                double flipMean = 0.0;
                if (hdrFlip(flipScript, c.composite, out.composite, &flipMean)) {
                    r.hasFlip = true;
                    r.flipMean = flipMean;
                }
            }

            report::checkTolerances(r);
            for (const std::string& f : extraFailures)
                r.failures.push_back(f);
            r.passed = r.failures.empty();
            (r.passed ? summary->passed : summary->failed)++;

            if (options.progress) {
                std::string line = "[" + std::to_string(index) + "/" + std::to_string(total) +
                                   "] " + name + " " + r.preset + ": " +
                                   (r.passed ? "pass" : "FAIL") + "  SMAPE " + percent(r.smape) +
                                   "  p99 " + percent(r.p99RelativeError) + "  p50 " +
                                   percent(r.p50RelativeError) + "  off " + percent(r.fractionOff);
                char text[200];
                std::snprintf(text, sizeof text, "  T max %.2g  composite SMAPE %s", tMax,
                              percent(compositeMetrics.smape).c_str());
                line += text;
                if (r.temporal.measured) {
                    // In 8-bit display steps, the unit of the temporal bounds' argument.
                    std::snprintf(text, sizeof text,
                                  "  temporal%s mean %.3g p99 %.3g steps (truth %.3g, %.3g)",
                                  r.temporal.filtered ? " (filtered)" : "",
                                  r.temporal.meanChange / image::kDisplayStep,
                                  r.temporal.p99Change / image::kDisplayStep,
                                  temporal.truth.meanChange / image::kDisplayStep,
                                  temporal.truth.p99Change / image::kDisplayStep);
                    line += text;
                }
                if (r.hasFlip) {
                    std::snprintf(text, sizeof text, "  FLIP %.4f", r.flipMean);
                    line += text;
                }
                std::snprintf(text, sizeof text, "  GPU %.2f ms  CPU %.1f ms  (%.1f s)",
                              r.gpu.valid ? r.gpu.totalMs : 0.0, r.cpuMs, seconds(caseStart));
                line += text;
                std::fprintf(options.progress, "%s\n", line.c_str());
                for (const std::string& f : r.failures)
                    std::fprintf(options.progress, "    %s\n", f.c_str());
                std::fflush(options.progress);
            }
            result.cases.push_back(std::move(r));
        }
        for (PeerBackend* peer : options.peers)
            if (!runPeer(*peer, backend, c, options, caseOut, exposure, total, &index, &result,
                         summary, error))
                return false;
    }

    if (!options.outDir.empty()) {
        const fs::path out(options.outDir);
        if (!report::writeResultsFile((out / "results.json").string(), result, error) ||
            !report::writeSpeedAccuracySvg((out / "chart.svg").string(), result, error) ||
            !report::writeHtmlReport((out / "report.html").string(), result,
                                     report::speedAccuracySvg(result), error))
            return false;
    }
    if (options.progress)
        std::fprintf(options.progress, "%u passed, %u failed%s (%.1f s)\n", summary->passed,
                     summary->failed,
                     summary->skippedResults
                         ? (", " + std::to_string(summary->skippedResults) + " skipped").c_str()
                         : "",
                     seconds(runStart));
    *run = std::move(result);
    return true;
}

} // namespace tyndall::suite
