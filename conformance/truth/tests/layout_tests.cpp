// Every shadow layout under canonical visibility: an omni light's baked cube and paraboloid maps
// and a spot light's perspective map against analytic visibility away from texel-scale edges;
// cascades against a single map holding the same exact content (a plane across the light, which
// bilinear filtering reproduces at any resolution) and against the closed form; and heavily
// overlapping cascades holding one map's texels, which must give that map's result (no interval
// counted twice or lost at a split).
#include <algorithm>
#include <random>
#include <vector>

#include <glm/glm.hpp>

#include "test_support.h"
#include "visibility_agreement.h"
#include "tyndall/scene/baker.h"
#include "tyndall/scene/scene.h"

using namespace truth_test;

namespace {

glm::dmat4 toGlm(const Float4x4& m) {
    glm::dmat4 r;
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row)
            r[c][row] = m.m[c * 4 + row];
    return r;
}

scene::Scene omniScene(ShadowMapLayout layout, ShadowDepth depth) {
    scene::Scene s;
    s.planes.push_back(scene::Plane{});
    scene::Box a;
    a.min = {-2.0f, 0.0f, -1.0f};
    a.max = {-0.5f, 3.0f, 1.5f};
    scene::Box b;
    b.min = {1.0f, 1.0f, -2.5f};
    b.max = {3.5f, 1.6f, -0.5f};
    scene::Box roof; // above the light: the +y face and the upper hemisphere see it
    roof.min = {-1.0f, 6.0f, -1.0f};
    roof.max = {2.0f, 6.5f, 3.0f};
    s.boxes = {a, b, roof};
    scene::Sphere ball;
    ball.centre = {1.5f, 2.5f, 2.0f};
    ball.radius = 1.0f;
    s.spheres.push_back(ball);
    scene::SceneLight lamp;
    lamp.light.type = LightType::Omni;
    lamp.light.local.position = {0.3f, 4.5f, 0.2f};
    lamp.light.local.zNear = 0.2f;
    lamp.light.local.zFar = 20.0f;
    lamp.shadow.layout = layout;
    lamp.shadow.depth = depth;
    lamp.shadow.resolution = 256;
    s.lights.push_back(lamp);
    return s;
}

} // namespace

TEST_CASE("an omni light's cube and paraboloid maps agree with analytic visibility off the edges",
          "[layouts]") {
    for (const ShadowMapLayout layout : {ShadowMapLayout::Cube, ShadowMapLayout::DualParaboloid})
        for (const ShadowDepth depthMode : {ShadowDepth::Standard, ShadowDepth::Reversed}) {
            INFO("layout " << int(layout) << " depth " << int(depthMode));
            const scene::Scene s = omniScene(layout, depthMode);
            const scene::BakedScene baked = scene::bake(s, 2);
            const scene::BakedLight& bl = baked.lights[0];
            REQUIRE(bl.shadowDesc.layout == layout);
            truth::LightInput light;
            light.light = s.lights[0].light;
            light.visibility = truth::Visibility::ShadowMap;
            light.shadowMap = &bl.shadowMap;
            light.shadowDesc = bl.shadowDesc;
            light.depthBias = 1e-4f;
            const glm::dvec3 position(0.3, 4.5, 0.2);
            // A texel spans at most 4/W radians (the paraboloid's pole; a cube face's centre:
            // 2/W): points within two of them, across or along the direction to the light, of a
            // visibility change are skipped.
            const double texelAngle = 4.0 / 256.0;
            auto analytic = [&](const glm::dvec3& p) {
                return scene::analyticallyLit(s, s.lights[0],
                                              {float(p.x), float(p.y), float(p.z)});
            };
            std::mt19937 rng(11);
            std::uniform_real_distribution<double> x(-6.0, 6.0), y(0.0, 8.0);
            truth_test::Agreement agreement;
            for (int k = 0; k < 20000; ++k) {
                const glm::dvec3 p(x(rng), y(rng), x(rng));
                const glm::dvec3 d = p - position;
                const double r = glm::length(d);
                if (r < 1.0) continue;
                const glm::dvec3 radial = d / r;
                const glm::dvec3 u = glm::normalize(glm::cross(
                    radial, std::fabs(radial.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0)));
                const glm::dvec3 v = glm::cross(radial, u);
                const double step = 2.0 * texelAngle * r;
                const glm::dvec3 offsets[] = {u * step,  -u * step, v * step,
                                              -v * step, radial * step, -radial * step};
                agreement.sample(light, p, offsets, analytic);
            }
            INFO("lit " << agreement.lit << " dark " << agreement.dark << " skipped "
                    << agreement.skipped);
            CHECK(agreement.lit > 2000);
            CHECK(agreement.dark > 2000);
            CHECK(agreement.skipped < 6000);
        }
}

TEST_CASE("a spot light's perspective map agrees with analytic visibility inside its cone",
          "[layouts]") {
    for (const ShadowDepth depthMode : {ShadowDepth::Standard, ShadowDepth::Reversed}) {
        scene::Scene s = omniScene(ShadowMapLayout::Single, depthMode);
        scene::SceneLight& spot = s.lights[0];
        spot.light.type = LightType::Spot;
        spot.light.spot.direction = {0.1f, -1.0f, 0.05f};
        spot.light.spot.cosOuter = 0.6f;
        const scene::BakedScene baked = scene::bake(s, 2);
        const scene::BakedLight& bl = baked.lights[0];
        REQUIRE(bl.shadowDesc.layout == ShadowMapLayout::Single);
        truth::LightInput light;
        light.light = spot.light;
        light.visibility = truth::Visibility::ShadowMap;
        light.shadowMap = &bl.shadowMap;
        light.shadowDesc = bl.shadowDesc;
        light.depthBias = 1e-4f;
        const glm::dvec3 position(0.3, 4.5, 0.2);
        const glm::dvec3 axis = glm::normalize(glm::dvec3(0.1, -1.0, 0.05));
        // The frustum's half-angle is atan(4/3·(1 + 4/256)) ≈ 53.5°: a texel spans at most
        // 2·tan(53.5°)/256 ≈ 0.0106 radians (at the centre, where dθ = d(tan θ)).
        const double texelAngle = 2.0 * (4.0 / 3.0) * (1.0 + 4.0 / 256.0) / 256.0;
        auto analytic = [&](const glm::dvec3& p) {
            return scene::analyticallyLit(s, spot, {float(p.x), float(p.y), float(p.z)});
        };
        std::mt19937 rng(13);
        std::uniform_real_distribution<double> x(-6.0, 6.0), y(0.0, 8.0);
        truth_test::Agreement agreement;
        for (int k = 0; k < 40000; ++k) {
            const glm::dvec3 p(x(rng), y(rng), x(rng));
            const glm::dvec3 d = p - position;
            const double r = glm::length(d);
            // Inside the cone (cos > 0.62, clear of its rim by more than two texels) only.
            if (r < 1.0 || glm::dot(d, axis) < 0.62 * r) continue;
            const glm::dvec3 radial = d / r;
            const glm::dvec3 u = glm::normalize(glm::cross(radial, glm::dvec3(1, 0, 0)));
            const glm::dvec3 v = glm::cross(radial, u);
            const double step = 2.0 * texelAngle * r;
            const glm::dvec3 offsets[] = {u * step,  -u * step, v * step,
                                          -v * step, radial * step, -radial * step};
            agreement.sample(light, p, offsets, analytic);
        }
        INFO("lit " << agreement.lit << " dark " << agreement.dark << " skipped "
                    << agreement.skipped);
        CHECK(agreement.lit > 1000);
        CHECK(agreement.dark > 1000);
    }
}

namespace {

// A camera over an empty world (every pixel sees the sky at zFar), a sun, and shadow maps of the
// scene's layouts whose texels hold a plane across the light.
struct PlaneCase {
    scene::Scene scene;
    scene::BakedScene baked;
    glm::dvec3 direction; // unit, propagation
    double offset = 0.0;  // the occluding plane: dot(direction, p) = offset; beyond it is dark
};

PlaneCase planeCase() {
    PlaneCase c;
    scene::Scene& s = c.scene;
    s.camera.eye = {0.0f, 2.0f, -10.0f};
    s.camera.target = {0.0f, 2.0f, 0.0f};
    s.camera.width = 40;
    s.camera.height = 24;
    s.camera.zNear = 0.1f;
    s.camera.zFar = 80.0f;
    s.medium = isotropicMedium({0.02f, 0.02f, 0.02f}, {0.005f, 0.005f, 0.005f});
    scene::SceneLight sun;
    sun.light.directional.direction = {0.3f, -1.0f, 0.2f};
    sun.shadow.centre = {0.0f, 2.0f, 30.0f};
    sun.shadow.halfExtent = 120.0f;
    sun.shadow.depthRange = 400.0f;
    sun.shadow.resolution = 16;
    s.lights.push_back(sun);
    c.baked = scene::bake(s, 1);
    c.direction = glm::normalize(glm::dvec3(0.3, -1.0, 0.2));
    c.offset = glm::dot(c.direction, glm::dvec3(0.0, 2.0, 20.0));
    return c;
}

// The layout's map with each texel the plane's depth along its own ray in its element's float
// matrix, clamped to [0, 1]: affine in the texel's position, so bilinearly exact.
image::Image planeMap(const PlaneCase& c, const ShadowMapDesc& desc) {
    uint32_t layers = 1;
    for (uint32_t e = 0; e < desc.elementCount; ++e)
        layers = std::max(layers, desc.elements[e].arrayLayer + 1);
    image::Image map(desc.width, desc.height * layers, 1, 1.0f);
    for (uint32_t e = 0; e < desc.elementCount; ++e) {
        const ShadowMapElement& el = desc.elements[e];
        const glm::dmat4 vp = toGlm(el.viewProjection), inverse = glm::inverse(vp);
        for (uint32_t j = 0; j < el.height; ++j)
            for (uint32_t i = 0; i < el.width; ++i) {
                const double x = (i + 0.5) / el.width * 2.0 - 1.0;
                const double y = (j + 0.5) / el.height * 2.0 - 1.0;
                const glm::dvec4 h0 = inverse * glm::dvec4(x, y, 0.0, 1.0);
                const glm::dvec4 h1 = inverse * glm::dvec4(x, y, 1.0, 1.0);
                const glm::dvec3 p0 = glm::dvec3(h0) / h0.w, p1 = glm::dvec3(h1) / h1.w;
                const double a = glm::dot(c.direction, p0), b = glm::dot(c.direction, p1);
                const double z = std::clamp((c.offset - a) / (b - a), 0.0, 1.0);
                map.at(el.offsetX + i, el.arrayLayer * desc.height + el.offsetY + j) = float(z);
            }
    }
    return map;
}

truth::Result integrateWith(const PlaneCase& c, const ShadowMapDesc& desc,
                            const image::Image& map) {
    truth::LightInput light;
    light.light = c.scene.lights[0].light;
    light.visibility = truth::Visibility::ShadowMap;
    light.shadowMap = &map;
    light.shadowDesc = desc;
    truth::Inputs inputs;
    inputs.viewer = c.baked.viewer;
    inputs.depth = &c.baked.depth;
    inputs.medium = c.scene.medium;
    inputs.lights = &light;
    inputs.lightCount = 1;
    truth::Result result;
    std::string error;
    REQUIRE(truth::integrate(inputs, tightOptions(), &result, &error));
    return result;
}

} // namespace

TEST_CASE("cascades of an exactly represented plane give the single map's and the closed form's "
          "result",
          "[layouts]") {
    PlaneCase c = planeCase();
    scene::SceneLight& sun = c.scene.lights[0];
    const ShadowMapDesc single = scene::shadowMapDesc(sun, c.scene.camera);
    const image::Image singleMap = planeMap(c, single);
    const truth::Result reference = integrateWith(c, single, singleMap);

    const double sigmaT = 0.025, sigmaS = 0.02;
    int shadowedPixels = 0;
    for (const ShadowMapLayout layout : {ShadowMapLayout::Single, ShadowMapLayout::CascadedAtlas,
                                         ShadowMapLayout::CascadedArray}) {
        sun.shadow.layout = layout;
        sun.shadow.cascades = layout == ShadowMapLayout::CascadedArray ? 3 : 4;
        sun.shadow.resolution = 64;
        const ShadowMapDesc desc = scene::shadowMapDesc(sun, c.scene.camera);
        const image::Image map = planeMap(c, desc);
        const truth::Result result = integrateWith(c, desc, map);
        const glm::dmat4 inverseView = glm::inverse(toGlm(c.baked.viewer.viewProjection));
        const glm::dvec3 eye(0.0, 2.0, -10.0);
        for (uint32_t py = 0; py < 24; ++py)
            for (uint32_t px = 0; px < 40; ++px) {
                // The closed form: lit where dot(direction, p) < offset, p = eye + t·v.
                const double ndcX = (px + 0.5) / 40 * 2 - 1, ndcY = (py + 0.5) / 24 * 2 - 1;
                const glm::dvec4 h = inverseView * glm::dvec4(ndcX, ndcY, 0.5, 1.0);
                const glm::dvec3 v = glm::normalize(glm::dvec3(h) / h.w - eye);
                const double length = truth::sceneDistance(c.baked.viewer, c.baked.depth, px, py);
                const double a = glm::dot(c.direction, eye), rate = glm::dot(c.direction, v);
                const double cross = rate != 0.0 ? (c.offset - a) / rate : 1e300;
                double lo = 0.0, hi = length;
                if (rate > 0.0) hi = std::clamp(cross, 0.0, length);
                if (rate < 0.0) lo = std::clamp(cross, 0.0, length);
                if (rate == 0.0 && a >= c.offset) hi = 0.0;
                shadowedPixels += hi - lo < length;
                const double expected =
                    sigmaS / (4.0 * kPi) * (hi > lo ? expIntegral(sigmaT, lo, hi) : 0.0);
                // The plane's crossing moves by the stored depth's rounding (2^-24 of the box's
                // depth range, at most 400 m) and the float matrices' (2^-24 of coordinates
                // within 500 m, a few times): about 1e-4 m across the plane, 1e-4 / |rate| along
                // the ray, at an integrand of at most σs/(4π).
                const double shift = 1e-4 / std::max(std::fabs(rate), 1e-3);
                const double edge = cross > 0.0 && cross < length ? sigmaS / (4.0 * kPi) * shift
                                                                  : 0.0;
                const size_t i = (size_t(py) * 40 + px) * 3;
                INFO("layout " << int(layout) << " pixel " << px << ", " << py);
                CHECK(std::fabs(result.inScatter.data[i] - expected) <=
                      result.errorBound.data[i] + edge + 1e-6 * expected);
                CHECK(std::fabs(result.inScatter.data[i] - reference.inScatter.data[i]) <=
                      result.errorBound.data[i] + reference.errorBound.data[i] + 2.0 * edge +
                          1e-6 * expected);
            }
    }
    CHECK(shadowedPixels > 100); // the plane crosses the frame
}

TEST_CASE("heavily overlapping cascades holding one map's texels give that map's result",
          "[layouts]") {
    PlaneCase c = planeCase();
    const scene::SceneLight& sun = c.scene.lights[0];
    const ShadowMapDesc single = scene::shadowMapDesc(sun, c.scene.camera);
    // Rough content: random depths across the frame's part of the box.
    image::Image singleMap(16, 16, 1);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> depth(0.45f, 0.6f);
    for (float& v : singleMap.data)
        v = depth(rng);
    const truth::Result reference = integrateWith(c, single, singleMap);

    // Four cascades, each the single element itself (every volume holds every point), split at
    // view depths the rays cross.
    for (const ShadowMapLayout layout : {ShadowMapLayout::CascadedAtlas,
                                         ShadowMapLayout::CascadedArray}) {
        const bool atlas = layout == ShadowMapLayout::CascadedAtlas;
        ShadowMapDesc desc = single;
        desc.layout = layout;
        desc.elementCount = 4;
        desc.width = atlas ? 64 : 16;
        image::Image map(desc.width, atlas ? 16 : 64, 1);
        const float splits[5] = {0.0f, 7.5f, 21.0f, 43.0f, 3.0e38f};
        for (uint32_t k = 0; k < 4; ++k) {
            ShadowMapElement& el = desc.elements[k];
            el = single.elements[0];
            el.offsetX = atlas ? 16 * k : 0;
            el.arrayLayer = atlas ? 0 : k;
            el.splitNear = splits[k];
            el.splitFar = splits[k + 1];
            for (uint32_t j = 0; j < 16; ++j)
                for (uint32_t i = 0; i < 16; ++i)
                    map.at(el.offsetX + i, el.arrayLayer * 16 + j) = singleMap.at(i, j);
        }
        const truth::Result result = integrateWith(c, desc, map);
        double worst = 0.0;
        int partial = 0; // pixels whose rays are partly shadowed
        for (size_t i = 0; i < result.inScatter.data.size(); ++i) {
            const size_t pixel = i / 3;
            const double length = truth::sceneDistance(c.baked.viewer, c.baked.depth,
                                                       uint32_t(pixel % 40), uint32_t(pixel / 40));
            const double unshadowed = 0.02 / (4.0 * kPi) * expIntegral(0.025, 0.0, length);
            partial += reference.inScatter.data[i] > 0.01 * unshadowed &&
                       reference.inScatter.data[i] < 0.99 * unshadowed;
            const double a = result.inScatter.data[i], b = reference.inScatter.data[i];
            // Each result within its own bound of the exact value, and float rounding of each.
            const double bound = result.errorBound.data[i] + reference.errorBound.data[i] +
                                 4.0 * std::ldexp(1.0, -24) * std::max(a, b);
            CHECK(std::fabs(a - b) <= bound);
            worst = std::max(worst, std::fabs(a - b) / std::max(b, 1e-30));
        }
        INFO("worst relative difference " << worst);
        CHECK(partial > 300);
    }
}
