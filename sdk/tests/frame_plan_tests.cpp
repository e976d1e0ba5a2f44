#include <catch2/catch.hpp>

#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "frame_plan.h"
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

TEST_CASE("the heightfield mesh follows the tessellation quality unless capped") {
    ShadowMapElement e;
    e.width = 512, e.height = 256;
    VolumeDesc volume;
    volume.maxMeshResolution = 4096;
    volume.tessellationQuality = TessellationQuality::High; // two cells per texel interval
    CHECK(planShadowHeightfield(e, volume).cellsU == 2 * 511 + 2);
    CHECK(planShadowHeightfield(e, volume).cellsV == 2 * 255 + 2);
    volume.tessellationQuality = TessellationQuality::Low; // one per two
    CHECK(planShadowHeightfield(e, volume).cellsU == 256 + 2);
    volume.tessellationQuality = TessellationQuality::Medium; // a vertex on every texel centre
    MeshPlan plan = planShadowHeightfield(e, volume);
    CHECK(plan.cellsU == 513);
    CHECK(plan.cellsV == 257);
    // cells + walls (each border cell once per side) + far quad, two triangles each
    CHECK(plan.vertexCount == (513u * 257u + 2u * (513u + 257u) + 1u) * 6u);
    volume.maxMeshResolution = 64;
    plan = planShadowHeightfield(e, volume);
    CHECK(plan.cellsU == 64);
    CHECK(plan.cellsV == 64);
    volume.maxMeshResolution = 1;
    // The smallest exact mesh: a border band each side and one interior cell between them.
    CHECK(planShadowHeightfield(e, volume).cellsU == 3);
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
