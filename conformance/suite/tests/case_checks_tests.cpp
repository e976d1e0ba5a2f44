// Every image a case loads is checked (case_checks.h): a stored case with one image replaced by
// NaN, ±Inf, 0, -1 or 1e30, or a manifest whose eps is not bless's, must not load. Each test
// copies a stored case, tampers with one file and loads the copy.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include <unistd.h>

#include "tyndall/suite/case_checks.h"
#include "tyndall/suite/case_data.h"

using namespace tyndall;
using namespace tyndall::suite;

namespace {

namespace fs = std::filesystem;

constexpr const char* kCase = "shadow_all_far"; // 320 x 180, one shadow map

// A fresh copy of the stored case under a scratch folder; removed with the object.
struct CaseCopy {
    fs::path root;
    CaseCopy() {
        root = fs::temp_directory_path() /
               ("tyndall_case_checks_" + std::to_string(::getpid()));
        fs::remove_all(root);
        fs::create_directories(root);
        fs::copy(fs::path(TYNDALL_CASES_DIR) / kCase, root / kCase, fs::copy_options::recursive);
    }
    ~CaseCopy() {
        std::error_code ignored;
        fs::remove_all(root, ignored);
    }
    std::string file(const char* folder, const std::string& name) const {
        return (root / kCase / folder / name).string();
    }
};

// Rewrites one stored image with every sample (or one sample) set to `value`.
void tamper(const std::string& path, image::ExrPixel pixel, float value, bool everySample) {
    image::Image image;
    std::string error;
    REQUIRE(image::readExr(path, &image, &error));
    if (everySample)
        for (float& v : image.data) v = value;
    else
        image.data[image.data.size() / 2 + 1] = value;
    REQUIRE(image::writeExr(path, image, pixel, &error));
}

std::string loadError(const CaseCopy& copy) {
    CaseData data;
    std::string error;
    const bool ok = loadCase(copy.root.string(), kCase, &data, &error);
    return ok ? std::string("(loaded)") : error;
}

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

} // namespace

TEST_CASE("the stored case loads as it is") {
    CaseCopy copy;
    CHECK(loadError(copy) == "(loaded)");
}

TEST_CASE("a reference composite of NaN, ±Inf, 0, -1 or 1e30 does not load") {
    // It was used only for previews and FLIP, so any of these passed.
    for (float value : {kNaN, kInf, -kInf, 0.0f, -1.0f, 1e30f, 2.0f}) {
        for (bool every : {true, false}) {
            CaseCopy copy;
            const std::string path = copy.file(kReferenceDir, kCompositeFile);
            // Float storage so 1e30 and the one changed sample survive as written.
            tamper(path, image::ExrPixel::Float, value, every);
            const std::string error = loadError(copy);
            INFO(value << (every ? " everywhere: " : " in one sample: ") << error);
            CHECK(error.rfind(path + ": pixel (", 0) == 0);
        }
    }
}

TEST_CASE("inputs and references outside their ranges do not load, naming the file and pixel") {
    struct Tamper {
        const char* folder;
        const char* file;
        float value;
        const char* range;
    };
    const Tamper tampers[] = {
        {kInputsDir, kColourFile, kNaN, "radiance"},
        {kInputsDir, kColourFile, kInf, "radiance"},
        {kInputsDir, kColourFile, -kInf, "radiance"},
        {kInputsDir, kColourFile, -1.0f, "radiance"},
        {kInputsDir, kDepthFile, kNaN, "clip depth"},
        {kInputsDir, kDepthFile, 1.5f, "clip depth"},
        {kInputsDir, kDepthFile, -0.25f, "clip depth"},
        {kInputsDir, "shadow0.exr", kNaN, "shadow depth"},
        {kInputsDir, "shadow0.exr", 1.01f, "shadow depth"},
        {kInputsDir, "shadow0.exr", -1.0f, "shadow depth"},
        {kReferenceDir, kInScatterFile, kNaN, "radiance"},
        {kReferenceDir, kInScatterFile, -1.0f, "radiance"},
        {kReferenceDir, kInScatterFile, kInf, "radiance"},
        {kReferenceDir, kTransmittanceFile, 1.5f, "transmittance"},
        {kReferenceDir, kTransmittanceFile, -0.5f, "transmittance"},
        {kReferenceDir, kTransmittanceFile, kNaN, "transmittance"},
    };
    for (const Tamper& t : tampers) {
        CaseCopy copy;
        const std::string path = copy.file(t.folder, t.file);
        tamper(path, image::ExrPixel::Float, t.value, false);
        const std::string error = loadError(copy);
        INFO(t.file << " = " << t.value << ": " << error);
        CHECK(error.rfind(path + ": pixel (", 0) == 0);
        CHECK(error.find(t.range) != std::string::npos);
    }
}

TEST_CASE("a reference composite that is not colour · T + L does not load") {
    // Within the ranges, but 1 % off in every sample: 20 times half's rounding.
    CaseCopy copy;
    const std::string path = copy.file(kReferenceDir, kCompositeFile);
    image::Image composite;
    std::string error;
    REQUIRE(image::readExr(path, &composite, &error));
    for (float& v : composite.data) v *= 1.01f;
    REQUIRE(image::writeExr(path, composite, image::ExrPixel::Float, &error));
    const std::string message = loadError(copy);
    INFO(message);
    CHECK(message.find("colour · T + L") != std::string::npos);
}

TEST_CASE("an eps that is not bless's rule for the stored in-scatter does not load") {
    CaseCopy copy;
    const std::string manifest = (copy.root / kCase / kManifestFile).string();
    std::string text, error;
    REQUIRE(readTextFile(manifest, &text, &error));
    const size_t at = text.find("metric eps ");
    REQUIRE(at != std::string::npos);
    const size_t end = text.find('\n', at);
    // Within the parser's range, but 100 times the rule's floor: most pixels would be weighed by
    // absolute error, below the reference's own scale.
    CaseData data;
    REQUIRE(loadCase(TYNDALL_CASES_DIR, kCase, &data, &error));
    const double rule = data.manifest.eps;
    REQUIRE(writeTextFile(manifest,
                          text.substr(0, at) + "metric eps " + std::to_string(100.0 * rule) +
                              text.substr(end),
                          &error));
    const std::string message = loadError(copy);
    INFO(message);
    CHECK(message.rfind(manifest + ": metric: field 'eps'", 0) == 0);
}

TEST_CASE("the composite bound adds the transmittance's share to the in-scatter's") {
    // Colour 1, composite 0.5 everywhere (T = 0.25, L = 0.25, say): the share of T's bound 0.001
    // is 0.001 / 0.5 plus rounding.
    image::Image colour(4, 4, 3, 1.0f), composite(4, 4, 3, 0.5f);
    const double bound = compositeSmapeBound(colour, composite, 1e-6, 0.01, 0.001);
    const double share = (0.001 + std::ldexp(1.0, -10) * 0.5 + compositeRounding(0.0, 0.5)) /
                         (0.5 + 1e-6);
    CHECK(bound == Approx(0.01 + share).epsilon(1e-12));
    CHECK(compositeSmapeBound(colour, composite, 1e-6, -1.0, 0.001) < 0.0);
    // No transmittance bound: T may be off by up to 1, so each sample's share is capped at 1.
    CHECK(compositeSmapeBound(colour, composite, 1e-6, 0.01, -1.0) == Approx(1.01));
}
