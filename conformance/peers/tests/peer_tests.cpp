// The peer methods against the suite's stored references: what each must get right by its own
// math (the march is exact without shadows; its visibility error is first order in the step, for
// every light type and shadow layout; the froxel grid's discretisation error shrinks with its
// cells), what it must refuse, and its settings' validation. Every frame under the validation
// layer.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "tyndall/image/metrics.h"
#include "tyndall/peers/peer_renderer.h"
#include "tyndall/peers/vulkan_peer_backend.h"
#include "tyndall/scene/baker.h"
#include "tyndall/suite/case_data.h"
#include "tyndall/suite/runner.h"

using namespace tyndall;

namespace {

struct Fixture {
    vk::headless::Device device;
    peers::PeerRenderer renderer;
    Fixture() {
        std::string error;
        vk::headless::DeviceOptions options;
        options.validation = true;
        REQUIRE(device.create(options, &error));
        REQUIRE(renderer.create(device, &error));
    }
    ~Fixture() {
        renderer.destroy();
        device.destroy();
        CHECK(device.validationMessages == 0);
    }
};

suite::CaseData loadCase(const std::string& name) {
    suite::CaseData c;
    std::string error;
    INFO(error);
    REQUIRE(suite::loadCase(TYNDALL_CASES_DIR, name, &c, &error));
    return c;
}

vk::headless::FrameInputs inputsOf(const suite::CaseData& c) {
    vk::headless::FrameInputs in;
    in.viewer = scene::viewerDesc(c.scene.camera);
    in.medium = c.scene.medium;
    in.depth = &c.depth;
    for (size_t i = 0; i < c.scene.lights.size(); ++i)
        in.lights.push_back({c.scene.lights[i].light,
                             c.shadowDescs[i].elementCount > 0 ? &c.shadowMaps[i] : nullptr,
                             c.shadowDescs[i]});
    return in;
}

// The frame the suite measures (peers::renderMeasured: a temporal setting's last of its frames).
image::Metrics render(Fixture& f, const suite::CaseData& c, const peers::PeerSetting& setting,
                      double* maxRelative = nullptr) {
    std::string error;
    peers::PeerOutputs out;
    INFO(error);
    REQUIRE(f.renderer.setFrame(inputsOf(c), &error));
    REQUIRE(peers::renderMeasured(f.renderer, setting, &out, &error));
    image::Metrics m;
    REQUIRE(image::computeMetrics(out.inScatter, c.inScatter, c.manifest.eps, &m, &error));
    if (maxRelative) {
        *maxRelative = 0.0;
        for (size_t i = 0; i < out.inScatter.data.size(); ++i)
            *maxRelative = std::max(*maxRelative,
                                    std::fabs(double(out.inScatter.data[i]) - c.inScatter.data[i]) /
                                        std::fabs(double(c.inScatter.data[i])));
    }
    // T is the homogeneous medium's e^{-σt d}: no method may lose it.
    double worstT = 0.0;
    for (size_t i = 0; i < out.transmittance.data.size(); ++i)
        worstT = std::max(worstT, std::fabs(double(out.transmittance.data[i]) -
                                            double(c.transmittance.data[i])));
    CHECK(worstT <= 1e-3); // the manifests' transmittance_max_abs
    return m;
}

peers::PeerSetting march(uint32_t steps) {
    return {peers::PeerMethod::RayMarch, steps, 12, 64, 0};
}
peers::PeerSetting froxel(uint32_t tile, uint32_t slices, uint32_t temporalFrames = 0) {
    return {peers::PeerMethod::Froxel, 64, tile, slices, temporalFrames};
}

// One frame of `setting` on the frame last set, as render() gives it.
peers::PeerOutputs frame(Fixture& f, const peers::PeerSetting& setting) {
    std::string error;
    peers::PeerOutputs out;
    INFO(error);
    REQUIRE(f.renderer.render(setting, &out, &error));
    return out;
}

double maxAbsDifference(const image::Image& a, const image::Image& b) {
    REQUIRE(a.data.size() == b.data.size());
    double worst = 0.0;
    for (size_t i = 0; i < a.data.size(); ++i)
        worst = std::max(worst, std::fabs(double(a.data[i]) - double(b.data[i])));
    return worst;
}

} // namespace

TEST_CASE("without shadows the ray march is exact at any step count") {
    // The medium's transmittance is integrated exactly per step, the phase term is constant
    // along a ray: with V = 1 the march's only error is rounding. The reference is stored in
    // half precision (2^-11 relative rounding); the march's fp32 sum of N = 8 steps and the view
    // ray's un-projection add a few 2^-24: 2^-11 + 2^-13 bounds every sample.
    Fixture f;
    const suite::CaseData c = loadCase("unshadowed_sun");
    double worst = 0.0;
    const image::Metrics m = render(f, c, march(8), &worst);
    CHECK(m.nonFiniteCount == 0);
    CHECK(worst <= std::ldexp(1.0, -11) + std::ldexp(1.0, -13));
}

TEST_CASE("the ray march's shadow error falls with the step") {
    // A step of length Δ holding a change of visibility contributes at most σs p E Δ of error;
    // the rest are exact. The bound is first order in Δ: 16 times finer steps bound the error
    // 16 times lower; at least 4 times lower is required (the coarse error may sit below its
    // bound).
    Fixture f;
    const suite::CaseData c = loadCase("sunset_town");
    const image::Metrics coarse = render(f, c, march(16));
    const image::Metrics fine = render(f, c, march(256));
    CHECK(coarse.nonFiniteCount == 0);
    CHECK(fine.nonFiniteCount == 0);
    CHECK(fine.smape * 4.0 <= coarse.smape);
    // Cascades: the same, each step shadowed by the cascade of its view depth.
    const suite::CaseData street = loadCase("cascaded_street");
    const image::Metrics streetCoarse = render(f, street, march(16));
    const image::Metrics streetFine = render(f, street, march(256));
    CHECK(streetFine.smape * 4.0 <= streetCoarse.smape);
}

TEST_CASE("the froxel grid's error shrinks with its cells") {
    // Unshadowed, the grid's error is its discretisation: the in-scatter interpolated linearly
    // between slice boundaries (second order in the slice) and bilinearly between the columns'
    // rays (second order in the cell). Cells 6 times smaller and slices 6 times thinner bound it
    // ~36 times lower; at least 4 times lower is required.
    Fixture f;
    const suite::CaseData c = loadCase("unshadowed_sun");
    const image::Metrics coarse = render(f, c, froxel(24, 32));
    const image::Metrics fine = render(f, c, froxel(4, 192));
    CHECK(coarse.nonFiniteCount == 0);
    CHECK(fine.nonFiniteCount == 0);
    CHECK(fine.smape * 4.0 <= coarse.smape);
    // Reversed infinite depth: sky pixels integrate to zFar, no NaN from w = 0.
    const suite::CaseData infinite = loadCase("reversed_infinite");
    CHECK(render(f, infinite, froxel(12, 64)).nonFiniteCount == 0);
    CHECK(render(f, infinite, march(64)).nonFiniteCount == 0);
}

TEST_CASE("the temporal froxel grid averages its jittered samples: lower error on shafts") {
    // A single-frame cell takes one visibility sample at its centre: a cell a shadow edge
    // crosses is lit or dark as a whole, and the light leaks across the edge by up to a cell.
    // With a static camera the reprojected history is the same cell (its centre maps onto
    // itself), so after K frames the cell holds a weighted average of K samples jittered over
    // the cell (Halton points in x, y and the slice): the fraction of the cell the light
    // reaches instead of all or nothing. Where the grid's error is the shafts' edges, as on
    // these two cases, the average lowers it. (Not everywhere: where the light is smooth, or a
    // dark medium borders a lit one, interpolating cell averages blurs by a cell and can raise
    // the error; docs/benchmark.md measures both.) Required: after kTemporalFrames frames, a
    // lower SMAPE than the single-frame grid at the same cells, on the town's shafts (a single
    // map) and the street's (cascades).
    Fixture f;
    for (const char* name : {"sunset_town", "cascaded_street"}) {
        INFO(name);
        const suite::CaseData c = loadCase(name);
        const image::Metrics single = render(f, c, froxel(12, 64));
        const image::Metrics temporal = render(f, c, froxel(12, 64, peers::kTemporalFrames));
        CHECK(temporal.nonFiniteCount == 0);
        CHECK(temporal.smape < single.smape);
    }
}

TEST_CASE("a temporal froxel's first frame after a reset is the single-frame grid's") {
    // Frame 0 of the jitter is the cell's centre and an empty history weighs 0: the same
    // samples and no blend, so the same result (the same shader code; only rounding could
    // differ, and here nothing is computed differently).
    Fixture f;
    const suite::CaseData c = loadCase("sunset_town");
    std::string error;
    INFO(error);
    REQUIRE(f.renderer.setFrame(inputsOf(c), &error));
    const peers::PeerSetting temporal = froxel(12, 64, 8);
    const peers::PeerOutputs single = frame(f, froxel(12, 64));
    const peers::PeerOutputs first = frame(f, temporal);
    CHECK(first.historyFrames == 0);
    CHECK(maxAbsDifference(first.inScatter, single.inScatter) <= 1e-6 * 50.0);
    // The history carries on: frame 1 blends (and differs), until a reset.
    const peers::PeerOutputs second = frame(f, temporal);
    CHECK(second.historyFrames == 1);
    CHECK(maxAbsDifference(second.inScatter, single.inScatter) > 0.0);
    f.renderer.resetHistory();
    const peers::PeerOutputs reset = frame(f, temporal);
    CHECK(reset.historyFrames == 0);
    CHECK(maxAbsDifference(reset.inScatter, single.inScatter) <= 1e-6 * 50.0);
}

TEST_CASE("temporal histories are kept per setting, so interleaved settings keep theirs") {
    // The benchmark renders its settings in rotation: a single-frame grid and a second temporal
    // grid between two temporal frames must not touch the first one's history.
    Fixture f;
    const suite::CaseData c = loadCase("sunset_town");
    std::string error;
    INFO(error);
    REQUIRE(f.renderer.setFrame(inputsOf(c), &error));
    const peers::PeerSetting a = froxel(12, 64, 16), b = froxel(24, 32, 16);
    std::vector<peers::PeerOutputs> alone;
    for (int i = 0; i < 3; ++i)
        alone.push_back(frame(f, a));
    f.renderer.resetHistory();
    for (int i = 0; i < 3; ++i) {
        const peers::PeerOutputs mixed = frame(f, a);
        CHECK(mixed.historyFrames == uint32_t(i));
        CHECK(maxAbsDifference(mixed.inScatter, alone[size_t(i)].inScatter) == 0.0);
        frame(f, froxel(12, 64));
        frame(f, b);
    }
    // A moved camera is reprojected, not reset: the history stays and the result is finite.
    suite::CaseData moved = loadCase("sunset_town");
    moved.scene.camera.eye.x += 0.25f;
    moved.scene.camera.target.x += 0.25f;
    vk::headless::FrameInputs in = inputsOf(moved);
    REQUIRE(f.renderer.setFrame(in, &error));
    const peers::PeerOutputs next = frame(f, a);
    CHECK(next.historyFrames == 3);
    size_t nonFinite = 0;
    for (float v : next.inScatter.data)
        nonFinite += std::isfinite(v) ? 0 : 1;
    CHECK(nonFinite == 0);
}

TEST_CASE("local lights: the march's error falls with the step for every local layout") {
    // Spot (perspective map, variable falloff), omni with a cube map, omni with a dual
    // paraboloid: the emission, phase and light-to-sample transmittance are smooth along a ray
    // (the lamps lie off the view rays), so the error is again the visibility's, first order in
    // Δ: 16 times finer steps, at least 4 times lower error.
    Fixture f;
    for (const char* name : {"spot_variable_inside", "lamp_fence_cube", "lamp_fence_paraboloid"}) {
        INFO(name);
        const suite::CaseData c = loadCase(name);
        const image::Metrics coarse = render(f, c, march(8));
        const image::Metrics fine = render(f, c, march(128));
        CHECK(coarse.nonFiniteCount == 0);
        CHECK(fine.nonFiniteCount == 0);
        CHECK(fine.smape * 4.0 <= coarse.smape);
    }
}

TEST_CASE("frames the peers cannot take are refused with the reason") {
    Fixture f;
    const suite::CaseData c = loadCase("spot_window");
    vk::headless::FrameInputs in = inputsOf(c);
    CHECK(peers::unsupportedReason(in.lights).empty());
    while (in.lights.size() < 33)
        in.lights.push_back(in.lights[0]);
    std::string error;
    CHECK_FALSE(f.renderer.setFrame(in, &error));
    CHECK(error == "33 lights (the peer methods take up to 32)");
    peers::PeerOutputs out;
    CHECK_FALSE(f.renderer.render(march(64), &out, &error));
    CHECK(error.find("without a frame") != std::string::npos);
}

TEST_CASE("settings are validated naming the field, and the ladders") {
    CHECK(peers::settingError(march(0)).find("PeerSetting::steps") != std::string::npos);
    CHECK(peers::settingError(march(4097)).find("PeerSetting::steps") != std::string::npos);
    CHECK(peers::settingError(froxel(0, 64)).find("PeerSetting::tilePixels") != std::string::npos);
    CHECK(peers::settingError(froxel(12, 1)).find("PeerSetting::slices") != std::string::npos);
    CHECK(peers::settingError(froxel(12, 64)).empty());
    CHECK(peers::settingError(froxel(12, 64, 1)).find("PeerSetting::temporalFrames") !=
          std::string::npos);
    CHECK(peers::settingError(froxel(12, 64, 257)).find("PeerSetting::temporalFrames") !=
          std::string::npos);
    CHECK(peers::settingError(froxel(12, 64, 16)).empty());
    CHECK(peers::settingLabel(froxel(12, 64, 16)) == "froxel 12px x64 t16");
    const auto froxels = peers::settingLadder(peers::PeerMethod::Froxel, true);
    CHECK(std::count_if(froxels.begin(), froxels.end(), [](const peers::PeerSetting& s) {
              return s.temporalFrames == peers::kTemporalFrames && s.tilePixels == 12;
          }) == 1);
    uint32_t grid[3];
    peers::froxelGrid(froxel(12, 64), 1920, 1080, grid);
    CHECK((grid[0] == 160 && grid[1] == 90 && grid[2] == 64));
    peers::froxelGrid(froxel(12, 64), 320, 180, grid);
    CHECK((grid[0] == 27 && grid[1] == 15));
    const auto marches = peers::settingLadder(peers::PeerMethod::RayMarch, true);
    REQUIRE(marches.size() == 8);
    CHECK((marches.front().steps == 8 && marches.back().steps == 1024));
    const auto defaults = peers::settingLadder(peers::PeerMethod::RayMarch, false);
    REQUIRE(defaults.size() == 1);
    CHECK(peers::settingLabel(defaults[0]) == "march 64");
    CHECK(peers::settingLabel(peers::settingLadder(peers::PeerMethod::Froxel, false)[0]) ==
          "froxel 12px x64");
    peers::PeerMethod m;
    CHECK(peers::parseMethodName("froxel", &m));
    CHECK(m == peers::PeerMethod::Froxel);
    CHECK_FALSE(peers::parseMethodName("tyndall", &m));
}
