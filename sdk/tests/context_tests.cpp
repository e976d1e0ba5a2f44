#include <catch2/catch.hpp>

#include <cstdlib>

#include "frame_plan.h"
#include "volume/light_volume_plan.h"
#include "recording_backend.h"
#include "test_viewer.h"
#include "tyndall/presets.h"

using namespace tyndall;
using tyndall::testing::MessageLog;
using tyndall::testing::RecordedContext;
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
    CHECK(backend.passes[2].pass.mesh.cellsU == 2 * 15 + 2); // Ultra: 2 cells per texel + borders
    CHECK(backend.passes[5].pass.sceneTarget == &target);

    destroyContext(ctx);
    CHECK(backend.destroyed);
    CHECK(allocator.frees == 1);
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
    CHECK(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), medium) == Status::InvalidState);
    REQUIRE(endAccumulation(ctx, &cmdStorage) == Status::Ok);
    REQUIRE(applyLighting(ctx, &cmdStorage, &target, &depth, PostprocessDesc{}) == Status::Ok);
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

TEST_CASE("light types and layouts not implemented yet say so") {
    RecordedContext recorded;
    REQUIRE(recorded.status == Status::Ok);
    Context* ctx = recorded.context;
    MessageLog& log = recorded.log;
    int depth = 0, shadowTexture = 0, cmdStorage = 0;
    REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, viewer(), MediumDesc{}) == Status::Ok);
    LightDesc omni;
    omni.type = LightType::Omni;
    CHECK(renderVolume(ctx, &cmdStorage, nullptr, shadow(8), omni, VolumeDesc{}) == Status::Unsupported);
    CHECK(log.mentions("LightDesc.type"));
    ShadowMapDesc atlas = shadow(8);
    atlas.layout = ShadowMapLayout::CascadedAtlas;
    CHECK(renderVolume(ctx, &cmdStorage, &shadowTexture, atlas, LightDesc{}, VolumeDesc{}) ==
          Status::Unsupported);
    CHECK(log.mentions("ShadowMapDesc.layout"));
}

TEST_CASE("presets trade mesh density and view-dependent coarsening monotonically") {
    const Quality order[] = {Quality::Low, Quality::Medium, Quality::High, Quality::Ultra};
    ShadowMapElement element;
    element.width = element.height = 512;
    // Low, Medium and High: a line on every texel centre; Ultra midway too.
    const uint32_t expectedCells[] = {511 + 2, 511 + 2, 511 + 2, 2 * 511 + 2};
    for (size_t i = 0; i < std::size(order); ++i)
        CHECK(tyndall::detail::planLightVolume(element, presetVolume(order[i])).cellsU ==
              expectedCells[i]);
    for (size_t i = 1; i < std::size(order); ++i) {
        const VolumeDesc finer = presetVolume(order[i]), coarser = presetVolume(order[i - 1]);
        CHECK(uint32_t(finer.tessellationQuality) >= uint32_t(coarser.tessellationQuality));
        // A longer target cell coarsens more; 0 turns the coarsening off.
        CHECK(finer.targetRayResolution <= coarser.targetRayResolution);
        CHECK(finer.flatTolerance <= coarser.flatTolerance);
        // Accumulation resolution never drops from one preset to the next one up.
        CHECK(uint32_t(presetContext(order[i], 1920, 1080).downsample) <=
              uint32_t(presetContext(order[i - 1], 1920, 1080).downsample));
    }
    CHECK(presetContext(Quality::Ultra, 1920, 1080).downsample == DownsampleMode::Full);
    CHECK(presetVolume(Quality::Ultra).targetRayResolution == 0.0f); // exact: never coarsened
}
