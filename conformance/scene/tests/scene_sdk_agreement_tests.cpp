// One rule for the parser and the SDK: a scene the parser accepts is one whose descriptors the
// SDK accepts. Each line below was accepted by the parser and refused by the SDK only after
// baking (singular or non-finite matrices, out-of-range descriptor fields); each must now be
// refused by the parser, naming the line and the field. Candidates the SDK accepts (fov 1e-5, a
// spot's cos_outer 1e-38, an omni far of 3e38, ...) are legal scenes and are not listed.
#include <catch2/catch.hpp>

#include <string>

#include "tyndall/scene/scene.h"

using tyndall::scene::parseScene;
using tyndall::scene::Scene;

namespace {

struct Hostile {
    const char* line;
    const char* mustName; // the scene field (quoted) the message must name
};

// Parsed as line 3 after a directional light on line 2 (so a `shadow` line has a light).
const Hostile kHostile[] = {
    {"shadow half_extent 1e-30", "'half_extent'"},
    {"shadow depth_range 1e-38", "'depth_range'"},
    {"shadow depth_range 3e32", "'depth_range'"},
    {"shadow centre 1e38 0 0", "'centre'"},
    {"camera fov 6e-29", "'fov'"},
    {"camera near 1e-31", "'near'"},
    {"camera eye 3.4e38 0 0", "'eye'"},
    {"camera far 1e30", "'far'"},
    {"camera near 1e-7", "'near'"},
    {"phase hg density 1 1 1 g 0.9995", "'g'"},
    {"light directional direction 1e-30 -1e-30 0", "'direction'"},
    {"light spot position 0 5 0 direction 0 -1 0 cos_outer 0.99999999", "'cos_outer'"},
    {"light spot position 0 5 0 direction 1e-30 -1e-30 0", "'direction'"},
    {"light spot position 0 5 0 direction 0 -1 0 near 1e-30", "'near'"},
    {"light omni position 1e38 0 0", "'position'"},
    {"light omni position 0 1 0 near 1e-30 far 30", "'near'"},
    {"shadow half_extent 3e38", "'half_extent'"},
    {"shadow layout array depth_range 3e38", "'depth_range'"},
    {"camera near 0.001 far 1000", "'near'"},
    {"camera depth reversed near 1e-30", "'near'"},
    {"camera depth reversed_infinite far 1e13", "'far'"},
    {"light omni position 0 1 0 near 1e-38 far 1e-37", "fields 'near' and 'far'"},
    {"shadow depth_range 1e-7", "'depth_range'"},
    {"shadow half_extent 1e-12", "'half_extent'"},
    {"shadow centre 0 1e30 0", "'centre'"},
};

std::string parseError(const std::string& text) {
    Scene scene;
    std::string error;
    const bool ok = parseScene(text, "hostile.scene", &scene, &error);
    return ok ? std::string("(accepted)") : error;
}

} // namespace

TEST_CASE("what the SDK refuses, the parser refuses on the line, naming the field") {
    for (const Hostile& h : kHostile) {
        const std::string text =
            std::string("# hostile\nlight directional direction 0.3 -1 0.2\n") + h.line + "\n";
        const std::string error = parseError(text);
        INFO("line: " << h.line << "\nerror: " << error);
        CHECK(error.rfind("hostile.scene:3: ", 0) == 0);
        CHECK(error.find(h.mustName) != std::string::npos);
    }
}
