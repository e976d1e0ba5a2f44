// tyndall-conformance: the conformance suite engine teams run before a release.
//   list   the cases, their tags and notes
//   bless  bake the scenes, store inputs and ground-truth references, update the provenance
//   run    render the stored inputs through a backend and compare with the references
//   derive-tolerances  measure low/medium/high and rewrite their bounds by the documented rule
// docs/conformance.md has the details. Exit status: 0 all passed, 1 a case failed or the
// backend's checking reported a problem, 2 the suite could not run (usage, files, device).
#include <algorithm>
#include <cstdio>
#include <memory>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "tyndall/peers/vulkan_peer_backend.h"
#include "tyndall/suite/bless.h"
#include "tyndall/suite/case_data.h"
#include "tyndall/suite/derive.h"
#include "tyndall/suite/runner.h"
#include "tyndall/suite/vulkan_suite_backend.h"

using namespace tyndall;
using namespace tyndall::suite;

namespace {

const char* kUsage =
    "usage: tyndall-conformance <command> [options]\n"
    "\n"
    "commands:\n"
    "  list   [--cases DIR]                  the cases with their tags and notes\n"
    "  bless  [--case NAME]... [--cases DIR] bake inputs, make references, update provenance\n"
    "  run    [options]                      render the cases and compare with the references\n"
    "  derive-tolerances [--case NAME]... [--cases DIR] [--no-validation]\n"
    "                                        run low, medium and high (8 jittered frames) and\n"
    "                                        rewrite their tolerance lines by the rule of\n"
    "                                        docs/conformance.md (cases tagged 'exact' are kept)\n"
    "\n"
    "run options:\n"
    "  --backend vulkan        the backend to render with (the only one built in)\n"
    "  --preset P              low, medium, high, ultra or all (repeatable; default: ultra,\n"
    "                          all with --full)\n"
    "  --case NAME             only this case (repeatable)\n"
    "  --tag TAG               only cases with this tag (repeatable), e.g. fast\n"
    "  --methods M,M,...       the method axis: tyndall (the presets), march (a per-pixel\n"
    "                          ray march), froxel (a froxel grid); default tyndall. The peers\n"
    "                          are measured at their default setting (march 64, froxel 12px\n"
    "                          x64), at their ladders with --full, never judged against the\n"
    "                          tolerances\n"
    "  --full                  every preset, temporal stability over 8 frames\n"
    "  --temporal-frames N     jittered frames for temporal stability (0: off; default 4, 8\n"
    "                          with --full)\n"
    "  --temporal-filter       temporal stability with ContextDesc::temporalFilter on, as an\n"
    "                          engine runs it (jitter, previous view-projection, reset, warm-up)\n"
    "  --out DIR               results.json, chart.svg, report.html, images (default\n"
    "                          out/conformance)\n"
    "  --no-validation         without the Vulkan validation layer (the run says so)\n"
    "  --flip-script PATH      the HDR-FLIP helper (default: tools/hdr_flip.py of the tree)\n"
    "\n"
    "common options:\n"
    "  --cases DIR             the cases folder (default conformance/cases)\n"
    "  --threads N             CPU threads of the baker and integrator (default: all)\n"
    "  --help                  this text\n";

int usageError(const std::string& what) {
    std::fprintf(stderr, "tyndall-conformance: %s\n\n%s", what.c_str(), kUsage);
    return 2;
}

int fatal(const std::string& what) {
    std::fprintf(stderr, "tyndall-conformance: %s\n", what.c_str());
    return 2;
}

bool parseCount(const std::string& text, int* value) {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || v < 0 || v > 100000) return false;
    *value = int(v);
    return true;
}

int list(const std::string& casesDir) {
    std::vector<std::string> names;
    std::string error;
    if (!listCases(casesDir, &names, &error)) return fatal(error);
    for (const std::string& name : names) {
        Manifest manifest;
        const std::string path = (std::filesystem::path(casesDir) / name / kManifestFile).string();
        if (!loadManifest(path, &manifest, &error)) {
            std::printf("%-24s (%s)\n", name.c_str(), error.c_str());
            continue;
        }
        std::string tags;
        for (const std::string& t : manifest.tags)
            tags += (tags.empty() ? "" : ",") + t;
        std::printf("%-24s %-10s %s%s\n", name.c_str(), tags.c_str(),
                    manifest.expectedHard ? "[expected hard] " : "", manifest.note.c_str());
    }
    return 0;
}

int bless(const std::string& casesDir, const std::vector<std::string>& requested,
          unsigned threads) {
    std::vector<std::string> names = requested;
    std::string error;
    if (names.empty() && !listCases(casesDir, &names, &error)) return fatal(error);
    BlessOptions options;
    options.threads = threads;
    for (const std::string& name : names) {
        Manifest blessed;
        if (!blessCase(casesDir, name, options, &blessed, &error)) return fatal(error);
        std::printf("blessed %-24s truth %.2f s, max relative error bound %.2g, eps %.3g\n",
                    name.c_str(), blessed.provenance.seconds,
                    blessed.provenance.maxRelativeErrorBound, blessed.eps);
        std::fflush(stdout);
    }
    std::printf("review: git diff %s (manifests); the references' images show in the report of "
                "tyndall-conformance run\n",
                casesDir.c_str());
    return 0;
}

// Runs the selected cases at low, medium and high through the Vulkan backend and rewrites their
// tolerance lines (and `rationale derived` lines) by the rule; everything else is kept.
int deriveCommand(RunOptions options, bool validation) {
    std::string error;
    VulkanSuiteBackend backend;
    if (!backend.create(validation, &error)) return fatal("vulkan: " + error);
    options.presets = {Quality::Low, Quality::Medium, Quality::High};
    options.temporalFrames = 8; // as --full: the flicker bounds are derived from what it measures
    options.outDir.clear();
    if (options.caseNames.empty() && !listCases(options.casesDir, &options.caseNames, &error))
        return fatal(error);
    report::RunResult run;
    RunSummary summary;
    const bool ran = runSuite(backend, options, &run, &summary, &error);
    const std::vector<std::string> late = backend.finish();
    if (!ran) return fatal(error);
    for (const std::string& p : late)
        std::fprintf(stderr, "vulkan at device destruction: %s\n", p.c_str());
    for (const std::string& name : options.caseNames) {
        const std::string path =
            (std::filesystem::path(options.casesDir) / name / kManifestFile).string();
        Manifest manifest;
        if (!loadManifest(path, &manifest, &error)) return fatal(error);
        if (hasTag(manifest, "exact")) {
            std::printf("kept    %-24s (tagged exact: its bounds are 0 by argument)\n",
                        name.c_str());
            continue;
        }
        // A case with a spot or an omni light is held at High to the local lights' target.
        scene::Scene scene;
        const std::string scenePath =
            (std::filesystem::path(options.casesDir) / name / kSceneFile).string();
        if (!scene::loadScene(scenePath, &scene, &error)) return fatal(error);
        const bool localLights = std::any_of(
            scene.lights.begin(), scene.lights.end(),
            [](const scene::SceneLight& l) { return l.light.type != LightType::Directional; });
        std::vector<DerivedTolerances> derived;
        for (const report::CaseResult& r : run.cases) {
            if (r.caseName != name) continue;
            Quality q;
            if (!parsePresetName(r.preset, &q)) return fatal(name + ": preset " + r.preset);
            const AccuracyTarget* target =
                localLights && q == Quality::High ? &kLocalLightHighTarget : nullptr;
            DerivedTolerances d;
            if (!deriveTolerances(r, q, tolerancesFor(manifest, q), target, &d, &error))
                return fatal(error);
            derived.push_back(d);
        }
        std::string text;
        if (!readTextFile(path, &text, &error)) return fatal(error);
        const std::string updated = replaceDerivedLines(text, derived);
        Manifest check;
        if (!parseManifest(updated, path, &check, &error))
            return fatal("derived manifest does not parse (a defect): " + error);
        if (!writeTextFile(path, updated, &error)) return fatal(error);
        std::printf("derived %-24s\n", name.c_str());
        for (const DerivedTolerances& d : derived)
            std::printf("    %s", formatTolerance(d.tolerances).c_str());
    }
    std::printf("review: git diff %s; then tyndall-conformance run --full must pass\n",
                options.casesDir.c_str());
    return late.empty() ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) return usageError("missing command");
    const std::string command = argv[1];
    if (command == "--help" || command == "-h" || command == "help") {
        std::fputs(kUsage, stdout);
        return 0;
    }
    RunOptions options;
    std::vector<std::string> methods = {"tyndall"};
    std::string backendName = "vulkan";
    bool validation = true;
    int threads = 0;
    for (int i = 2; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&](std::string* out) {
            if (i + 1 >= argc) return false;
            *out = argv[++i];
            return true;
        };
        std::string v;
        if (arg == "--help" || arg == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (arg == "--cases") {
            if (!value(&options.casesDir)) return usageError("--cases needs a folder");
        } else if (arg == "--case") {
            if (!value(&v)) return usageError("--case needs a name");
            options.caseNames.push_back(v);
        } else if (arg == "--threads") {
            if (!value(&v) || !parseCount(v, &threads))
                return usageError("--threads needs a number");
        } else if (command == "derive-tolerances" && arg == "--no-validation") {
            validation = false;
        } else if (command != "run") {
            return usageError("unknown option '" + arg + "' for '" + command + "'");
        } else if (arg == "--backend") {
            if (!value(&backendName)) return usageError("--backend needs a name");
        } else if (arg == "--preset") {
            if (!value(&v)) return usageError("--preset needs low, medium, high, ultra or all");
            if (v == "all") {
                options.presets = {Quality::Low, Quality::Medium, Quality::High, Quality::Ultra};
            } else {
                Quality q;
                if (!parsePresetName(v, &q))
                    return usageError("unknown preset '" + v +
                                      "' (low, medium, high, ultra or all)");
                options.presets.push_back(q);
            }
        } else if (arg == "--tag") {
            if (!value(&v)) return usageError("--tag needs a tag");
            options.tags.push_back(v);
        } else if (arg == "--methods") {
            if (!value(&v)) return usageError("--methods needs a list, e.g. tyndall,march,froxel");
            methods.clear();
            size_t start = 0;
            while (start <= v.size()) {
                const size_t comma = std::min(v.find(',', start), v.size());
                const std::string name = v.substr(start, comma - start);
                peers::PeerMethod m;
                if (name != "tyndall" && !peers::parseMethodName(name, &m))
                    return usageError("unknown method '" + name + "' (tyndall, march, froxel)");
                if (std::find(methods.begin(), methods.end(), name) == methods.end())
                    methods.push_back(name);
                start = comma + 1;
            }
        } else if (arg == "--full") {
            options.full = true;
        } else if (arg == "--temporal-frames") {
            if (!value(&v) || !parseCount(v, &options.temporalFrames) ||
                options.temporalFrames == 1)
                return usageError("--temporal-frames needs 0 or a count >= 2");
        } else if (arg == "--temporal-filter") {
            options.temporalFilter = true;
        } else if (arg == "--out") {
            if (!value(&options.outDir)) return usageError("--out needs a folder");
        } else if (arg == "--no-validation") {
            validation = false;
        } else if (arg == "--flip-script") {
            if (!value(&options.flipScript)) return usageError("--flip-script needs a path");
        } else {
            return usageError("unknown option '" + arg + "'");
        }
    }
    options.threads = unsigned(threads);

    if (command == "list") return list(options.casesDir);
    if (command == "bless") return bless(options.casesDir, options.caseNames, options.threads);
    if (command == "derive-tolerances") return deriveCommand(options, validation);
    if (command != "run") return usageError("unknown command '" + command + "'");

    if (backendName != "vulkan")
        return usageError("unknown backend '" + backendName +
                          "' (built in: vulkan; an engine links its own SuiteBackend, see "
                          "docs/conformance.md)");
    std::string error;
    VulkanSuiteBackend backend;
    if (!backend.create(validation, &error)) return fatal("vulkan: " + error);
    std::fprintf(stderr, "backend vulkan on %s\n", backend.device().c_str());
    options.tyndall = std::find(methods.begin(), methods.end(), "tyndall") != methods.end();
    std::vector<std::unique_ptr<peers::VulkanPeerBackend>> peerBackends;
    for (const std::string& name : methods) {
        peers::PeerMethod m;
        if (!peers::parseMethodName(name, &m)) continue;
        peerBackends.push_back(
            std::make_unique<peers::VulkanPeerBackend>(m, backend.headlessDevice()));
        if (!peerBackends.back()->create(&error)) return fatal(name + ": " + error);
        options.peers.push_back(peerBackends.back().get());
    }
    report::RunResult run;
    RunSummary summary;
    const bool ran = runSuite(backend, options, &run, &summary, &error);
    peerBackends.clear(); // before the device goes

    const std::vector<std::string> late = backend.finish();
    if (!ran) return fatal(error);
    for (const std::string& s : summary.skipped)
        std::fprintf(stderr, "skipped: %s\n", s.c_str());
    if (!summary.flipAvailable)
        std::fprintf(stderr, "HDR-FLIP not measured (python3 with flip_evaluator not found)\n");
    for (const std::string& p : late)
        std::fprintf(stderr, "FAIL: vulkan at device destruction: %s\n", p.c_str());
    if (!options.outDir.empty())
        std::fprintf(stderr, "report: %s\n",
                     (std::filesystem::path(options.outDir) / "report.html").string().c_str());
    if (!validation) std::fprintf(stderr, "note: run without the validation layer\n");
    return summary.failed == 0 && late.empty() ? 0 : 1;
}
