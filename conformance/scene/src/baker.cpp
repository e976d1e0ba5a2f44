#include "tyndall/scene/baker.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "light_irradiance.h"
#include "projection.h"
#include "ray_cast.h"
#include "vector_math.h"

namespace tyndall::scene {
namespace {

constexpr double kPi = 3.14159265358979323846;

double ndc(uint32_t index, uint32_t size) {
    return (double(index) + 0.5) / double(size) * 2.0 - 1.0;
}

// Lifts a surface point off its surface before casting its shadow rays, so the surface does not
// shadow itself through rounding. Relative to the point's magnitude, which bounds that rounding.
glm::dvec3 shadowRayOrigin(const glm::dvec3& point, const glm::dvec3& normal) {
    const double scale =
        std::max({1.0, std::fabs(point.x), std::fabs(point.y), std::fabs(point.z)});
    return point + normal * (1e-9 * scale);
}

glm::dvec3 sceneRadiance(const Scene& scene, const glm::dvec3& point, const RayHit& hit) {
    glm::dvec3 light = toDouble(scene.ambient);
    const glm::dvec3 origin = shadowRayOrigin(point, hit.normal);
    for (const SceneLight& sceneLight : scene.lights) {
        const Incidence in = incidence(sceneLight.light, point);
        const double cosine = glm::dot(hit.normal, -in.propagation);
        if (cosine <= 0.0 || in.irradiance == glm::dvec3(0.0)) continue;
        if (occluded(scene, origin, in.towardLight, 0.0, in.shadowTMax)) continue;
        light += in.irradiance * (cosine / kPi);
    }
    return toDouble(hit.albedo) * light;
}

void bakeCameraRow(const Scene& scene, const CameraFrame& frame, uint32_t y, BakedScene* baked) {
    const Camera& camera = scene.camera;
    const bool reversed = camera.depth == DepthConvention::Reversed ||
                          camera.depth == DepthConvention::ReversedInfinite;
    const float farDepth = reversed ? 0.0f : 1.0f;
    // An infinite projection clips nothing beyond the near plane: the depth buffer holds every
    // surface, also those beyond the sky distance zFar (whose medium ends at zFar).
    const bool infinite = camera.depth == DepthConvention::ReversedInfinite ||
                          camera.depth == DepthConvention::StandardInfinite;
    const double tMax = infinite ? std::numeric_limits<double>::infinity() : double(camera.zFar);
    // The pixel centre's NDC before the jitter translation: the unjittered camera's ray there.
    const double v = (ndc(y, camera.height) - frame.jitterNdc.y) * frame.tanHalfFovY;
    for (uint32_t x = 0; x < camera.width; ++x) {
        const double u =
            (ndc(x, camera.width) - frame.jitterNdc.x) * frame.tanHalfFovY * frame.aspect;
        // Forward component 1, so t is the view-space depth and the near/far planes bound t.
        // NDC y grows downward while the view's up is +y: hence -v.
        const glm::dvec3 dir = frame.forward + frame.right * u - frame.up * v;
        RayHit hit;
        if (castRay(scene, frame.eye, dir, double(camera.zNear), tMax, RayKind::Camera, &hit)) {
            baked->depth.at(x, y) = float(clipDepth(frame, hit.t));
            const glm::dvec3 radiance = sceneRadiance(scene, frame.eye + dir * hit.t, hit);
            for (uint32_t c = 0; c < 3; ++c)
                baked->colour.at(x, y, c) = float(radiance[int(c)]);
        } else {
            baked->depth.at(x, y) = farDepth;
            baked->colour.at(x, y, 0) = scene.sky.x;
            baked->colour.at(x, y, 1) = scene.sky.y;
            baked->colour.at(x, y, 2) = scene.sky.z;
        }
    }
}

void bakeDirectionalShadowRow(const Scene& scene, const DirectionalShadowFrame& frame, uint32_t j,
                              image::Image* map) {
    const float nothing = frame.reversed ? 0.0f : 1.0f;
    const glm::dmat4 viewProjection = frame.projection * frame.view;
    const double v = ndc(j, map->height) * frame.halfExtent;
    for (uint32_t i = 0; i < map->width; ++i) {
        const double u = ndc(i, map->width) * frame.halfExtent;
        const glm::dvec3 origin = frame.eye + frame.right * u + frame.up * v;
        RayHit hit;
        if (castRay(scene, origin, frame.direction, 0.0, frame.depthRange, RayKind::Light, &hit)) {
            const glm::dvec4 clip =
                viewProjection * glm::dvec4(origin + frame.direction * hit.t, 1.0);
            map->at(i, j) = float(std::clamp(clip.z / clip.w, 0.0, 1.0));
        } else {
            map->at(i, j) = nothing;
        }
    }
}

struct ShadowJob {
    DirectionalShadowFrame frame;
    image::Image* map = nullptr;
};

} // namespace

BakedScene bake(const Scene& scene, unsigned threads) {
    BakedScene baked;
    const Camera& camera = scene.camera;
    baked.viewer = viewerDesc(camera);
    baked.depth = image::Image(camera.width, camera.height, 1);
    baked.colour = image::Image(camera.width, camera.height, 3);
    const CameraFrame cameraSpace = cameraFrame(camera);

    baked.lights.resize(scene.lights.size());
    std::vector<ShadowJob> shadowJobs;
    for (size_t l = 0; l < scene.lights.size(); ++l) {
        const SceneLight& light = scene.lights[l];
        BakedLight& out = baked.lights[l];
        // Spot and omni shadow maps are not baked yet (shadowMapDesc gives them no element).
        out.shadowDesc = shadowMapDesc(light);
        if (out.shadowDesc.elementCount == 0) continue;
        out.shadowMap = image::Image(out.shadowDesc.width, out.shadowDesc.height, 1);
        shadowJobs.push_back(
            {directionalShadowFrame(light.light.directional.direction, light.shadow),
             &out.shadowMap});
    }

    // Work items are rows: the camera's, then each shadow map's. Every output value depends only
    // on its own row's inputs, so any assignment of rows to threads gives the same bytes.
    size_t rowCount = camera.height;
    for (const ShadowJob& job : shadowJobs)
        rowCount += job.map->height;
    std::atomic<size_t> nextRow{0};
    auto work = [&]() {
        for (size_t row; (row = nextRow.fetch_add(1)) < rowCount;) {
            if (row < camera.height) {
                bakeCameraRow(scene, cameraSpace, uint32_t(row), &baked);
                continue;
            }
            row -= camera.height;
            for (const ShadowJob& job : shadowJobs) {
                if (row < job.map->height) {
                    bakeDirectionalShadowRow(scene, job.frame, uint32_t(row), job.map);
                    break;
                }
                row -= job.map->height;
            }
        }
    };

    unsigned threadCount =
        threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
    threadCount = unsigned(std::min<size_t>(threadCount, std::max<size_t>(rowCount, 1)));
    std::vector<std::thread> pool;
    try {
        for (unsigned t = 1; t < threadCount; ++t)
            pool.emplace_back(work);
    } catch (...) {
        // Fewer threads than asked only costs time: the rows left are taken by those running.
    }
    work();
    for (std::thread& thread : pool)
        thread.join();
    return baked;
}

} // namespace tyndall::scene
