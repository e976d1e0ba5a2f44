// Fixed-order quadrature shared by the table builders and their bounds (point_light.cpp) and by
// the tests that check them against the rule itself.
#pragma once

namespace tyndall::lights {

// 5-point Gauss–Legendre on [a, b]: exact to degree 9, so halving an interval shrinks its error by
// about 2^10 on the smooth parts; the comparison with the two halves is the error estimate.
template <class F> double gauss5(const F& f, double a, double b) {
    static constexpr double x[3] = {0.0, 0.5384693101056831, 0.9061798459386640};
    static constexpr double w[3] = {0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
    const double m = 0.5 * (a + b), r = 0.5 * (b - a);
    double s = w[0] * f(m);
    for (int k = 1; k < 3; ++k) s += w[k] * (f(m - r * x[k]) + f(m + r * x[k]));
    return s * r;
}

} // namespace tyndall::lights
