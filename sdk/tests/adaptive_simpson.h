// Adaptive Simpson quadrature for the tests' references, in the ray parameter t (independent of
// the half-angle substitution the solvers use): the local criterion |S2 − S| <= 15 ε makes the
// error of a smooth integrand about ε per piece, so the sum over the pieces is within a few ε of
// the integral.
#pragma once

#include <cmath>

namespace tyndall::testing {

template <class F>
double adaptiveSimpson(const F& f, double a, double b, double fa, double fm, double fb,
                       double whole, double eps, int depth) {
    const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
    const double flm = f(lm), frm = f(rm);
    const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
    const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
    if (depth <= 0 || std::abs(left + right - whole) <= 15.0 * eps)
        return left + right + (left + right - whole) / 15.0;
    return adaptiveSimpson(f, a, m, fa, flm, fm, left, 0.5 * eps, depth - 1) +
           adaptiveSimpson(f, m, b, fm, frm, fb, right, 0.5 * eps, depth - 1);
}

// ∫_a^b f(t) dt with the tolerance eps per piece (0 when b <= a).
template <class F> double integrateT(const F& f, double a, double b, double eps) {
    if (!(b > a)) return 0.0;
    const double fa = f(a), fb = f(b), fm = f(0.5 * (a + b));
    return adaptiveSimpson(f, a, b, fa, fm, fb, (b - a) / 6.0 * (fa + 4.0 * fm + fb), eps, 50);
}

} // namespace tyndall::testing
