// Whole frames through the public API (beginAccumulation, renderVolume, endAccumulation,
// applyLighting) on tiny synthetic scenes whose in-scattering has a closed form.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "test_support.h"

using namespace tyndall;

namespace {

constexpr uint32_t kWidth = 32, kHeight = 18;

// A camera looking down -z at a wall 20 m away, in a hazy mix of Rayleigh and Henyey-Greenstein.
test::Frame wallFrame(glm::dvec3 eye) {
    test::Frame f;
    f.viewer = test::makeViewer(eye, eye + glm::dvec3(0, 0, -1), 60.0, kWidth, kHeight, 1.0, 100.0);
    f.depth = test::planeDepth(f.viewer, {0, 0, 1}, -20.0);
    f.medium = test::hazyMedium();
    f.light = test::testSun();
    return f;
}

// A shadow map whose stored depth is linear in the texel indices (a plane through the middle of
// the box, tilted by `slope` in depth units across the map). Bilinear interpolation and every
// mesh resolution reproduce a linear surface exactly away from the border, so the shadowed region
// is a half-space and each ray's lit part one interval: a closed form.
struct PlaneShadow {
    glm::dmat4 viewProjection{1.0};
    uint32_t texels = 8;
    glm::dvec2 slope{0.0};
    bool reversed = false;

    double stored(double s, double t) const {
        const double c = 0.5 * (texels - 1);
        return 0.5 + (slope.x * (s - c) + slope.y * (t - c)) / texels;
    }
    // <= 0 where lit (canonical visibility), linear in the world position.
    double signedDepth(glm::dvec3 p) const {
        const glm::dvec4 clip = viewProjection * glm::dvec4(p, 1.0);
        const double s = (clip.x + 1) / 2 * texels - 0.5, t = (clip.y + 1) / 2 * texels - 0.5;
        const double z = clip.z / clip.w;
        return reversed ? stored(s, t) - z : z - stored(s, t);
    }
};

PlaneShadow shadowByPlane(test::Frame& f, glm::dvec3 centre, bool reversed,
                          glm::dvec2 slope = glm::dvec2(0.0)) {
    const auto& d = f.light.directional.direction;
    PlaneShadow plane;
    plane.reversed = reversed;
    plane.slope = slope;
    f.shadowed = true;
    f.shadowDesc = test::orthoShadow({d.x, d.y, d.z}, centre, 60.0, 100.0, plane.texels, reversed);
    plane.viewProjection = test::toGlm(f.shadowDesc.elements[0].viewProjection);
    f.shadowMap = image::Image(plane.texels, plane.texels, 1);
    for (uint32_t t = 0; t < plane.texels; ++t)
        for (uint32_t s = 0; s < plane.texels; ++s)
            f.shadowMap.at(s, t) = float(plane.stored(s, t));
    return plane;
}

// The closed form of the frames above: the lit part of each ray is one interval.
glm::dvec3 expectedInScatter(const test::Frame& f, uint32_t x, uint32_t y,
                             const PlaneShadow& plane) {
    const test::Ray ray = test::pixelRay(f.viewer, f.depth, x, y);
    const auto F = [&](double t) {
        return test::directionalF(f.medium, f.light, ray.direction, t);
    };
    if (!f.shadowed) return F(ray.distance);
    const glm::dvec3 eye(f.viewer.eyePosition.x, f.viewer.eyePosition.y, f.viewer.eyePosition.z);
    // s(t) = s0 + k t along the ray; lit where s <= 0.
    const double s0 = plane.signedDepth(eye), k = plane.signedDepth(eye + ray.direction) - s0;
    double a = 0.0, b = ray.distance;
    if (k == 0.0) {
        if (s0 > 0.0) b = 0.0;
    } else {
        const double t0 = -s0 / k;
        if (k > 0.0)
            b = std::min(b, t0);
        else
            a = std::max(a, t0);
    }
    return b > a ? F(b) - F(a) : glm::dvec3(0.0);
}

void checkFrame(test::Gpu& gpu, const test::Frame& frame, const PlaneShadow& plane = {}) {
    test::Renderer renderer(gpu, kWidth, kHeight);
    const test::Separated result = test::renderSeparated(renderer, frame);
    double worst = 0.0, worstT = 0.0;
    int nonFinite = 0;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            for (uint32_t c = 0; c < 3; ++c)
                nonFinite += !std::isfinite(result.inScatter.at(x, y, c)) ||
                             !std::isfinite(result.transmittance.at(x, y, c));
            const glm::dvec3 expected = expectedInScatter(frame, x, y, plane);
            const test::Ray ray = test::pixelRay(frame.viewer, frame.depth, x, y);
            // Scale: the unshadowed value, so nearly-cancelled pixels are judged fairly.
            const glm::dvec3 scale =
                test::directionalF(frame.medium, frame.light, ray.direction, ray.distance);
            const glm::dvec3 sigmaT(0.05, 0.062, 0.085); // absorption + scattering above
            for (int c = 0; c < 3; ++c) {
                const double got = result.inScatter.at(x, y, uint32_t(c));
                worst = std::max(worst, std::abs(got - expected[c]) / scale[c]);
                const double t = result.transmittance.at(x, y, uint32_t(c));
                worstT = std::max(worstT, std::abs(t - std::exp(-sigmaT[c] * ray.distance)));
            }
        }
    CHECK(nonFinite == 0); // NaN would slip through the maxima below
    INFO("largest error relative to the unshadowed in-scattering: " << worst);
    CHECK(worst < 2e-5);
    INFO("largest transmittance error: " << worstT);
    CHECK(worstT < 1e-5);
    CHECK(renderer.frames().messages().empty());
}

} // namespace

TEST_CASE("an unshadowed directional light matches the closed form", "[frame]") {
    test::Gpu gpu;
    checkFrame(gpu, wallFrame({0, 0, 0}));
    gpu.finish();
}

TEST_CASE("a shadowed directional light matches the closed form of its lit intervals", "[frame]") {
    test::Gpu gpu;
    const glm::dvec3 centre(0, -1, 0), lit(0, 0, 0), shadowed(0, -3, 0);
    const glm::dvec2 tilt(0.4, -0.3);
    struct Case {
        const char* name;
        glm::dvec3 eye;
        bool reversed;
        glm::dvec2 slope;
        uint32_t maxCells; // VolumeDesc::maxMeshResolution (texels + 1 = full resolution)
    };
    const Case cases[] = {
        {"eye in the lit region", lit, false, {}, 2048},
        {"eye in the shadowed region", shadowed, false, {}, 2048},
        {"reversed shadow depth", lit, true, {}, 2048},
        {"reversed shadow depth, eye in the shadowed region", shadowed, true, {}, 2048},
        {"faces between the eye and the near plane", {0, -1.2, 0}, false, {}, 2048},
        {"tilted surface", lit, false, tilt, 2048},
        {"tilted surface, reversed depth, eye in the shadowed region", shadowed, true, tilt, 2048},
        {"tilted surface on a coarse mesh", lit, false, tilt, 5},
        {"tilted surface on the coarsest exact mesh", shadowed, false, tilt, 3},
    };
    for (const Case& c : cases) {
        INFO(c.name);
        test::Frame f = wallFrame(c.eye);
        const PlaneShadow plane = shadowByPlane(f, centre, c.reversed, c.slope);
        f.volume.maxMeshResolution = c.maxCells;
        checkFrame(gpu, f, plane);
    }
    gpu.finish();
}

TEST_CASE("every depth convention: sky pixels, ground and ground beyond the sky distance are "
          "finite and match the closed form", "[frame]") {
    // Eye 2 m above the ground plane y = 0, looking 0.04 down: rows below the centre meet the
    // ground within 30 m, the row above it at about 250 m (beyond zFar = 50 m: clipped by the
    // finite projections, drawn by the infinite ones and integrated to the sky plane), the rest
    // is sky. zNear = 0.5, so zFar / zNear = 100. The closed form integrates each ray to its
    // surface or to the plane at view depth zFar (pixelRay), the same for all four conventions.
    // Bounds: checkFrame's. At the sky plane the un-projection is the least precise: with
    // Standard depth its fp32 error is at most about 8 (zFar / zNear) 2^-24 = 4.8e-5 of the
    // distance d (docs/conformance.md's model); F moves by its slope there,
    // x e^-x / (1 - e^-x) <= 0.034 at x = sigma_t d >= 5, times that: 1.6e-6 of F, and T by
    // T x delta = e^-5 5 4.8e-5 = 1.6e-6, both within checkFrame's 2e-5 and 1e-5. The reversed
    // conventions un-project in one term (w = depth / zNear), far more precisely.
    test::Gpu gpu;
    const DepthConvention conventions[] = {DepthConvention::Standard, DepthConvention::Reversed,
                                           DepthConvention::ReversedInfinite,
                                           DepthConvention::StandardInfinite};
    for (DepthConvention convention : conventions)
        for (bool shadowed : {false, true}) {
            INFO("convention " << int(convention) << (shadowed ? ", shadowed" : ""));
            test::Frame f;
            const glm::dvec3 eye(0, 2, 0);
            f.viewer = test::makeViewer(eye, eye + glm::dvec3(0, -0.04, -1), 60.0, kWidth,
                                        kHeight, 0.5, 50.0, convention);
            f.depth = test::planeDepth(f.viewer, {0, 1, 0}, 0.0);
            f.medium = test::hazyMedium();
            f.light = test::testSun();
            // The three kinds of pixel are all there.
            const float farDepth = test::isReversed(convention) ? 0.0f : 1.0f;
            int sky = 0, beyond = 0;
            for (uint32_t y = 0; y < kHeight; ++y)
                for (uint32_t x = 0; x < kWidth; ++x) {
                    const test::Ray ray = test::pixelRay(f.viewer, f.depth, x, y);
                    sky += f.depth.at(x, y) == farDepth;
                    beyond += f.depth.at(x, y) != farDepth && ray.distance > 49.0;
                }
            CHECK(sky > 0);
            CHECK(beyond == (test::isInfinite(convention) ? int(kWidth) : 0));
            PlaneShadow plane;
            if (shadowed) plane = shadowByPlane(f, {0, 0, -30}, false, {0.4, -0.3});
            checkFrame(gpu, f, plane);
        }
    gpu.finish();
}

TEST_CASE("the composite applies scene · T + L with blend and fog", "[frame]") {
    test::Gpu gpu;
    test::Frame f = wallFrame({0, 0, 0});
    f.postprocess.blendFactor = 0.75f;
    f.postprocess.fog = true;
    f.postprocess.fogLight = {0.5f, 0.25f, 1.0f};
    image::Image result;
    {
        test::Renderer renderer(gpu, kWidth, kHeight);
        result = renderer.render(f, image::Image(kWidth, kHeight, 3, 2.0f));
    }
    const glm::dvec3 sigmaT(0.05, 0.062, 0.085), sigmaS(0.04, 0.05, 0.07), fog(0.5, 0.25, 1.0);
    double worst = 0.0;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const test::Ray ray = test::pixelRay(f.viewer, f.depth, x, y);
            const glm::dvec3 L = expectedInScatter(f, x, y, PlaneShadow{});
            for (int c = 0; c < 3; ++c) {
                const double T = std::exp(-sigmaT[c] * ray.distance);
                const double fogL = fog[c] * sigmaS[c] / sigmaT[c] * (1.0 - T);
                const double blend = 0.75;
                const double expected = blend * (L[c] + fogL) + 2.0 * ((1.0 - blend) + blend * T);
                worst =
                    std::max(worst, std::abs(result.at(x, y, uint32_t(c)) - expected) / expected);
            }
        }
    INFO("largest relative error: " << worst);
    CHECK(worst < 1e-5);
    gpu.finish();
}

TEST_CASE("timings are valid once a frame has completed", "[frame][timings]") {
    test::Gpu gpu;
    FrameTimings t;
    {
        test::Renderer renderer(gpu, kWidth, kHeight);
        CHECK_FALSE(renderer.timings().valid);
        test::Frame f = wallFrame({0, 0, 0});
        shadowByPlane(f, {0, -1, 0}, false);
        renderer.render(f, image::Image(kWidth, kHeight, 3, 0.0f));
        t = renderer.timings();
    }
    REQUIRE(t.valid);
    CHECK(t.beginMs >= 0.0);
    CHECK(t.renderVolumeMs > 0.0);
    CHECK(t.filterCompositeMs > 0.0);
    CHECK(t.totalMs == Approx(t.beginMs + t.renderVolumeMs + t.filterCompositeMs));
    gpu.finish();
}
