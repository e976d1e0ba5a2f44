#include "visibility.h"

#include <algorithm>
#include <cmath>

#include "tyndall/scene/scene.h"

namespace tyndall::truth::internal {
namespace {

// A linear function of the ray parameter: f(t) = c0 + c1·t.
struct Linear {
    double c0 = 0.0, c1 = 0.0;
    double operator()(double t) const { return c0 + c1 * t; }
};

// Clips [*lo, *hi] to f(t) >= 0.
void clipTo(const Linear& f, double* lo, double* hi) {
    if (f.c1 == 0.0) {
        if (f.c0 < 0.0) *hi = *lo - 1.0; // empty
        return;
    }
    const double root = -f.c0 / f.c1;
    if (f.c1 > 0.0)
        *lo = std::max(*lo, root);
    else
        *hi = std::min(*hi, root);
}

// The ray in one element's space: homogeneous clip coordinates and texel-space numerators, all
// linear in t (s = ns / w, with texel centres at integer s).
struct ElementRay {
    Linear x, y, z, w, ns, nt;
};

ElementRay elementRay(const ShadowElement& e, const RayD& ray) {
    const glm::dvec4 c0 = e.viewProjection * glm::dvec4(ray.origin, 1.0);
    const glm::dvec4 c1 = e.viewProjection * glm::dvec4(ray.direction, 0.0);
    ElementRay r;
    r.x = {c0.x, c1.x};
    r.y = {c0.y, c1.y};
    r.z = {c0.z, c1.z};
    r.w = {c0.w, c1.w};
    // s = (x/w + 1)/2·W − 1/2, so s·w = x·W/2 + w·(W − 1)/2.
    const double hs = 0.5 * e.width, os = 0.5 * (double(e.width) - 1.0);
    const double ht = 0.5 * e.height, ot = 0.5 * (double(e.height) - 1.0);
    r.ns = {c0.x * hs + c0.w * os, c1.x * hs + c1.w * os};
    r.nt = {c0.y * ht + c0.w * ot, c1.y * ht + c1.w * ot};
    return r;
}

// The part of [lo, hi] inside the element's volume: x, y in [-w, w] (u, v in [0, 1]), w >= 0, and
// for directional lights depth z in [0, w]. Convex, so one interval (empty when *hi < *lo).
void elementRange(const ElementRay& r, bool boundDepth, double* lo, double* hi) {
    clipTo({r.w.c0 + r.x.c0, r.w.c1 + r.x.c1}, lo, hi);
    clipTo({r.w.c0 - r.x.c0, r.w.c1 - r.x.c1}, lo, hi);
    clipTo({r.w.c0 + r.y.c0, r.w.c1 + r.y.c1}, lo, hi);
    clipTo({r.w.c0 - r.y.c0, r.w.c1 - r.y.c1}, lo, hi);
    clipTo(r.w, lo, hi);
    if (boundDepth) {
        clipTo(r.z, lo, hi);
        clipTo({r.w.c0 - r.z.c0, r.w.c1 - r.z.c1}, lo, hi);
    }
}

bool insideElement(const glm::dvec4& clip, bool boundDepth) {
    if (!(clip.w > 0.0)) return false;
    if (clip.x < -clip.w || clip.x > clip.w || clip.y < -clip.w || clip.y > clip.w) return false;
    if (boundDepth && (clip.z < 0.0 || clip.z > clip.w)) return false;
    return true;
}

// One axis of the bilinear lookup inside a cell: the texel index i of the cell's first column and
// the weight of column i + 1, either varying (fraction = s − i) or held by the edge clamp.
struct AxisCell {
    uint32_t i = 0;
    bool varying = false;
    double constantFraction = 0.0;
};

AxisCell axisCell(double s, uint32_t size) {
    AxisCell a;
    if (size < 2) return a; // one texel: constant
    const double last = double(size - 1);
    if (s <= 0.0) return a;
    if (s >= last) {
        a.i = size - 2;
        a.constantFraction = 1.0;
        return a;
    }
    a.i = std::min(uint32_t(s), size - 2);
    a.varying = true;
    return a;
}

// The four texels of a cell and the lit condition there, multiplied through by w² > 0 so that it
// is a quadratic in t: lit iff value(t) >= 0.
struct CellCondition {
    const ElementRay* r = nullptr;
    AxisCell as, at;
    double d00 = 0, d10 = 0, d01 = 0, d11 = 0;
    bool reversed = false;
    double bias = 0.0;

    double value(double t) const {
        const double w = r->w(t);
        const double fs = as.varying ? r->ns(t) - double(as.i) * w : as.constantFraction * w;
        const double ft = at.varying ? r->nt(t) - double(at.i) * w : at.constantFraction * w;
        const double surface = (w - fs) * (w - ft) * d00 + fs * (w - ft) * d10 +
                               (w - fs) * ft * d01 + fs * ft * d11; // bilinear depth · w²
        const double depth = r->z(t) * w;                           // (z/w) · w²
        return reversed ? depth - surface + bias * w * w : surface + bias * w * w - depth;
    }
};

double fetch(const ShadowElement& e, uint32_t i, uint32_t j) {
    return e.texel(std::min(i, e.width - 1), std::min(j, e.height - 1));
}

// Roots in (0, 1) of A u² + B u + C, ascending; returns their count.
int rootsInUnit(double A, double B, double C, double roots[2]) {
    const double scale = std::max({std::abs(A), std::abs(B), std::abs(C)});
    if (scale == 0.0) return 0;
    int n = 0;
    double r[2];
    if (std::abs(A) <= 1e-12 * scale) { // linear (the quadratic term is rounding)
        if (B == 0.0) return 0;
        r[n++] = -C / B;
    } else {
        const double disc = B * B - 4.0 * A * C;
        if (disc < 0.0) return 0; // no real roots (or a touching double root: no sign change)
        const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
        r[n++] = q / A;
        if (q != 0.0) r[n++] = C / q;
    }
    int kept = 0;
    for (int k = 0; k < n; ++k)
        if (r[k] > 0.0 && r[k] < 1.0) roots[kept++] = r[k];
    if (kept == 2 && roots[0] > roots[1]) std::swap(roots[0], roots[1]);
    return kept;
}

// Breakpoints where s(t) = ns/w crosses the integer lines 0 .. size-1 inside (lo, hi), ascending.
void lineCrossings(const Linear& n, const Linear& w, uint32_t size, double lo, double hi,
                   std::vector<double>* out) {
    out->clear();
    const double sLo = n(lo) / w(lo), sHi = n(hi) / w(hi);
    if (!std::isfinite(sLo) || !std::isfinite(sHi) || sLo == sHi) return;
    const double last = double(size - 1);
    auto crossing = [&](double k) {
        const double denominator = n.c1 - k * w.c1;
        double t = denominator != 0.0 ? (k * w.c0 - n.c0) / denominator : lo;
        t = std::clamp(t, lo, hi);
        if (!out->empty()) t = std::max(t, out->back());
        out->push_back(t);
    };
    if (sHi > sLo) {
        for (double k = std::max(0.0, std::floor(sLo) + 1.0);
             k <= std::min(last, std::ceil(sHi) - 1.0); k += 1.0)
            crossing(k);
    } else {
        for (double k = std::min(last, std::ceil(sLo) - 1.0);
             k >= std::max(0.0, std::floor(sHi) + 1.0); k -= 1.0)
            crossing(k);
    }
}

void walkElement(const PreparedLight& light, const ShadowElement& e, const ElementRay& r, double lo,
                 double hi, Scratch* scratch, std::vector<Interval>* lit) {
    lineCrossings(r.ns, r.w, e.width, lo, hi, &scratch->sLines);
    lineCrossings(r.nt, r.w, e.height, lo, hi, &scratch->tLines);
    std::vector<double>& cells = scratch->cells;
    cells.clear();
    cells.push_back(lo);
    std::merge(scratch->sLines.begin(), scratch->sLines.end(), scratch->tLines.begin(),
               scratch->tLines.end(), std::back_inserter(cells));
    cells.push_back(hi);

    CellCondition cond;
    cond.r = &r;
    cond.reversed = light.reversedDepth;
    cond.bias = light.depthBias;
    const double bias = light.depthBias;
    for (size_t k = 0; k + 1 < cells.size(); ++k) {
        const double c0 = cells[k], c1 = cells[k + 1];
        if (!(c1 > c0)) continue;
        const double cm = 0.5 * (c0 + c1);
        const double wm = r.w(cm);
        cond.as = axisCell(r.ns(cm) / wm, e.width);
        cond.at = axisCell(r.nt(cm) / wm, e.height);
        cond.d00 = fetch(e, cond.as.i, cond.at.i);
        cond.d10 = fetch(e, cond.as.i + 1, cond.at.i);
        cond.d01 = fetch(e, cond.as.i, cond.at.i + 1);
        cond.d11 = fetch(e, cond.as.i + 1, cond.at.i + 1);

        // The bilinear surface lies between its texels' extremes and the ray's depth is monotonic
        // in t, so most cells are decided by their ends alone.
        const double sMin = std::min({cond.d00, cond.d10, cond.d01, cond.d11});
        const double sMax = std::max({cond.d00, cond.d10, cond.d01, cond.d11});
        const double z0 = r.z(c0) / r.w(c0), z1 = r.z(c1) / r.w(c1);
        const double zMin = std::min(z0, z1), zMax = std::max(z0, z1);
        if (std::isfinite(zMin) && std::isfinite(zMax)) {
            const bool allLit = light.reversedDepth ? zMin >= sMax - bias : zMax <= sMin + bias;
            const bool allDark = light.reversedDepth ? zMax < sMin - bias : zMin > sMax + bias;
            if (allLit) {
                appendInterval(lit, c0, c1);
                continue;
            }
            if (allDark) continue;
        }

        // value(t) is exactly quadratic in t on the cell: fit it through the cell's ends and
        // centre (well scaled whatever the cell's position on the ray) and solve in closed form.
        const double g0 = cond.value(c0), gm = cond.value(cm), g1 = cond.value(c1);
        const double A = 2.0 * g0 - 4.0 * gm + 2.0 * g1;
        const double B = -3.0 * g0 + 4.0 * gm - g1;
        double roots[2];
        const int n = rootsInUnit(A, B, g0, roots);
        double edges[4];
        int count = 0;
        edges[count++] = c0;
        for (int i = 0; i < n; ++i)
            edges[count++] = c0 + roots[i] * (c1 - c0);
        edges[count++] = c1;
        // Each piece is classified by the condition itself at its centre, so a rounding error in
        // a root can shift a boundary but never flip a piece.
        for (int i = 0; i + 1 < count; ++i) {
            const double a = edges[i], b = edges[i + 1];
            if (!(b > a)) continue;
            if (cond.value(0.5 * (a + b)) >= 0.0) appendInterval(lit, a, b);
        }
    }
}

// Bilinear depth at texel coordinates (s, t) (texel centres at integers), edge-clamped.
double bilinearDepth(const ShadowElement& e, double s, double t) {
    const AxisCell as = axisCell(s, e.width), at = axisCell(t, e.height);
    const double fs = as.varying ? s - as.i : as.constantFraction;
    const double ft = at.varying ? t - at.i : at.constantFraction;
    return (1 - fs) * (1 - ft) * fetch(e, as.i, at.i) + fs * (1 - ft) * fetch(e, as.i + 1, at.i) +
           (1 - fs) * ft * fetch(e, as.i, at.i + 1) + fs * ft * fetch(e, as.i + 1, at.i + 1);
}

bool depthTest(const PreparedLight& light, double depth, double surface) {
    return light.reversedDepth ? depth >= surface - light.depthBias
                               : depth <= surface + light.depthBias;
}

bool projectiveLit(const PreparedLight& light, const ShadowElement& e, const glm::dvec4& clip) {
    const double s = (clip.x / clip.w + 1.0) * 0.5 * e.width - 0.5;
    const double t = (clip.y / clip.w + 1.0) * 0.5 * e.height - 0.5;
    return depthTest(light, clip.z / clip.w, bilinearDepth(e, s, t));
}

// The inverse distance 1 / r of a paraboloid texel, its stored depth biased (toward the far
// plane) and clamped to it: r = zNear + depth (zFar − zNear).
double inverseDistance(const PreparedLight& light, const ShadowElement& e, uint32_t i, uint32_t j) {
    const double stored = fetch(e, i, j);
    const double depth =
        std::min(1.0, (light.reversedDepth ? 1.0 - stored : stored) + light.depthBias);
    return 1.0 / (light.zNear + depth * (light.zFar - light.zNear));
}

// A paraboloid hemisphere, `v` the point in its view space (z >= 0 in its hemisphere):
// (x, y) = (v.x, v.y) / (|v| + v.z). The stored depth is linear in the distance,
// (|v| − zNear) / (zFar − zNear); what is interpolated bilinearly between texel centres is the
// inverse distance 1 / r (docs/conventions.md): the paraboloid's analog of a projective depth,
// which is affine in 1 / z, and what a straight mesh edge between two texels' points
// interpolates, so the light volume represents it as it does a perspective map's.
bool paraboloidLit(const PreparedLight& light, const ShadowElement& e, const glm::dvec3& v) {
    const double r = std::sqrt(glm::dot(v, v));
    const double denominator = r + std::max(v.z, 0.0);
    if (!(denominator > 0.0)) return true; // the light's own position
    const double x = v.x / denominator, y = v.y / denominator;
    const double s = (x + 1.0) * 0.5 * e.width - 0.5;
    const double t = (y + 1.0) * 0.5 * e.height - 0.5;
    const AxisCell as = axisCell(s, e.width), at = axisCell(t, e.height);
    const double fs = as.varying ? s - as.i : as.constantFraction;
    const double ft = at.varying ? t - at.i : at.constantFraction;
    const double q = (1 - fs) * (1 - ft) * inverseDistance(light, e, as.i, at.i) +
                     fs * (1 - ft) * inverseDistance(light, e, as.i + 1, at.i) +
                     (1 - fs) * ft * inverseDistance(light, e, as.i, at.i + 1) +
                     fs * ft * inverseDistance(light, e, as.i + 1, at.i + 1);
    return r * q <= 1.0;
}

glm::dvec3 viewPoint(const ShadowElement& e, const glm::dvec3& p) {
    return glm::dvec3(e.viewProjection * glm::dvec4(p, 1.0));
}

// The paraboloid hemisphere of a point: element 0 where its view-space z >= 0, else element 1.
size_t paraboloidElement(const PreparedLight& light, const glm::dvec3& p) {
    return viewPoint(light.elements[0], p).z >= 0.0 ? 0 : 1;
}

// The cascade whose view-depth range holds view depth w, or elements.size() where none does.
size_t cascadeOf(const PreparedLight& light, double w) {
    for (size_t k = 0; k < light.elements.size(); ++k)
        if (light.elements[k].splitNear <= w && w < light.elements[k].splitFar) return k;
    return light.elements.size();
}

double viewDepth(const PreparedLight& light, const glm::dvec3& p) {
    return glm::dot(light.viewDepthRow, glm::dvec4(p, 1.0));
}

// Paraboloid: the mapping is not projective, so the walk samples. The step at distance r from
// the light is max(r, zNear) / (20·W): the direction then turns by at most 1/(16W) radians per
// step, and the paraboloid's (x, y) move at most as far as the direction turns (|∂(x, y)/∂θ| <=
// 1), so each step moves under 1/32 of a texel (2/W). Each change of the lit state between two
// samples is bisected to rounding. A lit or dark piece lying between two samples (narrower
// than a 32nd of a texel: a ray grazing the interpolated surface) can be missed; at 1/8 of a
// texel the walk tests met one.
void paraboloidLitIntervals(const PreparedLight& light, const RayD& ray, double begin, double end,
                            std::vector<Interval>* lit) {
    // Split at the hemispheres' boundary, z = 0 in element 0's view space (affine in t).
    const glm::dvec3 z0 = viewPoint(light.elements[0], ray.origin);
    const glm::dvec3 z1 = viewPoint(light.elements[0], ray.origin + ray.direction);
    const double dz = z1.z - z0.z;
    double cuts[3] = {begin, end, end};
    size_t cutCount = 2;
    if (dz != 0.0) {
        const double root = -z0.z / dz;
        if (root > begin && root < end) cuts[cutCount++] = root;
    }
    sortSmall(cuts, cutCount);
    for (size_t k = 0; k + 1 < cutCount; ++k) {
        const double a = cuts[k], b = cuts[k + 1];
        if (!(b > a)) continue;
        const ShadowElement& e = light.elements[paraboloidElement(light, ray.at(0.5 * (a + b)))];
        const double size = double(std::max(e.width, e.height));
        auto litAt = [&](double t) { return paraboloidLit(light, e, viewPoint(e, ray.at(t))); };
        auto step = [&](double t) {
            const glm::dvec3 d = ray.at(t) - light.position;
            return std::max(std::sqrt(glm::dot(d, d)), light.zNear) / (20.0 * size);
        };
        double pieceBegin = a, previous = a;
        bool state = litAt(a);
        while (previous < b) {
            const double t = std::min(b, previous + step(previous));
            const bool now = litAt(t);
            if (now != state) {
                double lo = previous, hi = t; // state at lo, the other at hi
                for (int i = 0; i < 80; ++i) {
                    const double m = 0.5 * (lo + hi);
                    if (m <= lo || m >= hi) break;
                    (litAt(m) == state ? lo : hi) = m;
                }
                const double change = 0.5 * (lo + hi);
                if (state) appendInterval(lit, pieceBegin, change);
                pieceBegin = change;
                state = now;
            }
            previous = t;
        }
        if (state) appendInterval(lit, pieceBegin, b);
    }
}

// Cascades: the pieces of the ray between the split planes (view depth is affine along it), each
// shadowed by its cascade's element where inside its volume and lit elsewhere.
void cascadeLitIntervals(const PreparedLight& light, const RayD& ray, double begin, double end,
                         Scratch* scratch, std::vector<Interval>* lit) {
    const double w0 = viewDepth(light, ray.origin);
    const double dw = viewDepth(light, ray.origin + ray.direction) - w0;
    double cuts[2 * kMaxShadowCascades + 2];
    size_t cutCount = 0;
    cuts[cutCount++] = begin;
    cuts[cutCount++] = end;
    const size_t count = std::min<size_t>(light.elements.size(), kMaxShadowCascades);
    if (dw != 0.0)
        for (size_t k = 0; k < count; ++k)
            for (const double split : {light.elements[k].splitNear, light.elements[k].splitFar}) {
                const double t = (split - w0) / dw;
                if (t > begin && t < end) cuts[cutCount++] = t;
            }
    sortSmall(cuts, cutCount);
    for (size_t k = 0; k + 1 < cutCount; ++k) {
        const double a = cuts[k], b = cuts[k + 1];
        if (!(b > a)) continue;
        const size_t owner = cascadeOf(light, w0 + dw * (0.5 * (a + b)));
        if (owner == light.elements.size()) {
            appendInterval(lit, a, b); // beyond the last split: lit
            continue;
        }
        const ShadowElement& e = light.elements[owner];
        const ElementRay r = elementRay(e, ray);
        double lo = a, hi = b;
        elementRange(r, true, &lo, &hi);
        if (!(hi > lo)) {
            appendInterval(lit, a, b);
            continue;
        }
        appendInterval(lit, a, lo);
        walkElement(light, e, r, lo, hi, scratch, lit);
        appendInterval(lit, hi, b);
    }
}

} // namespace

bool shadowMapLit(const PreparedLight& light, const glm::dvec3& point) {
    if (light.layout == ShadowMapLayout::DualParaboloid) {
        const ShadowElement& e = light.elements[paraboloidElement(light, point)];
        return paraboloidLit(light, e, viewPoint(e, point));
    }
    if (light.cascaded()) {
        const size_t k = cascadeOf(light, viewDepth(light, point));
        if (k == light.elements.size()) return true;
        const ShadowElement& e = light.elements[k];
        const glm::dvec4 clip = e.viewProjection * glm::dvec4(point, 1.0);
        return !insideElement(clip, true) || projectiveLit(light, e, clip);
    }
    const bool boundDepth = !light.isLocal();
    for (const ShadowElement& e : light.elements) {
        const glm::dvec4 clip = e.viewProjection * glm::dvec4(point, 1.0);
        if (!insideElement(clip, boundDepth)) continue;
        return projectiveLit(light, e, clip);
    }
    return !light.isLocal();
}

void shadowMapLitIntervals(const PreparedLight& light, const RayD& ray, double begin, double end,
                           Scratch* scratch, std::vector<Interval>* lit) {
    if (!(end > begin)) return;
    if (light.layout == ShadowMapLayout::DualParaboloid) {
        paraboloidLitIntervals(light, ray, begin, end, lit);
        return;
    }
    if (light.cascaded()) {
        cascadeLitIntervals(light, ray, begin, end, scratch, lit);
        return;
    }
    const bool boundDepth = !light.isLocal();
    const bool outsideLit = !light.isLocal();
    // Single and Cube: each element's part of the segment; a point belongs to the first element
    // containing it (for a cube's 90° faces, the face of the major axis of p − light).
    ElementRay rays[kMaxShadowElements];
    double lo[kMaxShadowElements], hi[kMaxShadowElements];
    double cuts[2 * kMaxShadowElements + 2];
    size_t cutCount = 0;
    cuts[cutCount++] = begin;
    cuts[cutCount++] = end;
    const size_t count = std::min<size_t>(light.elements.size(), kMaxShadowElements);
    for (size_t e = 0; e < count; ++e) {
        rays[e] = elementRay(light.elements[e], ray);
        lo[e] = begin;
        hi[e] = end;
        elementRange(rays[e], boundDepth, &lo[e], &hi[e]);
        if (hi[e] > lo[e]) {
            cuts[cutCount++] = lo[e];
            cuts[cutCount++] = hi[e];
        }
    }
    sortSmall(cuts, cutCount);
    for (size_t k = 0; k + 1 < cutCount; ++k) {
        const double a = cuts[k], b = cuts[k + 1];
        if (!(b > a)) continue;
        const double mid = 0.5 * (a + b);
        size_t owner = count;
        for (size_t e = 0; e < count && owner == count; ++e)
            if (hi[e] > lo[e] && lo[e] <= mid && mid <= hi[e]) owner = e;
        if (owner == count) {
            if (outsideLit) appendInterval(lit, a, b);
            continue;
        }
        walkElement(light, light.elements[owner], rays[owner], a, b, scratch, lit);
    }
}

void analyticLitIntervals(const PreparedLight& light, const RayD& ray, double begin, double end,
                          double step, double resolution, std::vector<Interval>* lit) {
    if (!(end > begin)) return;
    auto litAt = [&](double t) {
        const glm::dvec3 p = ray.at(t);
        const Float3 point = {static_cast<float>(p.x), static_cast<float>(p.y),
                              static_cast<float>(p.z)};
        return scene::analyticallyLit(*light.scene, *light.sceneLight, point);
    };
    const double span = end - begin;
    const double steps = std::min(std::ceil(span / std::max(step, 1e-300)), 1048576.0);
    const uint32_t n = std::max<uint32_t>(1, static_cast<uint32_t>(steps));
    const double h = span / n;
    double pieceBegin = begin;
    double previousT = begin + 0.5 * h;
    bool state = litAt(previousT);
    for (uint32_t k = 1; k < n; ++k) {
        const double t = begin + (double(k) + 0.5) * h;
        const bool now = litAt(t);
        if (now != state) {
            double a = previousT, b = t; // state at a, the other at b
            while (b - a > resolution) {
                const double m = 0.5 * (a + b);
                if (m <= a || m >= b) break;
                if (litAt(m) == state)
                    a = m;
                else
                    b = m;
            }
            const double change = 0.5 * (a + b);
            if (state) appendInterval(lit, pieceBegin, change);
            pieceBegin = change;
            state = now;
        }
        previousT = t;
    }
    if (state) appendInterval(lit, pieceBegin, end);
}

} // namespace tyndall::truth::internal
