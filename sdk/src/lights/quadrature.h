// Fixed-order quadrature shared by the table builders and their bounds (point_light.cpp) and by
// the tests that check them against the rule itself.
#pragma once

namespace tyndall::lights {

// 5-point Gauss–Legendre's nodes on [-1, 1] (0, ±x[1], ±x[2]) and their weights.
inline constexpr double kGauss5Nodes[3] = {0.0, 0.5384693101056831, 0.9061798459386640};
inline constexpr double kGauss5Weights[3] = {0.5688888888888889, 0.4786286704993665,
                                             0.2369268850561891};

// 5-point Gauss–Legendre on [a, b]: exact to degree 9, so halving an interval shrinks its error by
// about 2^10 on the smooth parts; the comparison with the two halves is the error estimate. The
// nodes in the order f is evaluated: m, m ∓ r x[1], m ∓ r x[2] (a caller that tabulates f at
// them, point_light.cpp, sums in the same order).
template <class F> double gauss5(const F& f, double a, double b) {
    const double m = 0.5 * (a + b), r = 0.5 * (b - a);
    double s = kGauss5Weights[0] * f(m);
    for (int k = 1; k < 3; ++k)
        s += kGauss5Weights[k] * (f(m - r * kGauss5Nodes[k]) + f(m + r * kGauss5Nodes[k]));
    return s * r;
}

} // namespace tyndall::lights
