// The resource limits of a scene (tyndall/scene/limits.h): what a scene may cost is refused at the
// line that crosses a limit, before anything is baked or allocated.
#include <catch2/catch.hpp>

#include <string>

#include "tyndall/scene/limits.h"
#include "tyndall/scene/scene.h"

using namespace tyndall::scene;

namespace {

std::string parseError(const std::string& text) {
    Scene scene;
    std::string error;
    const bool ok = parseScene(text, "big.scene", &scene, &error);
    return ok ? std::string("(accepted)") : error;
}

std::string repeat(const std::string& line, int count) {
    std::string text;
    for (int i = 0; i < count; ++i) text += line;
    return text;
}

} // namespace

TEST_CASE("the camera's pixels are bounded, and the sizes the suite and the benchmark use fit") {
    // 16384² was the documented maximum: 2.7 · 10^8 pixels, 23 GB of case images.
    const std::string error = parseError("name x\ncamera size 16384 16384\n");
    INFO(error);
    CHECK(error.rfind("big.scene:2: camera: field 'size' ", 0) == 0);
    CHECK(error.find(std::to_string(kMaxImagePixels)) != std::string::npos);
    CHECK(parseError("camera size 16384 513\n").rfind("big.scene:1: camera: field 'size'", 0) == 0);
    for (const char* size : {"320 180", "1920 1080", "3840 2160", "16384 512"})
        CHECK(parseError(std::string("camera size ") + size + "\n") == "(accepted)");
}

TEST_CASE("at most kMaxLights lights: the next light line is refused") {
    const std::string lamp = "light omni position 0 1 0\nshadow enabled false\n";
    CHECK(parseError(repeat(lamp, int(kMaxLights))) == "(accepted)");
    const std::string error = parseError(repeat(lamp, int(kMaxLights) + 1));
    INFO(error);
    CHECK(error.rfind("big.scene:" + std::to_string(2 * kMaxLights + 1) + ": light: more than " +
                          std::to_string(kMaxLights) + " lights",
                      0) == 0);
}

TEST_CASE("shadow texels over every map are bounded; 4096² maps stay legal") {
    // 64 suns with 8192² maps made 4.3 · 10^9 texels (6 GB in 14 s): the third map crosses 2^27.
    const std::string sun =
        "light directional direction 0.3 -1 0.2\nshadow resolution 8192 half_extent 40\n";
    const std::string error = parseError(repeat(sun, 64));
    INFO(error);
    CHECK(error.rfind("big.scene:6: shadow: field 'resolution' ", 0) == 0);
    CHECK(error.find(std::to_string(kMaxShadowTexels)) != std::string::npos);
    // Without a shadow line the light's default 512² map counts, blamed on the light's line.
    const std::string many = repeat(sun, 2) + repeat("light directional direction 0 -1 0\n", 2);
    CHECK(parseError(many).rfind("big.scene:5: light: its default shadow ", 0) == 0);
    // What the benchmark's sweeps use: 4096² suns, a 4096² cube next to a 4096² sun.
    CHECK(parseError("camera size 1920 1080\n" + repeat("light directional direction 0 -1 0.2\n"
                                                        "shadow resolution 4096\n",
                                                        4)) == "(accepted)");
    CHECK(parseError("light omni position 0 1 0\nshadow layout cube resolution 4096\n"
                     "light directional direction 0 -1 0.2\nshadow resolution 4096\n") ==
          "(accepted)");
}

TEST_CASE("what a case holds in memory is bounded, naming the line that crosses the limit") {
    // 3840 × 2160 pixels (0.73 GB) and two 8192² suns (1.07 GB): within each limit, not both.
    const std::string text = "camera size 3840 2160\n"
                             "light directional direction 0.3 -1 0.2\nshadow resolution 8192\n"
                             "light directional direction 0.3 -1 0.2\nshadow resolution 8192\n";
    const std::string error = parseError(text);
    INFO(error);
    CHECK(error.rfind("big.scene:5: shadow: brings what the case holds in memory to ", 0) == 0);
    CHECK(error.find(std::to_string(kMaxSceneBytes)) != std::string::npos);
    // The same scene with a smaller camera fits; the camera after the lights is blamed in turn.
    CHECK(parseError("camera size 1920 1080\n" + text.substr(text.find('\n') + 1)) ==
          "(accepted)");
    CHECK(parseError(text.substr(text.find('\n') + 1) + "camera size 3840 2160\n")
              .rfind("big.scene:5: camera: brings", 0) == 0);

    Scene scene;
    std::string why;
    REQUIRE(parseScene("camera size 1920 1080\n", "s", &scene, &why));
    CHECK(checkSceneLimits(scene, &why));
    scene.camera.width = scene.camera.height = 16384; // a tool's size override
    CHECK_FALSE(checkSceneLimits(scene, &why));
    CHECK(why.find("'size'") != std::string::npos);
}

TEST_CASE("primitives are bounded") {
    const std::string box = "box min 0 0 0 max 1 1 1\n";
    CHECK(parseError(repeat(box, int(kMaxPrimitives))) == "(accepted)");
    CHECK(parseError(repeat(box, int(kMaxPrimitives) + 1))
              .rfind("big.scene:" + std::to_string(kMaxPrimitives + 1) + ": box: more than", 0) ==
          0);
}
