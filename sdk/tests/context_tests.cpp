#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "frame_plan.h"
#include "volume/light_volume_plan.h"
#include "recording_backend.h"
#include "test_viewer.h"
#include "tyndall/presets.h"

using namespace tyndall;
using tyndall::testing::MessageLog;
using tyndall::testing::RecordedContext;
using tyndall::testing::RecordedPass;
using tyndall::testing::RecordingBackend;

namespace {

struct CountingAllocator {
    int allocations = 0, frees = 0;
    AllocationCallbacks callbacks() {
        AllocationCallbacks a;
        a.userData = this;
        a.allocate = [](size_t size, size_t, void* user) {
            ++static_cast<CountingAllocator*>(user)->allocations;
            return std::malloc(size);
        };
        a.free = [](void* memory, void* user) {
            ++static_cast<CountingAllocator*>(user)->frees;
            std::free(memory);
        };
        return a;
    }
};

ViewerDesc viewer() { return tyndall::testing::perspectiveViewer({0, 2, 0}, 64, 32); }

ShadowMapDesc shadow(uint32_t texels) {
    ShadowMapDesc s;
    s.width = s.height = texels;
    s.elements[0].width = s.elements[0].height = texels;
    return s;
}

} // namespace

TEST_CASE("a frame records the talk's workflow as passes with the timestamp slots") {
    RecordingBackend backend;
    CountingAllocator allocator;
    ContextDesc desc = presetContext(Quality::Ultra, 64, 32);
    desc.backend = backend.table();
    desc.allocator = allocator.callbacks();
    Context* ctx = nullptr;
    REQUIRE(createContext(desc, &ctx) == Status::Ok);
    REQUIRE(backend.created);
    CHECK(allocator.allocations == 1);
    CHECK(backend.resources.accumulationWidth == 64);
    CHECK(backend.resources.accumulationHeight == 32);

    int depth = 0, shadowTexture = 0, target = 0, cmdStorage = 0;
    MediumDesc medium;
    medium.phaseTermCount = 1;
    medium.phaseTerms[0].density = {0.01f, 0.01f, 0.01f};
    LightDesc light;
    const ShadowMapDesc shadowDesc = shadow(16);
    REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), medium) == Status::Ok);
    REQUIRE(renderVolume(ctx, &cmdStorage, &shadowTexture, shadowDesc, light, presetVolume(Quality::Ultra)) ==
            Status::Ok);
    REQUIRE(renderVolume(ctx, &cmdStorage, nullptr, shadowDesc, light, presetVolume(Quality::Ultra)) ==
            Status::Ok); // an unshadowed second light
    REQUIRE(endAccumulation(ctx, &cmdStorage) == Status::Ok);
    REQUIRE(applyLighting(ctx, &cmdStorage, &target, &depth, presetPostprocess(Quality::Ultra)) ==
            Status::Ok);

    const PassKind expected[] = {PassKind::BeginAccumulation, PassKind::ScatteringToSceneDepth,
                                 PassKind::ShadowVolumeMesh,  PassKind::ScatteringToSceneDepth,
                                 PassKind::EndAccumulation,   PassKind::Composite};
    REQUIRE(backend.passes.size() == std::size(expected));
    for (size_t i = 0; i < std::size(expected); ++i) CHECK(backend.passes[i].pass.kind == expected[i]);
    CHECK(backend.passes[0].pass.timestampBefore == 0);
    CHECK(backend.passes[0].pass.timestampAfter == 1);
    CHECK(backend.passes[4].pass.timestampBefore == 2); // the MSAA resolve counts as filter
    CHECK(backend.passes[4].pass.stage == TimingStage::FilterComposite);
    CHECK(backend.passes[5].pass.timestampAfter == 3);
    CHECK(backend.passes[5].pass.stage == TimingStage::FilterComposite);
    CHECK(backend.passes[2].pass.shadowMap == &shadowTexture);
    // Ultra: 2 cells per texel, the border bands and the doubled border line (backend.h).
    CHECK(backend.passes[2].pass.mesh.cellsU == 2 * 15 + 3);
    CHECK(backend.passes[5].pass.sceneTarget == &target);

    destroyContext(ctx);
    CHECK(backend.destroyed);
    CHECK(allocator.frees == 1);
}

TEST_CASE("separate outputs record WriteOutputs after the filter and before the composite") {
    for (bool temporal : {false, true}) {
        INFO("temporal filter " << temporal);
        RecordingBackend backend;
        ContextDesc desc = presetContext(Quality::High, 64, 32);
        desc.temporalFilter = temporal;
        desc.separateOutputs = true;
        desc.backend = backend.table();
        Context* ctx = nullptr;
        REQUIRE(createContext(desc, &ctx) == Status::Ok);
        CHECK(backend.resources.separateOutputs);
        OutputTextures outputs;
        REQUIRE(getOutputTextures(ctx, &outputs) == Status::Ok);
        CHECK(outputs.inScatter == &backend.inScatter);
        CHECK(outputs.transmittance == &backend.transmittance);

        int depth = 0, target = 0, cmdStorage = 0;
        const auto frame = [&](TextureHandle sceneTarget) {
            backend.passes.clear();
            REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), MediumDesc{}) ==
                    Status::Ok);
            REQUIRE(endAccumulation(ctx, &cmdStorage) == Status::Ok);
            REQUIRE(applyLighting(ctx, &cmdStorage, sceneTarget, &depth, PostprocessDesc{}) ==
                    Status::Ok);
            std::vector<PassKind> kinds;
            for (const auto& r : backend.passes) kinds.push_back(r.pass.kind);
            return kinds;
        };
        const auto tail = [&](std::vector<PassKind> rest) {
            std::vector<PassKind> kinds = {PassKind::BeginAccumulation, PassKind::EndAccumulation};
            if (temporal) kinds.push_back(PassKind::TemporalFilter);
            kinds.insert(kinds.end(), rest.begin(), rest.end());
            return kinds;
        };

        // With a scene target: the outputs, then the composite, which closes the stage.
        CHECK(frame(&target) == tail({PassKind::WriteOutputs, PassKind::Composite}));
        const PassDesc& write = backend.passes[backend.passes.size() - 2].pass;
        CHECK(write.stage == TimingStage::FilterComposite);
        CHECK(write.timestampAfter == kNoTimestamp);
        CHECK(write.sceneDepth == &depth);
        CHECK(write.sceneTarget == nullptr);
        CHECK(backend.passes.back().pass.timestampAfter == 3);
        CHECK(backend.passes.back().pass.sceneTarget == &target);

        // Without one (an engine that composites itself): the outputs alone close the stage.
        CHECK(frame(nullptr) == tail({PassKind::WriteOutputs}));
        CHECK(backend.passes.back().pass.timestampAfter == 3);
        destroyContext(ctx);
    }
}

TEST_CASE("without separate outputs a frame has no WriteOutputs and needs a scene target") {
    RecordedContext recorded;
    REQUIRE(recorded.status == Status::Ok);
    Context* ctx = recorded.context;
    CHECK_FALSE(recorded.backend.resources.separateOutputs);
    OutputTextures outputs;
    CHECK(getOutputTextures(ctx, &outputs) == Status::InvalidState);
    CHECK(recorded.log.mentions("ContextDesc.separateOutputs"));
    CHECK(outputs.inScatter == nullptr);
    CHECK(outputs.transmittance == nullptr);

    int depth = 0, target = 0, cmdStorage = 0;
    REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), MediumDesc{}) == Status::Ok);
    REQUIRE(endAccumulation(ctx, &cmdStorage) == Status::Ok);
    CHECK(applyLighting(ctx, &cmdStorage, nullptr, &depth, PostprocessDesc{}) ==
          Status::InvalidArgument);
    CHECK(recorded.log.mentions("applyLighting.sceneTarget"));
    // Refused before anything was recorded: the frame can still be composited.
    REQUIRE(recorded.backend.passes.size() == 2);
    REQUIRE(applyLighting(ctx, &cmdStorage, &target, &depth, PostprocessDesc{}) == Status::Ok);
    REQUIRE(recorded.backend.passes.size() == 3);
    CHECK(recorded.backend.passes[2].pass.kind == PassKind::Composite);
}

TEST_CASE("separate outputs need a backend that hands out output textures") {
    RecordingBackend backend;
    CountingAllocator allocator;
    MessageLog log;
    ContextDesc desc = presetContext(Quality::High, 64, 32);
    desc.separateOutputs = true;
    desc.backend = backend.table();
    desc.backend.getOutputs = nullptr;
    desc.allocator = allocator.callbacks();
    desc.messageCallback = &MessageLog::callback;
    desc.messageUserData = &log;
    Context* ctx = nullptr;
    CHECK(createContext(desc, &ctx) == Status::Unsupported);
    CHECK(ctx == nullptr);
    CHECK(log.mentions("ContextDesc.separateOutputs"));
    CHECK(log.mentions("getOutputs"));
    CHECK_FALSE(backend.created);
    CHECK(allocator.allocations == allocator.frees);
}

TEST_CASE("lights record nothing when there is nothing to scatter") {
    RecordedContext recorded;
    REQUIRE(recorded.status == Status::Ok);
    int depth = 0, shadowTexture = 0, target = 0, cmdStorage = 0;
    MediumDesc absorbing; // absorption only: T < 1, but L = 0 exactly
    absorbing.absorption = {0.1f, 0.1f, 0.1f};
    absorbing.phaseTermCount = 1; // a term of zero density scatters nothing either
    MediumDesc scattering = absorbing;
    scattering.phaseTerms[0].density = {0.0f, 0.0f, 0.02f};
    LightDesc dark;
    dark.intensity = {0.0f, 0.0f, 0.0f};
    struct Case {
        const MediumDesc& medium;
        LightDesc light;
        size_t passes; // begin, [scene depth + mesh,] end, composite
    } cases[] = {{absorbing, LightDesc{}, 3}, {scattering, dark, 3}, {scattering, LightDesc{}, 5}};
    for (const Case& c : cases) {
        recorded.backend.passes.clear();
        REQUIRE(beginAccumulation(recorded.context, &cmdStorage, &depth, viewer(), c.medium) == Status::Ok);
        REQUIRE(renderVolume(recorded.context, &cmdStorage, &shadowTexture, shadow(8), c.light,
                             VolumeDesc{}) == Status::Ok);
        REQUIRE(endAccumulation(recorded.context, &cmdStorage) == Status::Ok);
        REQUIRE(applyLighting(recorded.context, &cmdStorage, &target, &depth, PostprocessDesc{}) ==
                Status::Ok);
        CHECK(recorded.backend.passes.size() == c.passes);
    }
}

TEST_CASE("calls out of order are rejected and leave the frame usable") {
    RecordedContext recorded;
    REQUIRE(recorded.status == Status::Ok);
    Context* ctx = recorded.context;
    RecordingBackend& backend = recorded.backend;
    MessageLog& log = recorded.log;
    int depth = 0, target = 0, cmdStorage = 0;
    MediumDesc medium;
    LightDesc light;
    CHECK(renderVolume(ctx, &cmdStorage, nullptr, shadow(8), light, VolumeDesc{}) == Status::InvalidState);
    CHECK(log.mentions("renderVolume"));
    CHECK(endAccumulation(ctx, &cmdStorage) == Status::InvalidState);
    CHECK(applyLighting(ctx, &cmdStorage, &target, &depth, PostprocessDesc{}) == Status::InvalidState);
    CHECK(backend.passes.empty());
    REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), medium) == Status::Ok);
    CHECK(applyLighting(ctx, &cmdStorage, &target, &depth, PostprocessDesc{}) == Status::InvalidState);
    REQUIRE(endAccumulation(ctx, &cmdStorage) == Status::Ok);
    REQUIRE(applyLighting(ctx, &cmdStorage, &target, &depth, PostprocessDesc{}) == Status::Ok);
}

TEST_CASE("beginAccumulation always starts a clean frame, abandoning one left open") {
    RecordedContext recorded;
    REQUIRE(recorded.status == Status::Ok);
    Context* ctx = recorded.context;
    RecordingBackend& backend = recorded.backend;
    int depth = 0, target = 0, cmdStorage = 0;
    REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), MediumDesc{}) == Status::Ok);
    CHECK(backend.abandonedFrames == 0);
    REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), MediumDesc{}) == Status::Ok);
    CHECK(backend.abandonedFrames == 1);
    REQUIRE(endAccumulation(ctx, &cmdStorage) == Status::Ok);
    // Left accumulated (say applyLighting failed validation): the next frame still begins.
    CHECK(applyLighting(ctx, &cmdStorage, nullptr, &depth, PostprocessDesc{}) ==
          Status::InvalidArgument);
    REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), MediumDesc{}) == Status::Ok);
    CHECK(backend.abandonedFrames == 2);
    REQUIRE(endAccumulation(ctx, &cmdStorage) == Status::Ok);
    REQUIRE(applyLighting(ctx, &cmdStorage, &target, &depth, PostprocessDesc{}) == Status::Ok);
}

TEST_CASE("a pass that fails to record abandons the frame; the next frame is clean") {
    RecordedContext recorded;
    REQUIRE(recorded.status == Status::Ok);
    Context* ctx = recorded.context;
    RecordingBackend& backend = recorded.backend;
    MessageLog& log = recorded.log;
    int depth = 0, shadowTexture = 0, target = 0, cmdStorage = 0;
    MediumDesc medium;
    medium.phaseTermCount = 1;
    medium.phaseTerms[0].density = {0.01f, 0.01f, 0.01f};
    const VolumeDesc volume = presetVolume(Quality::High);
    // Mid-light: the light's ScatteringToSceneDepth is recorded, its mesh pass fails.
    backend.failNext = true;
    REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), medium) == Status::Ok);
    CHECK(renderVolume(ctx, &cmdStorage, &shadowTexture, shadow(16), LightDesc{}, volume) ==
          Status::BackendError);
    CHECK(log.mentions("the frame is abandoned"));
    CHECK(backend.abandonedFrames == 1);
    // The rest of the abandoned frame is refused, by state.
    CHECK(renderVolume(ctx, &cmdStorage, &shadowTexture, shadow(16), LightDesc{}, volume) ==
          Status::InvalidState);
    CHECK(endAccumulation(ctx, &cmdStorage) == Status::InvalidState);
    CHECK(log.mentions("abandoned frame"));

    backend.passes.clear();
    REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), medium) == Status::Ok);
    REQUIRE(renderVolume(ctx, &cmdStorage, &shadowTexture, shadow(16), LightDesc{}, volume) ==
            Status::Ok);
    REQUIRE(endAccumulation(ctx, &cmdStorage) == Status::Ok);
    REQUIRE(applyLighting(ctx, &cmdStorage, &target, &depth, PostprocessDesc{}) == Status::Ok);
    // The clean frame: begin, both passes of light 0, end, composite.
    REQUIRE(backend.passes.size() == 5);
    CHECK(backend.passes[1].pass.kind == PassKind::ScatteringToSceneDepth);
    CHECK(backend.passes[1].pass.lightIndex == 0);
    CHECK(backend.passes[2].pass.kind == PassKind::ShadowVolumeMesh);
    CHECK(backend.passes[2].pass.lightIndex == 0);
    CHECK(backend.abandonedFrames == 1);
}

TEST_CASE("lights are numbered per frame and limited by maxLightsPerFrame") {
    RecordingBackend backend;
    ContextDesc desc = presetContext(Quality::High, 64, 32);
    desc.maxLightsPerFrame = 3;
    desc.backend = backend.table();
    MessageLog log;
    desc.messageCallback = &MessageLog::callback;
    desc.messageUserData = &log;
    Context* ctx = nullptr;
    REQUIRE(createContext(desc, &ctx) == Status::Ok);
    CHECK(backend.resources.maxLightsPerFrame == 3);
    int depth = 0, target = 0, cmdStorage = 0;
    MediumDesc medium;
    medium.phaseTermCount = 1;
    medium.phaseTerms[0].density = {0.01f, 0.01f, 0.01f};
    LightDesc dark;
    dark.intensity = {0, 0, 0};
    for (int frame = 0; frame < 2; ++frame) {
        backend.passes.clear();
        REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), medium) == Status::Ok);
        // A dark light scatters nothing: no passes, no slot.
        REQUIRE(renderVolume(ctx, &cmdStorage, nullptr, shadow(8), dark, VolumeDesc{}) ==
                Status::Ok);
        for (int i = 0; i < 3; ++i)
            REQUIRE(renderVolume(ctx, &cmdStorage, nullptr, shadow(8), LightDesc{}, VolumeDesc{}) ==
                    Status::Ok);
        CHECK(renderVolume(ctx, &cmdStorage, nullptr, shadow(8), LightDesc{}, VolumeDesc{}) ==
              Status::InvalidState);
        CHECK(log.mentions("ContextDesc.maxLightsPerFrame"));
        // The refused light recorded nothing and the frame goes on.
        REQUIRE(endAccumulation(ctx, &cmdStorage) == Status::Ok);
        REQUIRE(applyLighting(ctx, &cmdStorage, &target, &depth, PostprocessDesc{}) == Status::Ok);
        REQUIRE(backend.passes.size() == 6);
        for (uint32_t i = 0; i < 3; ++i)
            CHECK(backend.passes[1 + i].pass.lightIndex == i);
    }
    destroyContext(ctx);
}

TEST_CASE("null handles are rejected by name") {
    RecordedContext recorded;
    REQUIRE(recorded.status == Status::Ok);
    Context* ctx = recorded.context;
    MessageLog& log = recorded.log;
    int cmdStorage = 0;
    CHECK(beginAccumulation(ctx, &cmdStorage, nullptr, viewer(), MediumDesc{}) == Status::InvalidArgument);
    CHECK(log.mentions("beginAccumulation.sceneDepth"));
    CHECK(beginAccumulation(ctx, nullptr, &cmdStorage, viewer(), MediumDesc{}) == Status::InvalidArgument);
    CHECK(log.mentions("beginAccumulation.cmd"));
    destroyContext(nullptr); // ignored
}

TEST_CASE("a backend failing to create its resources fails context creation cleanly") {
    RecordingBackend backend;
    backend.createStatus = Status::OutOfMemory;
    CountingAllocator allocator;
    ContextDesc desc = presetContext(Quality::High, 64, 32);
    desc.backend = backend.table();
    desc.allocator = allocator.callbacks();
    Context* ctx = nullptr;
    CHECK(createContext(desc, &ctx) == Status::OutOfMemory);
    CHECK(ctx == nullptr);
    CHECK(allocator.allocations == allocator.frees);
}

TEST_CASE("each light type takes only its shadow layouts, by name") {
    RecordedContext recorded;
    REQUIRE(recorded.status == Status::Ok);
    Context* ctx = recorded.context;
    MessageLog& log = recorded.log;
    int depth = 0, shadowTexture = 0, cmdStorage = 0;
    REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), MediumDesc{}) == Status::Ok);
    LightDesc omni;
    omni.type = LightType::Omni;
    CHECK(renderVolume(ctx, &cmdStorage, &shadowTexture, shadow(8), omni, VolumeDesc{}) ==
          Status::InvalidArgument);
    CHECK(log.mentions("ShadowMapDesc.layout: an omni light takes Cube or DualParaboloid"));
    REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), MediumDesc{}) == Status::Ok);
    ShadowMapDesc paraboloid = shadow(8);
    paraboloid.layout = ShadowMapLayout::DualParaboloid;
    paraboloid.elementCount = 2;
    paraboloid.elements[1] = paraboloid.elements[0];
    CHECK(renderVolume(ctx, &cmdStorage, &shadowTexture, paraboloid, LightDesc{}, VolumeDesc{}) ==
          Status::InvalidArgument);
    CHECK(log.mentions("ShadowMapDesc.layout: a directional light takes Single, CascadedAtlas"));
    REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), MediumDesc{}) == Status::Ok);
    LightDesc spot;
    spot.type = LightType::Spot;
    CHECK(renderVolume(ctx, &cmdStorage, &shadowTexture, paraboloid, spot, VolumeDesc{}) ==
          Status::InvalidArgument);
    CHECK(log.mentions("ShadowMapDesc.layout: a spot light takes a Single (perspective)"));
}

namespace {

// A medium that scatters (isotropic), and the six faces of a cube map around `position`.
MediumDesc foggy() {
    MediumDesc m;
    m.phaseTermCount = 1;
    m.phaseTerms[0].function = PhaseFunction::Isotropic;
    m.phaseTerms[0].density = {0.05f, 0.05f, 0.05f};
    return m;
}

ShadowMapDesc cube(const glm::dvec3& position, uint32_t texels, double zNear, double zFar) {
    ShadowMapDesc s;
    s.layout = ShadowMapLayout::Cube;
    s.width = s.height = texels;
    s.elementCount = 6;
    const glm::dvec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const glm::dvec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    for (uint32_t i = 0; i < 6; ++i) {
        glm::dmat4 p = glm::perspectiveRH_ZO(glm::radians(90.0), 1.0, zNear, zFar);
        p[1][1] = -p[1][1];
        s.elements[i].viewProjection =
            tyndall::testing::toFloat4x4(p * glm::lookAtRH(position, position + axes[i], ups[i]));
        s.elements[i].width = s.elements[i].height = texels;
        s.elements[i].arrayLayer = i;
    }
    return s;
}

struct DebugLog {
    std::vector<std::string> lines;
    static void callback(Severity, const char* text, void* user) {
        static_cast<DebugLog*>(user)->lines.emplace_back(text);
    }
    bool mentions(const std::string& s) const {
        for (const std::string& l : lines)
            if (l.find(s) != std::string::npos) return true;
        return false;
    }
};

} // namespace

TEST_CASE("local lights: the table once per frame, the cheaper solver by the budget, out of view "
          "costs nothing, each light's passes keep to its screen rectangle") {
    RecordingBackend backend;
    DebugLog log;
    ContextDesc desc = presetContext(Quality::High, 64, 32);
    desc.backend = backend.table();
    desc.messageCallback = &DebugLog::callback;
    desc.messageUserData = &log;
    Context* ctx = nullptr;
    REQUIRE(createContext(desc, &ctx) == Status::Ok);
    int depth = 0, shadowTexture = 0, cmdStorage = 0;
    REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), foggy()) == Status::Ok);
    // The viewer is at (0, 2, 0) looking along -z.
    LightDesc lamp;
    lamp.type = LightType::Omni;
    // Beside the view (its right edge is 11.5 m out at 10 m), its range reaching into it.
    lamp.local.position = {14.0f, 2.0f, -10.0f};
    lamp.local.zFar = 3.0f;
    const ShadowMapDesc lampShadow = cube({14.0, 2.0, -10.0}, 16, 0.05, 3.0);
    VolumeDesc volume = presetVolume(Quality::High);
    REQUIRE(renderVolume(ctx, &cmdStorage, &shadowTexture, lampShadow, lamp, volume) == Status::Ok);
    LightDesc second = lamp;
    second.local.position = {-1.0f, 2.0f, -10.0f}; // unshadowed, in view
    REQUIRE(renderVolume(ctx, &cmdStorage, nullptr, lampShadow, second, volume) == Status::Ok);
    LightDesc behind = lamp;
    behind.local.position = {0.0f, 2.0f, 10.0f};
    REQUIRE(renderVolume(ctx, &cmdStorage, nullptr, lampShadow, behind, volume) == Status::Ok);
    LightDesc spot;
    spot.type = LightType::Spot;
    spot.local.position = {0.0f, 4.0f, -8.0f};
    spot.local.zFar = 6.0f;
    spot.spot.direction = {0.0f, -1.0f, 0.0f};
    spot.spot.falloff = SpotFalloffMode::Variable;
    spot.spot.falloffPower = 3.0f;
    REQUIRE(renderVolume(ctx, &cmdStorage, nullptr, lampShadow, spot, volume) == Status::Ok);

    // Passes after BeginAccumulation: the table once, before the first light that needs it; the
    // lamp's scattering and its faces (those whose volume the view may see); the second lamp's
    // scattering; nothing for the lamp behind; the spot's scattering, numerical.
    std::vector<PassKind> kinds;
    for (const RecordedPass& r : backend.passes) kinds.push_back(r.pass.kind);
    REQUIRE(kinds.size() >= 4);
    CHECK(kinds[0] == PassKind::BeginAccumulation);
    CHECK(kinds[1] == PassKind::PointLightTable);
    CHECK(std::count(kinds.begin(), kinds.end(), PassKind::PointLightTable) == 1);
    CHECK(std::count(kinds.begin(), kinds.end(), PassKind::ScatteringToSceneDepth) == 3);
    // The lamp's faces: the -x face looks into the view, the +x face (away from it, its volume
    // out to 2 zFar) cannot show and is skipped.
    std::vector<uint32_t> faces;
    for (const RecordedPass& r : backend.passes)
        if (r.pass.kind == PassKind::ShadowVolumeMesh) faces.push_back(r.pass.shadowElement);
    CHECK(std::count(faces.begin(), faces.end(), 1u) == 1);
    CHECK(std::count(faces.begin(), faces.end(), 0u) == 0);
    for (const RecordedPass& r : backend.passes) {
        if (r.pass.kind != PassKind::ScatteringToSceneDepth &&
            r.pass.kind != PassKind::ShadowVolumeMesh)
            continue;
        INFO("light " << r.pass.lightIndex);
        // Each light's passes keep to a rectangle inside the 64 x 32 viewport.
        CHECK(r.pass.bounds.width > 0);
        CHECK(r.pass.bounds.x + r.pass.bounds.width <= 64);
        CHECK(r.pass.bounds.y + r.pass.bounds.height <= 32);
        const float solver = r.light.localParams[3];
        CHECK(solver == float(r.pass.lightIndex == 2 ? LightSolver::Numerical
                                                      : LightSolver::PointTable));
    }
    const LightReport* reports = nullptr;
    uint32_t count = 0;
    REQUIRE(getLightReports(ctx, &reports, &count) == Status::Ok);
    REQUIRE(count == 4);
    CHECK(reports[0].solver == LightSolver::PointTable);
    CHECK(reports[0].relativeBound > 0.0f);
    CHECK(reports[0].relativeBound <= volume.solverErrorBudget);
    CHECK_FALSE(reports[0].culled);
    CHECK(reports[2].culled);
    CHECK(reports[3].solver == LightSolver::Numerical);
    CHECK(log.mentions("light 0 (omni): point table solver"));
    CHECK(log.mentions("light 2 (omni): its range misses the view"));
    CHECK(log.mentions("light 3 (spot): numerical solver: a Variable falloff"));

    // A budget below the table's bound takes the numerical rule instead.
    backend.passes.clear();
    REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), foggy()) == Status::Ok);
    volume.solverErrorBudget = 1e-3f;
    REQUIRE(renderVolume(ctx, &cmdStorage, nullptr, lampShadow, lamp, volume) == Status::Ok);
    REQUIRE(getLightReports(ctx, &reports, &count) == Status::Ok);
    REQUIRE(count == 1);
    CHECK(reports[0].solver == LightSolver::Numerical);
    for (const RecordedPass& r : backend.passes) CHECK(r.pass.kind != PassKind::PointLightTable);
    destroyContext(ctx);
}

namespace {

// The light constants of each pass renderVolume records for `light` (unshadowed, at High) in a
// frame of the foggy medium.
std::vector<GpuLightConstants> lightConstantsOf(const LightDesc& light) {
    RecordedContext recorded;
    REQUIRE(recorded.status == Status::Ok);
    int depth = 0, cmd = 0;
    REQUIRE(beginAccumulation(recorded.context, &cmd, &depth, viewer(), foggy()) == Status::Ok);
    REQUIRE(renderVolume(recorded.context, &cmd, nullptr, ShadowMapDesc{}, light,
                         presetVolume(Quality::High)) == Status::Ok);
    REQUIRE(endAccumulation(recorded.context, &cmd) == Status::Ok);
    std::vector<GpuLightConstants> constants;
    for (const RecordedPass& r : recorded.backend.passes)
        if (r.hasLight) constants.push_back(r.light);
    REQUIRE_FALSE(constants.empty());
    return constants;
}

} // namespace

TEST_CASE("an omni light's ignored spot fields do not reach the light constants") {
    // LightDesc::spot is ignored for an omni light, so validation leaves it alone; the constants
    // must not carry it either: normalizing a zero or NaN spot axis gave a NaN direction
    // (docs/hardening.md, finding 8).
    for (const Float3 axis : {Float3{0.0f, 0.0f, 0.0f}, Float3{NAN, 1.0f, 0.0f}}) {
        LightDesc lamp;
        lamp.type = LightType::Omni;
        lamp.local.position = {0.0f, 2.0f, -6.0f};
        lamp.local.zFar = 5.0f;
        lamp.spot.direction = axis;
        for (const GpuLightConstants& c : lightConstantsOf(lamp))
            for (float d : c.direction) CHECK(d == 0.0f);
    }
}

TEST_CASE("a spot's falloff power reaches the light constants only for a Variable falloff") {
    // falloffPower is validated (and used) only for SpotFalloffMode::Variable; another falloff
    // with an infinite power passed it to the constants (docs/hardening.md, finding 9).
    for (const SpotFalloffMode falloff : {SpotFalloffMode::None, SpotFalloffMode::Fixed}) {
        LightDesc spot;
        spot.type = LightType::Spot;
        spot.local.position = {0.0f, 4.0f, -8.0f};
        spot.local.zFar = 6.0f;
        spot.spot.direction = {0.0f, -1.0f, 0.0f};
        spot.spot.falloff = falloff;
        spot.spot.falloffPower = INFINITY;
        for (const GpuLightConstants& c : lightConstantsOf(spot)) CHECK(c.spotParams[2] == 1.0f);
    }
}

TEST_CASE("a directional light's ignored local fields do not reach the light constants") {
    // LightDesc::local is ignored for a directional light; rebasing its position to the eye gave
    // ±Inf for a position near the float range (docs/hardening.md, finding 9).
    LightDesc sun;
    sun.local.position = {-3.4e38f, NAN, INFINITY};
    for (const GpuLightConstants& c : lightConstantsOf(sun))
        for (float p : c.position) CHECK(p == 0.0f);
}

TEST_CASE("a phase term's ignored eccentricity does not reach the view constants") {
    // g is ignored (and unvalidated) for every function but Henyey-Greenstein; the view constants
    // carry 0 in its place, and nothing for the terms past phaseTermCount (finding 6).
    RecordedContext recorded;
    REQUIRE(recorded.status == Status::Ok);
    MediumDesc medium = foggy();
    medium.phaseTermCount = 2;
    medium.phaseTerms[0] = {PhaseFunction::Rayleigh, {0.01f, 0.01f, 0.01f}, NAN};
    medium.phaseTerms[1] = {PhaseFunction::HenyeyGreenstein, {0.01f, 0.01f, 0.01f}, 0.6f};
    medium.phaseTerms[2] = {PhaseFunction::MieHazy, {NAN, NAN, NAN}, INFINITY};
    int depth = 0, cmd = 0;
    REQUIRE(beginAccumulation(recorded.context, &cmd, &depth, viewer(), medium) == Status::Ok);
    REQUIRE(endAccumulation(recorded.context, &cmd) == Status::Ok);
    REQUIRE_FALSE(recorded.backend.passes.empty());
    const GpuViewConstants& view = recorded.backend.passes.front().view;
    CHECK(view.phaseParams[0][0] == 0.0f);
    CHECK(view.phaseParams[1][0] == 0.6f);
    for (uint32_t k = 2; k < kMaxPhaseTerms; ++k)
        for (int c = 0; c < 4; ++c) {
            CHECK(view.phaseScattering[k][c] == 0.0f);
            CHECK(view.phaseParams[k][c] == 0.0f);
        }
}

TEST_CASE("a cascaded light records one scattering pass and one volume pass per cascade, each "
          "with its element and split range") {
    for (ShadowMapLayout layout : {ShadowMapLayout::CascadedAtlas, ShadowMapLayout::CascadedArray}) {
        INFO("layout " << int(layout));
        RecordedContext recorded;
        REQUIRE(recorded.status == Status::Ok);
        Context* ctx = recorded.context;
        RecordingBackend& backend = recorded.backend;
        const bool array = layout == ShadowMapLayout::CascadedArray;
        ShadowMapDesc s;
        s.layout = layout;
        s.width = s.height = 64;
        s.elementCount = 3;
        const float splits[] = {0.0f, 4.0f, 20.0f, 3.0e38f};
        for (uint32_t i = 0; i < 3; ++i) {
            ShadowMapElement& e = s.elements[i];
            e.viewProjection = Float4x4{};
            for (int k = 0; k < 4; ++k) e.viewProjection.m[k * 5] = 1.0f / float(i + 1);
            e.viewProjection.m[15] = 1.0f;
            e.offsetX = array ? 0 : 32 * (i % 2);
            e.offsetY = array ? 0 : 32 * (i / 2);
            e.width = e.height = array ? 64 : 32 - 8 * i;
            e.arrayLayer = array ? 2 - i : 0;
            e.splitNear = splits[i];
            e.splitFar = splits[i + 1];
        }
        int depth = 0, shadowTexture = 0, cmdStorage = 0;
        MediumDesc medium;
        medium.phaseTermCount = 1;
        medium.phaseTerms[0].density = {0.01f, 0.01f, 0.01f};
        const VolumeDesc volume = presetVolume(Quality::High);
        const ViewerDesc view = viewer(); // looks down -z
        REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, view, medium) == Status::Ok);
        REQUIRE(renderVolume(ctx, &cmdStorage, &shadowTexture, s, LightDesc{}, volume) == Status::Ok);
        REQUIRE(endAccumulation(ctx, &cmdStorage) == Status::Ok);
        const auto& passes = backend.passes;
        REQUIRE(passes.size() == 6); // begin, scattering, 3 volumes, end
        CHECK(passes[1].pass.kind == PassKind::ScatteringToSceneDepth);
        CHECK(passes[1].pass.shadowElement == 0);
        // One (lightIndex, shadowElement), one constant block (PassDesc::lightIndex).
        CHECK(std::memcmp(&passes[1].light, &passes[2].light, sizeof(GpuLightConstants)) == 0);
        for (uint32_t i = 0; i < 3; ++i) {
            INFO("cascade " << i);
            const tyndall::testing::RecordedPass& r = passes[2 + i];
            const ShadowMapElement& e = s.elements[i];
            CHECK(r.pass.kind == PassKind::ShadowVolumeMesh);
            CHECK(r.pass.lightIndex == 0);
            CHECK(r.pass.shadowElement == i);
            CHECK(r.pass.shadowLayout == layout);
            CHECK(r.pass.shadowArrayLayer == e.arrayLayer);
            CHECK(r.pass.shadowMap == &shadowTexture);
            const MeshPlan plan = tyndall::detail::planLightVolume(e, volume);
            CHECK(r.pass.mesh.cellsU == plan.cellsU);
            CHECK(r.light.meshParams[0] == float(plan.cellsU));
            CHECK(r.light.shadowRect[0] == float(e.offsetX));
            CHECK(r.light.shadowRect[1] == float(e.offsetY));
            CHECK(r.light.shadowRect[2] == float(e.width));
            // Its own matrices: the element's scale 1 / (i + 1) on x.
            CHECK(r.light.shadowViewProjection[0] == Approx(1.0 / (i + 1)));
            CHECK(r.light.shadowSplit[0] == splits[i]);
            CHECK(r.light.shadowSplit[1] == splits[i + 1]);
            CHECK(r.light.shadowSplit[2] == float(e.arrayLayer));
            // The view axis of a camera looking down -z.
            CHECK(r.light.viewAxis[0] == Approx(0.0).margin(1e-7));
            CHECK(r.light.viewAxis[1] == Approx(0.0).margin(1e-7));
            CHECK(r.light.viewAxis[2] == Approx(-1.0).epsilon(1e-7));
        }
        // A Single map's element shadows the whole ray, whatever its split fields hold.
        ShadowMapDesc single = shadow(16);
        single.elements[0].splitNear = 5.0f;
        single.elements[0].splitFar = 6.0f;
        REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, view, medium) == Status::Ok);
        REQUIRE(renderVolume(ctx, &cmdStorage, &shadowTexture, single, LightDesc{}, volume) ==
                Status::Ok);
        REQUIRE(endAccumulation(ctx, &cmdStorage) == Status::Ok);
        REQUIRE(passes.size() == 6 + 4);
        CHECK(passes[8].pass.kind == PassKind::ShadowVolumeMesh);
        CHECK(passes[8].light.shadowSplit[0] == 0.0f);
        CHECK(passes[8].light.shadowSplit[1] == 3.0e38f);
    }
}

TEST_CASE("presets trade mesh density, view-dependent coarsening and the local solvers monotonically") {
    const Quality order[] = {Quality::Low, Quality::Medium, Quality::High, Quality::Ultra};
    ShadowMapElement element;
    element.width = element.height = 512;
    // Low and Medium: a line on every texel centre; High and Ultra midway too (and the half-texel
    // grid's doubled border line), High keeping the midpoints only where the twist is seen.
    const uint32_t expectedCells[] = {511 + 2, 511 + 2, 2 * 511 + 3, 2 * 511 + 3};
    for (size_t i = 0; i < std::size(order); ++i)
        CHECK(tyndall::detail::planLightVolume(element, presetVolume(order[i])).cellsU ==
              expectedCells[i]);
    for (size_t i = 1; i < std::size(order); ++i) {
        const VolumeDesc finer = presetVolume(order[i]), coarser = presetVolume(order[i - 1]);
        CHECK(uint32_t(finer.tessellationQuality) >= uint32_t(coarser.tessellationQuality));
        // A longer target cell coarsens more; 0 turns the coarsening off.
        CHECK(finer.targetRayResolution <= coarser.targetRayResolution);
        CHECK(finer.flatTolerance <= coarser.flatTolerance);
        // Local lights: a budget no looser and a numerical rule no coarser one preset up.
        CHECK(finer.solverErrorBudget <= coarser.solverErrorBudget);
        CHECK(finer.integrationPanels >= coarser.integrationPanels);
        // Accumulation resolution never drops from one preset to the next one up.
        CHECK(uint32_t(presetContext(order[i], 1920, 1080).downsample) <=
              uint32_t(presetContext(order[i - 1], 1920, 1080).downsample));
    }
    CHECK(presetContext(Quality::Ultra, 1920, 1080).downsample == DownsampleMode::Full);
    CHECK(presetVolume(Quality::Ultra).targetRayResolution == 0.0f); // exact: never coarsened
    CHECK(presetVolume(Quality::Ultra).twistTolerance == 0.0f);      // every midpoint drawn
    // High leaves midpoints out, within a fill budget; the presets below it have none.
    CHECK(presetVolume(Quality::High).twistTolerance > 0.0f);
    CHECK(presetVolume(Quality::High).twistFillBudget > 0.0f);
    // The full-resolution presets bound one light's fill, High falling back to the coarser
    // resolution; a bound without a fallback would be ignored, so the two go together.
    for (Quality q : order) {
        const bool full = presetContext(q, 1920, 1080).downsample == DownsampleMode::Full;
        CHECK((presetVolume(q).fillBudget > 0.0f) == full);
        CHECK((presetContext(q, 1920, 1080).fillFallback != DownsampleMode::Full) == full);
    }
    CHECK(uint32_t(presetContext(Quality::High, 1920, 1080).fillFallback) >
          uint32_t(presetContext(Quality::Ultra, 1920, 1080).fillFallback));
}
