// Cascaded shadow maps (ShadowMapLayout::CascadedAtlas and CascadedArray) through the public API, against closed
// forms. Every cascade's element holds a plane-shaped shadow: a world plane, stored in each
// element as the depth where the light ray through each texel centre meets it. The stored depth
// is then linear in the texel indices, which bilinear interpolation and every mesh resolution
// reproduce exactly, so each cascade's shadowed region is a half-space and each ray's lit part in
// a cascade's slab one interval.
//
// Bounds: frame_tests.cpp's (2e-5 of the unshadowed in-scattering, 1e-5 on T). The slab clamp adds
// per face F(clamp(t, a, b)) - F(a) in place of F(min(t, d)): two more fp32 evaluations of F, each
// within a few ulp of its value <= F(d) (so ~1e-6 of the scale), and a, b = split / c with c a
// dot product of unit vectors, a few ulp relative: F moves by at most F'(a) a 4e-7 <= 4e-7 of
// F(d). Both far below the bound, which the single-map frames already meet.
#include <algorithm>
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "test_support.h"

using namespace tyndall;

namespace {

constexpr uint32_t kWidth = 32, kHeight = 18;

// The half-space shadow of one cascade: points beyond the plane dot(normal, p - point) = 0, seen
// along the light's propagation direction, are shadowed.
struct ShadowPlane {
    glm::dvec3 point, normal;
    // <= 0 where lit.
    double signedDistance(glm::dvec3 p, glm::dvec3 light) const {
        const double side = glm::dot(normal, light) > 0.0 ? 1.0 : -1.0;
        return side * glm::dot(normal, p - point);
    }
};

struct Cascade {
    glm::dvec3 centre;
    double halfExtent;
    uint32_t texels;
    float splitFar;     // splitNear: the previous cascade's splitFar (0 for the first)
    ShadowPlane plane;  // its content
    double depthRange = 100.0;
};

// The frame's shadow map with the stored depths of the cascades' planes. CascadedAtlas: the
// elements side by side in one row, each `texels` square. CascadedArray: one layer per element
// (all of one size), element i in layer count - 1 - i, the layers stacked top to bottom in the
// image (test::Frame's convention for an array).
void shadowByCascades(test::Frame& f, const std::vector<Cascade>& cascades, bool reversed,
                      ShadowMapLayout layout = ShadowMapLayout::CascadedAtlas) {
    const auto& d = f.light.directional.direction;
    const bool array = layout == ShadowMapLayout::CascadedArray;
    const uint32_t count = uint32_t(cascades.size());
    uint32_t width = 0, height = 0;
    for (const Cascade& c : cascades) {
        if (array) REQUIRE(c.texels == cascades[0].texels);
        width = array ? c.texels : width + c.texels, height = std::max(height, c.texels);
    }
    f.shadowed = true;
    f.shadowDesc = ShadowMapDesc{};
    f.shadowDesc.layout = layout;
    f.shadowDesc.width = width;
    f.shadowDesc.height = height;
    f.shadowDesc.depth = reversed ? ShadowDepth::Reversed : ShadowDepth::Standard;
    f.shadowDesc.elementCount = count;
    f.shadowMap = image::Image(width, array ? height * count : height, 1, 0.5f);
    uint32_t offsetX = 0;
    float splitNear = 0.0f;
    for (size_t i = 0; i < cascades.size(); ++i) {
        const Cascade& c = cascades[i];
        const ShadowMapDesc one =
            test::orthoShadow({d.x, d.y, d.z}, c.centre, c.halfExtent, c.depthRange, c.texels,
                              reversed);
        ShadowMapElement& e = f.shadowDesc.elements[i];
        e = one.elements[0];
        e.offsetX = offsetX;
        e.offsetY = 0;
        e.arrayLayer = array ? count - 1 - uint32_t(i) : 0;
        e.splitNear = splitNear;
        e.splitFar = c.splitFar;
        const glm::dmat4 inv = glm::inverse(test::toGlm(e.viewProjection));
        const auto unproject = [&](double x, double y, double z) {
            const glm::dvec4 p = inv * glm::dvec4(x, y, z, 1.0);
            return glm::dvec3(p) / p.w;
        };
        for (uint32_t t = 0; t < c.texels; ++t)
            for (uint32_t s = 0; s < c.texels; ++s) {
                const double x = (s + 0.5) / c.texels * 2 - 1, y = (t + 0.5) / c.texels * 2 - 1;
                const glm::dvec3 p0 = unproject(x, y, 0.0), p1 = unproject(x, y, 1.0);
                const double z = glm::dot(c.plane.normal, c.plane.point - p0) /
                                 glm::dot(c.plane.normal, p1 - p0);
                REQUIRE(z > 0.0);
                REQUIRE(z < 1.0);
                f.shadowMap.at(offsetX + s, e.arrayLayer * height + t) = float(z);
            }
        if (!array) offsetX += c.texels;
        splitNear = c.splitFar;
    }
}

// The viewer's forward axis (the direction clip w grows in).
glm::dvec3 viewAxis(const ViewerDesc& viewer) {
    const glm::dmat4 m = test::toGlm(viewer.viewProjection);
    return glm::normalize(glm::dvec3(m[0][3], m[1][3], m[2][3]));
}

// The closed form: per cascade, the lit part of the ray inside its slab (view depths
// [splitNear, splitFar)) and before the scene; beyond the last split everything is lit.
glm::dvec3 expectedInScatter(const test::Frame& f, const std::vector<Cascade>& cascades,
                             uint32_t x, uint32_t y) {
    const test::Ray ray = test::pixelRay(f.viewer, f.depth, x, y);
    const auto F = [&](double t) {
        return test::directionalF(f.medium, f.light, ray.direction, t);
    };
    const glm::dvec3 eye(f.viewer.eyePosition.x, f.viewer.eyePosition.y, f.viewer.eyePosition.z);
    const auto& ld = f.light.directional.direction;
    const glm::dvec3 light(ld.x, ld.y, ld.z);
    const double c = glm::dot(ray.direction, viewAxis(f.viewer));
    glm::dvec3 sum(0.0);
    double splitNear = 0.0;
    for (const Cascade& cascade : cascades) {
        double a = splitNear / c, b = std::min(double(cascade.splitFar) / c, ray.distance);
        splitNear = cascade.splitFar;
        // s(t) = s0 + k t along the ray; lit where s <= 0.
        const double s0 = cascade.plane.signedDistance(eye, light),
                     k = cascade.plane.signedDistance(eye + ray.direction, light) - s0;
        if (k == 0.0) {
            if (s0 > 0.0) b = a;
        } else if (k > 0.0) {
            b = std::min(b, -s0 / k);
        } else {
            a = std::max(a, -s0 / k);
        }
        if (b > a) sum += F(b) - F(a);
    }
    const double last = splitNear / c;
    if (ray.distance > last) sum += F(ray.distance) - F(last);
    return sum;
}

struct Errors {
    double inScatter = 0.0, transmittance = 0.0;
};

Errors checkFrame(test::Gpu& gpu, const test::Frame& frame, const std::vector<Cascade>& cascades,
                  test::Separated* out = nullptr) {
    test::Renderer renderer(gpu, kWidth, kHeight);
    const test::Separated result = test::renderSeparated(renderer, frame);
    Errors e;
    int nonFinite = 0;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const glm::dvec3 expected = expectedInScatter(frame, cascades, x, y);
            const test::Ray ray = test::pixelRay(frame.viewer, frame.depth, x, y);
            const glm::dvec3 scale =
                test::directionalF(frame.medium, frame.light, ray.direction, ray.distance);
            const glm::dvec3 sigmaT(0.05, 0.062, 0.085); // test::hazyMedium
            for (uint32_t c = 0; c < 3; ++c) {
                const double got = result.inScatter.at(x, y, c);
                const double t = result.transmittance.at(x, y, c);
                nonFinite += !std::isfinite(got) || !std::isfinite(t);
                e.inScatter = std::max(e.inScatter, std::abs(got - expected[c]) / scale[c]);
                e.transmittance =
                    std::max(e.transmittance, std::abs(t - std::exp(-sigmaT[c] * ray.distance)));
            }
        }
    CHECK(nonFinite == 0);
    INFO("largest error relative to the unshadowed in-scattering: " << e.inScatter);
    CHECK(e.inScatter < 2e-5);
    INFO("largest transmittance error: " << e.transmittance);
    CHECK(e.transmittance < 1e-5);
    CHECK(renderer.frames().messages().empty());
    if (out) *out = result;
    return e;
}

// frame_tests.cpp's wall: a camera looking down -z at a wall 20 m away.
test::Frame wallFrame(glm::dvec3 eye) {
    test::Frame f;
    f.viewer = test::makeViewer(eye, eye + glm::dvec3(0, 0, -1), 60.0, kWidth, kHeight, 1.0, 100.0);
    f.depth = test::planeDepth(f.viewer, {0, 0, 1}, -20.0);
    f.medium = test::hazyMedium();
    f.light = test::testSun();
    return f;
}

// A shadow plane through (0, -1, 0), nearly facing the light, tilted.
ShadowPlane tiltedPlane(const test::Frame& f, double offset = 0.0) {
    const auto& d = f.light.directional.direction;
    const glm::dvec3 l = glm::normalize(glm::dvec3(d.x, d.y, d.z));
    return {glm::dvec3(0, -1 + offset, 0), glm::normalize(-l + glm::dvec3(0.1, 0.0, 0.05))};
}

// Cascades of different extents, centres and resolutions, each covering the whole view (so their
// volumes overlap everywhere), with splits inside the 20 m the rays travel; the last unbounded,
// so the slabs' closed form (expectedInScatter) is the single map's: one interval per ray.
std::vector<Cascade> overlappingCascades(const ShadowPlane& plane, uint32_t count) {
    const std::vector<Cascade> all = {{{0, -1, -3}, 30.0, 9, 3.0f, plane},
                                      {{1, -1, -6}, 40.0, 12, 7.5f, plane},
                                      {{-1, -2, -8}, 50.0, 8, 13.0f, plane},
                                      {{0, -1, 0}, 60.0, 16, 3.0e38f, plane}};
    std::vector<Cascade> cascades(all.begin(), all.begin() + count);
    cascades.back().splitFar = 3.0e38f;
    return cascades;
}

} // namespace

TEST_CASE("overlapping cascades of one plane-shaped shadow match the single map's closed form",
          "[frame][cascades]") {
    // The cascades' volumes overlap everywhere; a volume counted outside its slab would add a
    // whole interval again (errors of order 1), one missing at a split would leave a gap.
    test::Gpu gpu;
    for (uint32_t count : {1u, 2u, 3u, 4u})
        for (bool reversed : {false, true})
            for (const glm::dvec3& eye : {glm::dvec3(0, 0, 0), glm::dvec3(0, -3, 0)}) {
                INFO(count << " cascades, reversed " << reversed << ", eye y " << eye.y);
                test::Frame f = wallFrame(eye);
                const std::vector<Cascade> cascades =
                    overlappingCascades(tiltedPlane(f), count);
                shadowByCascades(f, cascades, reversed);
                checkFrame(gpu, f, cascades);
            }
    gpu.finish();
}

TEST_CASE("a CascadedArray (the engine's 2D-array view) matches the same closed form",
          "[frame][cascades]") {
    test::Gpu gpu;
    for (uint32_t count : {1u, 3u, 4u})
        for (bool reversed : {false, true}) {
            INFO(count << " layers, reversed " << reversed);
            test::Frame f = wallFrame({0, 0, 0});
            std::vector<Cascade> cascades = overlappingCascades(tiltedPlane(f), count);
            for (Cascade& c : cascades) c.texels = 12;
            shadowByCascades(f, cascades, reversed, ShadowMapLayout::CascadedArray);
            checkFrame(gpu, f, cascades);
        }
    gpu.finish();
}

TEST_CASE("cascades: the scene at a split and rays grazing the splits", "[frame][cascades]") {
    test::Gpu gpu;
    {
        INFO("the wall at the view depth of a split: d = b for every wall pixel");
        test::Frame f = wallFrame({0, 0, 0});
        std::vector<Cascade> cascades = overlappingCascades(tiltedPlane(f), 3);
        cascades[1].splitFar = 20.0f;
        cascades[2].splitFar = 3.0e38f;
        shadowByCascades(f, cascades, false);
        checkFrame(gpu, f, cascades);
    }
    {
        // frame_tests.cpp's ground: eye 2 m above it, looking 0.04 down. The ground rows end
        // between 15 m and 50 m, the splits at 20, 25 and 35 m cross them, and the rays of a row
        // run nearly along the split planes' traces on the ground.
        INFO("ground seen at a grazing angle");
        test::Frame f;
        const glm::dvec3 eye(0, 2, 0);
        f.viewer = test::makeViewer(eye, eye + glm::dvec3(0, -0.04, -1), 60.0, kWidth, kHeight,
                                    0.5, 50.0);
        f.depth = test::planeDepth(f.viewer, {0, 1, 0}, 0.0);
        f.medium = test::hazyMedium();
        f.light = test::testSun();
        const ShadowPlane plane = {{0, 1, -30}, glm::normalize(glm::dvec3(0.1, 1.0, 0.15))};
        const std::vector<Cascade> cascades = {{{0, 0, -15}, 60.0, 8, 20.0f, plane, 200.0},
                                               {{0, 0, -25}, 65.0, 12, 25.0f, plane, 200.0},
                                               {{0, 0, -35}, 70.0, 16, 35.0f, plane, 200.0},
                                               {{0, 0, -30}, 75.0, 10, 3.0e38f, plane, 200.0}};
        shadowByCascades(f, cascades, false);
        checkFrame(gpu, f, cascades);
    }
    {
        INFO("beyond the last split the medium is lit");
        test::Frame f = wallFrame({0, -3, 0});
        std::vector<Cascade> cascades = overlappingCascades(tiltedPlane(f), 2);
        cascades[1].splitFar = 12.0f;
        shadowByCascades(f, cascades, false);
        checkFrame(gpu, f, cascades);
    }
    gpu.finish();
}

TEST_CASE("cascades: each slab takes its own cascade's shadow, so a seam shows only the coarser "
          "cascade's own error", "[frame][cascades]") {
    // The coarse cascade's content is the fine one's plane shifted by delta = 0.15 m along its
    // normal: its own error, as a coarser map's texels would make. The shadow boundary on the wall
    // crosses the split at 8 m. Each pixel must take the fine plane before the split and the
    // coarse one after it (expectedInScatter sums them slab by slab), so the step at the seam is
    // that of the coarse cascade alone: |cascaded - fine everywhere| <= |coarse everywhere - fine
    // everywhere| per pixel, up to the frames' own error.
    test::Gpu gpu;
    test::Frame f = wallFrame({0, 0, 0});
    const ShadowPlane fine = tiltedPlane(f), coarse = tiltedPlane(f, 0.15);
    const std::vector<Cascade> cascaded = {{{0, -1, -4}, 30.0, 16, 8.0f, fine},
                                           {{0, -1, 0}, 60.0, 8, 3.0e38f, coarse}};
    std::vector<Cascade> allFine = cascaded, allCoarse = cascaded;
    for (Cascade& c : allFine) c.plane = fine;
    for (Cascade& c : allCoarse) c.plane = coarse;
    test::Separated split, fineOnly, coarseOnly;
    shadowByCascades(f, cascaded, false);
    checkFrame(gpu, f, cascaded, &split);
    test::Frame g = f;
    shadowByCascades(g, allFine, false);
    checkFrame(gpu, g, allFine, &fineOnly);
    shadowByCascades(g, allCoarse, false);
    checkFrame(gpu, g, allCoarse, &coarseOnly);
    double worstExcess = -1.0, largestStep = 0.0;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const test::Ray ray = test::pixelRay(f.viewer, f.depth, x, y);
            const glm::dvec3 scale =
                test::directionalF(f.medium, f.light, ray.direction, ray.distance);
            for (uint32_t c = 0; c < 3; ++c) {
                const double step = std::abs(split.inScatter.at(x, y, c) - fineOnly.inScatter.at(x, y, c));
                const double own =
                    std::abs(coarseOnly.inScatter.at(x, y, c) - fineOnly.inScatter.at(x, y, c));
                largestStep = std::max(largestStep, step / scale[c]);
                worstExcess = std::max(worstExcess, (step - own) / scale[c]);
            }
        }
    INFO("largest seam step " << largestStep << ", largest excess over the coarse error "
                              << worstExcess);
    CHECK(largestStep > 1e-3); // the seam is there: the coarse cascade's error shows
    CHECK(worstExcess < 4e-5); // two frames' errors of 2e-5 each
    gpu.finish();
}
