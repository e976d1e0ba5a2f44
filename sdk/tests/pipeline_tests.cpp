// The low-resolution pipeline's planning: accumulation size, jitter, the temporal filter's pass
// and history state, the reprojection and upsampling constants.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <utility>

#include "pipeline/low_resolution.h"
#include "recording_backend.h"
#include "test_viewer.h"
#include "tyndall/presets.h"

using namespace tyndall;
using tyndall::testing::RecordingBackend;

namespace {

struct Recorded {
    RecordingBackend backend;
    Context* context = nullptr;
    explicit Recorded(ContextDesc desc) {
        desc.backend = backend.table();
        REQUIRE(createContext(desc, &context) == Status::Ok);
    }
    ~Recorded() { destroyContext(context); }
    // One frame; returns the composite constants of its last pass.
    void frame(const ViewerDesc& viewer, const PostprocessDesc& post) {
        int depth = 0, target = 0, cmd = 0;
        MediumDesc medium;
        medium.phaseTermCount = 1;
        medium.phaseTerms[0].density = {0.01f, 0.01f, 0.01f};
        REQUIRE(beginAccumulation(context, &cmd, &depth, viewer, medium) == Status::Ok);
        REQUIRE(endAccumulation(context, &cmd) == Status::Ok);
        REQUIRE(applyLighting(context, &cmd, &target, &depth, post) == Status::Ok);
    }
};

// A camera at x, matrices a plain translation: for the planning functions, which take any matrix.
ViewerDesc viewer(float x) {
    ViewerDesc v;
    v.viewport = {0, 0, 64, 32};
    v.eyePosition = {x, 0, 0};
    v.viewProjection.m[12] = -x; // translate(-eye): a camera at x
    v.previousViewProjection = v.viewProjection;
    return v;
}

} // namespace

TEST_CASE("accumulation sizes round up so every pixel lies in a block") {
    using detail::accumulationSize;
    CHECK(accumulationSize(1920, DownsampleMode::Full) == 1920);
    CHECK(accumulationSize(1920, DownsampleMode::Half) == 960);
    CHECK(accumulationSize(1081, DownsampleMode::Half) == 541);
    CHECK(accumulationSize(1081, DownsampleMode::Quarter) == 271);
    RecordingBackend backend;
    ContextDesc desc = presetContext(Quality::High, 65, 33);
    desc.downsample = DownsampleMode::Quarter;
    desc.backend = backend.table();
    Context* ctx = nullptr;
    REQUIRE(createContext(desc, &ctx) == Status::Ok);
    CHECK(backend.resources.accumulationWidth == 17);
    CHECK(backend.resources.accumulationHeight == 9);
    destroyContext(ctx);
}

TEST_CASE("the jitter sequence covers the pixel without repeating within its period") {
    std::set<std::pair<float, float>> seen;
    double meanX = 0.0, meanY = 0.0;
    for (uint32_t i = 0; i < detail::kJitterPeriod; ++i) {
        float x = 0, y = 0;
        detail::accumulationJitter(i, &x, &y);
        CHECK(x >= -0.5f);
        CHECK(x < 0.5f);
        CHECK(y >= -0.5f);
        CHECK(y < 0.5f);
        seen.insert({x, y});
        meanX += x / detail::kJitterPeriod, meanY += y / detail::kJitterPeriod;
    }
    CHECK(seen.size() == detail::kJitterPeriod);
    // Halton points 1..16: base 2 averages to 1/2 - 1/32 exactly; base 3 stays within 1/16 of it.
    CHECK(std::abs(meanX) <= 1.0 / 32 + 1e-6);
    CHECK(std::abs(meanY) <= 1.0 / 16);
}

TEST_CASE("the temporal filter is planned between the accumulation and the composite, with its "
          "history valid from the second frame until a reset") {
    ContextDesc desc = presetContext(Quality::High, 64, 32);
    desc.downsample = DownsampleMode::Quarter;
    desc.temporalFilter = true;
    Recorded r(desc);
    PostprocessDesc post;
    post.temporalFactor = 0.9f;
    auto historyFlags = [&]() {
        // the TemporalFilter pass's view constants carry this frame's jitter
        const auto& passes = r.backend.passes;
        REQUIRE(passes.size() >= 4);
        CHECK(passes[passes.size() - 2].pass.kind == PassKind::TemporalFilter);
        CHECK(passes[passes.size() - 2].pass.stage == TimingStage::FilterComposite);
        CHECK(passes.back().pass.kind == PassKind::Composite);
        return passes.back().view.accumulation;
    };
    // Through the API: perspective cameras (validation takes no other).
    const auto camera = [](double x) {
        return tyndall::testing::perspectiveViewer({x, 0, 0}, 64, 32);
    };
    r.frame(camera(0), post);
    const float* first = historyFlags();
    CHECK(first[0] == 4.0f);
    CHECK(first[1] == 0.25f);
    float x0 = first[2], y0 = first[3];
    r.frame(camera(1), post);
    const float* second = historyFlags();
    CHECK((second[2] != x0 || second[3] != y0)); // the jitter moves on
    ViewerDesc cut = camera(2);
    cut.resetHistory = true;
    r.frame(cut, post);
    const float* third = historyFlags();
    CHECK(third[2] == x0); // restarted
    CHECK(third[3] == y0);
}

TEST_CASE("reprojection constants are rebased to this frame's eye and flag the history") {
    detail::TemporalState state;
    float jx = 0, jy = 0;
    ViewerDesc v = viewer(1000.0f);
    detail::beginTemporalFrame(&state, true, v, &jx, &jy);
    GpuCompositeConstants c{};
    detail::setPipelineComposite(&c, PostprocessDesc{}, DownsampleMode::Half, state);
    CHECK(c.history[3] == 0.0f); // the first frame has no history
    CHECK(c.upsample[1] == 2.0f);
    CHECK(c.upsample[0] == float(UpsampleQuality::Bilateral));
    detail::endTemporalFrame(&state);
    ViewerDesc next = viewer(1000.5f);
    next.previousViewProjection = v.viewProjection;
    detail::beginTemporalFrame(&state, true, next, &jx, &jy);
    detail::setPipelineComposite(&c, PostprocessDesc{}, DownsampleMode::Half, state);
    CHECK(c.history[3] == 1.0f);
    CHECK(c.history[0] == Approx(-0.5f)); // the previous eye, relative to this one
    // previous clip of a camera-relative position p: p + eye - previousEye = p + 0.5 (x)
    CHECK(c.previousViewProjection[12] == Approx(0.5f)); // the large translations cancelled
}

TEST_CASE("the engine's jitter is taken out of the view-projection") {
    ViewerDesc v = viewer(0);
    v.jitterX = 0.5f;
    v.jitterY = -0.25f;
    const Float4x4 m = detail::removeEngineJitter(v.viewProjection, v);
    // An NDC shift of -2 jitter / size: x by -1/64, y by +1/64 (viewport 64 x 32).
    CHECK(m.m[12] == Approx(-2.0 * 0.5 / 64));
    CHECK(m.m[13] == Approx(2.0 * 0.25 / 32));
}
