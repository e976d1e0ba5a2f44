// Numbers as text for people (messages, chart labels, report tables): locale-independent.
#pragma once

#include <string>

namespace tyndall::report {

// `value` with `significant` significant digits in the shortest of fixed or exponent notation
// ("0.0132", "1.5e-7", "2e20"); "NaN", "Inf", "-Inf" for non-finite values.
std::string numberText(double value, int significant = 4);

// The fewest significant digits (at least 3, at most 17) that print `value` and `other`
// differently when they differ, so "x > bound" never reads "0.01 > 0.01".
int distinguishingDigits(double value, double other);

} // namespace tyndall::report
