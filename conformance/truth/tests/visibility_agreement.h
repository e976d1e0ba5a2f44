// Canonical visibility against analytic visibility, sampled: a point whose analytic visibility
// changes within any of the given offsets (a texel-scale edge, where the shadow map cannot agree)
// is skipped; every other point must agree.
#pragma once

#include <cstddef>

#include <catch2/catch.hpp>
#include <glm/glm.hpp>

#include "tyndall/truth/detail/ray.h"
#include "tyndall/truth/integrator.h"

namespace truth_test {

struct Agreement {
    int lit = 0, dark = 0, skipped = 0;

    template <class Analytic, size_t N>
    void sample(const tyndall::truth::LightInput& light, const glm::dvec3& p,
                const glm::dvec3 (&offsets)[N], const Analytic& analytic) {
        const bool expected = analytic(p);
        for (const glm::dvec3& o : offsets)
            if (analytic(p + o) != expected) {
                ++skipped;
                return;
            }
        (expected ? lit : dark)++;
        const bool got = tyndall::truth::detail::canonicallyLit(light, {p.x, p.y, p.z});
        if (got != expected) {
            INFO("point " << p.x << " " << p.y << " " << p.z << " analytic " << expected);
            CHECK(got == expected);
        }
    }
};

} // namespace truth_test
