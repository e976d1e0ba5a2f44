#include <catch2/catch.hpp>

#include <string>
#include <utility>

#include "tyndall/scene/scene.h"

using tyndall::scene::parseScene;
using tyndall::scene::Scene;

namespace {

struct BadLine {
    const char* line;
    const char* mustName; // the field (quoted) or keyword the message must name
};

// Each line is parsed as line 3 of a file whose line 2 is a valid directional light, so `shadow`
// lines have a light to apply to.
const BadLine kBadLines[] = {
    {"frobnicate 1 2 3", "unknown keyword 'frobnicate'"},
    {"camera eye 0 2", "'eye'"},
    {"camera eye 0 2 target 0 0 0", "'eye'"},
    {"camera fov abc", "'fov'"},
    {"camera fov nan", "'fov'"},
    {"camera fov inf", "'fov'"},
    {"camera fov 1e50", "'fov'"},
    {"camera fov 180", "'fov'"},
    {"camera fov 0", "'fov'"},
    {"camera near 0", "'near'"},
    {"camera near 10 far 5", "'far'"},
    {"camera size 0 180", "'size'"},
    {"camera size 320", "'size'"},
    {"camera size 320.5 180", "'size'"},
    {"camera eye 0 0 0 target 0 0 0", "'target'"},
    {"camera eye 0 0 0 target 0 0 5 up 0 0 1", "'up'"},
    {"camera depth sideways", "'depth'"},
    {"camera bogus 1", "'bogus'"},
    {"camera eye 1 2 3 eye 1 2 3", "'eye'"},
    {"medium absorption -1 0 0", "'absorption'"},
    {"medium absorption 0 0", "'absorption'"},
    {"phase hg density -0.01 0 0 g 0.5", "'density'"},
    {"phase hg density 0.01 0.01 0.01 g 1", "'g'"},
    {"phase hg density 0.01 0.01 0.01 g -1.5", "'g'"},
    {"phase rayleigh density 1 1 1 g 0.5", "'g'"},
    {"phase fog density 1 1 1", "'fog'"},
    {"phase", "phase function"},
    {"phase hg g 0.5", "'density'"},
    {"light directional irradiance 1 1 1", "'direction'"},
    {"light directional direction 0 0 0", "'direction'"},
    {"light directional direction 0 -1 0 irradiance -1 0 0", "'irradiance'"},
    {"light directional direction 0 -1 0 intensity 1 1 1", "'intensity'"},
    {"light laser direction 0 -1 0", "'laser'"},
    {"light spot position 0 5 0 intensity 1 1 1", "'direction'"},
    {"light spot position 0 5 0 direction 0 -1 0 cos_outer 1", "'cos_outer'"},
    {"light spot position 0 5 0 direction 0 -1 0 power 0", "'power'"},
    {"light spot position 0 5 0 direction 0 -1 0 falloff steep", "'falloff'"},
    {"light omni intensity 1 1 1", "'position'"},
    {"light omni position 0 1 0 near 2 far 1", "'far'"},
    {"light omni position 0 1 0 attenuation cubic", "'attenuation'"},
    {"light omni position 0 1 0 attenuation inv_polynomial factors 0 0 0", "'factors'"},
    {"light omni position 0 1 0 cos_outer 0.5", "'cos_outer'"},
    {"shadow resolution 0", "'resolution'"},
    {"shadow resolution 9000", "'resolution'"},
    {"shadow half_extent -1", "'half_extent'"},
    {"shadow depth_range 0", "'depth_range'"},
    {"shadow depth sideways", "'depth'"},
    {"shadow enabled maybe", "'enabled'"},
    {"shadow layout hexagon", "'layout'"},
    {"shadow layout cube", "'layout'"},
    {"shadow layout paraboloid", "'layout'"},
    {"shadow cascades 2", "'cascades'"},
    {"shadow split_lambda 0.5 layout single", "'split_lambda'"},
    {"shadow layout atlas cascades 0", "'cascades'"},
    {"shadow layout array cascades 5", "'cascades'"},
    {"shadow layout array split_lambda 1.5", "'split_lambda'"},
    {"shadow layout atlas split_lambda -0.1", "'split_lambda'"},
    {"ambient 1 1", "'ambient'"},
    {"ambient 1 1 1 1", "ambient"},
    {"sky -1 0 0", "'sky'"},
    {"plane normal 0 0 0", "'normal'"},
    {"plane offset 3", "'normal'"},
    {"box min 0 0 0 max 1 0 1", "'max'"},
    {"box min 0 0 0", "'max'"},
    {"box min 0 0 0 max 1 1 1 albedo 2 0 0", "'albedo'"},
    {"box min 0 0 0 max 1 1 1 shadow_only 2", "'shadow_only'"},
    {"sphere centre 0 0 0 radius -1", "'radius'"},
    {"sphere centre 0 0 0 radius 0", "'radius'"},
    {"sphere radius 1", "'centre'"},
    {"quad origin 0 0 0 edge_u 1 0 0 edge_v 2 0 0", "'edge_v'"},
    {"quad origin 0 0 0 edge_u 1 0 0 edge_v 0 1 0 cells 0", "'cells'"},
    {"quad origin 0 0 0 edge_u 1 0 0 edge_v 0 1 0 coverage 0", "'coverage'"},
    {"quad origin 0 0 0 edge_u 1 0 0 edge_v 0 1 0 coverage 1.5", "'coverage'"},
    {"quad origin 0 0 0 edge_u 1 0 0 edge_v 0 1 0 seed -3", "'seed'"},
    {"quad origin 0 0 0 edge_v 0 1 0", "'edge_u'"},
    {"name", "name"},
};

std::string parseError(const std::string& text) {
    Scene scene;
    std::string error;
    const bool ok = parseScene(text, "bad.scene", &scene, &error);
    return ok ? std::string("(accepted)") : error;
}

} // namespace

TEST_CASE("bad lines are rejected with the file, line number and field") {
    for (const BadLine& bad : kBadLines) {
        const std::string text =
            std::string("# a bad scene\nlight directional direction 0 -1 0\n") + bad.line + "\n";
        const std::string error = parseError(text);
        INFO("line: " << bad.line << "\nerror: " << error);
        CHECK(error.rfind("bad.scene:3: ", 0) == 0);
        CHECK(error.find(bad.mustName) != std::string::npos);
    }
}

TEST_CASE("a shadow layout the light's type cannot have is refused, naming the line and field") {
    const std::pair<const char*, const char*> cases[] = {
        {"light spot position 0 5 0 direction 0 -1 0\nshadow layout cube\n", "'cube'"},
        {"light spot position 0 5 0 direction 0 -1 0\nshadow layout atlas\n", "'atlas'"},
        {"light omni position 0 5 0\nshadow layout single\n", "'single'"},
        {"light omni position 0 5 0\nshadow layout array cascades 2\n", "'array'"},
    };
    for (const auto& [text, layout] : cases) {
        const std::string error = parseError(text);
        INFO(error);
        CHECK(error.rfind("bad.scene:2: shadow: field 'layout' ", 0) == 0);
        CHECK(error.find(layout) != std::string::npos);
    }
}

TEST_CASE("statement-level errors name the line") {
    CHECK(parseError("\nshadow resolution 512\n").rfind("bad.scene:2: shadow: no light", 0) == 0);
    CHECK(parseError("camera fov 50\n\ncamera fov 60\n")
              .rfind("bad.scene:3: camera: given twice", 0) == 0);
    const std::string fivePhases = "phase isotropic density 1 1 1\n"
                                   "phase isotropic density 1 1 1\n"
                                   "phase isotropic density 1 1 1\n"
                                   "phase isotropic density 1 1 1\n"
                                   "phase isotropic density 1 1 1\n";
    CHECK(parseError(fivePhases).rfind("bad.scene:5: phase: more than 4 phase terms", 0) == 0);
    const std::string twoShadows = "light directional direction 0 -1 0\nshadow resolution 64\n"
                                   "shadow resolution 128\n";
    CHECK(parseError(twoShadows).rfind("bad.scene:3: shadow: given twice", 0) == 0);
}

TEST_CASE("comments, blank lines and CRLF endings are accepted") {
    Scene scene;
    std::string error;
    REQUIRE(parseScene("  # comment\r\n\r\nsphere centre 0 0 0 radius 2 # trailing\r\n", "ok.scene",
                       &scene, &error));
    REQUIRE(scene.spheres.size() == 1);
    CHECK(scene.spheres[0].radius == 2.0f);
}
