#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "tyndall/scene/scene.h"

using namespace tyndall;
using namespace tyndall::scene;

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// Intersections are computed in double and rounded to float: one rounding of the result, plus
// the inputs' own float values (all exactly representable here). 1e-6 relative covers it.
constexpr double kRel = 1e-6;

Hit hitOf(const Scene& scene, Float3 origin, Float3 dir, float tMax = kInf) {
    Hit hit;
    REQUIRE(intersect(scene, origin, dir, 0.0f, tMax, &hit));
    return hit;
}

void checkNormal(const Float3& n, double x, double y, double z) {
    CHECK(n.x == Approx(x).margin(kRel));
    CHECK(n.y == Approx(y).margin(kRel));
    CHECK(n.z == Approx(z).margin(kRel));
}

} // namespace

TEST_CASE("plane intersections") {
    Scene scene;
    scene.planes.push_back({{0, 2, 0}, 4, {0.25f, 0.5f, 0.75f}}); // 2y = 4: the plane y = 2
    const Hit down = hitOf(scene, {0, 5, 0}, {0, -1, 0});
    CHECK(down.t == Approx(3.0).epsilon(kRel));
    checkNormal(down.normal, 0, 1, 0);
    CHECK(down.albedo.z == 0.75f);
    // t is in units of |dir|: (1, -1, 0) from y = 5 reaches y = 2 at t = 3.
    CHECK(hitOf(scene, {0, 5, 0}, {1, -1, 0}).t == Approx(3.0).epsilon(kRel));
    // From below the normal faces the ray's origin.
    checkNormal(hitOf(scene, {0, -1, 0}, {0, 1, 0}).normal, 0, -1, 0);
    CHECK_FALSE(intersect(scene, {0, 5, 0}, {1, 0, 0}, 0.0f, kInf, nullptr));  // parallel
    CHECK_FALSE(intersect(scene, {0, 5, 0}, {0, 1, 0}, 0.0f, kInf, nullptr));  // behind
    CHECK_FALSE(intersect(scene, {0, 5, 0}, {0, -1, 0}, 0.0f, 2.5f, nullptr)); // beyond tMax
    CHECK_FALSE(intersect(scene, {0, 5, 0}, {0, -1, 0}, 3.5f, kInf, nullptr)); // before tMin
}

TEST_CASE("box intersections") {
    Scene scene;
    scene.boxes.push_back({{-1, -1, -1}, {1, 2, 3}, {}});
    const Hit front = hitOf(scene, {-5, 0, 0}, {1, 0, 0});
    CHECK(front.t == Approx(4.0).epsilon(kRel));
    checkNormal(front.normal, -1, 0, 0);
    const Hit top = hitOf(scene, {0.5f, 10, 0.5f}, {0, -2, 0}); // |dir| = 2: 8 m is t = 4
    CHECK(top.t == Approx(4.0).epsilon(kRel));
    checkNormal(top.normal, 0, 1, 0);
    // Starting inside, the exit face is hit; its normal faces the origin (inward).
    const Hit inside = hitOf(scene, {0, 0, 0}, {0, 0, 1});
    CHECK(inside.t == Approx(3.0).epsilon(kRel));
    checkNormal(inside.normal, 0, 0, -1);
    // Oblique: from (-3, 0, -3) along (1, 0, 1) the slabs x in [-1, 1] and z in [-1, 3] overlap
    // for t in [2, 4]: entry through x = -1 and z = -1 at once, at t = 2.
    CHECK(hitOf(scene, {-3, 0, -3}, {1, 0, 1}).t == Approx(2.0).epsilon(kRel));
    // A ray in the plane of a face (y = 2) still counts as touching the box.
    CHECK(hitOf(scene, {-5, 2, 0}, {1, 0, 0}).t == Approx(4.0).epsilon(kRel));
    CHECK_FALSE(intersect(scene, {-5, 2.5f, 0}, {1, 0, 0}, 0.0f, kInf, nullptr));
    CHECK_FALSE(intersect(scene, {-5, 0, 0}, {-1, 0, 0}, 0.0f, kInf, nullptr));
}

TEST_CASE("sphere intersections") {
    Scene scene;
    scene.spheres.push_back({{0, 0, 10}, 2, {}});
    const Hit centre = hitOf(scene, {0, 0, 0}, {0, 0, 1});
    CHECK(centre.t == Approx(8.0).epsilon(kRel));
    checkNormal(centre.normal, 0, 0, -1);
    // Offset by 1: the surface is at z = 10 - √(4 - 1), the normal (1, 0, -√3) / 2.
    const Hit offset = hitOf(scene, {1, 0, 0}, {0, 0, 1});
    CHECK(offset.t == Approx(10.0 - std::sqrt(3.0)).epsilon(kRel));
    checkNormal(offset.normal, 0.5, 0, -std::sqrt(3.0) / 2.0);
    // From the centre the far side is hit at t = radius, normal facing back to the origin.
    const Hit fromInside = hitOf(scene, {0, 0, 10}, {0, 0, 1});
    CHECK(fromInside.t == Approx(2.0).epsilon(kRel));
    checkNormal(fromInside.normal, 0, 0, -1);
    CHECK_FALSE(intersect(scene, {2.5f, 0, 0}, {0, 0, 1}, 0.0f, kInf, nullptr));
}

TEST_CASE("alpha quad intersections") {
    Scene scene;
    AlphaQuad quad;
    quad.origin = {0, 0, 5};
    quad.edgeU = {2, 0, 0};
    quad.edgeV = {0, 3, 0};
    quad.coverage = 1.0f; // fully opaque: the geometry alone decides
    scene.quads.push_back(quad);
    const Hit hit = hitOf(scene, {1, 1.5f, 0}, {0, 0, 1});
    CHECK(hit.t == Approx(5.0).epsilon(kRel));
    checkNormal(hit.normal, 0, 0, -1);
    checkNormal(hitOf(scene, {1, 1.5f, 9}, {0, 0, -1}).normal, 0, 0, 1);       // two-sided
    CHECK_FALSE(intersect(scene, {3, 1, 0}, {0, 0, 1}, 0.0f, kInf, nullptr));  // a > 1
    CHECK_FALSE(intersect(scene, {1, -1, 0}, {0, 0, 1}, 0.0f, kInf, nullptr)); // b < 0
}

TEST_CASE("the leaves pattern covers the requested fraction") {
    // One cell sampled at n² points. A sample can only misjudge the square it stands for when
    // the disc's boundary crosses that square, i.e. lies within half a square diagonal d of it;
    // for the convex opaque shape (disc, or disc clipped by the cell, whose sides the squares
    // never straddle) those squares cover at most 2·L·d + π·d², L <= 2πr the arc length.
    const double pi = 3.14159265358979;
    const int n = 1024;
    const double d = std::sqrt(2.0) / (2.0 * n);
    AlphaQuad quad;
    quad.cells = 1;
    for (uint32_t seed : {1u, 7u}) {
        for (float coverage : {0.05f, 0.2f, 0.5f, 0.75f, 0.9f, 0.99f}) {
            quad.coverage = coverage;
            quad.seed = seed;
            long opaque = 0;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i)
                    opaque += alphaQuadOpaque(quad, (float(i) + 0.5f) / float(n),
                                              (float(j) + 0.5f) / float(n));
            const double r = coverage <= pi / 4.0 ? std::sqrt(coverage / pi) : std::sqrt(0.5);
            const double bound = 2.0 * (2.0 * pi * r) * d + pi * d * d;
            INFO("coverage " << coverage << " seed " << seed);
            CHECK(double(opaque) / double(n) / double(n) == Approx(coverage).margin(bound));
        }
    }
}

TEST_CASE("the leaves pattern is deterministic and depends on the seed") {
    AlphaQuad a;
    a.cells = 16;
    a.coverage = 0.4f;
    a.seed = 1;
    AlphaQuad b = a;
    b.seed = 2;
    int differences = 0;
    for (int j = 0; j < 256; ++j) {
        for (int i = 0; i < 256; ++i) {
            const float u = (float(i) + 0.5f) / 256.0f, v = (float(j) + 0.5f) / 256.0f;
            CHECK(alphaQuadOpaque(a, u, v) == alphaQuadOpaque(a, u, v));
            differences += alphaQuadOpaque(a, u, v) != alphaQuadOpaque(b, u, v);
        }
    }
    CHECK(differences > 0);
    a.coverage = 1.0f;
    CHECK(alphaQuadOpaque(a, 0.0f, 0.0f)); // cell corners are covered at full coverage
    CHECK(alphaQuadOpaque(a, 1.0f, 1.0f));
}

TEST_CASE("analytic visibility") {
    Scene scene;
    scene.boxes.push_back({{-1, 2, -1}, {1, 3, 1}, {}});
    SceneLight sun;
    sun.light.directional.direction = {0, -1, 0};
    CHECK_FALSE(analyticallyLit(scene, sun, {0, 0, 0}));
    CHECK(analyticallyLit(scene, sun, {2, 0, 0}));
    CHECK(analyticallyLit(scene, sun, {0, 4, 0})); // above the occluder
    SceneLight lamp;
    lamp.light.type = LightType::Omni;
    lamp.light.local.position = {0, 1.5f, 0}; // between the point and the box
    CHECK(analyticallyLit(scene, lamp, {0, 0, 0}));
    lamp.light.local.position = {0, 5, 0};
    CHECK_FALSE(analyticallyLit(scene, lamp, {0, 0, 0}));
}
