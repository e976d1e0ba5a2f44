// Local lights through the Vulkan backend against the core's double-precision references
// (sdk/src/lights): the solver the core picks by the budget, and the frame within the bound it
// picked by; lights on a view ray and far behind the eye stay finite.
#include <cmath>
#include <cstdio>
#include <string>

#include <catch2/catch.hpp>
#include <glm/glm.hpp>

#include "lights/falloff_table.h"
#include "lights/local_light.h"
#include "lights/point_light.h"
#include "lights/solver_choice.h"
#include "test_support.h"
#include "tyndall/presets.h"
#include "tyndall/vulkan/frame_renderer.h"

using namespace tyndall;

namespace {

constexpr uint32_t kWidth = 96, kHeight = 54;

MediumDesc isotropicFog() {
    MediumDesc m;
    m.absorption = {0.01f, 0.012f, 0.014f};
    m.phaseTermCount = 1;
    m.phaseTerms[0].function = PhaseFunction::Isotropic;
    m.phaseTerms[0].density = {0.05f, 0.045f, 0.04f};
    return m;
}

LightDesc lamp(glm::dvec3 position, float range) {
    LightDesc l;
    l.type = LightType::Omni;
    l.intensity = {30.0f, 25.0f, 20.0f};
    l.local.position = {float(position.x), float(position.y), float(position.z)};
    l.local.zFar = range;
    return l;
}

// A camera 1.5 m above a ground plane, looking along -z.
test::Frame groundFrame() {
    test::Frame frame;
    frame.viewer = test::makeViewer({0.0, 1.5, 0.0}, {0.0, 1.5, -10.0}, 60.0, kWidth, kHeight,
                                    0.1, 60.0);
    frame.depth = test::planeDepth(frame.viewer, {0.0, 1.0, 0.0}, 0.0);
    return frame;
}

struct Rendered {
    image::Image inScatter;
    LightReport report;
};

Rendered renderLamp(test::Gpu& gpu, const test::Frame& frame) {
    test::Renderer renderer(gpu, presetContext(Quality::High, kWidth, kHeight));
    Rendered r;
    r.inScatter = test::renderSeparated(renderer, frame).inScatter;
    const LightReport* reports = nullptr;
    uint32_t count = 0;
    REQUIRE(getLightReports(renderer.frames().context(), &reports, &count) == Status::Ok);
    REQUIRE(count == 1);
    r.report = reports[0];
    return r;
}

} // namespace

TEST_CASE("local lights: the point table where its bound meets the budget, and the frame within "
          "that bound") {
    test::Frame frame = groundFrame();
    frame.medium = isotropicFog();
    frame.light = lamp({0.7, 2.0, -6.0}, 40.0f);
    frame.volume = presetVolume(Quality::High);

    test::Gpu gpu;
    const Rendered r = renderLamp(gpu, frame);
    gpu.finish();

    // The choice: the table's derived bound (isotropic: 2 · 7.8e-4 / 0.25 of a whole ray) is
    // within High's budget, so the cheaper solver.
    const double bound = lights::pointLightLutErrorBound(PhaseFunction::Isotropic, 0.0);
    const double wholeRay = lights::fullRayPhaseIntegral(PhaseFunction::Isotropic, 0.0);
    CHECK(r.report.solver == LightSolver::PointTable);
    CHECK(r.report.relativeBound == Approx(2.0 * bound / wholeRay).epsilon(1e-6));
    CHECK(r.report.relativeBound <= frame.volume.solverErrorBudget);

    // Per pixel: |L − L_exact| <= I e^{-σt b} / h · σs · 2 bound (the two look-ups' interpolation
    // bound, point_light.h), plus the table's own fp32 nodes (6.2 · 2^-24 of G(π/2, τ) measured,
    // so 1e-6 of G(π/2, 0) per look-up) and the shader's fp32 arithmetic (1e-4 of L: atan, exp
    // and the difference of two look-ups of up to 0.25 each).
    const glm::dvec3 c(frame.light.local.position.x, frame.light.local.position.y,
                       frame.light.local.position.z);
    const glm::dvec3 eye(frame.viewer.eyePosition.x, frame.viewer.eyePosition.y,
                         frame.viewer.eyePosition.z);
    const Rgb sigmaT = extinction(frame.medium);
    double worst = 0.0;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const test::Ray ray = test::pixelRay(frame.viewer, frame.depth, x, y);
            const Float3 dir = {float(ray.direction.x), float(ray.direction.y),
                                float(ray.direction.z)};
            const Rgb exact = lights::localLightInScatter(
                frame.medium, frame.light, frame.viewer.eyePosition, dir, ray.distance, 2048);
            const double b = glm::dot(c - eye, ray.direction);
            const double h = glm::length(glm::cross(c - eye, ray.direction));
            const double e[3] = {exact.r, exact.g, exact.b};
            const double st[3] = {sigmaT.r, sigmaT.g, sigmaT.b};
            const double intensity[3] = {frame.light.intensity.x, frame.light.intensity.y,
                                         frame.light.intensity.z};
            const double ss[3] = {frame.medium.phaseTerms[0].density.x,
                                  frame.medium.phaseTerms[0].density.y,
                                  frame.medium.phaseTerms[0].density.z};
            for (int k = 0; k < 3; ++k) {
                const double scale = intensity[k] * std::exp(-st[k] * b) / h * ss[k];
                const double tolerance =
                    scale * (2.0 * bound + 2e-6 * wholeRay) + 1e-4 * std::abs(e[k]);
                const double error = std::abs(double(r.inScatter.at(x, y, uint32_t(k))) - e[k]);
                worst = std::max(worst, error / tolerance);
                if (!(error <= tolerance)) {
                    INFO("pixel " << x << ", " << y << " channel " << k << ": " << r.inScatter.at(x, y, uint32_t(k))
                                  << " against " << e[k] << ", tolerance " << tolerance);
                    CHECK(error <= tolerance);
                }
            }
        }
    std::printf("point table frame: worst error %.3g of its derived bound\n", worst);

    // A budget below the table's bound takes the numerical rule.
    frame.volume.solverErrorBudget = 0.5f * r.report.relativeBound;
    test::Gpu gpu2;
    const Rendered numerical = renderLamp(gpu2, frame);
    gpu2.finish();
    CHECK(numerical.report.solver == LightSolver::Numerical);
}

TEST_CASE("local lights: a Fixed-falloff spot takes the falloff table where its bound meets the "
          "budget, and the frame stays within that bound") {
    test::Frame frame = groundFrame();
    // Grey (one σt for the three channels): the falloff table's 14 look-ups are then made once,
    // fewer than the cost of High's 13 numerical nodes on every backend the cost model knows.
    frame.medium = isotropicFog();
    frame.medium.absorption = {0.01f, 0.01f, 0.01f};
    frame.medium.phaseTerms[0].density = {0.05f, 0.05f, 0.05f};
    LightDesc spot = lamp({0.5, 4.0, -7.0}, 30.0f);
    spot.type = LightType::Spot;
    const glm::dvec3 axis = glm::normalize(glm::dvec3(-0.2, -1.0, -0.3));
    spot.spot.direction = {float(axis.x), float(axis.y), float(axis.z)};
    spot.spot.falloff = SpotFalloffMode::Fixed;
    spot.spot.cosOuter = 0.6f; // a wide lamp cone: 53 degrees
    frame.light = spot;
    frame.volume = presetVolume(Quality::High);

    test::Gpu gpu;
    const Rendered r = renderLamp(gpu, frame);
    gpu.finish();

    // The choice: the falloff table's bound at this cone (falloff_table.h) within High's budget.
    const lights::PointLutCells cells = lights::pointLutCells(PhaseFunction::Isotropic, 0.0);
    const double bound = lights::fixedFalloffLutErrorBound(cells, spot.spot.cosOuter);
    const double wholeRay = lights::fullRayPhaseIntegral(PhaseFunction::Isotropic, 0.0);
    std::printf("falloff table: cosOuter %.2f, bound %.3g of G (%.3g of a whole ray)\n",
                double(spot.spot.cosOuter), bound, 2.0 * bound / wholeRay);
    CHECK(r.report.solver == LightSolver::FalloffTable);
    CHECK(r.report.relativeBound == Approx(2.0 * bound / wholeRay).epsilon(1e-6));
    CHECK(r.report.relativeBound <= frame.volume.solverErrorBudget);

    // Per pixel: |L − L_exact| <= I e^{-σt b} / h · σs · 2 bound (the bound has the fp32 nodes,
    // coefficients and sums in it), plus the shader's atan and exp (1e-4 of L).
    const glm::dvec3 c(spot.local.position.x, spot.local.position.y, spot.local.position.z);
    const glm::dvec3 eye(frame.viewer.eyePosition.x, frame.viewer.eyePosition.y,
                         frame.viewer.eyePosition.z);
    const Rgb sigmaT = extinction(frame.medium);
    double worst = 0.0, lit = 0.0;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const test::Ray ray = test::pixelRay(frame.viewer, frame.depth, x, y);
            const Float3 dir = {float(ray.direction.x), float(ray.direction.y),
                                float(ray.direction.z)};
            const Rgb exact = lights::localLightInScatter(frame.medium, spot,
                                                          frame.viewer.eyePosition, dir,
                                                          ray.distance, 2048);
            const double b = glm::dot(c - eye, ray.direction);
            const double h = glm::length(glm::cross(c - eye, ray.direction));
            const double e[3] = {exact.r, exact.g, exact.b};
            const double st[3] = {sigmaT.r, sigmaT.g, sigmaT.b};
            const double intensity[3] = {spot.intensity.x, spot.intensity.y, spot.intensity.z};
            const double ss[3] = {frame.medium.phaseTerms[0].density.x,
                                  frame.medium.phaseTerms[0].density.y,
                                  frame.medium.phaseTerms[0].density.z};
            lit += e[0] > 0.0 ? 1.0 : 0.0;
            for (int k = 0; k < 3; ++k) {
                const double scale = intensity[k] * std::exp(-st[k] * b) / h * ss[k];
                const double tolerance = scale * 2.0 * bound + 1e-4 * std::abs(e[k]);
                const double error = std::abs(double(r.inScatter.at(x, y, uint32_t(k))) - e[k]);
                worst = std::max(worst, error / tolerance);
                if (!(error <= tolerance)) {
                    INFO("pixel " << x << ", " << y << " channel " << k << ": "
                                  << r.inScatter.at(x, y, uint32_t(k)) << " against " << e[k]
                                  << ", tolerance " << tolerance);
                    CHECK(error <= tolerance);
                }
            }
        }
    CHECK(lit > 0.25 * kWidth * kHeight); // the cone covers much of the frame
    std::printf("falloff table frame: worst error %.3g of its derived bound\n", worst);

    // A narrow cone's coefficients put the bound beyond every preset's budget: the numerical rule.
    frame.light.spot.cosOuter = 0.95f;
    test::Gpu gpu2;
    const Rendered narrow = renderLamp(gpu2, frame);
    gpu2.finish();
    CHECK(narrow.report.solver == LightSolver::Numerical);
}

TEST_CASE("local lights on a view ray, at the eye and far behind it stay finite, and the table "
          "is not trusted behind the eye") {
    test::Frame frame = groundFrame();
    MediumDesc thick = isotropicFog();
    thick.phaseTerms[0].density = {2.0f, 2.0f, 2.0f}; // σt b < -60 for a light 40 m behind
    // Behind the eye the table's error is multiplied by e^{-σt b} (b < 0 on every ray): e^{80}
    // here, so the core takes the numerical rule whatever the budget.
    const struct {
        const char* name;
        glm::dvec3 position;
        MediumDesc medium;
        bool behind;
    } cases[] = {
        {"on the centre ray", test::pixelRay(frame.viewer, frame.depth, kWidth / 2, kHeight / 2)
                                      .direction * 5.0 + glm::dvec3(0.0, 1.5, 0.0),
         isotropicFog(), false},
        {"at the eye", {0.0, 1.5, 0.0}, isotropicFog(), false},
        {"40 m behind the eye in thick fog", {0.0, 1.5, 40.0}, thick, true},
    };
    for (const auto& c : cases)
        for (float budget : {1.0f, 1e-6f}) { // the table, then the numerical rule
            INFO(c.name << ", budget " << budget);
            frame.medium = c.medium;
            frame.light = lamp(c.position, 60.0f);
            frame.volume = presetVolume(Quality::High);
            frame.volume.solverErrorBudget = budget;
            test::Gpu gpu;
            const Rendered r = renderLamp(gpu, frame);
            gpu.finish();
            CHECK(r.report.solver == (budget == 1.0f && !c.behind ? LightSolver::PointTable
                                                                  : LightSolver::Numerical));
            size_t nonFinite = 0, negative = 0;
            for (float v : r.inScatter.data) {
                nonFinite += std::isfinite(v) ? 0 : 1;
                negative += v < 0.0f ? 1 : 0;
            }
            CHECK(nonFinite == 0);
            CHECK(negative == 0);
        }
}
