// The low-resolution pipeline (accumulation at Half / Quarter resolution, upsampling, MSAA and its
// resolve, the temporal filter) on small synthetic scenes whose in-scattering has a closed form.
// The bounds follow from what each stage computes: the accumulation is exact at its own samples
// (the ray through f (i + 0.5 + jitter), the block's nearest or farthest distance in a
// checkerboard), and every upsampling or filtering step is a convex combination of such samples,
// so its error against the full-resolution value is at most the largest difference between that
// value and the samples it combines.
#include <algorithm>
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "test_support.h"

using namespace tyndall;

namespace {

constexpr uint32_t kWidth = 64, kHeight = 36;
// The GPU's fp32 evaluation of F against the double closed form, relative to the value (the
// full-resolution frame tests hold 2e-5; the sum of up to four weighted samples adds a few ulp).
constexpr double kFloatTolerance = 3e-5;

// A wall at `wallDistance` in a hazy medium, optionally with a near plane (an occluder) covering
// the columns x < nearColumns at `nearDistance`.
test::Frame wallFrame(glm::dvec3 eye, double wallDistance = 20.0, uint32_t nearColumns = 0,
                      double nearDistance = 0.0) {
    test::Frame f;
    f.viewer = test::makeViewer(eye, eye + glm::dvec3(0, 0, -1), 60.0, kWidth, kHeight, 1.0, 100.0);
    f.depth = test::planeDepth(f.viewer, {0, 0, 1}, eye.z - wallDistance);
    if (nearColumns) {
        const image::Image near = test::planeDepth(f.viewer, {0, 0, 1}, eye.z - nearDistance);
        for (uint32_t y = 0; y < kHeight; ++y)
            for (uint32_t x = 0; x < nearColumns; ++x) f.depth.at(x, y) = near.at(x, y);
    }
    f.medium = test::hazyMedium();
    f.light = test::testSun();
    f.viewer.previousViewProjection = f.viewer.viewProjection; // a static camera
    return f;
}

// A shadow map holding a tilted plane (frame_tests.cpp: canonical visibility reproduces it
// exactly, so each ray's lit part is one interval).
struct PlaneShadow {
    glm::dmat4 viewProjection{1.0};
    uint32_t texels = 8;
    glm::dvec2 slope{0.4, -0.3};
    double stored(double s, double t) const {
        const double c = 0.5 * (texels - 1);
        return 0.5 + (slope.x * (s - c) + slope.y * (t - c)) / texels;
    }
    double signedDepth(glm::dvec3 p) const {
        const glm::dvec4 clip = viewProjection * glm::dvec4(p, 1.0);
        const double s = (clip.x + 1) / 2 * texels - 0.5, t = (clip.y + 1) / 2 * texels - 0.5;
        return clip.z / clip.w - stored(s, t);
    }
};

PlaneShadow shadowByPlane(test::Frame& f) {
    const auto& d = f.light.directional.direction;
    PlaneShadow plane;
    f.shadowed = true;
    f.shadowDesc = test::orthoShadow({d.x, d.y, d.z}, {0, -1, 0}, 60.0, 100.0, plane.texels, false);
    plane.viewProjection = test::toGlm(f.shadowDesc.elements[0].viewProjection);
    f.shadowMap = image::Image(plane.texels, plane.texels, 1);
    for (uint32_t t = 0; t < plane.texels; ++t)
        for (uint32_t s = 0; s < plane.texels; ++s) f.shadowMap.at(s, t) = float(plane.stored(s, t));
    return plane;
}

glm::dvec3 eyeOf(const test::Frame& f) {
    return {f.viewer.eyePosition.x, f.viewer.eyePosition.y, f.viewer.eyePosition.z};
}

// The view ray through a framebuffer position (pixels, not rounded).
glm::dvec3 rayThrough(const test::Frame& f, double px, double py) {
    const glm::dmat4 inv = glm::inverse(test::toGlm(f.viewer.viewProjection));
    const glm::dvec4 p = inv * glm::dvec4(px / kWidth * 2 - 1, py / kHeight * 2 - 1, 0.5, 1.0);
    return glm::normalize(glm::dvec3(p) / p.w - eyeOf(f));
}

// The closed form along one ray up to distance d (shadowed: the lit interval of the plane).
glm::dvec3 inScatter(const test::Frame& f, glm::dvec3 dir, double d, const PlaneShadow* plane) {
    const auto F = [&](double t) { return test::directionalF(f.medium, f.light, dir, t); };
    if (!plane) return F(d);
    const double s0 = plane->signedDepth(eyeOf(f)), k = plane->signedDepth(eyeOf(f) + dir) - s0;
    double a = 0.0, b = d;
    if (k == 0.0) {
        if (s0 > 0.0) b = 0.0;
    } else if (k > 0.0) {
        b = std::min(b, -s0 / k);
    } else {
        a = std::max(a, -s0 / k);
    }
    return b > a ? F(b) - F(a) : glm::dvec3(0.0);
}

// What accumulation pixel (i, j) holds: the closed form for its sample's ray and its block's
// nearest (i + j even) or farthest (odd) distance.
struct Accumulation {
    uint32_t f = 1, width = 0, height = 0;
    std::vector<glm::dvec3> value;
    std::vector<double> distance;
    const glm::dvec3& at(int i, int j) const {
        i = std::clamp(i, 0, int(width) - 1), j = std::clamp(j, 0, int(height) - 1);
        return value[size_t(j) * width + size_t(i)];
    }
    double distanceAt(int i, int j) const {
        i = std::clamp(i, 0, int(width) - 1), j = std::clamp(j, 0, int(height) - 1);
        return distance[size_t(j) * width + size_t(i)];
    }
};

Accumulation expectedAccumulation(const test::Frame& frame, uint32_t f, const PlaneShadow* plane,
                                  double jitterX = 0.0, double jitterY = 0.0) {
    Accumulation a;
    a.f = f, a.width = (kWidth + f - 1) / f, a.height = (kHeight + f - 1) / f;
    for (uint32_t j = 0; j < a.height; ++j)
        for (uint32_t i = 0; i < a.width; ++i) {
            // The depth copy's rule (distance_downsample.frag): the distance of the block's
            // nearest texel by depth where i + j is even, its farthest where it is odd (the
            // first of equals, in row order).
            const bool reversed =
                frame.viewer.depthConvention == DepthConvention::Reversed ||
                frame.viewer.depthConvention == DepthConvention::ReversedInfinite;
            const bool larger = reversed != (((i + j) & 1u) != 0);
            uint32_t nx = i * f, ny = j * f;
            for (uint32_t y = j * f; y < std::min(kHeight, j * f + f); ++y)
                for (uint32_t x = i * f; x < std::min(kWidth, i * f + f); ++x) {
                    const float depth = frame.depth.at(x, y), best = frame.depth.at(nx, ny);
                    if (larger ? depth > best : depth < best) nx = x, ny = y;
                }
            const double d = test::pixelRay(frame.viewer, frame.depth, nx, ny).distance;
            const glm::dvec3 dir = rayThrough(frame, (i + 0.5 + jitterX) * f, (j + 0.5 + jitterY) * f);
            a.value.push_back(inScatter(frame, dir, d, plane));
            a.distance.push_back(d);
        }
    return a;
}

ContextDesc contextDesc(DownsampleMode mode, uint32_t samples = 1, bool temporal = false) {
    ContextDesc desc;
    desc.framebufferWidth = kWidth;
    desc.framebufferHeight = kHeight;
    desc.downsample = mode;
    desc.msaaSamples = samples;
    desc.temporalFilter = temporal;
    return desc;
}

image::Image renderInScatter(test::Gpu& gpu, const ContextDesc& desc, const test::Frame& frame) {
    test::Renderer renderer(gpu, desc);
    image::Image result = renderer.render(frame, image::Image(kWidth, kHeight, 3, 0.0f));
    CHECK(renderer.frames().messages().empty());
    return result;
}

// Per pixel and channel, |got - L(pixel)| must not exceed the largest |sample - L(pixel)| over
// the accumulation samples in `taps` (plus the float tolerance). Returns the largest error and
// the largest bound relative to the pixel's L.
struct Judged {
    double worstExcess = 0.0; // max of (error - bound) / scale: must be <= kFloatTolerance
    double worstError = 0.0;  // max error / scale
    double worstBound = 0.0;  // max bound / scale
};
template <typename Taps>
Judged judge(const test::Frame& frame, const image::Image& got, const PlaneShadow* plane,
             Taps taps) {
    Judged j;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const test::Ray ray = test::pixelRay(frame.viewer, frame.depth, x, y);
            const glm::dvec3 full = inScatter(frame, ray.direction, ray.distance, plane);
            const glm::dvec3 scale =
                test::directionalF(frame.medium, frame.light, ray.direction, ray.distance);
            const std::vector<glm::dvec3> samples = taps(x, y, ray.distance);
            for (int c = 0; c < 3; ++c) {
                double bound = 0.0;
                for (const glm::dvec3& s : samples) bound = std::max(bound, std::abs(s[c] - full[c]));
                const double error = std::abs(got.at(x, y, uint32_t(c)) - full[c]);
                j.worstExcess = std::max(j.worstExcess, (error - bound) / scale[c]);
                j.worstError = std::max(j.worstError, error / scale[c]);
                j.worstBound = std::max(j.worstBound, bound / scale[c]);
            }
        }
    return j;
}

// The 2 x 2 bilinear footprint of a framebuffer pixel in the accumulation.
std::vector<glm::dvec3> footprint(const Accumulation& a, uint32_t x, uint32_t y) {
    const double u = (x + 0.5) / a.f - 0.5, v = (y + 0.5) / a.f - 0.5;
    const int i = int(std::floor(u)), j = int(std::floor(v));
    return {a.at(i, j), a.at(i + 1, j), a.at(i, j + 1), a.at(i + 1, j + 1)};
}

} // namespace

TEST_CASE("half and quarter resolution match the full-resolution closed form within the spread "
          "of the samples they upsample",
          "[pipeline]") {
    test::Gpu gpu;
    for (bool shadowed : {false, true}) {
        for (DownsampleMode mode : {DownsampleMode::Half, DownsampleMode::Quarter}) {
            test::Frame frame = wallFrame({0, 0, 0});
            PlaneShadow plane;
            if (shadowed) plane = shadowByPlane(frame);
            const PlaneShadow* p = shadowed ? &plane : nullptr;
            const uint32_t f = mode == DownsampleMode::Half ? 2 : 4;
            const Accumulation a = expectedAccumulation(frame, f, p);
            for (UpsampleQuality q :
                 {UpsampleQuality::Point, UpsampleQuality::Bilinear, UpsampleQuality::Bilateral}) {
                INFO("shadowed " << shadowed << ", factor " << f << ", upsample " << int(q));
                frame.postprocess.upsampleQuality = q;
                const image::Image got = renderInScatter(gpu, contextDesc(mode), frame);
                Judged j;
                if (q == UpsampleQuality::Point) // exactly the block's sample
                    j = judge(frame, got, p, [&](uint32_t x, uint32_t y, double) {
                        return std::vector<glm::dvec3>{a.at(int(x / f), int(y / f))};
                    });
                else // a smooth scene: every footprint sample is on the pixel's surface
                    j = judge(frame, got, p,
                              [&](uint32_t x, uint32_t y, double) { return footprint(a, x, y); });
                INFO("largest error " << j.worstError << ", largest bound " << j.worstBound
                                      << " (relative to the unshadowed L)");
                CHECK(j.worstExcess <= kFloatTolerance);
            }
        }
    }
    gpu.finish();
}

TEST_CASE("bilateral upsampling keeps a silhouette sharp where bilinear blurs it", "[pipeline]") {
    test::Gpu gpu;
    // An occluder 6 m away over the left 26 columns (not a multiple of 4: the silhouette cuts
    // blocks) in front of a wall 60 m away: L differs by a factor of several across it.
    test::Frame frame = wallFrame({0, 0, 0}, 60.0, 26, 6.0);
    const Accumulation a = expectedAccumulation(frame, 4, nullptr);
    const auto sameSurface = [](double d, double tap) { return std::abs(tap - d) < 0.5 * d; };
    // Samples on the pixel's own surface: from the 3 x 3 around its block (bilateral weighs the
    // others by e^-(r / 0.1)^2 with r >= 0.9, below 1e-35, and falls back to the 3 x 3).
    const auto ownSurface = [&](uint32_t x, uint32_t y, double d) {
        std::vector<glm::dvec3> same;
        const int bi = int(x / 4), bj = int(y / 4);
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di)
                if (sameSurface(d, a.distanceAt(bi + di, bj + dj)))
                    same.push_back(a.at(bi + di, bj + dj));
        REQUIRE_FALSE(same.empty());
        return same;
    };
    Judged bilinear, bilateral;
    for (UpsampleQuality q : {UpsampleQuality::Bilinear, UpsampleQuality::Bilateral}) {
        frame.postprocess.upsampleQuality = q;
        const image::Image got = renderInScatter(gpu, contextDesc(DownsampleMode::Quarter), frame);
        (q == UpsampleQuality::Bilinear ? bilinear : bilateral) = judge(frame, got, nullptr, ownSurface);
        if (q == UpsampleQuality::Bilinear) // still convex in its footprint, across the silhouette
            CHECK(judge(frame, got, nullptr, [&](uint32_t x, uint32_t y, double) {
                      return footprint(a, x, y);
                  }).worstExcess <= kFloatTolerance);
    }
    INFO("largest error relative to L: bilinear " << bilinear.worstError << ", bilateral "
         << bilateral.worstError << "; beyond the spread of the pixel's own surface's samples: "
         << "bilinear " << bilinear.worstExcess << ", bilateral " << bilateral.worstExcess);
    // Bilateral stays within what the resolution loses on each surface; bilinear mixes the
    // occluder's haze into the far wall (and back), far beyond it.
    CHECK(bilateral.worstExcess <= kFloatTolerance);
    CHECK(bilinear.worstExcess > 0.25);
    CHECK(bilinear.worstError > 3.0 * bilateral.worstError);
    gpu.finish();
}

// Only scenes without edges: where a light-volume face's edge crosses a pixel, MSAA legitimately
// differs (coverage per sample; and a face's inWorld is extrapolated to the pixel centre when the
// centre is not covered, see the report on centroid interpolation in docs/backend-contract.md).
TEST_CASE("MSAA 4x with its resolve matches 1x on a scene without edges", "[pipeline]") {
    test::Gpu gpu;
    VkImageFormatProperties properties{};
    REQUIRE(vkGetPhysicalDeviceImageFormatProperties(
                gpu.device.physicalDevice, VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_TYPE_2D,
                VK_IMAGE_TILING_OPTIMAL, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0,
                &properties) == VK_SUCCESS);
    REQUIRE((properties.sampleCounts & VK_SAMPLE_COUNT_4_BIT) != 0);
    for (DownsampleMode mode : {DownsampleMode::Full, DownsampleMode::Quarter}) {
        for (bool occluder : {false, true}) {
            INFO("mode " << int(mode) << ", near occluder " << occluder);
            // Depth edges are no edges for MSAA here: every sample of a pixel reads the pixel's
            // one distance (the depth copy is single-sampled).
            test::Frame frame = occluder ? wallFrame({0, 0, 0}, 60.0, 26, 6.0) : wallFrame({0, 0, 0});
            const image::Image one = renderInScatter(gpu, contextDesc(mode, 1), frame);
            const image::Image four = renderInScatter(gpu, contextDesc(mode, 4), frame);
            double worst = 0.0;
            size_t where = 0;
            for (size_t i = 0; i < one.data.size(); ++i) {
                const double r = double(std::abs(four.data[i] - one.data[i])) /
                                 std::max(double(std::abs(one.data[i])), 1e-3);
                if (r > worst) worst = r, where = i / 3;
            }
            INFO("largest relative difference " << worst << " at pixel (" << where % kWidth << ", "
                                                << where / kWidth << ")");
            // Every sample of a pixel computes the pixel's value (shading is per pixel, the
            // full-screen triangle covers every sample), and the mean of four equal floats is
            // exact.
            CHECK(worst == 0.0);
        }
    }
    gpu.finish();
}

namespace {

double halton(uint32_t index, uint32_t base) {
    double result = 0.0, scale = 1.0;
    for (; index > 0; index /= base) scale /= base, result += scale * (index % base);
    return result;
}

} // namespace

TEST_CASE("the temporal filter converges to the unjittered result on a static scene",
          "[pipeline][temporal]") {
    test::Gpu gpu;
    test::Frame frame = wallFrame({0, 0, 0});
    frame.postprocess.upsampleQuality = UpsampleQuality::Point; // the accumulation pixels as they are
    frame.postprocess.temporalFactor = 0.9f;
    const uint32_t f = 4, frames = 32;
    const Accumulation unjittered = expectedAccumulation(frame, f, nullptr);
    std::vector<Accumulation> jittered; // the sequence's 16 points (sdk/src/pipeline/)
    for (uint32_t k = 1; k <= 16; ++k)
        jittered.push_back(expectedAccumulation(frame, f, nullptr, halton(k, 2) - 0.5,
                                                halton(k, 3) - 0.5));
    image::Image first, last;
    {
        test::Renderer renderer(gpu, contextDesc(DownsampleMode::Quarter, 1, true));
        for (uint32_t k = 0; k < frames; ++k) {
            const image::Image got = renderer.render(frame, image::Image(kWidth, kHeight, 3, 0.0f));
            if (k == 0) first = got;
            last = got;
        }
        CHECK(renderer.frames().messages().empty());
    }
    // The output is a convex combination of jittered samples of the pixel and, through the
    // neighbourhood clamp, of its 3 x 3 neighbours: bounded by their spread around the unjittered
    // sample.
    const auto spread = [&](uint32_t x, uint32_t y, double) {
        std::vector<glm::dvec3> s;
        for (const Accumulation& a : jittered)
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di) s.push_back(a.at(int(x / f) + di, int(y / f) + dj));
        return s;
    };
    const auto centre = [&](uint32_t x, uint32_t y) { return unjittered.at(int(x / f), int(y / f)); };
    double firstError = 0.0, lastError = 0.0, worstExcess = 0.0;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const glm::dvec3 u = centre(x, y);
            double bound = 0.0;
            for (const glm::dvec3& s : spread(x, y, 0.0)) bound = std::max(bound, glm::length(s - u));
            const glm::dvec3 a(first.at(x, y, 0), first.at(x, y, 1), first.at(x, y, 2));
            const glm::dvec3 b(last.at(x, y, 0), last.at(x, y, 1), last.at(x, y, 2));
            firstError += glm::length(a - u) / glm::length(u);
            lastError += glm::length(b - u) / glm::length(u);
            worstExcess = std::max(worstExcess, (glm::length(b - u) - bound) / glm::length(u));
        }
    INFO("mean relative error against the unjittered samples: first (jittered) frame "
         << firstError / (kWidth * kHeight) << ", after " << frames << " frames "
         << lastError / (kWidth * kHeight));
    CHECK(worstExcess <= kFloatTolerance);
    CHECK(lastError < 0.5 * firstError); // the jitter averages out
    gpu.finish();
}

TEST_CASE("a camera cut with resetHistory shows nothing of the frames before it",
          "[pipeline][temporal]") {
    test::Gpu gpu;
    // Before the cut: a bright, shadowed view; after: another light on the same geometry (so the
    // depth test cannot reject the stale history; only the neighbourhood clamp and the reset can).
    test::Frame before = wallFrame({0, 0, 0});
    shadowByPlane(before);
    before.light.intensity = {40.0f, 40.0f, 40.0f};
    test::Frame after = wallFrame({0, 0, 0});
    after.light.directional.direction = {-0.2f, -1.0f, -0.4f};
    for (test::Frame* f : {&before, &after}) {
        f->postprocess.temporalFactor = 0.9f;
        f->postprocess.upsampleQuality = UpsampleQuality::Bilinear;
    }
    const ContextDesc desc = contextDesc(DownsampleMode::Half, 1, true);
    image::Image fresh;
    {
        test::Renderer renderer(gpu, desc);
        fresh = renderer.render(after, image::Image(kWidth, kHeight, 3, 0.0f));
    }
    const auto cutTo = [&](bool reset) {
        test::Renderer renderer(gpu, desc);
        for (int k = 0; k < 8; ++k) renderer.render(before, image::Image(kWidth, kHeight, 3, 0.0f));
        test::Frame cut = after;
        cut.viewer.resetHistory = reset;
        const image::Image got = renderer.render(cut, image::Image(kWidth, kHeight, 3, 0.0f));
        double worst = 0.0;
        for (size_t i = 0; i < got.data.size(); ++i)
            worst = std::max(worst, double(std::abs(got.data[i] - fresh.data[i])) /
                                        std::max(double(std::abs(fresh.data[i])), 1e-3));
        return worst;
    };
    const double withReset = cutTo(true), withoutReset = cutTo(false);
    INFO("largest relative difference from a fresh context's first frame: with reset "
         << withReset << ", without " << withoutReset);
    // The same frame as the first one after creation. Both halves of the reset are needed, as
    // checked by disabling each in beginTemporalFrame (sdk/src/pipeline/low_resolution.cpp):
    // ignoring resetHistory gives 0.091 here (= without), dropping only the history (the jitter
    // sequence not restarted) 0.016, restarting only the jitter (the history kept) 0.074.
    CHECK(withReset < 1e-6);
    CHECK(withoutReset > 1e-3); // what the reset prevents: the clamped history still shows
    gpu.finish();
}
