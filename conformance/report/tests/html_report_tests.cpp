#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "file_io.h"
#include "markup.h"
#include "sample_run.h"
#include "tyndall/image/image.h"
#include "tyndall/report/html_report.h"
#include "tyndall/report/speed_accuracy_chart.h"

using namespace tyndall::report;
namespace fs = std::filesystem;

namespace {

std::string readBack(const fs::path& path) {
    std::string text;
    REQUIRE(readTextFile(path.string(), &text, nullptr));
    return text;
}

} // namespace

TEST_CASE("html: text is escaped, a <script> case name included") {
    RunResult run;
    run.backend = "vulkan";
    run.device = "Device & Co <1>";
    CaseResult c = sampleCase("<script>alert('x')</script>", "high", 1.0, 0.02);
    c.note = "quotes \" and ' and &";
    c.failures = {"SMAPE 0.02 > 0.01 <b>"};
    run.cases.push_back(c);
    const fs::path path = scratchFolder() / "escaped.html";
    std::string error;
    REQUIRE(writeHtmlReport(path.string(), run, speedAccuracySvg(run), &error));
    const std::string html = readBack(path);
    CHECK(html.find("<script") == std::string::npos);
    CHECK(html.find("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;") != std::string::npos);
    CHECK(html.find("Device &amp; Co &lt;1&gt;") != std::string::npos);
    CHECK(html.find("quotes &quot; and &#39; and &amp;") != std::string::npos);
    CHECK(html.find("SMAPE 0.02 &gt; 0.01 &lt;b&gt;") != std::string::npos);
    CHECK(html.find("<b>") == std::string::npos);
}

TEST_CASE("html: summary, chart, tables and embedded images") {
    const fs::path folder = scratchFolder() / "report";
    fs::create_directories(folder / "images");
    tyndall::image::Image image(2, 2, 3, 0.5f);
    std::string error;
    REQUIRE(tyndall::image::writePng8((folder / "images" / "ref.png").string(), image, &error));
    std::string pngBytes;
    REQUIRE(readTextFile((folder / "images" / "ref.png").string(), &pngBytes, nullptr));
    REQUIRE(writeTextFile((folder / "images" / "fake.png").string(), "GIF89a", nullptr));

    RunResult run;
    run.tyndallVersion = "0.1.0";
    run.backend = "vulkan";
    run.device = "Test GPU";
    run.startedAt = "2016-03-16T14:05:00Z";
    CaseResult pass = sampleCase("sun shafts", "high", 2.0, 0.004);
    pass.referenceImage = "images/ref.png";
    pass.resultImage = "images/missing.png";
    pass.differenceImage = "images/fake.png";
    pass.temporal = {true, 16, 0.001, 0.01};
    pass.tolerances.temporalP99Change = 0.05;
    checkTolerances(pass);
    CaseResult fail = sampleCase("thin walls", "low", 0.5, 0.02);
    checkTolerances(fail);
    run.cases = {pass, fail};

    const fs::path path = folder / "report.html";
    REQUIRE(writeHtmlReport(path.string(), run, "<?xml version=\"1.0\"?>\n" + speedAccuracySvg(run),
                            &error));
    const std::string html = readBack(path);
    CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
    CHECK(html.find("1 of 2 results failed") != std::string::npos);
    CHECK(html.find("Test GPU") != std::string::npos);
    CHECK(html.find("0.1.0") != std::string::npos);
    CHECK(html.find("<svg xmlns") != std::string::npos);
    CHECK(html.find("<?xml") == std::string::npos);
    CHECK(html.find("data:image/png;base64," + base64(pngBytes) + "\"") != std::string::npos);
    CHECK(html.find("Result image not available: ") != std::string::npos);
    CHECK(html.find("missing.png") != std::string::npos);
    CHECK(html.find("is not a PNG file") != std::string::npos);
    CHECK(html.find("No image was recorded.") != std::string::npos); // the second case
    CHECK(html.find("SMAPE 0.02 &gt; 0.01") != std::string::npos);
    CHECK(html.find("GPU: render volume") != std::string::npos);
    CHECK(html.find("p99 change") != std::string::npos);
    CHECK(html.find("<td class=\"fail\">FAIL</td>") != std::string::npos);
    CHECK(html.find("<td class=\"pass\">pass</td>") != std::string::npos);
    // Self-contained: nothing is fetched.
    CHECK(html.find("src=\"http") == std::string::npos);
    CHECK(html.find("<link") == std::string::npos);
}

TEST_CASE("html: an unwritable path fails naming the file") {
    std::string error;
    const std::string path = (scratchFolder() / "no-such-folder" / "r.html").string();
    CHECK_FALSE(writeHtmlReport(path, RunResult(), "", &error));
    CHECK(error.find(path) == 0);
}

TEST_CASE("base64 of the RFC 4648 test vectors") {
    CHECK(base64("") == "");
    CHECK(base64("f") == "Zg==");
    CHECK(base64("fo") == "Zm8=");
    CHECK(base64("foo") == "Zm9v");
    CHECK(base64("foob") == "Zm9vYg==");
    CHECK(base64("fooba") == "Zm9vYmE=");
    CHECK(base64("foobar") == "Zm9vYmFy");
    CHECK(base64(std::string("\xff\xfe\x00", 3)) == "//4A");
}
