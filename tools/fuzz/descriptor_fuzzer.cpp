// The public API's descriptor validation (sdk/include/tyndall, sdk/src/validation.*) on
// descriptors built from fuzz bytes: a context on a stub backend, then a few frames of the
// per-frame calls. Valid starting points come from the scene library (a camera's viewerDesc, a
// light's shadowMapDesc) and the presets; Mutator then bends single fields to edge cases, so
// inputs exercise both the refusals and the planning behind an accepted call.
//
// Properties, besides the sanitizers' "no crash, no leak, no undefined behaviour":
// - every call that does not return Ok has said why: an Error message through the callback;
// - a refused createContext leaves the context null and the backend's resources released;
// - every host allocation through ContextDesc::allocator is freed by destroyContext, and the
//   callbacks get a power-of-two alignment within the documented bound;
// - what reaches the backend keeps backend.h's contract: the constant blocks each pass kind
//   uses are present and finite, light indices and shadow elements within their bounds, mesh
//   plans within [3, kMaxVolumeMeshCells] with their tile counts, and pass bounds inside the
//   frame's viewport.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include <fuzzer/FuzzedDataProvider.h>

#include "fuzz_check.h"
#include "fuzz_mutator.h"
#include "tyndall/scene/scene.h"
#include "tyndall/tyndall.h"

namespace {

using tyndall::fuzz::check;
using tyndall::fuzz::Mutator;
namespace td = tyndall;

struct Messages {
    uint32_t errors = 0;
    static void callback(td::Severity severity, const char*, void* user) {
        if (severity == td::Severity::Error) ++static_cast<Messages*>(user)->errors;
    }
};

struct Allocations {
    int64_t live = 0;
    static void* allocate(size_t size, size_t alignment, void* user) {
        check(alignment > 0 && (alignment & (alignment - 1)) == 0 &&
                  alignment <= alignof(std::max_align_t) * 4,
              "allocation alignment is a power of two <= 4 * alignof(max_align_t)");
        void* memory = std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
        if (memory) ++static_cast<Allocations*>(user)->live;
        return memory;
    }
    static void release(void* memory, void* user) {
        if (!memory) return;
        --static_cast<Allocations*>(user)->live;
        std::free(memory);
    }
};

// Whether every float of a constant block is finite; names the first that is not. Every block is
// checked whole: the fields a descriptor leaves ignored (g of a term that is not
// Henyey-Greenstein, the terms past phaseTermCount, a light's unused direction or position) reach
// the constants as fixed values (docs/hardening.md, "Findings" 6, 8, 9), the extinction's overflow
// from finite coefficients ("Findings" 3) and the previous view-projection's or a shadow
// element's overflow when rebased to this frame's eye ("Findings" 4, 7) are refused by validation.
template <class Block> bool finite(const Block& block) {
    const float* values = reinterpret_cast<const float*>(&block);
    for (size_t i = 0; i < sizeof(Block) / sizeof(float); ++i)
        if (!std::isfinite(values[i])) {
            std::fprintf(stderr, "float %zu of a %zu-float block is %g\n", i,
                         sizeof(Block) / sizeof(float), double(values[i]));
            return false;
        }
    return true;
}

// The stub backend: checks each pass against backend.h and records nothing. Its per-context
// resources are a heap object, so a context that forgets destroyResources leaks visibly.
struct StubBackend {
    int live = 0;
    td::BackendResourceDesc desc;
    td::Viewport viewport; // the frame's, set before beginAccumulation

    struct Resources {
        uint32_t maxLights = 0;
    };

    td::BackendInterface table() {
        td::BackendInterface b;
        b.version = td::kBackendInterfaceVersion;
        b.name = "fuzz stub";
        b.userData = this;
        b.createResources = [](void* user, const td::BackendResourceDesc& d, void** out) {
            auto* self = static_cast<StubBackend*>(user);
            check(d.accumulationWidth >= 1 && d.accumulationWidth <= d.framebufferWidth &&
                      d.accumulationHeight >= 1 && d.accumulationHeight <= d.framebufferHeight,
                  "the accumulation is at most the framebuffer's size and not empty");
            check(d.maxLightsPerFrame >= 1, "BackendResourceDesc::maxLightsPerFrame >= 1");
            self->desc = d;
            ++self->live;
            *out = new Resources{d.maxLightsPerFrame};
            return td::Status::Ok;
        };
        b.destroyResources = [](void* user, void* resources) {
            --static_cast<StubBackend*>(user)->live;
            delete static_cast<Resources*>(resources);
        };
        b.recordPass = [](void* user, void* resources, td::CommandList, const td::PassDesc& pass) {
            const auto* self = static_cast<StubBackend*>(user);
            const auto* r = static_cast<Resources*>(resources);
            check(pass.kind == td::PassKind::BeginAccumulation || pass.view != nullptr,
                  "every pass but BeginAccumulation has view constants");
            if (pass.view) check(finite(*pass.view), "view constants are finite");
            const bool lightPass = pass.kind == td::PassKind::ScatteringToSceneDepth ||
                                   pass.kind == td::PassKind::ShadowVolumeMesh;
            if (lightPass) {
                check(pass.light != nullptr, "light passes have light constants");
                check(finite(*pass.light), "light constants are finite");
                check(pass.lightIndex < r->maxLights, "lightIndex < maxLightsPerFrame");
                check(pass.shadowElement < td::kMaxShadowElements,
                      "shadowElement < kMaxShadowElements");
                if (pass.bounds.width > 0) {
                    const td::Viewport& v = self->viewport;
                    check(pass.bounds.x >= v.x && pass.bounds.y >= v.y &&
                              uint64_t(pass.bounds.x) + pass.bounds.width <=
                                  uint64_t(v.x) + v.width &&
                              uint64_t(pass.bounds.y) + pass.bounds.height <=
                                  uint64_t(v.y) + v.height,
                          "a light's bounds lie inside the viewport");
                }
            }
            if (pass.kind == td::PassKind::ShadowVolumeMesh) {
                const td::MeshPlan& m = pass.mesh;
                check(m.cellsU >= 3 && m.cellsU <= td::kMaxVolumeMeshCells && m.cellsV >= 3 &&
                          m.cellsV <= td::kMaxVolumeMeshCells,
                      "mesh cells in [3, kMaxVolumeMeshCells]");
                check(m.tilesU == (m.cellsU + td::kVolumeTileCells - 1) / td::kVolumeTileCells &&
                          m.tilesV == (m.cellsV + td::kVolumeTileCells - 1) / td::kVolumeTileCells,
                      "mesh tiles = ceil(cells / kVolumeTileCells)");
            }
            if (pass.kind == td::PassKind::TemporalFilter || pass.kind == td::PassKind::Composite ||
                pass.kind == td::PassKind::WriteOutputs)
                check(pass.composite != nullptr && finite(*pass.composite),
                      "filter and composite passes have finite composite constants");
            return td::Status::Ok;
        };
        b.getOutputs = [](void* user, void*, td::TextureHandle* inScatter,
                          td::TextureHandle* transmittance) {
            *inScatter = &static_cast<StubBackend*>(user)->desc;
            *transmittance = &static_cast<StubBackend*>(user)->viewport;
            return td::Status::Ok;
        };
        return b;
    }
};

td::scene::Camera pickCamera(Mutator& m) {
    td::scene::Camera c;
    c.eye = m.pick3(-100.0f, 100.0f);
    c.target = m.pick3(-100.0f, 100.0f);
    if (c.target.x == c.eye.x && c.target.z == c.eye.z) c.target.x += 1.0f;
    c.fovYDegrees = m.pick(1.0f, 170.0f);
    c.zNear = m.pick(0.01f, 10.0f);
    c.zFar = c.zNear * m.pick(2.0f, 1.0e5f);
    c.width = m.pick(1u, 256u);
    c.height = m.pick(1u, 256u);
    c.depth = static_cast<td::DepthConvention>(m.pick(0u, 3u));
    c.jitterX = m.pick(-0.5f, 0.5f);
    c.jitterY = m.pick(-0.5f, 0.5f);
    return c;
}

td::ViewerDesc mutateViewer(Mutator& m, td::ViewerDesc v) {
    m.matrix(&v.projection);
    m.matrix(&v.viewProjection);
    v.eyePosition = m.real3(v.eyePosition);
    v.viewport.x = m.integer(v.viewport.x);
    v.viewport.y = m.integer(v.viewport.y);
    v.viewport.width = m.integer(v.viewport.width);
    v.viewport.height = m.integer(v.viewport.height);
    v.zNear = m.real(v.zNear);
    v.zFar = m.real(v.zFar);
    v.depthConvention = m.enumeration(v.depthConvention);
    v.jitterX = m.real(v.jitterX);
    v.jitterY = m.real(v.jitterY);
    m.matrix(&v.previousViewProjection);
    v.resetHistory = m.flag(v.resetHistory);
    return v;
}

// The starting eccentricities and cones come from short lists, not a continuum: each new
// (phase term, cone) of a local light costs the solver choice a table bound (~40 ms in release,
// far more in this build; sdk/src/lights/table_bounds.h), which a continuum made the cost of
// nearly every input (99 % of the target's time, 345 inputs/s). With the lists the process's
// bound cache serves them, and the mutator's edge cases (neighbours, scaled values, raw bits)
// still reach other values now and then. The bounds themselves, at any g and cone, are the core
// tests' subject (point_light_tests.cpp, falloff_table_tests.cpp, table_bounds_tests.cpp).
constexpr float kEccentricities[] = {-td::kMaxEccentricity, -0.5f, 0.0f, 0.5f, 0.8f,
                                     td::kMaxEccentricity};
constexpr uint32_t kEccentricityCount = sizeof kEccentricities / sizeof kEccentricities[0];
constexpr float kCosOuters[] = {0.05f, 0.5f, 0.8f, 0.95f, 0.99f};
constexpr uint32_t kCosOuterCount = sizeof kCosOuters / sizeof kCosOuters[0];

td::MediumDesc pickMedium(Mutator& m) {
    td::MediumDesc medium;
    medium.absorption = m.real3(m.pick3(0.0f, 0.1f));
    medium.phaseTermCount = m.integer(m.pick(0u, td::kMaxPhaseTerms));
    for (td::PhaseTerm& term : medium.phaseTerms) {
        term.function = m.enumeration(static_cast<td::PhaseFunction>(m.pick(0u, 4u)));
        term.density = m.real3(m.pick3(0.0f, 0.1f));
        term.eccentricity = m.real(kEccentricities[m.pick(0u, kEccentricityCount - 1)]);
    }
    return medium;
}

td::scene::SceneLight pickLight(Mutator& m) {
    td::scene::SceneLight s;
    td::LightDesc& l = s.light;
    l.type = static_cast<td::LightType>(m.pick(0u, 2u));
    l.intensity = m.pick3(0.0f, 100.0f);
    l.directional.direction = m.pick3(-1.0f, 1.0f);
    if (l.directional.direction.y == 0.0f) l.directional.direction.y = -1.0f;
    l.local.position = m.pick3(-50.0f, 50.0f);
    l.local.zNear = m.pick(0.01f, 1.0f);
    l.local.zFar = l.local.zNear * m.pick(2.0f, 1000.0f);
    l.local.attenuation = static_cast<td::AttenuationMode>(m.pick(0u, 2u));
    for (float& a : l.local.attenuationFactors) a = m.pick(0.0f, 2.0f);
    l.spot.direction = m.pick3(-1.0f, 1.0f);
    if (l.spot.direction.y == 0.0f) l.spot.direction.y = -1.0f;
    l.spot.cosOuter = kCosOuters[m.pick(0u, kCosOuterCount - 1)];
    l.spot.falloff = static_cast<td::SpotFalloffMode>(m.pick(0u, 2u));
    l.spot.falloffPower = m.pick(0.1f, 8.0f);

    td::scene::ShadowSetup& sh = s.shadow;
    switch (l.type) {
    case td::LightType::Directional:
        sh.layout = static_cast<td::ShadowMapLayout>(m.pick(0u, 2u));
        break;
    case td::LightType::Omni:
        sh.layout = m.pick(0u, 1u) ? td::ShadowMapLayout::Cube : td::ShadowMapLayout::DualParaboloid;
        break;
    default:
        sh.layout = td::ShadowMapLayout::Single;
    }
    sh.resolution = m.pick(2u, 64u);
    sh.depth = static_cast<td::ShadowDepth>(m.pick(0u, 1u));
    sh.centre = m.pick3(-50.0f, 50.0f);
    sh.halfExtent = m.pick(1.0f, 200.0f);
    sh.depthRange = m.pick(1.0f, 500.0f);
    sh.cascades = m.pick(1u, td::kMaxShadowCascades);
    sh.splitLambda = m.pick(0.0f, 1.0f);
    sh.enabled = m.pick(0u, 7u) != 0;
    return s;
}

td::LightDesc mutateLight(Mutator& m, td::LightDesc l) {
    l.type = m.enumeration(l.type);
    l.intensity = m.real3(l.intensity);
    l.directional.direction = m.real3(l.directional.direction);
    l.local.position = m.real3(l.local.position);
    l.local.zNear = m.real(l.local.zNear);
    l.local.zFar = m.real(l.local.zFar);
    l.local.attenuation = m.enumeration(l.local.attenuation);
    for (float& a : l.local.attenuationFactors) a = m.real(a);
    l.spot.direction = m.real3(l.spot.direction);
    l.spot.cosOuter = m.real(l.spot.cosOuter);
    l.spot.falloff = m.enumeration(l.spot.falloff);
    l.spot.falloffPower = m.real(l.spot.falloffPower);
    return l;
}

td::ShadowMapDesc mutateShadowMap(Mutator& m, td::ShadowMapDesc s) {
    s.layout = m.enumeration(s.layout);
    s.width = m.integer(s.width);
    s.height = m.integer(s.height);
    s.depth = m.enumeration(s.depth);
    s.elementCount = m.integer(s.elementCount);
    for (td::ShadowMapElement& e : s.elements) {
        m.matrix(&e.viewProjection);
        e.offsetX = m.integer(e.offsetX);
        e.offsetY = m.integer(e.offsetY);
        e.width = m.integer(e.width);
        e.height = m.integer(e.height);
        e.arrayLayer = m.integer(e.arrayLayer);
        e.splitNear = m.real(e.splitNear);
        e.splitFar = m.real(e.splitFar);
    }
    return s;
}

td::VolumeDesc mutateVolume(Mutator& m, td::VolumeDesc v) {
    v.targetRayResolution = m.real(v.targetRayResolution);
    v.maxMeshResolution = m.integer(v.maxMeshResolution);
    v.depthBias = m.real(v.depthBias);
    v.flatTolerance = m.real(v.flatTolerance);
    v.twistTolerance = m.real(v.twistTolerance);
    v.twistFillBudget = m.real(v.twistFillBudget);
    v.fillBudget = m.real(v.fillBudget);
    v.tessellationQuality = m.enumeration(v.tessellationQuality);
    v.prefilterShadowMap = m.flag(v.prefilterShadowMap);
    v.solverErrorBudget = m.real(v.solverErrorBudget);
    v.integrationPanels = m.integer(v.integrationPanels);
    return v;
}

td::PostprocessDesc mutatePostprocess(Mutator& m, td::PostprocessDesc p) {
    p.temporalFactor = m.real(p.temporalFactor);
    p.filterThreshold = m.real(p.filterThreshold);
    p.upsampleQuality = m.enumeration(p.upsampleQuality);
    p.fog = m.flag(p.fog);
    p.fogLight = m.real3(p.fogLight);
    p.blendFactor = m.real(p.blendFactor);
    return p;
}

// A call's status: anything but Ok must have come with an Error message.
void expectExplained(td::Status status, const Messages& messages, uint32_t errorsBefore,
                     const char* what) {
    if (status != td::Status::Ok) check(messages.errors > errorsBefore, what);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    FuzzedDataProvider bytes(data, size);
    Mutator m(bytes);

    const td::Quality quality = static_cast<td::Quality>(m.pick(0u, 3u));
    td::scene::Camera camera = pickCamera(m);
    StubBackend backend;
    Messages messages;
    Allocations allocations;
    td::ContextDesc desc = td::presetContext(quality, camera.width, camera.height);
    desc.headerVersion = m.integer(desc.headerVersion);
    desc.framebufferWidth = m.integer(desc.framebufferWidth);
    desc.framebufferHeight = m.integer(desc.framebufferHeight);
    desc.downsample = m.enumeration(desc.downsample);
    desc.msaaSamples = m.integer(desc.msaaSamples);
    desc.fillFallback = m.enumeration(desc.fillFallback);
    desc.temporalFilter = m.flag(desc.temporalFilter);
    desc.maxLightsPerFrame = m.integer(m.pick(1u, 4u));
    desc.separateOutputs = m.flag(desc.separateOutputs);
    desc.backend = backend.table();
    desc.backend.version = m.integer(desc.backend.version);
    desc.messageCallback = &Messages::callback;
    desc.messageUserData = &messages;
    if (m.pick(0u, 1u)) {
        desc.allocator.userData = &allocations;
        desc.allocator.allocate = &Allocations::allocate;
        desc.allocator.free = &Allocations::release;
    }

    td::Context* context = nullptr;
    const td::Status created = td::createContext(desc, &context);
    expectExplained(created, messages, 0, "a refused createContext says why");
    if (created != td::Status::Ok) {
        check(context == nullptr, "a refused createContext leaves the context null");
        check(backend.live == 0, "a refused createContext releases the backend's resources");
        check(allocations.live == 0, "a refused createContext frees what it allocated");
        return 0;
    }
    check(context != nullptr, "an accepted createContext returns a context");

    int depthTexture = 0, targetTexture = 0, shadowTexture = 0;
    const uint32_t frames = m.pick(1u, 3u);
    for (uint32_t frame = 0; frame < frames && bytes.remaining_bytes() > 0; ++frame) {
        if (m.pick(0u, 3u) == 0) camera = pickCamera(m);
        const td::ViewerDesc viewer = mutateViewer(m, td::scene::viewerDesc(camera));
        const td::MediumDesc medium = pickMedium(m);
        backend.viewport = viewer.viewport;
        uint32_t before = messages.errors;
        const td::Status begun =
            td::beginAccumulation(context, &targetTexture, &depthTexture, viewer, medium);
        expectExplained(begun, messages, before, "a refused beginAccumulation says why");

        const uint32_t lights = m.pick(0u, 3u);
        for (uint32_t i = 0; i < lights; ++i) {
            const td::scene::SceneLight light = pickLight(m);
            const td::ShadowMapDesc shadow =
                mutateShadowMap(m, td::scene::shadowMapDesc(light, camera));
            const td::VolumeDesc volume =
                mutateVolume(m, td::presetVolume(static_cast<td::Quality>(m.pick(0u, 3u))));
            before = messages.errors;
            const td::Status rendered =
                td::renderVolume(context, &targetTexture, &shadowTexture, shadow,
                                 mutateLight(m, light.light), volume);
            expectExplained(rendered, messages, before, "a refused renderVolume says why");
        }
        const td::LightReport* reports = nullptr;
        uint32_t reportCount = 0;
        if (td::getLightReports(context, &reports, &reportCount) == td::Status::Ok)
            check(reportCount <= desc.maxLightsPerFrame, "at most maxLightsPerFrame reports");

        before = messages.errors;
        const td::Status ended = td::endAccumulation(context, &targetTexture);
        expectExplained(ended, messages, before, "a refused endAccumulation says why");
        const td::PostprocessDesc post =
            mutatePostprocess(m, td::presetPostprocess(static_cast<td::Quality>(m.pick(0u, 3u))));
        before = messages.errors;
        const td::Status applied =
            td::applyLighting(context, &targetTexture, m.pick(0u, 7u) ? &targetTexture : nullptr,
                              &depthTexture, post);
        expectExplained(applied, messages, before, "a refused applyLighting says why");
    }
    td::destroyContext(context);
    check(backend.live == 0, "destroyContext releases the backend's resources");
    check(allocations.live == 0, "destroyContext frees every host allocation");
    return 0;
}
