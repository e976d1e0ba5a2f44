#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "lights/spot_cone.h"
#include "test_vectors.h"

using namespace tyndall;
using namespace tyndall::lights;

namespace {

using tyndall::testing::unit;


} // namespace

TEST_CASE("spot cone: the clipped interval is where the ray is inside the cone") {
    // Random rays and cones; every sample of [0, 10] is inside iff it lies in the interval,
    // except within 1e-6 m of the interval's ends: there the classification depends on rounding
    // (a ray grazing the cone has a near-double root, moved by up to √ε·|t| ≈ 1.5e-7 m at 10 m).
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> s(-1.0, 1.0);
    int samples = 0, nonEmpty = 0;
    for (int n = 0; n < 2000; ++n) {
        const Float3 eye = {float(3 * s(rng)), float(3 * s(rng)), float(3 * s(rng))};
        const Float3 dir = unit(s(rng), s(rng), s(rng));
        const Float3 apex = {float(3 * s(rng)), float(3 * s(rng)), float(3 * s(rng))};
        const Float3 axis = unit(s(rng), s(rng), s(rng));
        const double k = 0.1 + 0.85 * (0.5 + 0.5 * s(rng));
        const RayInterval clip = clipToCone(eye, dir, apex, axis, k, 0.0, 10.0);
        nonEmpty += clip.empty() ? 0 : 1;
        for (int i = 0; i <= 400; ++i) {
            const double t = 10.0 * i / 400.0;
            if (!clip.empty() && (std::abs(t - clip.begin) < 1e-6 || std::abs(t - clip.end) < 1e-6))
                continue;
            const double q[3] = {eye.x + t * dir.x, eye.y + t * dir.y, eye.z + t * dir.z};
            const double d[3] = {q[0] - apex.x, q[1] - apex.y, q[2] - apex.z};
            const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            const bool in = d[0] * axis.x + d[1] * axis.y + d[2] * axis.z >= k * len;
            const bool inInterval = !clip.empty() && t >= clip.begin && t <= clip.end;
            CHECK(in == inInterval);
            ++samples;
        }
    }
    CHECK(nonEmpty > 200); // the random cones are hit often enough to test both branches
    CHECK(samples > 0);
}

TEST_CASE("spot cone: the axis, a generator and the apex") {
    const Float3 apex = {0.0f, 0.0f, 0.0f}, axis = {0.0f, 0.0f, 1.0f};
    // Along the axis from behind the apex: inside from the apex on.
    RayInterval r = clipToCone({0.0f, 0.0f, -2.0f}, axis, apex, axis, 0.7, 0.0, 10.0);
    CHECK(std::abs(r.begin - 2.0) < 1e-12);
    CHECK(r.end == 10.0);
    // Looking back along the axis from inside: inside until the apex. The ray through the apex is
    // the quadratic's double root: a rounding δ ≈ 4 ulps of B² = 9.4 in the discriminant moves it
    // by √δ / (2A) ≈ 6e-8 (A = 0.51).
    r = clipToCone({0.0f, 0.0f, 3.0f}, {0.0f, 0.0f, -1.0f}, apex, axis, 0.7, 0.0, 10.0);
    CHECK(r.begin == 0.0);
    CHECK(std::abs(r.end - 3.0) < 1e-7);
    // Across the cone at z = 1 (radius tan of the half angle, 1 for cosOuter = √½).
    r = clipToCone({-5.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 0.0f}, apex, axis, std::sqrt(0.5), 0.0, 10.0);
    CHECK(std::abs(r.begin - 4.0) < 1e-6);
    CHECK(std::abs(r.end - 6.0) < 1e-6);
    // Through the mirror nappe only: empty.
    r = clipToCone({-5.0f, 0.0f, -1.0f}, {1.0f, 0.0f, 0.0f}, apex, axis, std::sqrt(0.5), 0.0, 10.0);
    CHECK(r.empty());
}
