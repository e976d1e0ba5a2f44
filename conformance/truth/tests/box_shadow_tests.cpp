// Closed form 3 (ARCHITECTURE.md §4): a directional light shadowed by an analytic box. The exact
// shadowed part of a ray is computed here independently — the ray against the box swept along the
// light, a convex set — and the expected value is closed form 1 summed over the lit intervals.
// Analytic mode is checked against it. ShadowMap mode, with the baked map, is checked exactly
// against the bilinear surface of a box whose faces lie on texel boundaries, under a vertical
// light: along a ray in the plane z = 0 (far from the box's corners) that surface is a plateau at
// the box top's depth, one-texel linear ramps, and the floor's depth, known from the geometry.
#include <algorithm>
#include <array>
#include <iomanip>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "test_support.h"
#include "tyndall/scene/baker.h"
#include "tyndall/scene/scene.h"

using namespace truth_test;
using truth::detail::Interval;

namespace {

const glm::dvec3 kBoxMin(-1.0, 1.5, -0.75), kBoxMax(1.0, 2.5, 0.75);

scene::Scene boxScene(ShadowDepth depth, Float3 direction) {
    scene::Scene s;
    s.name = "box shadow";
    s.medium = isotropicMedium({0.02f, 0.03f, 0.01f}, {0.01f, 0.0f, 0.005f});
    scene::Plane floor;
    s.planes.push_back(floor);
    scene::Box box;
    box.min = {float(kBoxMin.x), float(kBoxMin.y), float(kBoxMin.z)};
    box.max = {float(kBoxMax.x), float(kBoxMax.y), float(kBoxMax.z)};
    s.boxes.push_back(box);
    scene::SceneLight light;
    light.light.type = LightType::Directional;
    light.light.directional.direction = direction;
    light.light.intensity = {4.0f, 3.0f, 2.0f};
    light.shadow.resolution = 128;
    light.shadow.centre = {0.0f, 1.0f, 0.0f};
    light.shadow.halfExtent = 4.0f;
    light.shadow.depthRange = 20.0f;
    light.shadow.depth = depth;
    s.lights.push_back(light);
    return s;
}

glm::dvec3 lightDirection(const scene::Scene& s) {
    const Float3& d = s.lights[0].light.directional.direction;
    return glm::normalize(glm::dvec3(d.x, d.y, d.z));
}

// t-range of the ray o + t v, t in [0, d], inside {q + s·l : q in box, s >= 0}: the projection on
// t of the convex polygon {(t, s) : box.min <= o + t v − s l <= box.max, s >= 0, 0 <= t <= d},
// found by clipping a large rectangle with those half-planes.
bool shadowedRange(const glm::dvec3& o, const glm::dvec3& v, double d, const glm::dvec3& l,
                   double* t0, double* t1) {
    std::vector<glm::dvec2> poly = {{0.0, 0.0}, {d, 0.0}, {d, 1e4}, {0.0, 1e4}};
    auto clip = [&](double a, double b, double c) { // keep a·t + b·s <= c
        std::vector<glm::dvec2> out;
        for (size_t i = 0; i < poly.size(); ++i) {
            const glm::dvec2 p = poly[i], q = poly[(i + 1) % poly.size()];
            const double fp = a * p.x + b * p.y - c, fq = a * q.x + b * q.y - c;
            if (fp <= 0.0) out.push_back(p);
            if ((fp < 0.0 && fq > 0.0) || (fp > 0.0 && fq < 0.0))
                out.push_back(p + (q - p) * (fp / (fp - fq)));
        }
        poly = out;
    };
    for (int i = 0; i < 3; ++i) {
        clip(v[i], -l[i], kBoxMax[i] - o[i]); // o + t v − s l <= max
        clip(-v[i], l[i], o[i] - kBoxMin[i]); // o + t v − s l >= min
    }
    if (poly.size() < 3) return false;
    *t0 = d;
    *t1 = 0.0;
    for (const glm::dvec2& p : poly) {
        *t0 = std::min(*t0, p.x);
        *t1 = std::max(*t1, p.x);
    }
    return *t1 > *t0;
}

double closedForm(const MediumDesc& m, const glm::dvec3& l, const glm::dvec3& v,
                  const Float3& irradiance, int c, double a, double b) {
    return channel(irradiance, c) * scatteringPhase(m, -glm::dot(l, v), c) *
           expIntegral(extinction(m, c), a, b);
}

// A ray segment that neither meets the box nor reaches the floor.
struct Segment {
    glm::dvec3 origin, direction;
    double length;
};

std::vector<Segment> segments() {
    std::vector<Segment> out;
    // Under the box through its shadow, beside it, and above it (lit throughout); every end at
    // least 0.3 m from the floor and the box, so that snapping by half a texel keeps that.
    const glm::dvec3 starts[] = {{-4.0, 1.0, -3.0}, {3.5, 0.6, 2.0},  {-3.0, 1.2, 1.5},
                                 {1.6, 2.0, -3.0},  {2.5, 0.3, -2.5}, {-3.5, 3.0, 0.0}};
    const glm::dvec3 ends[] = {{4.0, 0.9, 2.5}, {-3.0, 0.8, -1.0}, {3.0, 0.4, -1.0},
                               {1.3, 0.5, 3.0}, {-2.0, 1.3, 2.5},  {3.5, 3.0, 0.3}};
    for (int i = 0; i < 6; ++i) {
        const glm::dvec3 d = ends[i] - starts[i];
        out.push_back({starts[i], glm::normalize(d), glm::length(d)});
    }
    return out;
}

bool hitsBox(const Segment& s) {
    double lo = 0.0, hi = s.length;
    for (int i = 0; i < 3; ++i) {
        if (s.direction[i] == 0.0) {
            if (s.origin[i] < kBoxMin[i] || s.origin[i] > kBoxMax[i]) return false;
            continue;
        }
        double a = (kBoxMin[i] - s.origin[i]) / s.direction[i];
        double b = (kBoxMax[i] - s.origin[i]) / s.direction[i];
        if (a > b) std::swap(a, b);
        lo = std::max(lo, a);
        hi = std::min(hi, b);
    }
    return lo <= hi;
}

} // namespace

TEST_CASE("a box's shadow: analytic visibility matches the exact shadowed interval", "[box]") {
    const scene::Scene s = boxScene(ShadowDepth::Standard, {0.35f, -1.0f, 0.2f});
    const glm::dvec3 l = lightDirection(s);
    truth::LightInput light;
    light.light = s.lights[0].light;
    light.visibility = truth::Visibility::Analytic;
    light.scene = &s;
    light.sceneLight = &s.lights[0];
    truth::Options options = tightOptions();
    options.analyticSamples = 2048;
    int shadowedRays = 0;
    for (const Segment& seg : segments()) {
        REQUIRE_FALSE(hitsBox(seg));
        REQUIRE(seg.origin.y + seg.direction.y * seg.length > 0.0);
        double t0 = 0.0, t1 = 0.0;
        std::vector<std::array<double, 2>> lit;
        if (shadowedRange(seg.origin, seg.direction, seg.length, l, &t0, &t1)) {
            ++shadowedRays;
            lit = {{0.0, t0}, {t1, seg.length}};
        } else {
            lit = {{0.0, seg.length}};
        }
        const Ray ray = makeRay({seg.origin.x, seg.origin.y, seg.origin.z},
                                {seg.direction.x, seg.direction.y, seg.direction.z}, seg.length);
        std::vector<Interval> found;
        REQUIRE(truth::detail::litIntervals(light, options, ray, &found, nullptr));
        RayResult got;
        REQUIRE(truth::detail::integrateRay(s.medium, &light, 1, options, ray, &got, nullptr));
        // Analytic change points are found in single precision (scene::analyticallyLit takes a
        // Float3): ~1e-7 of the coordinates, more at grazing angles; 1e-5 m covers both here.
        const double endSlack = 1e-5;
        REQUIRE(found.size() == lit.size());
        for (size_t i = 0; i < lit.size(); ++i) {
            CHECK(std::abs(found[i].begin - lit[i][0]) <= endSlack);
            CHECK(std::abs(found[i].end - lit[i][1]) <= endSlack);
        }
        for (int c = 0; c < 3; ++c) {
            double expected = 0.0, edgeValue = 0.0;
            for (const auto& piece : lit) {
                if (piece[1] > piece[0])
                    expected += closedForm(s.medium, l, seg.direction, s.lights[0].light.intensity,
                                           c, piece[0], piece[1]);
                edgeValue += closedForm(s.medium, l, seg.direction, s.lights[0].light.intensity, c,
                                        piece[0], piece[0] + 1.0); // ~ the integrand at the end
            }
            INFO(std::setprecision(17)
                 << "channel " << c << " got " << got.inScatter[c] << " expected " << expected);
            CHECK(withinBound(got.inScatter[c], expected,
                              got.errorBound[c] + 2.0 * endSlack * edgeValue));
        }
    }
    CHECK(shadowedRays >= 3);
}

TEST_CASE("a box's shadow: the baked shadow map's visibility is found exactly", "[box]") {
    for (const ShadowDepth depthMode : {ShadowDepth::Standard, ShadowDepth::Reversed}) {
        const scene::Scene s = boxScene(depthMode, {0.0f, -1.0f, 0.0f});
        const scene::BakedScene baked = scene::bake(s, 2);
        REQUIRE(baked.lights.size() == 1);
        const scene::BakedLight& bl = baked.lights[0];
        REQUIRE(bl.shadowDesc.elementCount == 1);
        const glm::dvec3 l(0.0, -1.0, 0.0);
        truth::LightInput light;
        light.light = s.lights[0].light;
        light.visibility = truth::Visibility::ShadowMap;
        light.shadowMap = &bl.shadowMap;
        light.shadowDesc = bl.shadowDesc;
        light.depthBias = 0.002f;
        const bool reversed = depthMode == ShadowDepth::Reversed;
        const ShadowMapElement& el = bl.shadowDesc.elements[0];
        glm::dmat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                m[c][r] = el.viewProjection.m[c * 4 + r];
        auto clipOf = [&](const glm::dvec3& p) {
            const glm::dvec4 c = m * glm::dvec4(p, 1.0);
            return glm::dvec3(c) / c.w;
        };
        // The texel grid: 128 texels over x in [-4, 4], centres at -4 + (i + 1/2)/16; the box's
        // x faces (±1) fall on texel boundaries. Checked through the baked descriptor.
        const double texel = 8.0 / 128.0;
        for (const double x : {-4.0 + 0.5 * texel, 1.0 - 0.5 * texel}) {
            const double sCoord = (clipOf({x, 1.0, 0.0}).x + 1.0) * 0.5 * el.width - 0.5;
            REQUIRE(std::abs(sCoord - std::round(sCoord)) < 1e-4);
        }
        const double zTop = clipOf({0.0, kBoxMax.y, 0.0}).z, zFloor = clipOf({0.0, 0.0, 0.0}).z;
        // The bilinear surface along z = 0 as a function of world x (plateau, ramps, floor).
        auto surface = [&](double x) {
            const double inner = 1.0 - 0.5 * texel, outer = 1.0 + 0.5 * texel;
            const double ax = std::abs(x);
            if (ax <= inner) return zTop;
            if (ax >= outer) return zFloor;
            return zTop + (zFloor - zTop) * (ax - inner) / texel;
        };
        struct Case {
            glm::dvec3 from, to;
        };
        const Case cases[] = {
            {{-3.0, 0.8, 0.0}, {3.0, 0.8, 0.0}},   // under the box, level
            {{-3.0, 1.2, 0.0}, {2.5, 0.3, 0.0}},   // under the box, descending
            {{-2.0, 3.0, 0.0}, {2.0, 2.8, 0.0}},   // above it: lit throughout
            {{0.0, 1.0, 0.0}, {3.0, 1.4, 0.0}},    // starts in the shadow
            {{0.3, 1.4, 0.0}, {0.2, 0.2, 0.0}},    // inside the shadow throughout
            {{-1.2, 0.2, 0.0}, {-0.9, 1.45, 0.0}}, // steep, through the ramp
        };
        const truth::Options options = tightOptions();
        for (const Case& cs : cases) {
            const double length = glm::length(cs.to - cs.from);
            const glm::dvec3 v = (cs.to - cs.from) / length;
            auto margin = [&](double t) { // >= 0 iff lit
                const glm::dvec3 p = cs.from + v * t;
                const double z = clipOf(p).z;
                return reversed ? z - surface(p.x) + light.depthBias
                                : surface(p.x) + light.depthBias - z;
            };
            // Pieces between the ray's crossings of the ramps' ends, where margin is linear.
            std::vector<double> cuts = {0.0, length};
            for (const double x :
                 {-1.0 - 0.5 * texel, -1.0 + 0.5 * texel, 1.0 - 0.5 * texel, 1.0 + 0.5 * texel})
                if (v.x != 0.0) {
                    const double t = (x - cs.from.x) / v.x;
                    if (t > 0.0 && t < length) cuts.push_back(t);
                }
            std::sort(cuts.begin(), cuts.end());
            std::vector<double> edges;
            for (size_t i = 0; i + 1 < cuts.size(); ++i) {
                edges.push_back(cuts[i]);
                const double g0 = margin(cuts[i]), g1 = margin(cuts[i + 1]);
                if ((g0 < 0.0) != (g1 < 0.0))
                    edges.push_back(cuts[i] + (cuts[i + 1] - cuts[i]) * g0 / (g0 - g1));
            }
            edges.push_back(length);
            std::vector<std::array<double, 2>> lit;
            for (size_t i = 0; i + 1 < edges.size(); ++i) {
                if (!(edges[i + 1] > edges[i]) || margin(0.5 * (edges[i] + edges[i + 1])) < 0.0)
                    continue;
                if (!lit.empty() && lit.back()[1] >= edges[i])
                    lit.back()[1] = edges[i + 1];
                else
                    lit.push_back({edges[i], edges[i + 1]});
            }

            const Ray ray = makeRay({cs.from.x, cs.from.y, cs.from.z}, {v.x, v.y, v.z}, length);
            std::vector<Interval> found;
            REQUIRE(truth::detail::litIntervals(light, options, ray, &found, nullptr));
            INFO("ray from " << cs.from.x << " " << cs.from.y << " to " << cs.to.x << " " << cs.to.y
                             << (reversed ? " reversed" : ""));
            REQUIRE(found.size() == lit.size());
            // The map stores float depths of a float matrix: ends agree to ~1e-6 m.
            const double endSlack = 1e-5;
            for (size_t i = 0; i < lit.size(); ++i) {
                CHECK(std::abs(found[i].begin - lit[i][0]) <= endSlack);
                CHECK(std::abs(found[i].end - lit[i][1]) <= endSlack);
            }
            RayResult got;
            REQUIRE(truth::detail::integrateRay(s.medium, &light, 1, options, ray, &got, nullptr));
            const Float3& e = s.lights[0].light.intensity;
            for (int c = 0; c < 3; ++c) {
                double expected = 0.0, edgeValue = 0.0;
                for (const auto& piece : lit) {
                    expected += closedForm(s.medium, l, v, e, c, piece[0], piece[1]);
                    edgeValue += closedForm(s.medium, l, v, e, c, piece[0], piece[0] + 1.0);
                }
                CHECK(withinBound(got.inScatter[c], expected,
                                  got.errorBound[c] + 2.0 * endSlack * edgeValue));
                // And against the box itself: the ramps move each shadow edge by under a texel.
                double t0 = 0.0, t1 = 0.0, exact;
                if (shadowedRange(cs.from, v, length, l, &t0, &t1))
                    exact = closedForm(s.medium, l, v, e, c, 0.0, t0) +
                            closedForm(s.medium, l, v, e, c, t1, length);
                else
                    exact = closedForm(s.medium, l, v, e, c, 0.0, length);
                const double perEdge = texel / std::max(std::abs(v.x), 0.05) * edgeValue;
                CHECK(std::abs(got.inScatter[c] - exact) <= 2.0 * perEdge + 1e-12);
            }
        }
    }
}
