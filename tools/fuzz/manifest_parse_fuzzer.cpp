// The case manifest parser on arbitrary text (docs/conformance.md). Properties, besides the
// sanitizers' "no crash, no leak, no undefined behaviour" and "no exception":
// - a refused text gets a message "<source>:<line>: ..." naming the source;
// - an accepted manifest formats to text that parses back equal;
// - replacing the text's blessed lines by the manifest's own values keeps it equal (bless's
//   rewrite of an unchanged blessing changes nothing that parses).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "tyndall/suite/manifest.h"

using tyndall::fuzz::check;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    tyndall::suite::Manifest manifest;
    std::string error;
    if (!tyndall::suite::parseManifest(text, "fuzz.manifest", &manifest, &error)) {
        check(error.rfind("fuzz.manifest:", 0) == 0, "a parse error starts with the source name");
        return 0;
    }
    tyndall::suite::Manifest again;
    const bool reparsed = tyndall::suite::parseManifest(tyndall::suite::formatManifest(manifest),
                                                        "formatted.manifest", &again, &error);
    if (!reparsed) std::fprintf(stderr, "%s\n", error.c_str());
    check(reparsed, "formatManifest's text parses");
    check(again == manifest, "formatManifest's text parses back equal");

    tyndall::suite::Manifest rewritten;
    const bool rewrittenParses = tyndall::suite::parseManifest(
        tyndall::suite::replaceBlessedLines(text, manifest), "rewritten.manifest", &rewritten,
        &error);
    if (!rewrittenParses) std::fprintf(stderr, "%s\n", error.c_str());
    check(rewrittenParses, "replaceBlessedLines with the manifest's own values parses");
    check(rewritten == manifest, "replaceBlessedLines with the manifest's own values keeps it");
    return 0;
}
