#include "ray_cast.h"

#include <cmath>
#include <limits>
#include <utility>

#include "leaves_pattern.h"
#include "vector_math.h"

namespace tyndall::scene {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Ray {
    glm::dvec3 origin, dir;
};

// Each primitive test returns the hit's t in (tMin, tMax) and its geometric normal (any side).

bool hitPlane(const Plane& plane, const Ray& ray, double tMin, double tMax, double* t,
              glm::dvec3* normal) {
    const glm::dvec3 n = toDouble(plane.normal);
    const double denominator = glm::dot(n, ray.dir);
    if (denominator == 0.0) return false;
    const double candidate = (double(plane.offset) - glm::dot(n, ray.origin)) / denominator;
    if (!(candidate > tMin && candidate < tMax)) return false;
    *t = candidate;
    *normal = glm::normalize(n);
    return true;
}

bool hitBox(const Box& box, const Ray& ray, double tMin, double tMax, double* t,
            glm::dvec3* normal) {
    const glm::dvec3 lo = toDouble(box.min), hi = toDouble(box.max);
    double tNear = -kInfinity, tFar = kInfinity;
    int nearAxis = -1, farAxis = -1;
    for (int axis = 0; axis < 3; ++axis) {
        const double o = ray.origin[axis], d = ray.dir[axis];
        if (d == 0.0) {
            // Parallel to this slab: inside it for every t or never (avoids 0 · ∞).
            if (o < lo[axis] || o > hi[axis]) return false;
            continue;
        }
        double t0 = (lo[axis] - o) / d, t1 = (hi[axis] - o) / d;
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > tNear) tNear = t0, nearAxis = axis;
        if (t1 < tFar) tFar = t1, farAxis = axis;
    }
    if (tNear > tFar) return false;
    int axis;
    if (tNear > tMin && tNear < tMax)
        *t = tNear, axis = nearAxis;
    else if (tFar > tMin && tFar < tMax)
        *t = tFar, axis = farAxis; // the ray starts inside
    else
        return false;
    *normal = glm::dvec3(0.0);
    (*normal)[axis] = 1.0;
    return true;
}

bool hitSphere(const Sphere& sphere, const Ray& ray, double tMin, double tMax, double* t,
               glm::dvec3* normal) {
    const glm::dvec3 centre = toDouble(sphere.centre);
    const glm::dvec3 offset = ray.origin - centre;
    const double a = glm::dot(ray.dir, ray.dir);
    const double halfB = glm::dot(offset, ray.dir);
    const double radius = sphere.radius;
    const double c = glm::dot(offset, offset) - radius * radius;
    const double discriminant = halfB * halfB - a * c;
    if (discriminant < 0.0) return false;
    const double root = std::sqrt(discriminant);
    const double candidates[2] = {(-halfB - root) / a, (-halfB + root) / a};
    for (const double candidate : candidates) {
        if (candidate > tMin && candidate < tMax) {
            *t = candidate;
            *normal = (ray.origin + candidate * ray.dir - centre) / radius;
            return true;
        }
    }
    return false;
}

bool hitQuad(const AlphaQuad& quad, const Ray& ray, double tMin, double tMax, double* t,
             glm::dvec3* normal) {
    const glm::dvec3 origin = toDouble(quad.origin);
    const glm::dvec3 edgeU = toDouble(quad.edgeU), edgeV = toDouble(quad.edgeV);
    const glm::dvec3 n = glm::cross(edgeU, edgeV);
    const double denominator = glm::dot(n, ray.dir);
    if (denominator == 0.0) return false;
    const double candidate = glm::dot(origin - ray.origin, n) / denominator;
    if (!(candidate > tMin && candidate < tMax)) return false;
    // (a, b) from w = a·U + b·V: cross with V (resp. U) isolates one coordinate along n.
    const glm::dvec3 w = ray.origin + candidate * ray.dir - origin;
    const double nn = glm::dot(n, n);
    const double a = glm::dot(glm::cross(w, edgeV), n) / nn;
    const double b = glm::dot(glm::cross(edgeU, w), n) / nn;
    if (a < 0.0 || a > 1.0 || b < 0.0 || b > 1.0) return false;
    if (!leavesOpaque(quad, a, b)) return false;
    *t = candidate;
    *normal = n / std::sqrt(nn);
    return true;
}

// Calls visit(t, normal, albedo) for each primitive hit nearer than the current tMax; visit
// returns the new tMax, or a value <= tMin to stop.
template <class Visit>
void forEachHit(const Scene& scene, const Ray& ray, double tMin, double tMax, RayKind kind,
                Visit visit) {
    double t = 0.0;
    glm::dvec3 normal;
    for (const Plane& p : scene.planes)
        if (hitPlane(p, ray, tMin, tMax, &t, &normal) &&
            (tMax = visit(t, normal, p.albedo)) <= tMin)
            return;
    for (const Box& b : scene.boxes)
        if (!(b.shadowOnly && kind == RayKind::Camera) && hitBox(b, ray, tMin, tMax, &t, &normal) &&
            (tMax = visit(t, normal, b.albedo)) <= tMin)
            return;
    for (const Sphere& s : scene.spheres)
        if (hitSphere(s, ray, tMin, tMax, &t, &normal) &&
            (tMax = visit(t, normal, s.albedo)) <= tMin)
            return;
    for (const AlphaQuad& q : scene.quads)
        if (hitQuad(q, ray, tMin, tMax, &t, &normal) && (tMax = visit(t, normal, q.albedo)) <= tMin)
            return;
}

} // namespace

bool castRay(const Scene& scene, const glm::dvec3& origin, const glm::dvec3& dir, double tMin,
             double tMax, RayKind kind, RayHit* hit) {
    if (dir == glm::dvec3(0.0)) return false;
    const Ray ray{origin, dir};
    bool found = false;
    forEachHit(scene, ray, tMin, tMax, kind,
               [&](double t, const glm::dvec3& normal, const Float3& albedo) {
                   found = true;
                   hit->t = t;
                   hit->normal = glm::dot(normal, dir) > 0.0 ? -normal : normal;
                   hit->albedo = albedo;
                   return t;
               });
    return found;
}

bool occluded(const Scene& scene, const glm::dvec3& origin, const glm::dvec3& dir, double tMin,
              double tMax) {
    if (dir == glm::dvec3(0.0)) return false;
    bool found = false;
    forEachHit(scene, Ray{origin, dir}, tMin, tMax, RayKind::Light, [&](double, const glm::dvec3&, const Float3&) {
        found = true;
        return tMin; // any hit will do
    });
    return found;
}

bool intersect(const Scene& scene, const Float3& origin, const Float3& dir, float tMin, float tMax,
               Hit* hit) {
    RayHit rayHit;
    if (!castRay(scene, toDouble(origin), toDouble(dir), tMin, tMax, RayKind::Camera, &rayHit))
        return false;
    if (hit) *hit = {float(rayHit.t), toFloat(rayHit.normal), rayHit.albedo};
    return true;
}

bool analyticallyLit(const Scene& scene, const SceneLight& light, const Float3& point) {
    const glm::dvec3 p = toDouble(point);
    if (light.light.type == LightType::Directional) {
        const glm::dvec3 towardLight = -toDouble(light.light.directional.direction);
        return !occluded(scene, p, towardLight, 0.0, kInfinity);
    }
    // t in (0, 1) spans the open segment from the point to the light's position.
    return !occluded(scene, p, toDouble(light.light.local.position) - p, 0.0, 1.0);
}

} // namespace tyndall::scene
