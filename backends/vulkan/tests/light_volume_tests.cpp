// The tiled light volume (VolumeMesh::TiledHeightfield) stays a closed surface however its tiles
// are classified: culled, flat, coarsened by the view, stitched to coarser neighbours.
//
// A closed surface around the shadowed region pairs every entry along a ray with an exit, so the
// in-scattering of a pixel is the lit part of F over its ray: 0 <= L <= F(d), F(d) the ray
// counted as wholly lit. A crack or a T-junction gap lets one face of a pair through unpaired and
// adds or removes a whole F(t) at that pixel: L < 0 or L > F(d) by far more than rounding. The
// frames mix every classification: the default town (flat ground and roofs, box silhouettes, the
// tree's alpha-tested crown, the camera under the sunset sun inside the shadowed columns) at
// targets that coarsen from nothing to nearly everything, at each tessellation quality.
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

} // namespace

TEST_CASE("the tiled light volume is closed at every level mix: 0 <= L <= F(d)", "[volume]") {
    scene::Scene s;
    std::string error;
    INFO(error);
    REQUIRE(scene::loadScene(TYNDALL_SCENES_DIR "/default.scene", &s, &error));
    s.camera.width = 320;
    s.camera.height = 180;
    const scene::BakedScene baked = scene::bake(s);

    test::Frame frame = test::bakedFrame(s, baked);

    test::Gpu gpu;
    {
        test::Renderer renderer(gpu, s.camera.width, s.camera.height);
        for (TessellationQuality q :
             {TessellationQuality::Low, TessellationQuality::Medium, TessellationQuality::High}) {
            for (float target : {0.0f, 1.0f, 4.0f, 16.0f, 64.0f}) {
                frame.volume = VolumeDesc{};
                frame.volume.tessellationQuality = q;
                frame.volume.targetRayResolution = target;
                // A loose flatness too at the coarsest target, so flat tiles (one quad) meet
                // stitched fine tiles along many edges.
                frame.volume.flatTolerance = target >= 64.0f ? 1e-3f : 1e-6f;
                const test::Separated result = test::renderSeparated(renderer, frame);
                const Bounds b = checkBounds(frame, result.inScatter);
                INFO("tessellation " << int(q) << ", targetRayResolution " << target);
                std::printf("tessellation %d, target %4.0f px: %u samples below 0, %u above F(d), "
                            "worst %.2e of F(d)\n",
                            int(q), double(target), b.belowZero, b.aboveLit, b.worst);
                CHECK(b.belowZero == 0);
                CHECK(b.aboveLit == 0);
            }
        }
    }
    gpu.finish();
}
