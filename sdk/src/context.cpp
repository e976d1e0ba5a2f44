// The context: validates each per-frame call, plans its passes and hands them to the backend.
#include "tyndall/context.h"

#include <cstdlib>
#include <initializer_list>
#include <new>

#include "frame_plan.h"
#include "lights/light_bounds.h"
#include "lights/solver_choice.h"
#include "lights/table_bounds.h"
#include "pipeline/low_resolution.h"
#include "shadows/shadow_elements.h"
#include "validation.h"
#include "volume/light_volume_plan.h"

namespace tyndall {

// Calls must come in the order of the talk's workflow; the state says what may come next.
// Failed: a pass of this frame failed to record; only beginAccumulation may follow.
enum class FrameState { Idle, Accumulating, Accumulated, Failed };

struct Context {
    ContextDesc desc;
    void* resources = nullptr; // the backend's for this context (BackendInterface)
    detail::Diagnostics diagnostics;
    uint32_t lightCount = 0; // lights of this frame that recorded passes
    uint32_t accumulationWidth = 0, accumulationHeight = 0;
    uint32_t fillFallbackFactor = 1; // ContextDesc::fillFallback as a factor (1: none)
    FrameState state = FrameState::Idle;
    GpuViewConstants view{};
    Float3 eye; // the viewer's, for rebasing each light into the camera-relative frame
    Float3 viewAxis; // the viewer's forward axis: cascades' view depths run along it
    double viewHalfDiagonal = 0.0; // the largest angle between viewAxis and a view ray, radians
    bool mediumScatters = false; // some phase term has a non-zero density this frame
    TextureHandle sceneDepth = nullptr;
    detail::TemporalState temporal;
    OutputTextures outputs; // ContextDesc::separateOutputs: the backend's, for the context's life
    MediumDesc medium;      // this frame's: local lights choose their solver by its phase terms
    Viewport viewport;      // this frame's render rectangle
    bool pointTableRecorded = false;   // this frame's PointLightTable pass
    bool falloffTableRecorded = false; // this frame's FalloffTable pass
    // The frame's LightReports (maxLightsPerFrame of them, after the Context in its allocation).
    LightReport* reports = nullptr;
    uint32_t reportCount = 0;
    // The tables' bounds of recent phase terms and cones (lights/table_bounds.h).
    lights::TableBoundCache tableBounds;
};

namespace {

using detail::Validator;

void* allocateHost(const AllocationCallbacks& a, size_t size, size_t alignment) {
    if (a.allocate) return a.allocate(size, alignment, a.userData);
    return std::malloc(size);
}

void freeHost(const AllocationCallbacks& a, void* memory) {
    if (a.free) a.free(memory, a.userData);
    else std::free(memory);
}

Status checkState(const Context* context, FrameState expected, const char* call) {
    if (!context) return Status::InvalidArgument;
    if (context->state == expected) return Status::Ok;
    static const char* names[] = {"idle (after applyLighting or before the first frame)",
                                  "accumulating (after beginAccumulation)",
                                  "accumulated (after endAccumulation)",
                                  "in an abandoned frame (a pass failed to record; "
                                  "beginAccumulation starts the next frame)"};
    context->diagnostics.report(Severity::Error,
                                "%s: called while the context is %s, but it needs it %s", call,
                                names[int(context->state)], names[int(expected)]);
    return Status::InvalidState;
}

// The frame's passes so far are incomplete: the backend drops its per-frame state and the context
// waits for the next beginAccumulation.
void abandonFrame(Context* context) {
    const BackendInterface& b = context->desc.backend;
    if (b.abandonFrame) b.abandonFrame(b.userData, context->resources);
    context->state = FrameState::Failed;
}

Status record(Context* context, CommandList cmd, const PassDesc& pass) {
    const BackendInterface& b = context->desc.backend;
    const Status status = b.recordPass(b.userData, context->resources, cmd, pass);
    if (status != Status::Ok) {
        context->diagnostics.report(Severity::Error,
                                    "backend '%s' failed to record a pass: %s; the frame is "
                                    "abandoned",
                                    b.name, toString(status));
        abandonFrame(context);
    }
    return status;
}

bool checkHandle(const Context* context, const void* handle, const char* name) {
    if (handle) return true;
    context->diagnostics.report(Severity::Error, "%s: must not be null", name);
    return false;
}

} // namespace

Status createContext(const ContextDesc& desc, Context** outContext) {
    if (!outContext) return Status::InvalidArgument;
    *outContext = nullptr;
    detail::Diagnostics diagnostics{desc.messageCallback, desc.messageUserData};
    Validator v(diagnostics);
    detail::validate(v, desc);
    if (desc.headerVersion >> 22 != TYNDALL_VERSION_MAJOR) return Status::VersionMismatch;
    const BackendInterface& b = desc.backend;
    if (b.version != kBackendInterfaceVersion) {
        diagnostics.report(Severity::Error,
                           "ContextDesc.backend.version: = %u, this library needs backend "
                           "interface version %u",
                           b.version, kBackendInterfaceVersion);
        return v.ok() ? Status::VersionMismatch : Status::InvalidArgument;
    }
    if (!b.name) v.fail("ContextDesc.backend.name", "must not be null");
    if (!b.createResources) v.fail("ContextDesc.backend.createResources", "must not be null");
    if (!b.destroyResources) v.fail("ContextDesc.backend.destroyResources", "must not be null");
    if (!b.recordPass) v.fail("ContextDesc.backend.recordPass", "must not be null");
    if (!(b.numericalNodeCost > 0.0f && b.numericalNodeCost <= 1e6f))
        v.fail("ContextDesc.backend.numericalNodeCost", "must be finite and > 0 (and <= 1e6)");
    if (!v.ok()) return Status::InvalidArgument;
    if (desc.separateOutputs && !b.getOutputs) {
        diagnostics.report(Severity::Error,
                           "ContextDesc.separateOutputs: backend '%s' has no getOutputs entry (no "
                           "output textures)",
                           b.name);
        return Status::Unsupported;
    }

    // The context and its light reports in one block.
    constexpr size_t kReportsOffset =
        (sizeof(Context) + alignof(LightReport) - 1) / alignof(LightReport) * alignof(LightReport);
    void* memory = allocateHost(desc.allocator,
                                kReportsOffset + sizeof(LightReport) * desc.maxLightsPerFrame,
                                alignof(Context));
    if (!memory) {
        diagnostics.report(Severity::Error, "createContext: host allocation failed");
        return Status::OutOfMemory;
    }
    Context* context = new (memory) Context;
    context->reports = new (static_cast<char*>(memory) + kReportsOffset)
        LightReport[desc.maxLightsPerFrame];
    context->desc = desc;
    context->diagnostics = diagnostics;
    context->accumulationWidth = detail::accumulationSize(desc.framebufferWidth, desc.downsample);
    context->accumulationHeight = detail::accumulationSize(desc.framebufferHeight, desc.downsample);

    BackendResourceDesc resources;
    resources.framebufferWidth = desc.framebufferWidth;
    resources.framebufferHeight = desc.framebufferHeight;
    resources.accumulationWidth = context->accumulationWidth;
    resources.accumulationHeight = context->accumulationHeight;
    resources.msaaSamples = desc.msaaSamples;
    resources.temporalHistory = desc.temporalFilter;
    context->fillFallbackFactor = detail::downsampleFactor(desc.fillFallback);
    resources.fillFallbackFactor = context->fillFallbackFactor;
    resources.separateOutputs = desc.separateOutputs;
    resources.maxLightsPerFrame = desc.maxLightsPerFrame;
    resources.allocator = desc.allocator;
    resources.messageCallback = desc.messageCallback;
    resources.messageUserData = desc.messageUserData;
    Status status = b.createResources(b.userData, resources, &context->resources);
    if (status == Status::Ok && !context->resources) {
        diagnostics.report(Severity::Error,
                           "backend '%s' returned no resources from createResources", b.name);
        status = Status::BackendError;
    }
    if (status != Status::Ok) {
        diagnostics.report(Severity::Error, "backend '%s' could not create its resources: %s",
                           b.name, toString(status));
        context->~Context();
        freeHost(desc.allocator, memory);
        return status;
    }
    if (desc.separateOutputs) {
        OutputTextures& out = context->outputs;
        status = b.getOutputs(b.userData, context->resources, &out.inScatter, &out.transmittance);
        if (status == Status::Ok && (!out.inScatter || !out.transmittance)) {
            diagnostics.report(Severity::Error, "backend '%s' returned a null output texture",
                               b.name);
            status = Status::BackendError;
        }
        if (status != Status::Ok) {
            diagnostics.report(Severity::Error,
                               "backend '%s' could not hand out its output textures: %s", b.name,
                               toString(status));
            destroyContext(context);
            return status;
        }
    }
    *outContext = context;
    return Status::Ok;
}

void destroyContext(Context* context) {
    if (!context) return;
    context->desc.backend.destroyResources(context->desc.backend.userData, context->resources);
    const AllocationCallbacks allocator = context->desc.allocator;
    context->~Context();
    freeHost(allocator, context);
}

Status beginAccumulation(Context* context, CommandList cmd, TextureHandle sceneDepth,
                         const ViewerDesc& viewer, const MediumDesc& medium) {
    if (!context) return Status::InvalidArgument;
    // Always a fresh frame: one left open (a call failed validation, or the engine skipped the
    // rest) is abandoned, one that failed to record was already.
    if (context->state == FrameState::Accumulating || context->state == FrameState::Accumulated) {
        context->diagnostics.report(Severity::Warning,
                                    "beginAccumulation: the previous frame was not finished "
                                    "(no applyLighting); it is abandoned");
        abandonFrame(context);
    }
    context->state = FrameState::Idle;
    Validator v(context->diagnostics);
    detail::validate(v, viewer, context->desc.framebufferWidth, context->desc.framebufferHeight);
    detail::validate(v, medium);
    if (!checkHandle(context, cmd, "beginAccumulation.cmd") ||
        !checkHandle(context, sceneDepth, "beginAccumulation.sceneDepth") || !v.ok())
        return Status::InvalidArgument;

    // The low-resolution pipeline: the engine's jitter out, the temporal filter's own in.
    ViewerDesc unjittered = viewer;
    unjittered.viewProjection = detail::removeEngineJitter(viewer.viewProjection, viewer);
    context->view = detail::makeViewConstants(unjittered, medium);
    float jitterX = 0.0f, jitterY = 0.0f;
    detail::beginTemporalFrame(&context->temporal, context->desc.temporalFilter, viewer, &jitterX,
                               &jitterY);
    detail::setAccumulationView(&context->view, context->desc.downsample, jitterX, jitterY, viewer);
    context->eye = viewer.eyePosition;
    context->viewAxis = detail::viewForwardAxis(unjittered.viewProjection);
    context->viewHalfDiagonal = detail::viewHalfDiagonal(context->view, context->viewAxis);
    context->mediumScatters = false;
    for (uint32_t i = 0; i < medium.phaseTermCount; ++i) {
        const Float3& d = medium.phaseTerms[i].density;
        context->mediumScatters = context->mediumScatters || d.x > 0 || d.y > 0 || d.z > 0;
    }
    context->sceneDepth = sceneDepth;
    context->lightCount = 0;
    context->reportCount = 0;
    context->pointTableRecorded = false;
    context->falloffTableRecorded = false;
    context->medium = medium;
    context->viewport = viewer.viewport;
    PassDesc pass;
    pass.kind = PassKind::BeginAccumulation;
    pass.stage = TimingStage::Begin;
    pass.timestampBefore = 0;
    pass.timestampAfter = 1;
    pass.view = &context->view;
    pass.sceneDepth = sceneDepth;
    if (Status s = record(context, cmd, pass); s != Status::Ok) return s;
    context->state = FrameState::Accumulating;
    return Status::Ok;
}

namespace {

const char* lightTypeName(LightType type) {
    switch (type) {
    case LightType::Directional: return "directional";
    case LightType::Spot: return "spot";
    case LightType::Omni: return "omni";
    }
    return "?";
}

const char* solverName(LightSolver solver) {
    switch (solver) {
    case LightSolver::Analytic: return "analytic";
    case LightSolver::PointTable: return "point table";
    case LightSolver::Numerical: return "numerical";
    case LightSolver::FalloffTable: return "falloff table";
    }
    return "?";
}

// The frame's report of the light renderVolume is handling (nullptr once maxLightsPerFrame are).
LightReport* newReport(Context* context, LightType type) {
    if (context->reportCount == context->desc.maxLightsPerFrame) return nullptr;
    LightReport* r = &context->reports[context->reportCount++];
    *r = LightReport{};
    r->type = type;
    return r;
}

// The cheapest solver that meets the volume's budget (lights/solver_choice.h), said at Debug.
// `toLight`: the light's position in the camera-relative frame.
LightSolver chooseSolver(Context* context, const LightDesc& light, const VolumeDesc& volume,
                         const Float3& toLight, LightReport* report) {
    const MediumDesc& medium = context->medium;
    double bounds[kMaxPhaseTerms] = {};
    const bool fixed = light.type == LightType::Spot && light.spot.falloff == SpotFalloffMode::Fixed;
    const bool tableMayApply = light.local.attenuation == AttenuationMode::None &&
                               (light.type == LightType::Omni ||
                                light.spot.falloff != SpotFalloffMode::Variable);
    if (tableMayApply)
        for (uint32_t i = 0; i < medium.phaseTermCount && i < kMaxPhaseTerms; ++i)
            bounds[i] = lights::tableBound(context->tableBounds, medium.phaseTerms[i],
                                           fixed ? light.spot.cosOuter : 0.0f);
    const double amplification =
        lights::viewAmplification(medium, toLight, context->viewAxis, context->viewHalfDiagonal);
    const lights::LocalSolverChoice choice = lights::chooseLocalSolver(
        light, medium, bounds, volume.solverErrorBudget, amplification, volume.integrationPanels,
        context->desc.backend.numericalNodeCost);
    const LightSolver solver = choice.solver;
    if (report) {
        report->solver = solver;
        report->relativeBound = float(choice.relativeBound);
    }
    context->diagnostics.report(Severity::Debug,
                                "renderVolume: light %u (%s): %s solver: %s (table bound %.3g of "
                                "a whole ray, cost %.3g against the numerical rule's %.3g look-ups; "
                                "budget %.3g)",
                                context->reportCount - 1, lightTypeName(light.type),
                                solverName(solver), choice.reason, choice.relativeBound,
                                choice.tableCost, choice.numericalCost,
                                double(volume.solverErrorBudget));
    return solver;
}

} // namespace

Status renderVolume(Context* context, CommandList cmd, TextureHandle shadowMap,
                    const ShadowMapDesc& shadowMapDesc, const LightDesc& light,
                    const VolumeDesc& volume) {
    if (Status s = checkState(context, FrameState::Accumulating, "renderVolume"); s != Status::Ok)
        return s;
    Validator v(context->diagnostics);
    // A null shadow map means an unshadowed light; its descriptor is then ignored.
    detail::validate(v, light, shadowMap ? &shadowMapDesc : nullptr);
    if (v.ok())
        detail::validateCameraRelative(v, shadowMap ? &shadowMapDesc : nullptr, context->eye);
    detail::validate(v, volume);
    if (!checkHandle(context, cmd, "renderVolume.cmd") || !v.ok()) return Status::InvalidArgument;

    LightReport* report = newReport(context, light.type);
    // Nothing to scatter (no scattering term, or a dark light): L = 0 exactly, so the light's
    // passes would only add zeros. Cost follows what the scene needs.
    const Float3& power = light.intensity;
    if (!context->mediumScatters || (power.x == 0 && power.y == 0 && power.z == 0)) {
        if (report) report->culled = true;
        return Status::Ok;
    }
    if (context->lightCount == context->desc.maxLightsPerFrame) {
        context->diagnostics.report(Severity::Error,
                                    "renderVolume: this frame already rendered "
                                    "ContextDesc.maxLightsPerFrame = %u lights; the light is "
                                    "skipped",
                                    context->desc.maxLightsPerFrame);
        return Status::InvalidState;
    }

    const bool local = light.type != LightType::Directional;
    const ShadowMapDesc* shadowDesc = shadowMap ? &shadowMapDesc : nullptr;
    detail::ShadowElement elements[kMaxShadowElements];
    const uint32_t elementCount = shadowMap ? detail::shadowElements(shadowMapDesc, elements) : 0;
    PassDesc pass;
    LightSolver solver = LightSolver::Analytic;
    if (local) {
        // Out of view: nothing recorded. Else the passes keep to the range's screen rectangle.
        // The camera-relative position and unit axis, as the light's constants carry them.
        const GpuLightConstants probe =
            detail::makeLightConstants(light, nullptr, 0, volume, context->eye);
        const Float3 position = {probe.position[0], probe.position[1], probe.position[2]};
        const Float3 axis = {probe.direction[0], probe.direction[1], probe.direction[2]};
        const lights::ScreenBounds bounds = lights::localLightBounds(
            light, context->view.viewProjection, position, axis, context->viewport);
        if (!bounds.visible) {
            if (report) report->culled = true;
            context->diagnostics.report(Severity::Debug,
                                        "renderVolume: light %u (%s): its range misses the view; "
                                        "nothing recorded",
                                        context->reportCount - 1, lightTypeName(light.type));
            return Status::Ok;
        }
        pass.bounds = bounds.rect;
        if (report) report->bounds = bounds.rect;
        solver = chooseSolver(context, light, volume, position, report);
        // The tables the solver reads, each filled once per frame before its first reader.
        const bool tables = solver == LightSolver::PointTable || solver == LightSolver::FalloffTable;
        for (const PassKind kind : {PassKind::PointLightTable, PassKind::FalloffTable}) {
            bool& recorded = kind == PassKind::PointLightTable ? context->pointTableRecorded
                                                               : context->falloffTableRecorded;
            const bool needed = kind == PassKind::PointLightTable
                                    ? tables
                                    : solver == LightSolver::FalloffTable;
            if (!needed || recorded) continue;
            PassDesc table;
            table.kind = kind;
            table.stage = TimingStage::RenderVolume;
            table.view = &context->view;
            if (Status s = record(context, cmd, table); s != Status::Ok) return s;
            recorded = true;
        }
    }

    // The fill bound in views of this frame's accumulation (VolumeDesc::fillBudget).
    const float fillBound =
        detail::fillBoundViews(volume.fillBudget, context->viewport,
                               detail::downsampleFactor(context->desc.downsample));
    // ScatteringToSceneDepth shares the first element's constants (PassDesc::shadowElement 0).
    GpuLightConstants constants =
        detail::makeLightConstants(light, shadowDesc, 0, volume, context->eye, solver,
                                   context->fillFallbackFactor, fillBound);
    if (elementCount > 0) detail::setShadowSplit(&constants, elements[0], context->viewAxis);
    pass.stage = TimingStage::RenderVolume;
    pass.view = &context->view;
    pass.light = &constants;
    pass.sceneDepth = context->sceneDepth;
    pass.lightIndex = context->lightCount++;

    // The scattering up to the scene depth counts every ray as lit, once per light (a local
    // light: over its range and cone); each element's light volume then subtracts what its
    // shadowed intervals inside its split range (cascades) or its half space (paraboloid
    // hemispheres) would have added. Those partition the ray, so no interval counts twice or is
    // lost; a cube's faces partition it by their frusta.
    pass.kind = PassKind::ScatteringToSceneDepth;
    if (Status s = record(context, cmd, pass); s != Status::Ok) return s;
    for (uint32_t i = 0; i < elementCount; ++i) {
        const detail::ShadowElement& e = elements[i];
        if (i > 0) {
            constants =
                detail::makeLightConstants(light, shadowDesc, e.index, volume, context->eye, solver,
                                           context->fillFallbackFactor, fillBound);
            detail::setShadowSplit(&constants, e, context->viewAxis);
        }
        // A cube face whose volume (its frustum, to the far plane) misses the view draws
        // nothing: skipped, classification and all.
        if (shadowMapDesc.layout == ShadowMapLayout::Cube &&
            !lights::projectiveElementVisible(
                context->view.viewProjection, constants.shadowInverseViewProjection,
                {constants.position[0], constants.position[1], constants.position[2]},
                shadowMapDesc.depth == ShadowDepth::Reversed))
            continue;
        pass.kind = PassKind::ShadowVolumeMesh;
        pass.mesh = detail::planElementVolume(shadowMapDesc, e.index, volume);
        pass.shadowMap = shadowMap;
        pass.shadowLayout = shadowMapDesc.layout;
        pass.shadowArrayLayer = e.arrayLayer;
        pass.shadowElement = e.index;
        if (Status s = record(context, cmd, pass); s != Status::Ok) return s;
    }
    return Status::Ok;
}

Status endAccumulation(Context* context, CommandList cmd) {
    if (Status s = checkState(context, FrameState::Accumulating, "endAccumulation"); s != Status::Ok)
        return s;
    if (!checkHandle(context, cmd, "endAccumulation.cmd")) return Status::InvalidArgument;
    PassDesc pass;
    pass.kind = PassKind::EndAccumulation;
    // Its MSAA resolve belongs to filter & composite (the talk's stages).
    pass.stage = TimingStage::FilterComposite;
    pass.timestampBefore = 2;
    pass.view = &context->view;
    if (Status s = record(context, cmd, pass); s != Status::Ok) return s;
    context->state = FrameState::Accumulated;
    return Status::Ok;
}

Status applyLighting(Context* context, CommandList cmd, TextureHandle sceneTarget,
                     TextureHandle sceneDepth, const PostprocessDesc& postprocess) {
    if (Status s = checkState(context, FrameState::Accumulated, "applyLighting"); s != Status::Ok)
        return s;
    Validator v(context->diagnostics);
    detail::validate(v, postprocess);
    const bool outputs = context->desc.separateOutputs;
    if (!outputs && !sceneTarget) {
        context->diagnostics.report(Severity::Error,
                                    "applyLighting.sceneTarget: must not be null (only a context "
                                    "with ContextDesc.separateOutputs may composite nothing)");
        return Status::InvalidArgument;
    }
    if (!checkHandle(context, cmd, "applyLighting.cmd") ||
        !checkHandle(context, sceneDepth, "applyLighting.sceneDepth") || !v.ok())
        return Status::InvalidArgument;

    GpuCompositeConstants constants = detail::makeCompositeConstants(
        postprocess, context->accumulationWidth, context->accumulationHeight);
    detail::setPipelineComposite(&constants, postprocess, context->desc.downsample,
                                 context->temporal);
    PassDesc pass;
    if (context->desc.temporalFilter) {
        pass.kind = PassKind::TemporalFilter;
        pass.stage = TimingStage::FilterComposite;
        pass.view = &context->view;
        pass.composite = &constants;
        if (Status s = record(context, cmd, pass); s != Status::Ok) return s;
        pass = PassDesc{};
    }
    // The last pass of the frame closes the filter & composite stage (timestamp 3).
    if (outputs) {
        pass.kind = PassKind::WriteOutputs;
        pass.stage = TimingStage::FilterComposite;
        pass.timestampAfter = sceneTarget ? kNoTimestamp : 3;
        pass.view = &context->view;
        pass.composite = &constants;
        pass.sceneDepth = sceneDepth;
        if (Status s = record(context, cmd, pass); s != Status::Ok) return s;
        pass = PassDesc{};
    }
    if (sceneTarget) {
        pass.kind = PassKind::Composite;
        pass.stage = TimingStage::FilterComposite;
        pass.timestampAfter = 3;
        pass.view = &context->view;
        pass.composite = &constants;
        pass.sceneDepth = sceneDepth;
        pass.sceneTarget = sceneTarget;
        if (Status s = record(context, cmd, pass); s != Status::Ok) return s;
    }
    if (context->desc.temporalFilter) detail::endTemporalFrame(&context->temporal);
    context->state = FrameState::Idle;
    return Status::Ok;
}

Status getOutputTextures(Context* context, OutputTextures* out) {
    if (!context || !out) return Status::InvalidArgument;
    *out = OutputTextures{};
    if (!context->desc.separateOutputs) {
        context->diagnostics.report(Severity::Error,
                                    "getOutputTextures: the context was created without "
                                    "ContextDesc.separateOutputs; it has no output textures");
        return Status::InvalidState;
    }
    *out = context->outputs;
    return Status::Ok;
}

Status getLightReports(Context* context, const LightReport** outReports, uint32_t* outCount) {
    if (!context || !outReports || !outCount) return Status::InvalidArgument;
    *outReports = context->reports;
    *outCount = context->reportCount;
    return Status::Ok;
}

Status getFrameTimings(Context* context, FrameTimings* outTimings) {
    if (!context || !outTimings) return Status::InvalidArgument;
    *outTimings = FrameTimings{};
    const BackendInterface& b = context->desc.backend;
    if (!b.readTimings) return Status::Unsupported;
    return b.readTimings(b.userData, context->resources, outTimings);
}

} // namespace tyndall
