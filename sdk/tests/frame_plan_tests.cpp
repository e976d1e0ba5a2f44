#include <catch2/catch.hpp>

#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "frame_plan.h"
#include "tyndall/presets.h"
#include "volume/light_volume_plan.h"
#include "validation.h"

using namespace tyndall;
using namespace tyndall::detail;

namespace {

Float4x4 fromGlm(const glm::mat4& m) {
    Float4x4 out;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out.m[c * 4 + r] = m[c][r];
    return out;
}

// One 512² orthographic element (a sun's), 100 m across and 200 m deep.
ShadowMapDesc orthographicShadow512() {
    ShadowMapDesc shadow;
    shadow.width = shadow.height = 512;
    shadow.elements[0].width = shadow.elements[0].height = 512;
    shadow.elements[0].viewProjection = fromGlm(glm::orthoRH_ZO(-50.0f, 50.0f, -50.0f, 50.0f,
                                                                0.0f, 200.0f));
    return shadow;
}

} // namespace

TEST_CASE("view constants carry the inverse and the medium's extinction") {
    const glm::mat4 proj = glm::perspectiveRH_ZO(glm::radians(60.0f), 2.0f, 0.1f, 500.0f);
    const glm::mat4 view = glm::lookAtRH(glm::vec3(3, 2, -10), glm::vec3(0, 2, 0), glm::vec3(0, 1, 0));
    ViewerDesc viewer;
    viewer.projection = fromGlm(proj);
    viewer.viewProjection = fromGlm(proj * view);
    viewer.eyePosition = {3, 2, -10};
    viewer.viewport = {0, 0, 320, 160};
    MediumDesc medium;
    medium.absorption = {0.1f, 0.2f, 0.3f};
    medium.phaseTermCount = 1;
    medium.phaseTerms[0] = {PhaseFunction::MieHazy, {0.5f, 0.25f, 0.125f}, 0.0f};
    const GpuViewConstants c = makeViewConstants(viewer, medium);
    glm::mat4 vp, inv;
    for (int i = 0; i < 16; ++i) vp[i / 4][i % 4] = c.viewProjection[i], inv[i / 4][i % 4] = c.inverseViewProjection[i];
    const glm::mat4 identity = vp * inv;
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) CHECK(identity[col][row] == Approx(col == row ? 1.0f : 0.0f).margin(1e-4));
    CHECK(c.extinction[0] == Approx(0.6f));
    CHECK(c.extinction[2] == Approx(0.425f));
    CHECK(c.phaseScattering[0][3] == float(PhaseFunction::MieHazy));
    CHECK(c.mediumParams[0] == 1.0f);
}

TEST_CASE("constants are camera-relative, so fp32 keeps its precision far from the origin") {
    // A camera 10 km from the origin looking at a point 20 m ahead.
    const glm::dvec3 eye(10000.0, 1.7, 9988.0), target(10000.0, 6.0, 10030.0);
    const glm::mat4 proj = glm::perspectiveRH_ZO(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 500.0f);
    const glm::mat4 view = glm::lookAtRH(glm::vec3(eye), glm::vec3(target), glm::vec3(0, 1, 0));
    ViewerDesc viewer;
    viewer.projection = fromGlm(proj);
    viewer.viewProjection = fromGlm(proj * view);
    viewer.eyePosition = {float(eye.x), float(eye.y), float(eye.z)};
    viewer.viewport = {0, 0, 320, 180};
    const GpuViewConstants c = makeViewConstants(viewer, MediumDesc{});
    CHECK(c.eyePosition[0] == 0.0f);
    CHECK(c.eyePosition[2] == 0.0f);
    glm::dmat4 inv;
    for (int i = 0; i < 16; ++i) inv[i / 4][i % 4] = c.inverseViewProjection[i];
    // A point 20 m ahead, projected with the engine's own float matrix, un-projected with the
    // float camera-relative inverse: it must land where the double-precision inverse of that same
    // matrix puts it, minus the eye. Float world coordinates near 1e4 carry ~1 mm of rounding
    // each; the relative frame keeps the result to float precision of its clip-space terms.
    glm::dmat4 given;
    for (int i = 0; i < 16; ++i) given[i / 4][i % 4] = viewer.viewProjection.m[i];
    const glm::dvec3 axis = glm::normalize(target - eye);
    const glm::dvec4 clip = given * glm::dvec4(eye + 20.0 * axis, 1.0);
    const glm::dvec4 ndc = clip / clip.w;
    const glm::dvec4 exact = glm::inverse(given) * ndc;
    const glm::dvec3 eyeF(viewer.eyePosition.x, viewer.eyePosition.y, viewer.eyePosition.z);
    const glm::dvec3 expectedPoint = glm::dvec3(exact) / exact.w - eyeF;
    const glm::dvec4 rel = inv * ndc;
    const glm::dvec3 point = glm::dvec3(rel) / rel.w;
    // Depth maps to distance with slope d²/near, so float rounding of the inverse (2^-24 relative)
    // moves the point by ~d²/near·2^-24 = 0.24 mm at 20 m; allow 4 such ulps.
    const double d = 20.0, ulpBound = 4.0 * d * d / 0.1 * std::ldexp(1.0, -24);
    CHECK(glm::length(point - expectedPoint) < ulpBound);

    // A light's shadow element rebased the same way: camera-relative point → the same clip.
    ShadowMapDesc shadow;
    shadow.width = shadow.height = 512;
    shadow.elements[0].width = shadow.elements[0].height = 512;
    const glm::mat4 lightView = glm::lookAtRH(glm::vec3(eye + glm::dvec3(0, 100, 0)), glm::vec3(eye),
                                              glm::vec3(0, 0, 1));
    const glm::mat4 lightProj = glm::orthoRH_ZO(-50.0f, 50.0f, -50.0f, 50.0f, 0.0f, 200.0f);
    shadow.elements[0].viewProjection = fromGlm(lightProj * lightView);
    LightDesc light;
    const GpuLightConstants l = makeLightConstants(light, &shadow, 0, VolumeDesc{}, viewer.eyePosition);
    glm::dmat4 shadowRel;
    for (int i = 0; i < 16; ++i) shadowRel[i / 4][i % 4] = l.shadowViewProjection[i];
    const glm::dvec3 offset(3.0, -1.5, 12.0);
    const glm::dvec4 expected = glm::dmat4(lightProj) * glm::dmat4(lightView) *
                                glm::dvec4(glm::dvec3(viewer.eyePosition.x, viewer.eyePosition.y,
                                                      viewer.eyePosition.z) + offset, 1.0);
    const glm::dvec4 got = shadowRel * glm::dvec4(offset, 1.0);
    CHECK(glm::length(glm::dvec3(got - expected)) < 1e-5);
}

TEST_CASE("the light-volume grid follows the tessellation quality unless capped") {
    ShadowMapElement e;
    e.width = 512, e.height = 256;
    VolumeDesc volume;
    // Two cells per texel interval, and the doubled border line that puts the even lines on
    // the centres.
    volume.tessellationQuality = TessellationQuality::High;
    CHECK(planLightVolume(e, volume).cellsU == 2 * 511 + 3);
    CHECK(planLightVolume(e, volume).cellsV == 2 * 255 + 3);
    volume.tessellationQuality = TessellationQuality::Low; // a line on every other centre
    CHECK(planLightVolume(e, volume).cellsU == 256 + 2);   // 255.5 intervals of 2, rounded up
    volume.tessellationQuality = TessellationQuality::Medium; // a line on every texel centre
    MeshPlan plan = planLightVolume(e, volume);
    CHECK(plan.mesh == VolumeMesh::TiledHeightfield);
    CHECK(plan.cellsU == 513);
    CHECK(plan.cellsV == 257);
    CHECK(plan.tilesU == (513 + kVolumeTileCells - 1) / kVolumeTileCells);
    CHECK(plan.tilesV == (257 + kVolumeTileCells - 1) / kVolumeTileCells);
    // A cap doubles the stride until the grid fits: 511 intervals / 8 = 64 cells, + 2 borders.
    volume.maxMeshResolution = 100;
    plan = planLightVolume(e, volume);
    CHECK(plan.strideNumerator == 8);
    CHECK(plan.strideDenominator == 1);
    CHECK(plan.cellsU == 64 + 2);
    CHECK(plan.cellsU <= 100);
    volume.maxMeshResolution = 1;
    // The smallest exact mesh: a border band each side and one interior cell between them.
    CHECK(planLightVolume(e, volume).cellsU == 3);
}

TEST_CASE("every preset puts the grid lines it promises on texel centres, 256² to 4096²") {
    // Where a preset's stride is whole, every interior line must be a texel centre; with a half
    // stride (High, Ultra) every even one is, so that the tiles drawn at level 1 (every other
    // line, twistTolerance) keep to the centres, and the odd ones lie midway. The last interior
    // line is the last centre, so the border band is exactly the edge-clamped half texel. This
    // is the property the old caps broke for power-of-two maps (2048² at High resampled
    // off-centre).
    for (uint32_t texels = 256; texels <= 4096; texels *= 2) {
        for (Quality q : {Quality::Low, Quality::Medium, Quality::High, Quality::Ultra}) {
            ShadowMapElement e;
            e.width = e.height = texels;
            const VolumeDesc volume = presetVolume(q);
            const MeshPlan plan = planLightVolume(e, volume);
            INFO(texels << "² at " << toString(q));
            REQUIRE(plan.cellsU <= kMaxVolumeMeshCells);
            const uint32_t promisedDenominator =
                volume.tessellationQuality == TessellationQuality::High ? 2 : 1;
            const uint32_t promisedNumerator =
                volume.tessellationQuality == TessellationQuality::Low ? 2 : 1;
            CHECK(plan.strideDenominator == promisedDenominator);
            CHECK(plan.strideNumerator == promisedNumerator);
            uint32_t centres = 0;
            for (uint32_t line = plan.strideDenominator; line < plan.cellsU; ++line) {
                uint32_t n = 0, d = 1;
                gridLinePosition(plan, line, texels, &n, &d);
                const bool centre = n % d == 0;
                centres += centre ? 1 : 0;
                if (plan.strideDenominator == 1) CHECK(centre);
                if (plan.strideDenominator == 2) CHECK(centre == (line % 2 == 0));
                CHECK(n <= (texels - 1) * d);
            }
            uint32_t n = 0, d = 1;
            gridLinePosition(plan, plan.cellsU - 1, texels, &n, &d);
            CHECK(n == (texels - 1) * d); // the last interior line is the last centre
            // Medium and finer: every texel centre carries a line.
            if (plan.strideNumerator == 1) CHECK(centres == texels);
        }
    }
}

TEST_CASE("orientation follows the handedness of the shadow element's clip → world map") {
    const glm::mat4 ortho = glm::orthoRH_ZO(-10.0f, 10.0f, -10.0f, 10.0f, 0.0f, 100.0f);
    const glm::mat4 view = glm::lookAtRH(glm::vec3(0, 50, 0), glm::vec3(0), glm::vec3(0, 0, 1));
    const Float4x4 inv = inverse(fromGlm(ortho * view));
    const float sign = shadowOrientation(inv);
    glm::mat4 mirrored = ortho * view;
    mirrored = glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1)) * mirrored; // flips handedness
    CHECK(shadowOrientation(inverse(fromGlm(mirrored))) == -sign);
    // lookAt is a rotation and orthoRH_ZO scales z by -1/depth: clip → world reverses handedness.
    CHECK(sign == -1.0f);
}

TEST_CASE("singular and scale-free matrices are told apart") {
    Float4x4 tiny;
    tiny.m[0] = tiny.m[5] = tiny.m[10] = 1e-6f; // a valid but small scale
    CHECK(determinantRatio(tiny) > kSingularRatio);
    Float4x4 rankDeficient;
    rankDeficient.m[10] = 0.0f;
    CHECK(determinantRatio(rankDeficient) <= kSingularRatio);
    const glm::mat4 far = glm::translate(glm::mat4(1.0f), glm::vec3(1e4f, 0, 1e4f)); // 10 km away
    CHECK(determinantRatio(fromGlm(far)) > kSingularRatio);
}

TEST_CASE("the twist rule and its fill budget reach the light constants where the grid has midpoints") {
    // backend.h (GpuLightConstants::meshRefine): x = twistTolerance on a half-texel grid of a
    // projective element, else 0; y = twistFillBudget in views, kUnlimitedFillBudget for 0.
    const ShadowMapDesc shadow = orthographicShadow512();
    LightDesc light;
    VolumeDesc volume;
    volume.tessellationQuality = TessellationQuality::High;
    volume.twistTolerance = 0.1f;
    GpuLightConstants l = makeLightConstants(light, &shadow, 0, volume, Float3{});
    CHECK(l.meshRefine[0] == 0.1f);
    CHECK(l.meshRefine[1] == kUnlimitedFillBudget);
    volume.twistFillBudget = 8.0f;
    l = makeLightConstants(light, &shadow, 0, volume, Float3{});
    CHECK(l.meshRefine[1] == 8.0f);
    // A texel-centre grid has no midpoints to leave out: the rule is off.
    volume.tessellationQuality = TessellationQuality::Medium;
    l = makeLightConstants(light, &shadow, 0, volume, Float3{});
    CHECK(l.meshRefine[0] == 0.0f);
    // Nor does a cap that doubles High's stride to whole texels.
    volume.tessellationQuality = TessellationQuality::High;
    volume.maxMeshResolution = 600;
    l = makeLightConstants(light, &shadow, 0, volume, Float3{});
    CHECK(l.meshRefine[0] == 0.0f);
}

TEST_CASE("the fill bound reaches a directional light's constants in views of the accumulation") {
    // backend.h: meshRefine.z = the bound in views (kUnlimitedFillBudget for none), w = the
    // fallback's factor; VolumeDesc::fillBudget is in millions of fragments, so the views are
    // fillBudget · 1e6 over the viewport's pixels at the accumulation's resolution.
    Viewport viewport;
    viewport.width = 1920;
    viewport.height = 1080;
    CHECK(fillBoundViews(32.0f, viewport, 1) == Approx(32e6 / (1920.0 * 1080.0)));
    CHECK(fillBoundViews(32.0f, viewport, 2) == Approx(32e6 / (960.0 * 540.0)));
    CHECK(fillBoundViews(0.0f, viewport, 1) == 0.0f);
    const ShadowMapDesc shadow = orthographicShadow512();
    LightDesc light;
    VolumeDesc volume;
    GpuLightConstants l = makeLightConstants(light, &shadow, 0, volume, Float3{},
                                             LightSolver::Analytic, 4, 15.0f);
    CHECK(l.meshRefine[2] == 15.0f);
    CHECK(l.meshRefine[3] == 4.0f);
    // No fallback to draw into, or no bound: none.
    l = makeLightConstants(light, &shadow, 0, volume, Float3{}, LightSolver::Analytic, 1, 15.0f);
    CHECK(l.meshRefine[2] == kUnlimitedFillBudget);
    CHECK(l.meshRefine[3] == 1.0f);
    l = makeLightConstants(light, &shadow, 0, volume, Float3{}, LightSolver::Analytic, 4, 0.0f);
    CHECK(l.meshRefine[2] == kUnlimitedFillBudget);
    // Cascades: none (the scene term the bound moves is the whole light's, the decision each
    // element's).
    ShadowMapDesc cascades = shadow;
    cascades.layout = ShadowMapLayout::CascadedAtlas;
    l = makeLightConstants(light, &cascades, 0, volume, Float3{}, LightSolver::Analytic, 4, 15.0f);
    CHECK(l.meshRefine[2] == kUnlimitedFillBudget);
    // A local light: none either (its volume has no fallback path).
    LightDesc spot;
    spot.type = LightType::Spot;
    spot.local.zNear = 0.1f;
    spot.local.zFar = 100.0f;
    spot.spot.cosOuter = 0.5f;
    spot.spot.direction = {0.0f, -1.0f, 0.0f};
    l = makeLightConstants(spot, &shadow, 0, volume, Float3{}, LightSolver::Numerical, 4, 15.0f);
    CHECK(l.meshRefine[2] == kUnlimitedFillBudget);
}

TEST_CASE("a dual-paraboloid element under the twist rule gets the texel-centre quality's grid") {
    // The rule cannot judge a paraboloid's tiles (meshRefine.x is 0 there), so High with the rule
    // must not draw it at High's density everywhere: it gets Medium's grid (a paraboloid's cells
    // are half as wide as its quality's: 1/2 texel), and without the rule High's (1/4).
    ShadowMapDesc paraboloid;
    paraboloid.layout = ShadowMapLayout::DualParaboloid;
    paraboloid.elementCount = 2;
    paraboloid.width = 256;
    paraboloid.height = 128;
    for (uint32_t i = 0; i < 2; ++i) {
        paraboloid.elements[i].width = paraboloid.elements[i].height = 128;
        paraboloid.elements[i].offsetX = 128 * i;
    }
    VolumeDesc volume;
    volume.tessellationQuality = TessellationQuality::High;
    CHECK(planElementVolume(paraboloid, 0, volume).strideDenominator == 4);
    volume.twistTolerance = 0.1f;
    const MeshPlan ruled = planElementVolume(paraboloid, 0, volume);
    volume.twistTolerance = 0.0f;
    volume.tessellationQuality = TessellationQuality::Medium;
    const MeshPlan medium = planElementVolume(paraboloid, 0, volume);
    CHECK(ruled.strideDenominator == 2);
    CHECK(ruled.cellsU == medium.cellsU);
    CHECK(ruled.cellsV == medium.cellsV);
}
