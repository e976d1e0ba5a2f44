#include "tyndall/truth/integrator.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <thread>
#include <vector>

#include "light_masks.h"
#include "prepared_light.h"
#include "ray_integrator.h"
#include "tyndall/scene/scene.h"
#include "tyndall/truth/detail/ray.h"
#include "visibility.h"

namespace tyndall::truth {
namespace {

using internal::PreparedLight;
using internal::RayD;

bool fail(std::string* error, const std::string& text) {
    if (error) *error = text;
    return false;
}

glm::dmat4 toDmat4(const Float4x4& m) {
    glm::dmat4 r;
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row)
            r[c][row] = double(m.m[c * 4 + row]);
    return r;
}

// Un-projects pixel centres of one viewer: the inverse is formed once per frame.
struct Unprojector {
    glm::dmat4 inverse{1.0};
    glm::dvec3 eye{0.0};
    double width = 1.0, height = 1.0;
    // Infinite depth conventions: the medium ends at view depth skyDistance (ViewerDesc::zFar)
    // along `axis`, the direction in which the view-projection's w grows.
    bool infinite = false;
    double farDepth = 1.0, skyDistance = 0.0;
    glm::dvec3 axis{0.0, 0.0, -1.0};

    glm::dvec2 ndc(uint32_t x, uint32_t y) const {
        return {(double(x) + 0.5) / width * 2.0 - 1.0, (double(y) + 0.5) / height * 2.0 - 1.0};
    }
    // The world point of pixel (x, y) at clip depth `depth`; false where it is not finite.
    bool point(uint32_t x, uint32_t y, double depth, glm::dvec3* out) const {
        const glm::dvec4 p = inverse * glm::dvec4(ndc(x, y), depth, 1.0);
        if (!(std::abs(p.w) > 0.0)) return false;
        *out = glm::dvec3(p) / p.w;
        return std::isfinite(out->x) && std::isfinite(out->y) && std::isfinite(out->z);
    }
    // Pixel (x, y)'s view ray up to its scene point, or with an infinite convention up to the
    // plane at view depth skyDistance where that comes first (docs/conventions.md): the sky, and
    // every surface beyond it. False where the depth does not un-project to a point ahead.
    bool ray(uint32_t x, uint32_t y, double depth, RayD* r) const {
        r->origin = eye;
        glm::dvec3 p(0.0);
        const bool surface = point(x, y, depth, &p);
        if (!infinite) {
            if (!surface) return false;
            const glm::dvec3 d = p - eye;
            r->length = std::sqrt(glm::dot(d, d));
            r->direction = r->length > 0.0 ? d / r->length : glm::dvec3(0.0, 0.0, 1.0);
            return true;
        }
        // The direction from the far plane's homogeneous point (w = 0 at infinity), whose xyz
        // points along the ray whatever the rounding does to w.
        const glm::dvec4 q = inverse * glm::dvec4(ndc(x, y), farDepth, 1.0);
        const glm::dvec3 toward = glm::dvec3(q) - q.w * eye;
        const double towardLength = std::sqrt(glm::dot(toward, toward));
        if (!(towardLength > 0.0)) return false;
        r->direction = toward / towardLength;
        const double ahead = glm::dot(r->direction, axis);
        if (!(ahead > 0.0)) return false;
        r->length = skyDistance / ahead;
        // A surface (ahead of the eye) nearer than the sky plane ends the ray there.
        const glm::dvec3 d = p - eye;
        if (surface && depth != farDepth && glm::dot(d, axis) > 0.0) {
            const double length = std::sqrt(glm::dot(d, d));
            if (length < r->length) r->length = length, r->direction = d / length;
        }
        return std::isfinite(r->length);
    }
};

bool makeUnprojector(const ViewerDesc& viewer, Unprojector* u, std::string* error) {
    if (viewer.viewport.width == 0 || viewer.viewport.height == 0)
        return fail(error, "ViewerDesc::viewport: width and height must be > 0");
    const glm::dmat4 vp = toDmat4(viewer.viewProjection);
    const double det = glm::determinant(vp);
    if (!std::isfinite(det) || det == 0.0)
        return fail(error, "ViewerDesc::viewProjection: not invertible");
    const Float3& e = viewer.eyePosition;
    if (!std::isfinite(e.x) || !std::isfinite(e.y) || !std::isfinite(e.z))
        return fail(error, "ViewerDesc::eyePosition: not finite");
    u->inverse = glm::inverse(vp);
    u->eye = {e.x, e.y, e.z};
    u->width = viewer.viewport.width;
    u->height = viewer.viewport.height;
    const DepthConvention c = viewer.depthConvention;
    u->infinite = c == DepthConvention::ReversedInfinite || c == DepthConvention::StandardInfinite;
    u->farDepth =
        c == DepthConvention::Reversed || c == DepthConvention::ReversedInfinite ? 0.0 : 1.0;
    if (u->infinite) {
        const glm::dvec3 w(vp[0][3], vp[1][3], vp[2][3]);
        const double length = std::sqrt(glm::dot(w, w));
        if (!(length > 0.0))
            return fail(error, "ViewerDesc::viewProjection: not a perspective projection");
        u->axis = w / length;
        u->skyDistance = viewer.zFar;
        if (!std::isfinite(u->skyDistance) || !(u->skyDistance > 0.0))
            return fail(error, "ViewerDesc::zFar: the sky distance must be finite and > 0");
    }
    return true;
}

bool prepareLights(const LightInput* lights, uint32_t count, std::vector<PreparedLight>* out,
                   std::string* error, const ViewerDesc* viewer = nullptr) {
    if (count > 0 && !lights) return fail(error, "lights: null with a non-zero count");
    out->resize(count);
    for (uint32_t i = 0; i < count; ++i) {
        std::string why;
        if (!internal::prepareLight(lights[i], &(*out)[i], &why, viewer))
            return fail(error, "lights[" + std::to_string(i) + "]: " + why);
    }
    return true;
}

bool validateMedium(const MediumDesc& m, std::string* error) {
    auto ok = [](const Float3& v) {
        return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && v.x >= 0.0f &&
               v.y >= 0.0f && v.z >= 0.0f;
    };
    if (!ok(m.absorption)) return fail(error, "MediumDesc::absorption: each channel finite, >= 0");
    if (m.phaseTermCount > kMaxPhaseTerms)
        return fail(error, "MediumDesc::phaseTermCount: above kMaxPhaseTerms");
    for (uint32_t i = 0; i < m.phaseTermCount; ++i) {
        const PhaseTerm& t = m.phaseTerms[i];
        const std::string name = "MediumDesc::phaseTerms[" + std::to_string(i) + "]";
        if (!ok(t.density)) return fail(error, name + ".density: each channel finite, >= 0");
        if (t.function == PhaseFunction::HenyeyGreenstein &&
            !(t.eccentricity > -1.0f && t.eccentricity < 1.0f))
            return fail(error, name + ".eccentricity: outside (-1, 1)");
        if (uint32_t(t.function) > uint32_t(PhaseFunction::MieMurky))
            return fail(error, name + ".function: unknown value");
    }
    return true;
}

std::string throughLightMessage(const std::string& ray, size_t light, double distance) {
    char text[64];
    std::snprintf(text, sizeof text, "%.3g", distance);
    return ray + " passes through lights[" + std::to_string(light) + "] (closest approach " + text +
           " m, within the rounding of the float inputs): its in-scattering integral diverges "
           "there; move the light off the pixel centres' rays";
}

RayD toRayD(const detail::Ray& ray) {
    RayD r;
    r.origin = {ray.origin.x, ray.origin.y, ray.origin.z};
    const glm::dvec3 d{ray.direction.x, ray.direction.y, ray.direction.z};
    const double n = std::sqrt(glm::dot(d, d));
    r.direction = n > 0.0 ? d / n : glm::dvec3(0.0, 0.0, 1.0);
    r.length = n > 0.0 ? std::max(0.0, ray.length) : 0.0;
    return r;
}

} // namespace

double sceneDistance(const ViewerDesc& viewer, const image::Image& depth, uint32_t x, uint32_t y) {
    Unprojector u;
    if (!makeUnprojector(viewer, &u, nullptr) || x >= depth.width || y >= depth.height ||
        depth.channels < 1)
        return 0.0;
    RayD r;
    if (!u.ray(x, y, double(depth.at(x, y, 0)), &r)) return 0.0;
    return r.length;
}

bool integrate(const Inputs& inputs, const Options& options, Result* result, std::string* error) {
    const auto start = std::chrono::steady_clock::now();
    if (!result) return fail(error, "result: null");
    if (!internal::validateOptions(options, error)) return false;
    Unprojector unproject;
    if (!makeUnprojector(inputs.viewer, &unproject, error)) return false;
    const uint32_t width = inputs.viewer.viewport.width, height = inputs.viewer.viewport.height;
    const image::Image* depth = inputs.depth;
    if (!depth || depth->channels < 1 ||
        depth->data.size() < size_t(depth->width) * depth->height * depth->channels)
        return fail(error, "Inputs::depth: missing or empty");
    if (depth->width != width || depth->height != height)
        return fail(error, "Inputs::depth: " + std::to_string(depth->width) + "x" +
                               std::to_string(depth->height) + " differs from the viewport's " +
                               std::to_string(width) + "x" + std::to_string(height));
    if (!validateMedium(inputs.medium, error)) return false;
    std::vector<PreparedLight> lights;
    if (!prepareLights(inputs.lights, inputs.lightCount, &lights, error, &inputs.viewer))
        return false;

    // Every view ray first, so that a bad depth value is reported before any output is written.
    std::vector<RayD> rays(size_t(width) * height);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const double z = double(depth->at(x, y, 0));
            if (!std::isfinite(z) || !unproject.ray(x, y, z, &rays[size_t(y) * width + x]))
                return fail(error, "Inputs::depth: pixel (" + std::to_string(x) + ", " +
                                       std::to_string(y) + ") does not un-project to a point");
        }

    // A ray through a local light has no finite in-scattering (1/r² is not integrable across
    // r = 0): refused, naming the first such pixel, rather than a value rounding picked.
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x)
            for (size_t i = 0; i < lights.size(); ++i) {
                double distance = 0.0;
                if (internal::passesThroughLight(lights[i], rays[size_t(y) * width + x], &distance))
                    return fail(error, throughLightMessage("pixel (" + std::to_string(x) + ", " +
                                                               std::to_string(y) + ")'s view ray",
                                                           i, distance));
            }

    const internal::MediumConstants constants = internal::mediumConstants(inputs.medium, options);
    result->inScatter = image::Image(width, height, 3);
    result->transmittance = image::Image(width, height, 3);
    result->errorBound = image::Image(width, height, 3);

    unsigned threads = options.threads ? options.threads : std::thread::hardware_concurrency();
    threads = std::max(1u, std::min(threads, height));
    std::atomic<uint32_t> nextRow{0};
    std::vector<double> worstRelative(threads, 0.0);
    // Rows are handed out dynamically for load balance; a pixel's result depends only on its own
    // ray, so the images are the same whichever thread computes which row.
    auto worker = [&](unsigned index) {
        internal::Scratch scratch;
        double worst = 0.0;
        for (;;) {
            const uint32_t y = nextRow.fetch_add(1);
            if (y >= height) break;
            for (uint32_t x = 0; x < width; ++x) {
                const RayD& ray = rays[size_t(y) * width + x];
                double value[3] = {0, 0, 0}, err[3] = {0, 0, 0};
                for (const PreparedLight& light : lights)
                    internal::integrateLight(light, constants, ray, &scratch, value, err);
                for (uint32_t c = 0; c < 3; ++c) {
                    result->inScatter.at(x, y, c) = static_cast<float>(value[c]);
                    result->errorBound.at(x, y, c) = static_cast<float>(err[c]);
                    result->transmittance.at(x, y, c) =
                        static_cast<float>(std::exp(-constants.sigmaT[c] * ray.length));
                    if (value[c] > 0.0) worst = std::max(worst, err[c] / value[c]);
                }
            }
        }
        worstRelative[index] = worst;
    };
    std::vector<std::thread> pool;
    for (unsigned i = 1; i < threads; ++i)
        pool.emplace_back(worker, i);
    worker(0);
    for (std::thread& t : pool)
        t.join();

    result->maxRelativeErrorBound = *std::max_element(worstRelative.begin(), worstRelative.end());
    result->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return true;
}

namespace {

bool litAt(const LightInput& input, const glm::dvec3& p) {
    PreparedLight light;
    if (!internal::prepareLight(input, &light, nullptr)) return false;
    if (!internal::withinRange(light, p)) return false;
    switch (light.visibility) {
    case Visibility::None:
        return true;
    case Visibility::ShadowMap:
        return internal::shadowMapLit(light, p);
    case Visibility::Analytic: {
        const Float3 point = {static_cast<float>(p.x), static_cast<float>(p.y),
                              static_cast<float>(p.z)};
        return scene::analyticallyLit(*light.scene, *light.sceneLight, point);
    }
    }
    return false;
}

} // namespace

bool canonicallyLit(const LightInput& input, const Float3& worldPoint) {
    return litAt(input, {worldPoint.x, worldPoint.y, worldPoint.z});
}

namespace detail {

bool integrateRay(const MediumDesc& medium, const LightInput* lights, uint32_t lightCount,
                  const Options& options, const Ray& ray, RayResult* result, std::string* error) {
    if (!result) return fail(error, "result: null");
    if (!internal::validateOptions(options, error) || !validateMedium(medium, error)) return false;
    std::vector<PreparedLight> prepared;
    if (!prepareLights(lights, lightCount, &prepared, error)) return false;
    const RayD r = toRayD(ray);
    for (size_t i = 0; i < prepared.size(); ++i) {
        double distance = 0.0;
        if (internal::passesThroughLight(prepared[i], r, &distance))
            return fail(error, throughLightMessage("the ray", i, distance));
    }
    const internal::MediumConstants constants = internal::mediumConstants(medium, options);
    internal::Scratch scratch;
    *result = RayResult{};
    for (const PreparedLight& light : prepared)
        internal::integrateLight(light, constants, r, &scratch, result->inScatter,
                                 result->errorBound);
    for (int c = 0; c < 3; ++c)
        result->transmittance[c] = std::exp(-constants.sigmaT[c] * r.length);
    return true;
}

bool litIntervals(const LightInput& light, const Options& options, const Ray& ray,
                  std::vector<Interval>* intervals, std::string* error) {
    if (!intervals) return fail(error, "intervals: null");
    if (!internal::validateOptions(options, error)) return false;
    PreparedLight prepared;
    if (!internal::prepareLight(light, &prepared, error)) return false;
    const MediumDesc none;
    const internal::MediumConstants constants = internal::mediumConstants(none, options);
    internal::Scratch scratch;
    internal::contributingIntervals(prepared, constants, toRayD(ray), &scratch, intervals);
    return true;
}

bool canonicallyLit(const LightInput& light, const Vec3& worldPoint) {
    return litAt(light, {worldPoint.x, worldPoint.y, worldPoint.z});
}

} // namespace detail
} // namespace tyndall::truth
