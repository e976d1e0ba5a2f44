#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>

#include "recording_backend.h"
#include "tyndall/presets.h"

using namespace tyndall;
using tyndall::testing::MessageLog;
using tyndall::testing::RecordedContext;
using tyndall::testing::RecordingBackend;

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

Float4x4 scale(float s) {
    Float4x4 m;
    m.m[0] = m.m[5] = m.m[10] = s;
    return m;
}

ViewerDesc goodViewer() {
    ViewerDesc v;
    v.viewport = {0, 0, 64, 32};
    return v;
}

MediumDesc goodMedium() {
    MediumDesc m;
    m.absorption = {0.001f, 0.001f, 0.001f};
    m.phaseTermCount = 2;
    m.phaseTerms[0] = {PhaseFunction::Rayleigh, kRayleighSeaLevel, 0.0f};
    m.phaseTerms[1] = {PhaseFunction::HenyeyGreenstein, {0.01f, 0.01f, 0.01f}, 0.6f};
    return m;
}

ShadowMapDesc goodShadow() {
    ShadowMapDesc s;
    s.width = s.height = 64;
    s.elements[0].width = s.elements[0].height = 64;
    s.elements[0].viewProjection = scale(0.1f);
    return s;
}

LightDesc spotLight() {
    LightDesc l;
    l.type = LightType::Spot;
    l.local.position = {0, 5, 0};
    return l;
}

// One bad field per case; the call must fail with InvalidArgument and a message naming the field.
struct BadCase {
    const char* field;
    std::function<void(ViewerDesc&, MediumDesc&, LightDesc&, ShadowMapDesc&, VolumeDesc&)> spoil;
};

} // namespace

TEST_CASE("every bad descriptor field is rejected with its name in the message") {
    const BadCase cases[] = {
        {"ViewerDesc.projection", [](auto& v, auto&, auto&, auto&, auto&) { v.projection = scale(0.0f); }},
        {"ViewerDesc.viewProjection", [](auto& v, auto&, auto&, auto&, auto&) { v.viewProjection.m[5] = kNaN; }},
        {"ViewerDesc.eyePosition", [](auto& v, auto&, auto&, auto&, auto&) { v.eyePosition.y = kInf; }},
        {"ViewerDesc.viewport.width", [](auto& v, auto&, auto&, auto&, auto&) { v.viewport.width = 0; }},
        {"ViewerDesc.viewport.height", [](auto& v, auto&, auto&, auto&, auto&) { v.viewport.height = 0; }},
        {"ViewerDesc.jitterX", [](auto& v, auto&, auto&, auto&, auto&) { v.jitterX = 1.5f; }},
        {"ViewerDesc.jitterY", [](auto& v, auto&, auto&, auto&, auto&) { v.jitterY = kNaN; }},
        {"ViewerDesc.previousViewProjection", [](auto& v, auto&, auto&, auto&, auto&) { v.previousViewProjection = scale(0.0f); }},
        {"ViewerDesc.zNear", [](auto& v, auto&, auto&, auto&, auto&) { v.zNear = -1.0f; }},
        {"ViewerDesc.zFar", [](auto& v, auto&, auto&, auto&, auto&) { v.zFar = 0.05f; }},
        {"MediumDesc.absorption", [](auto&, auto& m, auto&, auto&, auto&) { m.absorption.z = -0.1f; }},
        {"MediumDesc.absorption", [](auto&, auto& m, auto&, auto&, auto&) { m.absorption.x = kNaN; }},
        {"MediumDesc.phaseTermCount", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTermCount = 5; }},
        {"MediumDesc.phaseTerms[1].eccentricity", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTerms[1].eccentricity = 1.0f; }},
        {"MediumDesc.phaseTerms[1].eccentricity", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTerms[1].eccentricity = -1.5f; }},
        {"MediumDesc.phaseTerms[1].eccentricity", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTerms[1].eccentricity = 0.9995f; }},
        {"MediumDesc.phaseTerms[1].eccentricity", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTerms[1].eccentricity = -0.9995f; }},
        {"MediumDesc.phaseTerms[0].density", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTerms[0].density.y = -1e-6f; }},
        {"MediumDesc.phaseTerms[0].function", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTerms[0].function = PhaseFunction(9); }},
        {"LightDesc.intensity", [](auto&, auto&, auto& l, auto&, auto&) { l.intensity.x = kInf; }},
        {"LightDesc.intensity", [](auto&, auto&, auto& l, auto&, auto&) { l.intensity.y = -2.0f; }},
        {"LightDesc.directional.direction", [](auto&, auto&, auto& l, auto&, auto&) { l.directional.direction = {0, 0, 0}; }},
        {"LightDesc.type", [](auto&, auto&, auto& l, auto&, auto&) { l.type = LightType(7); }},
        {"LightDesc.local.zFar", [](auto&, auto&, auto& l, auto&, auto&) { l = spotLight(); l.local.zFar = 0.01f; }},
        {"LightDesc.local.zNear", [](auto&, auto&, auto& l, auto&, auto&) { l = spotLight(); l.local.zNear = 0.0f; }},
        {"LightDesc.local.position", [](auto&, auto&, auto& l, auto&, auto&) { l = spotLight(); l.local.position.x = kNaN; }},
        {"LightDesc.local.attenuationFactors[2]", [](auto&, auto&, auto& l, auto&, auto&) { l = spotLight(); l.local.attenuationFactors[2] = kInf; }},
        {"LightDesc.spot.cosOuter", [](auto&, auto&, auto& l, auto&, auto&) { l = spotLight(); l.spot.cosOuter = 1.0f; }},
        {"LightDesc.spot.falloffPower", [](auto&, auto&, auto& l, auto&, auto&) { l = spotLight(); l.spot.falloff = SpotFalloffMode::Variable; l.spot.falloffPower = 0.0f; }},
        {"ShadowMapDesc.width", [](auto&, auto&, auto&, auto& s, auto&) { s.width = 0; }},
        {"ShadowMapDesc.elements[0].height", [](auto&, auto&, auto&, auto& s, auto&) { s.elements[0].height = 0; }},
        {"ShadowMapDesc.elementCount", [](auto&, auto&, auto&, auto& s, auto&) { s.layout = ShadowMapLayout::CascadedArray; s.elementCount = 5; }},
        {"ShadowMapDesc.elementCount", [](auto&, auto&, auto&, auto& s, auto&) { s.layout = ShadowMapLayout::Cube; s.elementCount = 4; }},
        {"ShadowMapDesc.elementCount", [](auto&, auto&, auto&, auto& s, auto&) { s.elementCount = 0; }},
        {"ShadowMapDesc.elements[0].viewProjection", [](auto&, auto&, auto&, auto& s, auto&) { s.elements[0].viewProjection = scale(0.0f); }},
        {"ShadowMapDesc.elements[0].offsetX", [](auto&, auto&, auto&, auto& s, auto&) { s.elements[0].offsetX = 1; }},
        {"ShadowMapDesc.elements[0].arrayLayer", [](auto&, auto&, auto&, auto& s, auto&) { s.elements[0].arrayLayer = 2; }},
        {"ShadowMapDesc.layout", [](auto&, auto&, auto&, auto& s, auto&) { s.layout = ShadowMapLayout(11); }},
        {"VolumeDesc.targetRayResolution", [](auto&, auto&, auto&, auto&, auto& vol) { vol.targetRayResolution = 65.0f; }},
        {"VolumeDesc.flatTolerance", [](auto&, auto&, auto&, auto&, auto& vol) { vol.flatTolerance = -1e-6f; }},
        {"VolumeDesc.maxMeshResolution", [](auto&, auto&, auto&, auto&, auto& vol) { vol.maxMeshResolution = 0; }},
        {"VolumeDesc.maxMeshResolution", [](auto&, auto&, auto&, auto&, auto& vol) { vol.maxMeshResolution = kMaxVolumeMeshCells + 1; }},
        {"VolumeDesc.depthBias", [](auto&, auto&, auto&, auto&, auto& vol) { vol.depthBias = kNaN; }},
        {"VolumeDesc.depthBias", [](auto&, auto&, auto&, auto&, auto& vol) { vol.depthBias = -0.01f; }},
    };

    for (const BadCase& c : cases) {
        INFO("field " << c.field);
        RecordedContext recorded;
        REQUIRE(recorded.status == Status::Ok);
        Context* ctx = recorded.context;
        RecordingBackend& backend = recorded.backend;
        MessageLog& log = recorded.log;

        ViewerDesc viewer = goodViewer();
        MediumDesc medium = goodMedium();
        LightDesc light;
        ShadowMapDesc shadow = goodShadow();
        VolumeDesc volume = presetVolume(Quality::High);
        c.spoil(viewer, medium, light, shadow, volume);

        int depth = 0, shadowTexture = 0, cmdStorage = 0;
        CommandList cmd = &cmdStorage;
        Status status = beginAccumulation(ctx, cmd, &depth, viewer, medium);
        if (status == Status::Ok) {
            status = renderVolume(ctx, cmd, &shadowTexture, shadow, light, volume);
            REQUIRE(endAccumulation(ctx, cmd) == Status::Ok);
        }
        CHECK(status == Status::InvalidArgument);
        CHECK(log.mentions(c.field));
        // Validation happens before recording: a rejected call records nothing of its own.
        const size_t passCount = backend.passes.size();
        CHECK((passCount == 0 || passCount == 2)); // begin + end when renderVolume was the bad call
    }
}

TEST_CASE("bad postprocess fields are rejected by name") {
    struct Case {
        const char* field;
        std::function<void(PostprocessDesc&)> spoil;
    } cases[] = {
        {"PostprocessDesc.temporalFactor", [](PostprocessDesc& p) { p.temporalFactor = 1.0f; }},
        {"PostprocessDesc.filterThreshold", [](PostprocessDesc& p) { p.filterThreshold = 0.0f; }},
        {"PostprocessDesc.blendFactor", [](PostprocessDesc& p) { p.blendFactor = 1.5f; }},
        {"PostprocessDesc.fogLight", [](PostprocessDesc& p) { p.fog = true; p.fogLight.z = kNaN; }},
        {"PostprocessDesc.upsampleQuality", [](PostprocessDesc& p) { p.upsampleQuality = UpsampleQuality(8); }},
    };
    for (const Case& c : cases) {
        INFO("field " << c.field);
        RecordedContext recorded;
        REQUIRE(recorded.status == Status::Ok);
        Context* ctx = recorded.context;
        MessageLog& log = recorded.log;
        int depth = 0, target = 0, cmdStorage = 0;
        REQUIRE(beginAccumulation(ctx, &cmdStorage, &depth, goodViewer(), goodMedium()) == Status::Ok);
        REQUIRE(endAccumulation(ctx, &cmdStorage) == Status::Ok);
        PostprocessDesc post = presetPostprocess(Quality::High);
        c.spoil(post);
        CHECK(applyLighting(ctx, &cmdStorage, &target, &depth, post) == Status::InvalidArgument);
        CHECK(log.mentions(c.field));
    }
}

TEST_CASE("bad context descriptors are rejected by name") {
    struct Case {
        const char* field;
        Status expected;
        std::function<void(ContextDesc&)> spoil;
    } cases[] = {
        {"ContextDesc.framebufferWidth", Status::InvalidArgument, [](ContextDesc& d) { d.framebufferWidth = 0; }},
        {"ContextDesc.framebufferHeight", Status::InvalidArgument, [](ContextDesc& d) { d.framebufferHeight = 20000; }},
        {"ContextDesc.msaaSamples", Status::InvalidArgument, [](ContextDesc& d) { d.msaaSamples = 3; }},
        {"ContextDesc.allocator", Status::InvalidArgument, [](ContextDesc& d) { d.allocator.free = [](void*, void*) {}; }},
        {"ContextDesc.headerVersion", Status::VersionMismatch, [](ContextDesc& d) { d.headerVersion = TYNDALL_MAKE_VERSION(7, 0, 0); }},
        {"ContextDesc.backend.version", Status::VersionMismatch, [](ContextDesc& d) { d.backend.version = 99; }},
        {"ContextDesc.backend.recordPass", Status::InvalidArgument, [](ContextDesc& d) { d.backend.recordPass = nullptr; }},
        {"ContextDesc.backend.createResources", Status::InvalidArgument, [](ContextDesc& d) { d.backend.createResources = nullptr; }},
    };
    for (const Case& c : cases) {
        INFO("field " << c.field);
        RecordingBackend backend;
        MessageLog log;
        ContextDesc desc = presetContext(Quality::Low, 64, 32);
        desc.backend = backend.table();
        desc.messageCallback = &MessageLog::callback;
        desc.messageUserData = &log;
        c.spoil(desc);
        Context* ctx = reinterpret_cast<Context*>(&log); // must be overwritten with null
        CHECK(createContext(desc, &ctx) == c.expected);
        CHECK(ctx == nullptr);
        CHECK(log.mentions(c.field));
        CHECK_FALSE(backend.created);
    }
}
