#include <catch2/catch.hpp>

#include <string>

#include "tyndall/scene/scene.h"

using namespace tyndall;
using namespace tyndall::scene;

namespace {

const std::string kDefaultScene = std::string(TYNDALL_SCENES_DIR) + "/default.scene";

} // namespace

TEST_CASE("the default scene loads and round-trips through formatScene") {
    Scene scene;
    std::string error;
    REQUIRE(loadScene(kDefaultScene, &scene, &error));
    CHECK(error.empty());
    CHECK(!scene.name.empty());
    CHECK(scene.camera.width == 320);
    CHECK(scene.camera.height == 180);
    REQUIRE(scene.lights.size() == 1);
    CHECK(scene.lights[0].light.type == LightType::Directional);
    CHECK(scene.lights[0].shadow.resolution == 512);
    CHECK(scene.medium.phaseTermCount == 2);
    CHECK(!scene.boxes.empty());
    CHECK(!scene.spheres.empty());
    CHECK(!scene.quads.empty());

    const std::string text = formatScene(scene);
    Scene back;
    REQUIRE(parseScene(text, "formatted", &back, &error));
    CHECK(back == scene);
    CHECK(formatScene(back) == text);
}

TEST_CASE("every statement and option round-trips exactly") {
    const char* text = R"(
name  every   feature # spaces inside the name are kept
camera eye 1.5 2.25 -3 target 0.1 0.2 7 up 0 1 0.01 fov 45.5 near 0.01 far 1000 size 64 32 depth reversed
medium absorption 1e-05 0.0002 3e-07
phase isotropic density 0.1 0.2 0.3
phase mie_hazy density 0.01 0 0
phase mie_murky density 0 0.01 0
phase hg density 0.001 0.002 0.003 g -0.3
ambient 0 0 0
sky 2 3 4
light spot position 1 9 2 direction 0 -1 0.1 intensity 100 90 80 cos_outer 0.8 falloff variable power 2.5 near 0.2 far 40 attenuation polynomial factors 1 -0.01 0
shadow resolution 256 depth reversed enabled false
light omni position -4 3 2 intensity 5 5 5 near 0.1 far 20 attenuation inv_polynomial factors 1 0.5 0.25
light directional direction 0.1 -1 0.3 irradiance 3.14159274 2 1
plane normal 0 0 1 offset -7.5 albedo 0.1 0.2 0.3
box min -1 -2 -3 max 1 2 3
box min 0 0 0 max 1 1 1 shadow_only true
sphere centre 0.3 0.1 0.7 radius 0.1
quad origin 0 0 0 edge_u 1 0 0 edge_v 0 0 2 cells 4096 coverage 1 seed 4294967295 albedo 1 1 1
)";
    Scene scene;
    std::string error;
    REQUIRE(parseScene(text, "all.scene", &scene, &error));
    CHECK(scene.name == "every   feature");
    CHECK(scene.camera.depth == DepthConvention::Reversed);
    CHECK(scene.medium.phaseTermCount == 4);
    CHECK(scene.medium.phaseTerms[3].eccentricity == -0.3f);
    REQUIRE(scene.lights.size() == 3);
    CHECK(scene.lights[0].light.spot.falloff == SpotFalloffMode::Variable);
    CHECK(scene.lights[0].shadow.depth == ShadowDepth::Reversed);
    CHECK_FALSE(scene.lights[0].shadow.enabled);
    CHECK(scene.lights[1].light.local.attenuation == AttenuationMode::InvPolynomial);
    CHECK(scene.lights[1].shadow.resolution == 512); // no shadow statement: defaults
    CHECK(scene.quads[0].seed == 4294967295u);
    REQUIRE(scene.boxes.size() == 2);
    CHECK(scene.boxes[1].shadowOnly);

    Scene back;
    REQUIRE(parseScene(formatScene(scene), "formatted", &back, &error));
    CHECK(back == scene);
}

TEST_CASE("every shadow layout round-trips; an omni light defaults to a cube") {
    const char* text = R"(
light directional direction 0.1 -1 0.3
shadow layout atlas cascades 3 split_lambda 0.75 resolution 128 depth reversed depth_range 80
light directional direction 0.1 -1 0.3
shadow layout array cascades 1 split_lambda 0 resolution 64
light directional direction 0 -1 0
shadow layout single resolution 32
light spot position 0 5 0 direction 0 -1 0
shadow layout single resolution 256
light omni position 0 2 0
light omni position 0 2 0
shadow layout paraboloid resolution 200 depth reversed
light omni position 0 2 0
shadow layout cube resolution 16
)";
    Scene scene, back;
    std::string error;
    REQUIRE(parseScene(text, "layouts.scene", &scene, &error));
    REQUIRE(scene.lights.size() == 7);
    const ShadowMapLayout expected[] = {
        ShadowMapLayout::CascadedAtlas, ShadowMapLayout::CascadedArray, ShadowMapLayout::Single,
        ShadowMapLayout::Single,        ShadowMapLayout::Cube,          ShadowMapLayout::DualParaboloid,
        ShadowMapLayout::Cube};
    for (size_t i = 0; i < 7; ++i)
        CHECK(scene.lights[i].shadow.layout == expected[i]);
    CHECK(scene.lights[0].shadow.cascades == 3);
    CHECK(scene.lights[0].shadow.splitLambda == 0.75f);
    CHECK(scene.lights[1].shadow.cascades == 1);
    CHECK(scene.lights[1].shadow.splitLambda == 0.0f);
    CHECK(scene.lights[5].shadow.resolution == 200);
    const std::string formatted = formatScene(scene);
    REQUIRE(parseScene(formatted, "formatted", &back, &error));
    CHECK(back == scene);
    CHECK(formatScene(back) == formatted);

    // Equality sees the layout, and the cascade fields only where they apply.
    Scene changed = scene;
    changed.lights[0].shadow.cascades = 2;
    CHECK(changed != scene);
    changed = scene;
    changed.lights[1].shadow.splitLambda = 0.5f;
    CHECK(changed != scene);
    changed = scene;
    changed.lights[2].shadow.cascades = 2; // a single map has no cascades
    CHECK(changed == scene);
    changed.lights[4].shadow.layout = ShadowMapLayout::DualParaboloid;
    CHECK(changed != scene);
}

TEST_CASE("the lamp-and-fence scene loads with its cube and spot maps and round-trips") {
    Scene scene, back;
    std::string error;
    REQUIRE(loadScene(std::string(TYNDALL_SCENES_DIR) + "/lamp_fence.scene", &scene, &error));
    REQUIRE(scene.lights.size() == 2);
    CHECK(scene.lights[0].light.type == LightType::Omni);
    CHECK(scene.lights[0].shadow.layout == ShadowMapLayout::Cube);
    CHECK(scene.lights[1].light.type == LightType::Spot);
    CHECK(scene.lights[1].shadow.layout == ShadowMapLayout::Single);
    const ShadowMapDesc lamp = shadowMapDesc(scene.lights[0], scene.camera);
    CHECK(lamp.elementCount == 6);
    CHECK(lamp.width <= 512); // baked data stays small
    REQUIRE(parseScene(formatScene(scene), "formatted", &back, &error));
    CHECK(back == scene);
}

TEST_CASE("every camera depth convention round-trips") {
    const std::pair<const char*, DepthConvention> conventions[] = {
        {"standard", DepthConvention::Standard},
        {"reversed", DepthConvention::Reversed},
        {"reversed_infinite", DepthConvention::ReversedInfinite},
        {"standard_infinite", DepthConvention::StandardInfinite}};
    for (const auto& [word, convention] : conventions) {
        INFO(word);
        Scene scene, back;
        std::string error;
        REQUIRE(parseScene(std::string("camera near 0.1 far 300 depth ") + word, "depth.scene",
                           &scene, &error));
        CHECK(scene.camera.depth == convention);
        REQUIRE(parseScene(formatScene(scene), "formatted", &back, &error));
        CHECK(back == scene);
    }
}

TEST_CASE("an empty file is the default scene; equality sees a changed field") {
    Scene parsed;
    std::string error;
    REQUIRE(parseScene("# nothing here\n\n", "empty", &parsed, &error));
    CHECK(parsed == Scene{});

    Scene changed = parsed;
    changed.camera.fovYDegrees = 61.0f;
    CHECK(changed != parsed);
}

TEST_CASE("loadScene names a missing file") {
    Scene scene;
    std::string error;
    CHECK_FALSE(loadScene("no/such/file.scene", &scene, &error));
    CHECK(error.find("no/such/file.scene") != std::string::npos);
}

TEST_CASE("a carriage return before a comment or the line end is a blank, not part of the name") {
    // A `\r` followed by a comment used to stay in the name (the line's `\r` was dropped before
    // the comment was), so formatScene wrote "name x\r\n" and the CRLF reading dropped it.
    for (const char* text : {"name lamp in fog\r# a comment\n", "name lamp in fog \r\r\n",
                             "name\tlamp in fog\r #\r\n", "name lamp in fog\r"}) {
        Scene scene;
        std::string error;
        REQUIRE(parseScene(text, "cr.scene", &scene, &error));
        CHECK(scene.name == "lamp in fog");
        Scene back;
        REQUIRE(parseScene(formatScene(scene), "formatted", &back, &error));
        CHECK(back == scene);
        CHECK(back.name == scene.name);
    }
    // A carriage return between words is a blank between tokens too.
    Scene scene;
    std::string error;
    REQUIRE(parseScene("camera size\r64 32\r\n", "cr.scene", &scene, &error));
    CHECK(scene.camera.width == 64);
}
