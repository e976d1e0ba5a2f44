// The tiled light volume (VolumeMesh::TiledHeightfield) stays a closed surface however its tiles
// are classified: culled, flat, coarsened by the view, stitched to coarser neighbours.
//
// A closed surface around the shadowed region pairs every entry along a ray with an exit, so the
// in-scattering of a pixel is the lit part of F over its ray: 0 <= L <= F(d), F(d) the ray
// counted as wholly lit. A crack or a T-junction gap lets one face of a pair through unpaired and
// adds or removes a whole F(t) at that pixel: L < 0 or L > F(d) by far more than rounding. The
// frames mix every classification: the default town (flat ground and roofs, box silhouettes, the
// tree's alpha-tested crown, the camera under the sunset sun inside the shadowed columns) at
// targets that coarsen from nothing to nearly everything, at each tessellation quality, and on
// the half-texel grid with its midpoints kept only where the twist is seen (twistTolerance), so
// level-0 tiles meet level-1 and coarser ones, without a fill budget and with one the frame is
// within (the refine pass keeps the candidates at level 0) and one it is over (all to level 1).
#include <cmath>
#include <cstdio>
#include <string>

#include <catch2/catch.hpp>

#include "baked_frame.h"
#include "test_support.h"
#include "tyndall/scene/baker.h"
#include "tyndall/scene/scene.h"

using namespace tyndall;

namespace {

struct Bounds {
    uint32_t belowZero = 0, aboveLit = 0;
    double worst = 0.0; // the largest violation, relative to F(d)
};

Bounds checkBounds(const test::Frame& frame, const image::Image& inScatter) {
    Bounds b;
    for (uint32_t y = 0; y < frame.depth.height; ++y)
        for (uint32_t x = 0; x < frame.depth.width; ++x) {
            const test::Ray ray = test::pixelRay(frame.viewer, frame.depth, x, y);
            const glm::dvec3 lit = test::directionalF(frame.medium, frame.light, ray.direction,
                                                      ray.distance);
            for (uint32_t c = 0; c < 3; ++c) {
                const double L = inScatter.at(x, y, c), F = lit[int(c)];
                // fp32: each face's F(t) carries ~1e-6 of F(d), a ray crosses at most a few
                // hundred faces here, and un-projecting fp32 depth moves d by ~1e-4 relative near
                // the far plane (docs/accuracy.md): 1e-3 of F(d) is far above rounding and far
                // below one unpaired face (whose F(t) is comparable to F(d) itself).
                const double slack = 1e-3 * F + 1e-9;
                if (L < -slack) ++b.belowZero;
                if (L > F + slack) ++b.aboveLit;
                const double over = std::max(-L, L - F) / std::max(F, 1e-9);
                b.worst = std::max(b.worst, over);
            }
        }
    return b;
}

// A scene file at a small test frame, 320 x 180.
scene::Scene loadSmall(const char* path) {
    scene::Scene s;
    std::string error;
    const bool loaded = scene::loadScene(path, &s, &error);
    INFO(path << ": " << error);
    REQUIRE(loaded);
    s.camera.width = 320;
    s.camera.height = 180;
    return s;
}

} // namespace

TEST_CASE("the tiled light volume is closed at every level mix: 0 <= L <= F(d)", "[volume]") {
    const scene::Scene s = loadSmall(TYNDALL_SCENES_DIR "/default.scene");
    const scene::BakedScene baked = scene::bake(s);

    test::Frame frame = test::bakedFrame(s, baked);

    test::Gpu gpu;
    {
        test::Renderer renderer(gpu, s.camera.width, s.camera.height);
        for (TessellationQuality q :
             {TessellationQuality::Low, TessellationQuality::Medium, TessellationQuality::High}) {
            for (float target : {0.0f, 1.0f, 4.0f, 16.0f, 64.0f}) {
                for (float twist : {0.0f, 1e-2f, 1.0f})
                for (float budget : {0.0f, 1e-3f, 1e6f}) {
                    // No midpoints to leave out below High; no budget without a twist rule.
                    if (twist > 0.0f && q != TessellationQuality::High) continue;
                    if (budget > 0.0f && twist == 0.0f) continue;
                    frame.volume = VolumeDesc{};
                    frame.volume.tessellationQuality = q;
                    frame.volume.targetRayResolution = target;
                    frame.volume.twistTolerance = twist;
                    frame.volume.twistFillBudget = budget;
                    // A loose flatness too at the coarsest target, so flat tiles (one quad) meet
                    // stitched fine tiles along many edges.
                    frame.volume.flatTolerance = target >= 64.0f ? 1e-3f : 1e-6f;
                    const test::Separated result = test::renderSeparated(renderer, frame);
                    const Bounds b = checkBounds(frame, result.inScatter);
                    INFO("tessellation " << int(q) << ", targetRayResolution " << target
                                         << ", twistTolerance " << twist << ", twistFillBudget "
                                         << budget);
                    std::printf("tessellation %d, target %4.0f px, twist %.2f, budget %g: %u "
                                "samples below 0, %u above F(d), worst %.2e of F(d)\n",
                                int(q), double(target), double(twist), double(budget),
                                b.belowZero, b.aboveLit, b.worst);
                    CHECK(b.belowZero == 0);
                    CHECK(b.aboveLit == 0);
                }
            }
        }
    }
    gpu.finish();
}

// VolumeDesc::twistFillBudget decides the tiles the twist rule selects all together, from the
// light's estimated fill (backend.h): a budget the frame is within draws exactly the mesh of no
// budget, one it is over exactly the mesh of a rule that selects nothing (twistTolerance 1: every
// tile on its texel centres). The two renders of one mesh differ only in the order the tiles were
// appended, so in the rounding of their sums: fp32 terms of ~6e-8 of F(d) each, a few hundred
// faces a ray, well under 1e-4 of F(d). The sun at the horizon's twisted box silhouettes make the
// two meshes differ by far more (a few % of F(d) along the streaks), so a budget that did nothing,
// or did the wrong thing, fails.
TEST_CASE("the fill budget keeps or drops the twisted tiles' midpoints all together",
          "[volume]") {
    const scene::Scene s = loadSmall(TYNDALL_SCENES_DIR "/../cases/sun_at_horizon/scene.scene");
    const scene::BakedScene baked = scene::bake(s);
    test::Frame frame = test::bakedFrame(s, baked);

    test::Gpu gpu;
    {
        test::Renderer renderer(gpu, s.camera.width, s.camera.height);
        auto render = [&](float twist, float budget) {
            frame.volume = VolumeDesc{};
            frame.volume.tessellationQuality = TessellationQuality::High;
            frame.volume.twistTolerance = twist;
            frame.volume.twistFillBudget = budget;
            return test::renderSeparated(renderer, frame).inScatter;
        };
        const image::Image unlimited = render(0.1f, 0.0f), within = render(0.1f, 1e6f),
                           over = render(0.1f, 1e-3f), centres = render(1.0f, 0.0f);
        // The largest difference of two renders, relative to the pixel's F(d).
        auto largest = [&](const image::Image& a, const image::Image& b) {
            double worst = 0.0;
            for (uint32_t y = 0; y < frame.depth.height; ++y)
                for (uint32_t x = 0; x < frame.depth.width; ++x) {
                    const test::Ray ray = test::pixelRay(frame.viewer, frame.depth, x, y);
                    const glm::dvec3 lit = test::directionalF(frame.medium, frame.light,
                                                              ray.direction, ray.distance);
                    for (uint32_t c = 0; c < 3; ++c)
                        worst = std::max(worst, std::abs(double(a.at(x, y, c)) - b.at(x, y, c)) /
                                                    std::max(lit[int(c)], 1e-9));
                }
            return worst;
        };
        const double keep = largest(unlimited, within), drop = largest(over, centres),
                     apart = largest(unlimited, centres);
        std::printf("within the budget vs none: %.2e of F(d); over it vs centres only: %.2e; "
                    "the two meshes apart: %.2e\n",
                    keep, drop, apart);
        CHECK(keep <= 1e-4);
        CHECK(drop <= 1e-4);
        CHECK(apart > 1e-2);
    }
    gpu.finish();
}

// VolumeDesc::fillBudget (backend.h): a light over the bound has its volume and its scene term
// drawn into the fill fallback at 1/k of the accumulation's resolution, on the rays and the
// distances a context accumulating at that resolution uses (the depth copy's block checkerboard),
// minus its scene term in the accumulation, and the composite upsamples the fallback as it
// upsamples a downsampled accumulation. So, for one light in a medium whose K is the same for
// every ray (isotropic: the factor K = σs p E does not depend on the direction, which the
// fallback reads at its block's centre pixel), the frame over the bound is the frame of a context
// with downsample = fillFallback, up to the rounding of its sums (the scene term's +F - F in the
// accumulation, and the fallback's terms summed in another order: fp32 terms of ~6e-8 of F(d),
// a few hundred a ray, well under 1e-4 of F(d)). A bound the frame is within draws the same mesh
// into the accumulation: the same frame up to the order the tiles were appended in, the same
// bound (as the fill budget's test). The frame over the bound differs from the one within it by
// far more than rounding at the boxes' shadow edges (a bound that did nothing fails), and no pixel
// is below 0.
// Also at a size no block divides (322 x 183), where the last row and column of blocks are
// partial and their samples' rays lie on or beyond the view's edge.
TEST_CASE("over the fill bound a light is drawn as a downsampled context draws it", "[volume]") {
    test::Gpu gpu;
    for (uint32_t size : {0u, 1u})
    for (DownsampleMode mode : {DownsampleMode::Half, DownsampleMode::Quarter}) {
        scene::Scene s = loadSmall(TYNDALL_SCENES_DIR "/../cases/camera_in_light/scene.scene");
        if (size == 1) s.camera.width = 322, s.camera.height = 183;
        const scene::BakedScene baked = scene::bake(s);
        test::Frame frame = test::bakedFrame(s, baked);
        frame.medium.phaseTermCount = 1;
        frame.medium.phaseTerms[0].function = PhaseFunction::Isotropic;
        ContextDesc desc;
        desc.framebufferWidth = s.camera.width;
        desc.framebufferHeight = s.camera.height;
        auto render = [&](test::Renderer& renderer, float budget) {
            frame.volume = VolumeDesc{};
            frame.volume.tessellationQuality = TessellationQuality::High;
            frame.volume.fillBudget = budget; // millions of fragments
            return test::renderSeparated(renderer, frame).inScatter;
        };
        image::Image none, within, over, downsampled;
        {
            desc.fillFallback = mode;
            test::Renderer renderer(gpu, desc);
            none = render(renderer, 0.0f);
            within = render(renderer, 1e6f);
            over = render(renderer, 1e-6f);
        }
        {
            desc.fillFallback = DownsampleMode::Full;
            desc.downsample = mode;
            test::Renderer renderer(gpu, desc);
            downsampled = render(renderer, 0.0f);
        }
        double same = 0.0, asDownsampled = 0.0, apart = 0.0;
        uint32_t negative = 0;
        for (uint32_t y = 0; y < frame.depth.height; ++y)
            for (uint32_t x = 0; x < frame.depth.width; ++x) {
                const test::Ray ray = test::pixelRay(frame.viewer, frame.depth, x, y);
                const glm::dvec3 lit =
                    test::directionalF(frame.medium, frame.light, ray.direction, ray.distance);
                for (uint32_t c = 0; c < 3; ++c) {
                    const double F = std::max(lit[int(c)], 1e-9), o = over.at(x, y, c);
                    same = std::max(same,
                                    std::abs(double(within.at(x, y, c)) - none.at(x, y, c)) / F);
                    asDownsampled =
                        std::max(asDownsampled, std::abs(o - downsampled.at(x, y, c)) / F);
                    apart = std::max(apart, std::abs(o - none.at(x, y, c)) / F);
                    if (o < 0.0) ++negative;
                }
            }
        INFO("fill fallback " << int(mode) << ", " << s.camera.width << " x " << s.camera.height);
        std::printf("fill fallback %s, %u x %u: within the bound vs none %.2e of F(d); over it "
                    "vs a context downsampled alike %.2e, vs none %.2e; %u samples below 0\n",
                    mode == DownsampleMode::Half ? "half" : "quarter", s.camera.width,
                    s.camera.height, same, asDownsampled, apart, negative);
        CHECK(same <= 1e-4);
        CHECK(asDownsampled <= 1e-4);
        CHECK(apart > 1e-3);
        CHECK(negative == 0);
    }
    gpu.finish();
}
