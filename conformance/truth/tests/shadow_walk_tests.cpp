// The exact shadow-map walk against canonical visibility evaluated point by point: along random
// rays through synthetic shadow maps (orthographic and perspective elements, standard and reversed
// depth, a depth bias, a two-cascade atlas split at a view depth the rays cross, a cube, dual
// paraboloids), every sample must be lit iff it lies in one of the walk's lit intervals, except
// within a rounding margin of an interval end. The paraboloid's walk samples at most an eighth of
// a texel apart (integrator.h): on these maps it misses no piece the test's samples see.
#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "test_support.h"

using namespace truth_test;

namespace {

Float4x4 toFloat(const glm::dmat4& m) {
    Float4x4 r;
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row)
            r.m[c * 4 + row] = static_cast<float>(m[c][row]);
    return r;
}

// Stored depths with the features that matter: flat plateaus (exact planes), steps (silhouettes)
// and noise (curved bilinear patches), in [lo, hi].
void fillDepths(image::Image* map, uint32_t x0, uint32_t y0, uint32_t w, uint32_t h, double lo,
                double hi, std::mt19937* rng) {
    std::uniform_real_distribution<double> noise(0.0, 1.0);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            double v;
            if ((x / 7 + y / 5) % 3 == 0)
                v = 0.35; // plateau
            else if ((x / 11) % 2 == 0)
                v = 0.2 + 0.6 * noise(*rng); // rough
            else
                v = 0.9; // far floor
            map->at(x0 + x, y0 + y) = static_cast<float>(lo + (hi - lo) * v);
        }
}

struct WalkCase {
    std::string name;
    truth::LightInput light;
    image::Image map;
    glm::dvec3 centre{0.0}; // rays are aimed through here
    double size = 10.0;     // metres
    ViewerDesc viewer;      // cascades: whose view depth picks the cascade
};

WalkCase orthographicCase(bool reversed, float bias, bool atlas, std::mt19937* rng) {
    WalkCase c;
    c.name = std::string("orthographic") + (reversed ? " reversed" : "") +
             (bias != 0.0f ? " biased" : "") + (atlas ? " atlas" : "");
    const glm::dvec3 direction = glm::normalize(glm::dvec3(0.3, -1.0, 0.45));
    c.light =
        directionalLight({float(direction.x), float(direction.y), float(direction.z)}, {1, 1, 1});
    c.light.visibility = truth::Visibility::ShadowMap;
    c.light.depthBias = bias;
    ShadowMapDesc& desc = c.light.shadowDesc;
    desc.depth = reversed ? ShadowDepth::Reversed : ShadowDepth::Standard;
    const glm::dmat4 view =
        glm::lookAtRH(c.centre - 20.0 * direction, c.centre, glm::dvec3(0, 0, 1));
    auto ortho = [&](double half, double range) {
        return reversed ? glm::orthoRH_ZO(-half, half, -half * 0.75, half * 0.75, range, 0.0)
                        : glm::orthoRH_ZO(-half, half, -half * 0.75, half * 0.75, 0.0, range);
    };
    if (!atlas) {
        desc.layout = ShadowMapLayout::Single;
        desc.width = 64;
        desc.height = 48;
        desc.elements[0].viewProjection = toFloat(ortho(8.0, 40.0) * view);
        desc.elements[0].width = 64;
        desc.elements[0].height = 48;
        c.map = image::Image(64, 48, 1);
        fillDepths(&c.map, 0, 0, 64, 48, 0.0, 1.0, rng);
    } else {
        desc.layout = ShadowMapLayout::CascadedAtlas;
        desc.width = 96;
        desc.height = 48;
        desc.elementCount = 2;
        desc.elements[0].viewProjection = toFloat(ortho(3.0, 40.0) * view); // the near cascade
        desc.elements[0].offsetX = 64;
        desc.elements[0].width = 32;
        desc.elements[0].height = 24;
        desc.elements[1].viewProjection = toFloat(ortho(8.0, 40.0) * view);
        desc.elements[1].width = 64;
        desc.elements[1].height = 48;
        // The viewer 15 m from the centre: the split at view depth 14 crosses the rays.
        const glm::dvec3 eye = c.centre + glm::dvec3(4.0, 3.0, -14.0);
        glm::dmat4 proj = glm::perspectiveRH_ZO(1.0, 1.5, 0.1, 200.0);
        proj[1][1] *= -1.0;
        c.viewer.viewProjection =
            toFloat(proj * glm::lookAtRH(eye, c.centre, glm::dvec3(0, 1, 0)));
        desc.elements[0].splitFar = 14.0f;
        desc.elements[1].splitNear = 14.0f;
        c.map = image::Image(96, 48, 1, 0.5f);
        fillDepths(&c.map, 0, 0, 64, 48, 0.0, 1.0, rng);
        fillDepths(&c.map, 64, 0, 32, 24, 0.0, 1.0, rng);
    }
    if (reversed)
        for (float& v : c.map.data)
            v = 1.0f - v;
    return c;
}

WalkCase perspectiveCase(std::mt19937* rng) {
    WalkCase c;
    c.name = "perspective spot";
    const glm::dvec3 position(0.0, 12.0, 0.0), axis = glm::normalize(glm::dvec3(0.1, -1.0, 0.05));
    c.light.light.type = LightType::Spot;
    c.light.light.local.position = {float(position.x), float(position.y), float(position.z)};
    c.light.light.local.zNear = 0.5f;
    c.light.light.local.zFar = 30.0f;
    c.light.light.spot.direction = {float(axis.x), float(axis.y), float(axis.z)};
    c.light.light.spot.cosOuter = 0.8f;
    c.light.visibility = truth::Visibility::ShadowMap;
    ShadowMapDesc& desc = c.light.shadowDesc;
    desc.width = desc.height = 40;
    const glm::dmat4 view = glm::lookAtRH(position, position + axis, glm::dvec3(0, 0, 1));
    glm::dmat4 proj = glm::perspectiveRH_ZO(2.0 * std::acos(0.75), 1.0, 0.5, 30.0);
    proj[1][1] *= -1.0;
    desc.elements[0].viewProjection = toFloat(proj * view);
    desc.elements[0].width = desc.elements[0].height = 40;
    c.map = image::Image(40, 40, 1);
    // Perspective depth crowds toward 1: spread the pattern over the depths of 3 m .. 30 m.
    fillDepths(&c.map, 0, 0, 40, 40, 0.85, 1.0, rng);
    c.centre = {0.5, 2.0, 0.0};
    return c;
}

truth::LightInput omniLight(const glm::dvec3& position, double zNear, double zFar) {
    truth::LightInput light;
    light.light.type = LightType::Omni;
    light.light.local.position = {float(position.x), float(position.y), float(position.z)};
    light.light.local.zNear = float(zNear);
    light.light.local.zFar = float(zFar);
    light.visibility = truth::Visibility::ShadowMap;
    return light;
}

// Six 90° faces in Vulkan's cube-map orientation (docs/conventions.md), standard depth.
WalkCase cubeCase(std::mt19937* rng) {
    WalkCase c;
    c.name = "omni cube";
    const glm::dvec3 position(0.5, 3.0, -0.5);
    c.light = omniLight(position, 0.5, 30.0);
    ShadowMapDesc& desc = c.light.shadowDesc;
    desc.layout = ShadowMapLayout::Cube;
    desc.elementCount = 6;
    desc.width = desc.height = 24;
    const glm::dvec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
    const glm::dvec3 faces[6][3] = {{X, -Z, -Y}, {-X, Z, -Y}, {Y, X, Z},
                                    {-Y, X, -Z}, {Z, X, -Y}, {-Z, -X, -Y}}; // major, sc, tc
    const glm::dmat4 proj = glm::perspectiveRH_ZO(std::acos(0.0), 1.0, 0.5, 30.0);
    c.map = image::Image(24, 6 * 24, 1);
    for (uint32_t k = 0; k < 6; ++k) {
        glm::dmat4 view(1.0);
        for (int i = 0; i < 3; ++i) {
            view[i][0] = faces[k][1][i];
            view[i][1] = faces[k][2][i];
            view[i][2] = -faces[k][0][i];
        }
        view[3][0] = -glm::dot(faces[k][1], position);
        view[3][1] = -glm::dot(faces[k][2], position);
        view[3][2] = glm::dot(faces[k][0], position);
        desc.elements[k].viewProjection = toFloat(proj * view);
        desc.elements[k].width = desc.elements[k].height = 24;
        desc.elements[k].arrayLayer = k;
        fillDepths(&c.map, 0, 24 * k, 24, 24, 0.85, 1.0, rng);
    }
    c.centre = {0.5, 1.5, -0.5};
    return c;
}

// Two hemispheres: element 0 the world axes (+z), element 1 rotated by π about +y (−z).
WalkCase paraboloidCase(bool reversed, std::mt19937* rng) {
    WalkCase c;
    c.name = std::string("omni paraboloid") + (reversed ? " reversed" : "");
    const glm::dvec3 position(-0.5, 2.5, 0.5);
    c.light = omniLight(position, 0.5, 30.0);
    ShadowMapDesc& desc = c.light.shadowDesc;
    desc.layout = ShadowMapLayout::DualParaboloid;
    desc.depth = reversed ? ShadowDepth::Reversed : ShadowDepth::Standard;
    desc.elementCount = 2;
    desc.width = 64; // side by side in one texture
    desc.height = 32;
    c.map = image::Image(64, 32, 1);
    for (uint32_t k = 0; k < 2; ++k) {
        const double flip = k == 0 ? 1.0 : -1.0;
        glm::dmat4 view(1.0);
        view[0][0] = flip;
        view[2][2] = flip;
        view[3] = glm::dvec4(-flip * position.x, -position.y, -flip * position.z, 1.0);
        desc.elements[k].viewProjection = toFloat(view);
        desc.elements[k].width = desc.elements[k].height = 32;
        desc.elements[k].offsetX = 32 * k;
        // Distances 2 m .. 15 m: depth (d − 0.5) / 29.5.
        fillDepths(&c.map, 32 * k, 0, 32, 32, 0.05, 0.5, rng);
    }
    if (reversed)
        for (float& v : c.map.data)
            v = 1.0f - v;
    c.centre = {0.0, 1.5, 0.0};
    return c;
}

bool inCone(const truth::LightInput& light, const glm::dvec3& p) {
    if (light.light.type != LightType::Spot) return true;
    const Float3& L = light.light.local.position;
    const Float3& a = light.light.spot.direction;
    const glm::dvec3 d = p - glm::dvec3(L.x, L.y, L.z);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(a.x, a.y, a.z));
    return glm::dot(d, axis) >= double(light.light.spot.cosOuter) * glm::length(d);
}

} // namespace

TEST_CASE("the shadow-map walk finds exactly where canonical visibility changes", "[walk]") {
    std::mt19937 rng(20160314);
    std::vector<WalkCase> cases;
    cases.push_back(orthographicCase(false, 0.0f, false, &rng));
    cases.push_back(orthographicCase(true, 0.0f, false, &rng));
    cases.push_back(orthographicCase(false, 0.01f, false, &rng));
    cases.push_back(orthographicCase(true, 0.01f, true, &rng));
    cases.push_back(orthographicCase(false, 0.0f, true, &rng));
    cases.push_back(perspectiveCase(&rng));
    cases.push_back(cubeCase(&rng));
    cases.push_back(paraboloidCase(false, &rng));
    cases.push_back(paraboloidCase(true, &rng));
    const truth::Options options = tightOptions();
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (WalkCase& c : cases) {
        c.light.shadowMap = &c.map;
        c.light.viewer = &c.viewer;
        size_t changes = 0, samples = 0;
        for (int r = 0; r < 60; ++r) {
            // From a random point around the scene through a random point near its centre, on to
            // beyond the shadow volume (rays start and end inside and outside it).
            const glm::dvec3 from =
                c.centre + c.size * glm::dvec3(unit(rng), 0.5 + unit(rng), unit(rng));
            const glm::dvec3 through =
                c.centre + 0.5 * c.size * glm::dvec3(unit(rng), unit(rng), unit(rng));
            const glm::dvec3 dir = glm::normalize(through - from);
            const double length = 2.5 * c.size * (0.5 + 0.5 * (unit(rng) + 1.0));
            const Ray ray = makeRay({from.x, from.y, from.z}, {dir.x, dir.y, dir.z}, length);
            std::vector<truth::detail::Interval> lit;
            std::string error;
            REQUIRE(truth::detail::litIntervals(c.light, options, ray, &lit, &error));
            for (size_t i = 0; i < lit.size(); ++i) {
                REQUIRE(lit[i].begin < lit[i].end);
                if (i > 0) REQUIRE(lit[i - 1].end < lit[i].begin);
            }
            changes += 2 * lit.size();
            const double margin = 1e-9 * length;
            const int n = 4000;
            for (int k = 0; k <= n; ++k) {
                const double t = length * k / n;
                bool nearEnd = false, inside = false;
                for (const auto& i : lit) {
                    if (std::abs(t - i.begin) <= margin || std::abs(t - i.end) <= margin)
                        nearEnd = true;
                    if (t >= i.begin && t <= i.end) inside = true;
                }
                if (nearEnd) continue;
                const glm::dvec3 p = from + t * dir;
                const bool expected =
                    truth::detail::canonicallyLit(c.light, {p.x, p.y, p.z}) && inCone(c.light, p);
                ++samples;
                if (expected != inside) {
                    INFO(c.name << " ray " << r << " t " << t << " expected lit " << expected);
                    CHECK(expected == inside);
                }
            }
        }
        INFO(c.name);
        CHECK(samples > 200000);
        CHECK(changes > 150); // the rays do cross shadow boundaries
    }
}

TEST_CASE("shadow-map visibility rejects unsupported or inconsistent inputs", "[walk]") {
    image::Image map(16, 16, 1, 1.0f);
    truth::LightInput light = directionalLight({0, -1, 0}, {1, 1, 1});
    light.visibility = truth::Visibility::ShadowMap;
    light.shadowMap = &map;
    light.shadowDesc.width = light.shadowDesc.height = 16;
    light.shadowDesc.elements[0].width = light.shadowDesc.elements[0].height = 16;
    const Ray ray = makeRay({0, 0, 0}, {0, 0, 1}, 10.0);
    std::vector<truth::detail::Interval> lit;
    std::string error;
    CHECK(truth::detail::litIntervals(light, truth::Options{}, ray, &lit, &error));

    truth::LightInput cube = light;
    cube.shadowDesc.layout = ShadowMapLayout::Cube;
    cube.shadowDesc.elementCount = 6;
    CHECK_FALSE(truth::detail::litIntervals(cube, truth::Options{}, ray, &lit, &error));
    CHECK(error.find("local lights only") != std::string::npos);

    truth::LightInput cascades = light;
    cascades.shadowDesc.layout = ShadowMapLayout::CascadedAtlas;
    CHECK_FALSE(truth::detail::litIntervals(cascades, truth::Options{}, ray, &lit, &error));
    CHECK(error.find("LightInput::viewer") != std::string::npos);
    ViewerDesc viewer;
    cascades.viewer = &viewer;
    cascades.shadowDesc.elementCount = 2;
    cascades.shadowDesc.elements[1] = cascades.shadowDesc.elements[0];
    cascades.shadowDesc.elements[0].splitFar = 5.0f;
    cascades.shadowDesc.elements[1].splitNear = 6.0f; // a gap
    CHECK_FALSE(truth::detail::litIntervals(cascades, truth::Options{}, ray, &lit, &error));
    CHECK(error.find("split") != std::string::npos);
    cascades.shadowDesc.elements[1].splitNear = 5.0f;
    CHECK(truth::detail::litIntervals(cascades, truth::Options{}, ray, &lit, &error));

    truth::LightInput wrongSize = light;
    wrongSize.shadowDesc.width = 32;
    CHECK_FALSE(truth::detail::litIntervals(wrongSize, truth::Options{}, ray, &lit, &error));
    CHECK(error.find("width") != std::string::npos);

    truth::LightInput missing = light;
    missing.shadowMap = nullptr;
    CHECK_FALSE(truth::detail::litIntervals(missing, truth::Options{}, ray, &lit, &error));
    CHECK_FALSE(truth::canonicallyLit(missing, Float3{0, 0, 0}));
}
