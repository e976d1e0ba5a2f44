// The scene parser on arbitrary text (docs/scene-format.md). Properties, besides "no crash, no
// leak, no undefined behaviour, no exception" (the sanitizers and libFuzzer check those):
// - a refused text gets a message "<source>:<line>: ..." naming the source;
// - an accepted scene formats to text that parses back equal, and formats the same again;
// - the SDK descriptors it implies (viewerDesc, shadowMapDesc) can be computed.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "tyndall/scene/scene.h"

using tyndall::fuzz::check;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    tyndall::scene::Scene scene;
    std::string error;
    if (!tyndall::scene::parseScene(text, "fuzz.scene", &scene, &error)) {
        check(error.rfind("fuzz.scene:", 0) == 0, "a parse error starts with the source name");
        return 0;
    }
    const std::string formatted = tyndall::scene::formatScene(scene);
    tyndall::scene::Scene again;
    std::string againError;
    const bool reparsed = tyndall::scene::parseScene(formatted, "formatted.scene", &again,
                                                     &againError);
    if (!reparsed) std::fprintf(stderr, "%s\n", againError.c_str());
    check(reparsed, "formatScene's text parses");
    check(again == scene, "formatScene's text parses back equal");
    check(tyndall::scene::formatScene(again) == formatted, "formatScene is stable");

    const tyndall::ViewerDesc viewer = tyndall::scene::viewerDesc(scene.camera);
    (void)viewer;
    for (const tyndall::scene::SceneLight& light : scene.lights) {
        const tyndall::ShadowMapDesc shadow = tyndall::scene::shadowMapDesc(light, scene.camera);
        check(shadow.elementCount <= tyndall::kMaxShadowElements,
              "shadowMapDesc's element count is at most kMaxShadowElements");
    }
    return 0;
}
