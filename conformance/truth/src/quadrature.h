// Adaptive Gauss–Kronrod G7/K15 quadrature of an RGB integrand, in double precision.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace tyndall::truth::internal {

struct Subinterval {
    double a = 0.0, b = 0.0;
    double value[3] = {0.0, 0.0, 0.0};
    double error[3] = {0.0, 0.0, 0.0};
    bool splittable = true;
};

struct QuadratureSettings {
    double relativeTolerance = 1e-6;
    double absoluteTolerance = 1e-12;
    uint32_t maxSubdivisions = 256;
};

namespace gk15 {
// Kronrod abscissae on [-1, 1] (positive half, descending; xk[1], xk[3], xk[5], xk[7] are the
// Gauss nodes) and weights, as in QUADPACK's qk15.
constexpr double xk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                          0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                          0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                          0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr double wk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                          0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                          0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                          0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double wg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                          0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
} // namespace gk15

// One K15 estimate of ∫_a^b f with error |K15 − G7|, raised to 50 ulps of ∫|f| so that the
// bound also covers the rounding of the sum itself. f(t, out) writes 3 channels.
template <class F> Subinterval kronrod15(const F& f, double a, double b) {
    Subinterval s;
    s.a = a;
    s.b = b;
    const double centre = 0.5 * (a + b), half = 0.5 * (b - a);
    double k[3] = {0, 0, 0}, g[3] = {0, 0, 0}, absK[3] = {0, 0, 0};
    double v[3];
    f(centre, v);
    for (int c = 0; c < 3; ++c) {
        k[c] = gk15::wk[7] * v[c];
        g[c] = gk15::wg[3] * v[c];
        absK[c] = std::abs(k[c]);
    }
    for (int j = 0; j < 7; ++j) {
        double lo[3], hi[3];
        f(centre - half * gk15::xk[j], lo);
        f(centre + half * gk15::xk[j], hi);
        for (int c = 0; c < 3; ++c) {
            const double sum = lo[c] + hi[c];
            k[c] += gk15::wk[j] * sum;
            absK[c] += gk15::wk[j] * (std::abs(lo[c]) + std::abs(hi[c]));
            if (j & 1) g[c] += gk15::wg[j / 2] * sum;
        }
    }
    constexpr double eps = std::numeric_limits<double>::epsilon();
    for (int c = 0; c < 3; ++c) {
        s.value[c] = k[c] * half;
        s.error[c] = std::max(std::abs((k[c] - g[c]) * half), 50.0 * eps * absK[c] * half);
    }
    // A piece whose midpoint rounds onto an end cannot be refined further.
    s.splittable = centre > a && centre < b;
    return s;
}

// Globally adaptive: bisects the subinterval with the largest error (relative to the tolerance)
// until every channel's summed error is within max(absoluteTolerance, relativeTolerance·|sum|),
// or maxSubdivisions pieces exist. Adds the sums to value[] and error[]. `work` is reused memory.
template <class F>
void integrateAdaptive(const F& f, double a, double b, const QuadratureSettings& settings,
                       std::vector<Subinterval>* work, double value[3], double error[3]) {
    if (!(b > a)) return;
    work->clear();
    work->push_back(kronrod15(f, a, b));
    for (;;) {
        double sum[3] = {0, 0, 0}, err[3] = {0, 0, 0};
        for (const Subinterval& s : *work)
            for (int c = 0; c < 3; ++c) {
                sum[c] += s.value[c];
                err[c] += s.error[c];
            }
        double tol[3];
        bool converged = true;
        for (int c = 0; c < 3; ++c) {
            tol[c] =
                std::max(settings.absoluteTolerance, settings.relativeTolerance * std::abs(sum[c]));
            if (err[c] > tol[c]) converged = false;
        }
        if (converged || work->size() >= settings.maxSubdivisions) {
            for (int c = 0; c < 3; ++c) {
                value[c] += sum[c];
                error[c] += err[c];
            }
            return;
        }
        size_t worst = work->size();
        double worstRatio = 0.0;
        for (size_t i = 0; i < work->size(); ++i) {
            const Subinterval& s = (*work)[i];
            if (!s.splittable) continue;
            double ratio = 0.0;
            for (int c = 0; c < 3; ++c)
                if (err[c] > tol[c]) ratio = std::max(ratio, s.error[c] / std::max(tol[c], 1e-300));
            if (ratio > worstRatio) {
                worstRatio = ratio;
                worst = i;
            }
        }
        if (worst == work->size()) { // nothing left that refining could improve
            for (int c = 0; c < 3; ++c) {
                value[c] += sum[c];
                error[c] += err[c];
            }
            return;
        }
        const double lo = (*work)[worst].a, hi = (*work)[worst].b, mid = 0.5 * (lo + hi);
        (*work)[worst] = kronrod15(f, lo, mid);
        work->push_back(kronrod15(f, mid, hi));
    }
}

} // namespace tyndall::truth::internal
