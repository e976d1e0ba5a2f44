#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "recording_backend.h"
#include "test_viewer.h"
#include "tyndall/presets.h"
#include "tyndall/validation.h"

using namespace tyndall;
using tyndall::testing::MessageLog;
using tyndall::testing::RecordedContext;
using tyndall::testing::RecordingBackend;
using tyndall::testing::perspectiveViewer;
using tyndall::testing::projectionOf;
using tyndall::testing::toFloat4x4;

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

Float4x4 scale(float s) {
    Float4x4 m;
    m.m[0] = m.m[5] = m.m[10] = s;
    return m;
}

// The recorded context's framebuffer is 64 x 32.
const glm::dvec3 kEye(3.0, 2.0, -10.0);

ViewerDesc goodViewer(DepthConvention convention = DepthConvention::Standard) {
    return perspectiveViewer(kEye, 64, 32, convention);
}

// viewProjection with another projection than `projection` (same eye and view).
Float4x4 viewProjectionWith(const glm::dmat4& projection) {
    return toFloat4x4(projection *
                      glm::lookAtRH(kEye, kEye + glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0)));
}

MediumDesc goodMedium() {
    MediumDesc m;
    m.absorption = {0.001f, 0.001f, 0.001f};
    m.phaseTermCount = 2;
    m.phaseTerms[0] = {PhaseFunction::Rayleigh, kRayleighSeaLevel, 0.0f};
    m.phaseTerms[1] = {PhaseFunction::HenyeyGreenstein, {0.01f, 0.01f, 0.01f}, 0.6f};
    return m;
}

// Three contiguous cascades of a 64 x 64 texture (atlas: three 32 x 32 quarters; array: three
// layers), splits 0, 10, 20, unbounded.
void cascades(ShadowMapDesc& s, ShadowMapLayout layout) {
    s.layout = layout;
    s.elementCount = 3;
    const float splits[] = {0.0f, 10.0f, 20.0f, 3.0e38f};
    for (uint32_t i = 0; i < 3; ++i) {
        ShadowMapElement& e = s.elements[i];
        e = s.elements[0];
        const bool atlas = layout == ShadowMapLayout::CascadedAtlas;
        e.offsetX = atlas ? 32 * (i % 2) : 0;
        e.offsetY = atlas ? 32 * (i / 2) : 0;
        e.width = e.height = atlas ? 32 : 64;
        e.arrayLayer = atlas ? 0 : i;
        e.splitNear = splits[i];
        e.splitFar = splits[i + 1];
    }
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
        // Finite and invertible as given, but rebased to the eye (3, 2, -10) its translation column
        // reaches 1e39, beyond float (docs/hardening.md, finding 4).
        {"ViewerDesc.previousViewProjection", [](auto& v, auto&, auto&, auto&, auto&) { v.previousViewProjection = scale(1e38f); }},
        {"ViewerDesc.zNear", [](auto& v, auto&, auto&, auto&, auto&) { v.zNear = -1.0f; }},
        {"ViewerDesc.zFar", [](auto& v, auto&, auto&, auto&, auto&) { v.zFar = 0.05f; }},
        // The viewport inside the context's 64 x 32 framebuffer.
        {"ViewerDesc.viewport", [](auto& v, auto&, auto&, auto&, auto&) { v.viewport.x = 1; }},
        {"ViewerDesc.viewport", [](auto& v, auto&, auto&, auto&, auto&) { v.viewport = {60, 0, 8, 32}; }},
        {"ViewerDesc.viewport", [](auto& v, auto&, auto&, auto&, auto&) { v.viewport = {0, 0, 64, 33}; }},
        {"ViewerDesc.viewport", [](auto& v, auto&, auto&, auto&, auto&) { v.viewport = {0, 4000000000u, 64, 400000000u}; }},
        // The eye where viewProjection's clip x, y, w vanish: 1 cm off, 5e4 times the float bound.
        {"ViewerDesc.eyePosition", [](auto& v, auto&, auto&, auto&, auto&) { v.eyePosition.x += 0.01f; }},
        {"ViewerDesc.eyePosition", [](auto& v, auto&, auto&, auto&, auto&) { v.eyePosition = {0, 0, 0}; }},
        // Perspective only.
        {"ViewerDesc.projection", [](auto& v, auto&, auto&, auto&, auto&) { v.projection = toFloat4x4(glm::orthoRH_ZO(-2.0, 2.0, -1.0, 1.0, 0.1, 1000.0)); }},
        {"ViewerDesc.viewProjection", [](auto& v, auto&, auto&, auto&, auto&) { v.viewProjection = viewProjectionWith(glm::orthoRH_ZO(-2.0, 2.0, -1.0, 1.0, 0.1, 1000.0)); }},
        // The matrices against the declared convention, zNear and zFar.
        {"ViewerDesc.depthConvention", [](auto& v, auto&, auto&, auto&, auto&) { v.depthConvention = DepthConvention(4); }},
        {"ViewerDesc.projection", [](auto& v, auto&, auto&, auto&, auto&) { v.depthConvention = DepthConvention::Reversed; }},
        {"ViewerDesc.projection", [](auto& v, auto&, auto&, auto&, auto&) { v.depthConvention = DepthConvention::StandardInfinite; }},
        {"ViewerDesc.projection", [](auto& v, auto&, auto&, auto&, auto&) { v = goodViewer(DepthConvention::Reversed); v.depthConvention = DepthConvention::ReversedInfinite; }},
        {"ViewerDesc.projection", [](auto& v, auto&, auto&, auto&, auto&) { v = goodViewer(DepthConvention::ReversedInfinite); v.depthConvention = DepthConvention::Reversed; }},
        {"ViewerDesc.projection", [](auto& v, auto&, auto&, auto&, auto&) { v = goodViewer(DepthConvention::ReversedInfinite); v.depthConvention = DepthConvention::StandardInfinite; }},
        {"ViewerDesc.projection", [](auto& v, auto&, auto&, auto&, auto&) { v = goodViewer(DepthConvention::StandardInfinite); v.depthConvention = DepthConvention::Standard; }},
        {"ViewerDesc.projection", [](auto& v, auto&, auto&, auto&, auto&) { v.zNear = 0.1001f; }},
        {"ViewerDesc.projection", [](auto& v, auto&, auto&, auto&, auto&) { v.zFar = 500.0f; }},
        {"ViewerDesc.projection", [](auto& v, auto&, auto&, auto&, auto&) { v = goodViewer(DepthConvention::Reversed); v.zFar = 999.0f; }},
        {"ViewerDesc.projection", [](auto& v, auto&, auto&, auto&, auto&) { v = goodViewer(DepthConvention::ReversedInfinite); v.zNear = 0.2f; }},
        // viewProjection made with another projection than `projection`.
        {"ViewerDesc.viewProjection", [](auto& v, auto&, auto&, auto&, auto&) { v.viewProjection = viewProjectionWith(projectionOf(DepthConvention::Reversed, 60.0, 2.0, 0.1, 1000.0)); }},
        {"ViewerDesc.viewProjection", [](auto& v, auto&, auto&, auto&, auto&) { v = goodViewer(DepthConvention::ReversedInfinite); v.viewProjection = viewProjectionWith(projectionOf(DepthConvention::Reversed, 60.0, 2.0, 0.1, 1000.0)); }},
        // Distances fp32 cannot carry.
        {"ViewerDesc.zFar", [](auto& v, auto&, auto&, auto&, auto&) { v = perspectiveViewer(kEye, 64, 32, DepthConvention::Standard, 0.001, 1000.0); }},
        {"ViewerDesc.zFar", [](auto& v, auto&, auto&, auto&, auto&) { v = perspectiveViewer(kEye, 64, 32, DepthConvention::StandardInfinite, 0.001, 1000.0); }},
        {"ViewerDesc.zFar", [](auto& v, auto&, auto&, auto&, auto&) { v = goodViewer(DepthConvention::ReversedInfinite); v.zFar = 3e38f; }},
        {"MediumDesc.absorption", [](auto&, auto& m, auto&, auto&, auto&) { m.absorption.z = -0.1f; }},
        {"MediumDesc.absorption", [](auto&, auto& m, auto&, auto&, auto&) { m.absorption.x = kNaN; }},
        {"MediumDesc.phaseTermCount", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTermCount = 5; }},
        {"MediumDesc.phaseTerms[1].eccentricity", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTerms[1].eccentricity = 1.0f; }},
        {"MediumDesc.phaseTerms[1].eccentricity", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTerms[1].eccentricity = -1.5f; }},
        {"MediumDesc.phaseTerms[1].eccentricity", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTerms[1].eccentricity = 0.9995f; }},
        {"MediumDesc.phaseTerms[1].eccentricity", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTerms[1].eccentricity = -0.9995f; }},
        {"MediumDesc.phaseTerms[0].density", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTerms[0].density.y = -1e-6f; }},
        {"MediumDesc.phaseTerms[0].function", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTerms[0].function = PhaseFunction(9); }},
        // Each coefficient finite, their sum (the extinction) not.
        {"MediumDesc.phaseTerms", [](auto&, auto& m, auto&, auto&, auto&) { m.phaseTerms[0].density.x = 3e38f; m.phaseTerms[1].density.x = 3e38f; }},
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
        {"ShadowMapDesc.elements[0].splitNear", [](auto&, auto&, auto&, auto& s, auto&) { cascades(s, ShadowMapLayout::CascadedAtlas); s.elements[0].splitNear = 1.0f; }},
        {"ShadowMapDesc.elements[2].splitNear", [](auto&, auto&, auto&, auto& s, auto&) { cascades(s, ShadowMapLayout::CascadedAtlas); s.elements[2].splitNear = 25.0f; }},
        {"ShadowMapDesc.elements[1].splitFar", [](auto&, auto&, auto&, auto& s, auto&) { cascades(s, ShadowMapLayout::CascadedAtlas); s.elements[1].splitFar = 5.0f; s.elements[2].splitNear = 5.0f; }},
        {"ShadowMapDesc.elements[2].splitFar", [](auto&, auto&, auto&, auto& s, auto&) { cascades(s, ShadowMapLayout::CascadedArray); s.elements[2].splitFar = std::numeric_limits<float>::infinity(); }},
        {"ShadowMapDesc.elements[1].offsetY", [](auto&, auto&, auto&, auto& s, auto&) { cascades(s, ShadowMapLayout::CascadedAtlas); s.elements[1].offsetY = 40; }},
        {"ShadowMapDesc.elements[1].width", [](auto&, auto&, auto&, auto& s, auto&) { cascades(s, ShadowMapLayout::CascadedArray); s.elements[1].width = 32; }},
        {"ShadowMapDesc.elements[1].arrayLayer", [](auto&, auto&, auto&, auto& s, auto&) { cascades(s, ShadowMapLayout::CascadedAtlas); s.elements[1].arrayLayer = 1; }},
        {"ShadowMapDesc.elementCount", [](auto&, auto&, auto&, auto& s, auto&) { cascades(s, ShadowMapLayout::CascadedAtlas); s.elementCount = 0; }},
        {"VolumeDesc.targetRayResolution", [](auto&, auto&, auto&, auto&, auto& vol) { vol.targetRayResolution = 65.0f; }},
        {"VolumeDesc.flatTolerance", [](auto&, auto&, auto&, auto&, auto& vol) { vol.flatTolerance = -1e-6f; }},
        {"VolumeDesc.twistTolerance", [](auto&, auto&, auto&, auto&, auto& vol) { vol.twistTolerance = 1.5f; }},
        {"VolumeDesc.twistFillBudget", [](auto&, auto&, auto&, auto&, auto& vol) { vol.twistFillBudget = -1.0f; }},
        {"VolumeDesc.fillBudget", [](auto&, auto&, auto&, auto&, auto& vol) { vol.fillBudget = -1.0f; }},
        {"VolumeDesc.fillBudget", [](auto&, auto&, auto&, auto&, auto& vol) { vol.fillBudget = kNaN; }},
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

        // The checks without a context (tyndall/validation.h) are the same rule: they refuse the
        // same descriptors with the same messages.
        MessageLog direct;
        const bool accepted =
            validateViewer(viewer, 64, 32, &MessageLog::callback, &direct) == Status::Ok &&
            validateMedium(medium, &MessageLog::callback, &direct) == Status::Ok &&
            validateLight(light, &shadow, &MessageLog::callback, &direct) == Status::Ok;
        if (std::string(c.field).rfind("VolumeDesc.", 0) == 0) {
            CHECK(accepted);
        } else {
            CHECK_FALSE(accepted);
            CHECK(direct.errors == log.errors);
        }
    }
}

TEST_CASE("renderVolume refuses a light or shadow map beyond float in the camera-relative frame, "
          "as validateLightForViewer does") {
    // Each descriptor is valid alone (validateLight accepts it): only rebased to the eye, as the
    // shaders take it, does it leave float (docs/hardening.md, finding 7).
    struct Case {
        const char* name;
        const char* field;
        std::function<void(ViewerDesc&, LightDesc&, ShadowMapDesc&)> spoil;
    };
    const Case cases[] = {
        // The eye (3, 2, -10) times 1e38: the translation column reaches 1e39.
        {"rebased", "ShadowMapDesc.elements[0].viewProjection",
         [](auto&, auto&, auto& s) { s.elements[0].viewProjection = scale(1e38f); }},
        // Invertible by the scale-free test, but the inverse's entries are 5e38.
        {"inverse", "ShadowMapDesc.elements[0].viewProjection",
         [](auto&, auto&, auto& s) { s.elements[0].viewProjection = scale(2e-39f); }},
    };
    for (const Case& c : cases) {
        INFO("case " << c.name);
        RecordedContext recorded;
        REQUIRE(recorded.status == Status::Ok);
        ViewerDesc viewer = goodViewer();
        LightDesc light;
        ShadowMapDesc shadow = goodShadow();
        c.spoil(viewer, light, shadow);
        const bool unshadowed = light.type != LightType::Directional;
        const ShadowMapDesc* shadowDesc = unshadowed ? nullptr : &shadow;
        REQUIRE(validateLight(light, shadowDesc, nullptr, nullptr) == Status::Ok);

        int depth = 0, shadowTexture = 0, cmdStorage = 0;
        CommandList cmd = &cmdStorage;
        REQUIRE(beginAccumulation(recorded.context, cmd, &depth, viewer, goodMedium()) ==
                Status::Ok);
        CHECK(renderVolume(recorded.context, cmd, unshadowed ? nullptr : &shadowTexture, shadow,
                           light, presetVolume(Quality::High)) == Status::InvalidArgument);
        REQUIRE(endAccumulation(recorded.context, cmd) == Status::Ok);
        CHECK(recorded.log.mentions(c.field));
        CHECK(recorded.log.mentions("beyond float"));

        MessageLog direct;
        CHECK(validateLightForViewer(light, shadowDesc, viewer, &MessageLog::callback, &direct) ==
              Status::InvalidArgument);
        CHECK(direct.errors == recorded.log.errors);
        CHECK(direct.mentions(c.field));
    }
}

TEST_CASE("the checks without a context take a null callback and an unshadowed light") {
    LightDesc light;
    light.directional.direction = {0, 0, 0};
    CHECK(validateLight(light, nullptr, nullptr, nullptr) == Status::InvalidArgument);
    light.directional.direction = {0, -1, 0};
    CHECK(validateLight(light, nullptr, nullptr, nullptr) == Status::Ok);
    ShadowMapDesc shadow = goodShadow();
    shadow.layout = ShadowMapLayout::Cube; // a directional light cannot have one
    MessageLog log;
    CHECK(validateLight(light, &shadow, &MessageLog::callback, &log) == Status::InvalidArgument);
    CHECK_FALSE(log.errors.empty());
    CHECK(validateViewer(goodViewer(), 64, 32, nullptr, nullptr) == Status::Ok);
    // The framebuffer the viewport must fit in is the caller's.
    CHECK(validateViewer(goodViewer(), 32, 32, nullptr, nullptr) == Status::InvalidArgument);
    CHECK(validateMedium(goodMedium(), nullptr, nullptr) == Status::Ok);
}

TEST_CASE("every depth convention is accepted, also far from the origin and jittered, and its "
          "sky depth reaches the backend") {
    struct Case {
        DepthConvention convention;
        bool reversed;
    };
    const double n = 0.1, f = 1000.0;
    // The depth of view depth zFar (viewer.h), of the float zNear and zFar the descriptor holds.
    const double ratio = double(float(n)) / double(float(f));
    const double skyDepths[] = {1.0, 0.0, ratio, 1.0 - ratio};
    const Case cases[] = {{DepthConvention::Standard, false},
                          {DepthConvention::Reversed, true},
                          {DepthConvention::ReversedInfinite, true},
                          {DepthConvention::StandardInfinite, false}};
    for (const Case& c : cases)
        for (const glm::dvec3& eye : {kEye, glm::dvec3(10000.0, 1.7, 9988.0)})
            for (float jitter : {0.0f, 0.37f}) {
                INFO("convention " << int(c.convention) << ", eye x " << eye.x << ", jitter "
                                   << jitter);
                RecordedContext recorded;
                ViewerDesc viewer = perspectiveViewer(eye, 64, 32, c.convention, n, f);
                if (jitter != 0.0f) { // the engine's TAA jitter, in both matrices
                    glm::dmat4 shift(1.0);
                    shift[3][0] = 2.0 * jitter / 64.0, shift[3][1] = -2.0 * jitter / 32.0;
                    const glm::dmat4 projection =
                        shift * projectionOf(c.convention, 60.0, 2.0, n, f);
                    viewer.projection = toFloat4x4(projection);
                    const glm::dmat4 view =
                        glm::lookAtRH(eye, eye + glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0));
                    viewer.viewProjection = toFloat4x4(projection * view);
                    viewer.jitterX = jitter, viewer.jitterY = -jitter;
                }
                MediumDesc medium = goodMedium();
                medium.phaseTerms[1].eccentricity =
                    eye == kEye ? kMaxEccentricity : -kMaxEccentricity; // the largest accepted
                int depth = 0, cmd = 0;
                REQUIRE(beginAccumulation(recorded.context, &cmd, &depth, viewer, medium) ==
                        Status::Ok);
                CHECK(recorded.log.errors.empty());
                const float* params = recorded.backend.passes.back().view.depthParams;
                CHECK(params[0] == viewer.zNear);
                CHECK(params[1] == viewer.zFar);
                CHECK(params[2] == (c.reversed ? 1.0f : 0.0f));
                CHECK(params[3] == float(skyDepths[int(c.convention)]));
                REQUIRE(endAccumulation(recorded.context, &cmd) == Status::Ok);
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
        {"ContextDesc.fillFallback", Status::InvalidArgument, [](ContextDesc& d) { d.fillFallback = DownsampleMode(3); }},
        {"ContextDesc.fillFallback", Status::InvalidArgument, [](ContextDesc& d) { d.fillFallback = DownsampleMode::Half; d.msaaSamples = 4; }},
        {"ContextDesc.maxLightsPerFrame", Status::InvalidArgument, [](ContextDesc& d) { d.maxLightsPerFrame = 0; }},
        {"ContextDesc.maxLightsPerFrame", Status::InvalidArgument, [](ContextDesc& d) { d.maxLightsPerFrame = 1025; }},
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
