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

// Row j of one element: each texel's ray, its nearest hit, the hit's depth in the element.
void bakeShadowRow(const Scene& scene, const ShadowElementFrame& e, uint32_t j, image::Image* map) {
    const float nothing = e.reversed ? 0.0f : 1.0f;
    const double y = ndc(j, e.size);
    for (uint32_t i = 0; i < e.size; ++i) {
        const double x = ndc(i, e.size);
        glm::dvec3 origin = e.eye, dir;
        switch (e.kind) {
        case ElementKind::Orthographic:
            origin = e.eye + e.right * (x * e.halfExtent) + e.up * (y * e.halfExtent);
            dir = e.forward;
            break;
        case ElementKind::Perspective:
            dir = e.forward + (e.right * x + e.up * y) * e.tanHalf;
            break;
        case ElementKind::Paraboloid: {
            // The paraboloid's (x, y) = (dx, dy) / (1 + dz) inverted: unit, every (x, y) a
            // direction (beyond the unit disc, the other hemisphere's).
            const double q = x * x + y * y;
            dir = (e.right * (2.0 * x) + e.up * (2.0 * y) + e.forward * (1.0 - q)) / (1.0 + q);
            break;
        }
        }
        RayHit hit;
        float& texel = map->at(e.imageX + i, e.imageY + j);
        if (!castRay(scene, origin, dir, e.tMin, e.tMax, RayKind::Light, &hit)) {
            texel = nothing;
            continue;
        }
        const glm::dvec3 point = origin + dir * hit.t;
        double depth;
        if (e.kind == ElementKind::Paraboloid) {
            depth = (glm::length(point - e.eye) - e.zNear) / (e.zFar - e.zNear);
            if (e.reversed) depth = 1.0 - depth;
        } else {
            const glm::dvec4 clip = e.viewProjection * glm::dvec4(point, 1.0);
            depth = clip.z / clip.w;
        }
        texel = float(std::clamp(depth, 0.0, 1.0));
    }
}

struct ShadowJob {
    ShadowElementFrame frame;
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
        const ShadowLayoutFrames frames = shadowLayoutFrames(light, camera);
        out.shadowDesc = shadowMapDesc(light, camera);
        if (frames.elements.empty()) continue;
        out.shadowMap = image::Image(frames.imageWidth, frames.imageHeight, 1);
        for (const ShadowElementFrame& frame : frames.elements)
            shadowJobs.push_back({frame, &out.shadowMap});
    }

    // Work items are rows: the camera's, then each shadow map's. Every output value depends only
    // on its own row's inputs, so any assignment of rows to threads gives the same bytes.
    size_t rowCount = camera.height;
    for (const ShadowJob& job : shadowJobs)
        rowCount += job.frame.size;
    std::atomic<size_t> nextRow{0};
    auto work = [&]() {
        for (size_t row; (row = nextRow.fetch_add(1)) < rowCount;) {
            if (row < camera.height) {
                bakeCameraRow(scene, cameraSpace, uint32_t(row), &baked);
                continue;
            }
            row -= camera.height;
            for (const ShadowJob& job : shadowJobs) {
                if (row < job.frame.size) {
                    bakeShadowRow(scene, job.frame, uint32_t(row), job.map);
                    break;
                }
                row -= job.frame.size;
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
