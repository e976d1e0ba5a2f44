// Separate outputs (ContextDesc::separateOutputs): the in-scattering and transmittance textures
// WriteOutputs writes, read back and compared with the composite path, which the frame and
// pipeline tests hold against the closed forms.
//
// The bounds. Both passes evaluate the same function (composite.glsl) in fp32; each evaluation
// lies within the existing path's fp32 error of the exact value (kRadianceFloat, relative to the
// pixel's unshadowed in-scattering as in pipeline_tests.cpp; kTransmittanceFloat, absolute as in
// frame_tests.cpp, plus two roundings of the blend with it), so two evaluations differ by at most
// twice that. The output textures then store each fp32 value x as a 16-bit float h(x): Vulkan
// leaves the rounding direction open, so |h(x) - x| is below one unit in the last place, at most
// 2^-10 |x| for |x| >= 2^-14 (2^-11 when rounding to nearest; lavapipe rounds toward zero, and
// its errors come close to 2^-10), and below 2^-14 under it (a subnormal, or flushed to zero):
// |h(x) - x| <= 2^-10 |x| + 2^-14.
//
// The references: L is the composite onto black (out0 + 0 · out1 = out0, exact in the fp32
// target); T is recovered from a composite onto S = 2^16 as (composite - L) / S, whose two fp32
// roundings add at most 2^-23 (T + L / S). The composite itself, onto a scene s, is
// fl(out0 + fl(s · out1)): within 2^-23 (|out0| + s · out1) of the exact blend.
#include <algorithm>
#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "test_support.h"

using namespace tyndall;

namespace {

constexpr uint32_t kWidth = 64, kHeight = 36;
constexpr double kRadianceFloat = 3e-5;                          // x unshadowed L
constexpr double kTransmittanceFloat = 1e-5 + 0x1p-23;           // absolute
constexpr double kHalfRelative = 0x1p-10, kHalfAbsolute = 0x1p-14; // |h(x) - x|
constexpr double kTransmittanceTarget = 65536.0;                 // FrameRenderer's S

// A wall 20 m away in the hazy medium, shadowed by a tilted plane (a shadow map whose depth is
// linear in its texel indices): lit and shadowed pixels, and rays that cross the boundary.
test::Frame shadowedWall() {
    test::Frame f;
    f.viewer = test::makeViewer({0, 0, 0}, {0, 0, -1}, 60.0, kWidth, kHeight, 1.0, 100.0);
    f.depth = test::planeDepth(f.viewer, {0, 0, 1}, -20.0);
    f.medium = test::hazyMedium();
    f.light = test::testSun();
    const auto& d = f.light.directional.direction;
    const uint32_t texels = 8;
    f.shadowed = true;
    f.shadowDesc = test::orthoShadow({d.x, d.y, d.z}, {0, -1, 0}, 60.0, 100.0, texels, false);
    f.shadowMap = image::Image(texels, texels, 1);
    const double c = 0.5 * (texels - 1);
    for (uint32_t t = 0; t < texels; ++t)
        for (uint32_t s = 0; s < texels; ++s)
            f.shadowMap.at(s, t) = float(0.5 + (0.4 * (s - c) - 0.3 * (t - c)) / texels);
    return f;
}

// A scene colour that varies per pixel and channel, in [0.5, 4.5].
image::Image patternedScene() {
    image::Image scene(kWidth, kHeight, 3);
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x)
            for (uint32_t c = 0; c < 3; ++c)
                scene.at(x, y, c) = 0.5f + float((x * 7 + y * 13 + c * 5) % 17) / 4.0f;
    return scene;
}

// The largest error and its ratio to the bound, over every pixel and channel.
struct Worst {
    double ratio = 0.0;    // max error / bound: must be <= 1
    double relative = 0.0; // max |got - reference| / |reference| where |reference| >= 2^-14
    void add(double got, double reference, double bound) {
        ratio = std::max(ratio, std::abs(got - reference) / bound);
        if (std::abs(reference) >= kHalfAbsolute)
            relative = std::max(relative, std::abs(got - reference) / std::abs(reference));
    }
};

void checkOutputs(test::Gpu& gpu, DownsampleMode mode, const PostprocessDesc& postprocess) {
    ContextDesc desc;
    desc.framebufferWidth = kWidth;
    desc.framebufferHeight = kHeight;
    desc.downsample = mode;
    desc.separateOutputs = true;
    test::Frame frame = shadowedWall();
    frame.postprocess = postprocess;
    const image::Image scene = patternedScene();

    test::Renderer renderer(gpu, desc);
    const test::Separated reference = test::renderSeparated(renderer, frame);
    const test::Outputs outputs = test::renderOutputs(renderer, frame, &scene);
    const test::Outputs alone = test::renderOutputs(renderer, frame, nullptr);
    CHECK(renderer.frames().messages().empty());

    Worst inScatter, transmittance, composite;
    uint32_t alphas = 0; // pixels with inScatter.a = 0 and transmittance.a = 1
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const test::Ray ray = test::pixelRay(frame.viewer, frame.depth, x, y);
            const glm::dvec3 unshadowed =
                test::directionalF(frame.medium, frame.light, ray.direction, ray.distance);
            for (uint32_t c = 0; c < 3; ++c) {
                const double L = reference.inScatter.at(x, y, c);
                const double T = reference.transmittance.at(x, y, c);
                // Two fp32 evaluations of each factor, and T's recovery.
                const double radianceApart = 2.0 * kRadianceFloat * unshadowed[c];
                const double transmittanceApart =
                    2.0 * kTransmittanceFloat + 0x1p-23 * (T + std::abs(L) / kTransmittanceTarget);
                // h(x) of an x that lies within `apart` of the reference.
                const auto half = [](double ref, double apart) {
                    return kHalfRelative * (std::abs(ref) + apart) + kHalfAbsolute + apart;
                };
                const double I = outputs.inScatter.at(x, y, c);
                const double X = outputs.transmittance.at(x, y, c);
                inScatter.add(I, L, half(L, radianceApart));
                transmittance.add(X, T, half(T, transmittanceApart));
                // The composite onto the scene against scene · transmittance + inScatter.
                const double s = scene.at(x, y, c);
                const double C = outputs.composite.at(x, y, c);
                const double bound = s * half(T, transmittanceApart) + half(L, radianceApart) +
                                     0x1p-23 * (std::abs(L) + s * T);
                composite.add(s * X + I, C, bound);
            }
            // The composite's alphas, exact in a half.
            alphas += outputs.inScatter.at(x, y, 3) == 0.0f &&
                      outputs.transmittance.at(x, y, 3) == 1.0f;
        }
    CHECK(alphas == kWidth * kHeight);
    INFO("error / bound: inScatter " << inScatter.ratio << ", transmittance "
                                     << transmittance.ratio << ", scene · transmittance + "
                                     << "inScatter against the composite " << composite.ratio);
    INFO("largest relative error: inScatter " << inScatter.relative << ", transmittance "
                                              << transmittance.relative << ", composite "
                                              << composite.relative << " (2^-11 = " << 0x1p-11
                                              << ")");
    CHECK(inScatter.ratio <= 1.0);
    CHECK(transmittance.ratio <= 1.0);
    CHECK(composite.ratio <= 1.0);
    // Without a scene target the same pass runs on the same inputs: by Vulkan's invariance
    // rule, the same values.
    CHECK(alone.composite.data.empty());
    CHECK(alone.inScatter.data == outputs.inScatter.data);
    CHECK(alone.transmittance.data == outputs.transmittance.data);
}

} // namespace

TEST_CASE("the separate outputs hold the composite's in-scattering and transmittance",
          "[outputs]") {
    test::Gpu gpu;
    PostprocessDesc blended;
    blended.blendFactor = 0.75f;
    blended.fog = true;
    blended.fogLight = {0.5f, 0.25f, 1.0f};
    for (DownsampleMode mode : {DownsampleMode::Full, DownsampleMode::Half})
        for (const PostprocessDesc& postprocess : {PostprocessDesc{}, blended}) {
            INFO("downsample " << int(mode) << ", blend " << postprocess.blendFactor << ", fog "
                               << postprocess.fog);
            checkOutputs(gpu, mode, postprocess);
        }
    gpu.finish();
}

TEST_CASE("with the temporal filter the outputs hold the filtered frame the composite applies",
          "[outputs][temporal]") {
    test::Gpu gpu;
    ContextDesc desc;
    desc.framebufferWidth = kWidth;
    desc.framebufferHeight = kHeight;
    desc.downsample = DownsampleMode::Half;
    desc.temporalFilter = true;
    desc.separateOutputs = true;
    test::Frame frame = shadowedWall();
    frame.viewer.previousViewProjection = frame.viewer.viewProjection; // a static camera
    frame.postprocess.temporalFactor = 0.9f;
    const image::Image scene = patternedScene();
    double worst = 0.0, filtered = 0.0;
    {
        test::Renderer renderer(gpu, desc);
        // Jittered frames: each frame's filtered history differs from its own accumulation.
        test::Outputs first, last;
        for (int k = 0; k < 4; ++k)
            (k == 0 ? first : last) = test::renderOutputs(renderer, frame, &scene);
        CHECK(renderer.frames().messages().empty());
        // The bounds above with the stored values h(x) as references: |h(x) - x| <= 2^-10 |x| +
        // 2^-14 gives |h(x) - x| <= (2^-10 |h(x)| + 2^-14) / (1 - 2^-10); then the two passes'
        // fp32 evaluations and the composite's two roundings.
        const auto half = [](double stored) {
            return (kHalfRelative * std::abs(stored) + kHalfAbsolute) / (1.0 - kHalfRelative);
        };
        for (uint32_t y = 0; y < kHeight; ++y)
            for (uint32_t x = 0; x < kWidth; ++x) {
                const test::Ray ray = test::pixelRay(frame.viewer, frame.depth, x, y);
                const glm::dvec3 unshadowed =
                    test::directionalF(frame.medium, frame.light, ray.direction, ray.distance);
                for (uint32_t c = 0; c < 3; ++c) {
                    const double s = scene.at(x, y, c), C = last.composite.at(x, y, c);
                    const double I = last.inScatter.at(x, y, c), X = last.transmittance.at(x, y, c);
                    const double bound = s * (half(X) + 2.0 * kTransmittanceFloat) + half(I) +
                                         2.0 * kRadianceFloat * unshadowed[c] +
                                         0x1p-22 * (std::abs(I) + s * X);
                    worst = std::max(worst, std::abs(s * X + I - C) / bound);
                    filtered = std::max(filtered, std::abs(I - double(first.inScatter.at(x, y, c))));
                }
            }
    }
    INFO("scene · transmittance + inScatter against the composite: error / bound " << worst
         << "; largest change of inScatter from the first frame " << filtered);
    CHECK(worst <= 1.0);
    CHECK(filtered > 0.0); // the history is in use
    gpu.finish();
}

TEST_CASE("without separate outputs there are no output textures and a scene target is needed",
          "[outputs]") {
    test::Gpu gpu;
    {
        test::Renderer renderer(gpu, kWidth, kHeight);
        const test::Frame frame = shadowedWall();
        vk::headless::FrameInputs in;
        in.viewer = frame.viewer;
        in.medium = frame.medium;
        in.depth = &frame.depth;
        in.lights.resize(1);
        in.lights[0].light = frame.light;
        const image::Image scene = patternedScene();
        image::Image composite, inScatter, transmittance;
        std::string error;
        // The frame composites, but has no outputs to read.
        CHECK_FALSE(renderer.frames().renderOutputs(in, &scene, &composite, &inScatter,
                                                    &transmittance, &error));
        CHECK(error.find("getOutputTextures: InvalidState") != std::string::npos);
        CHECK(error.find("ContextDesc.separateOutputs") != std::string::npos);
        CHECK(composite.width == kWidth);
        // Without a scene target the frame is refused, naming the field.
        CHECK_FALSE(renderer.frames().renderOutputs(in, nullptr, &composite, &inScatter,
                                                    &transmittance, &error));
        CHECK(error.find("applyLighting.sceneTarget") != std::string::npos);
    }
    gpu.finish();
}
