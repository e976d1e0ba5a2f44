#include "number_text.h"

#include <cmath>
#include <cstdio>

namespace tyndall::report {

std::string numberText(double value, int significant) {
    if (std::isnan(value)) return "NaN";
    if (std::isinf(value)) return value > 0 ? "Inf" : "-Inf";
    // %g honours LC_NUMERIC; the library never calls setlocale, so it is "C" unless the host
    // changed it, and then only the decimal mark differs.
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", significant, value);
    // "1.5e-07" -> "1.5e-7", "2e+20" -> "2e20": the padding says nothing.
    std::string out = text;
    const size_t e = out.find('e');
    if (e != std::string::npos) {
        size_t digits = e + 1;
        if (out[digits] == '+')
            out.erase(digits, 1);
        else if (out[digits] == '-')
            ++digits;
        while (digits + 1 < out.size() && out[digits] == '0')
            out.erase(digits, 1);
    }
    return out;
}

int distinguishingDigits(double value, double other) {
    int digits = 3;
    while (digits < 17 && value != other && numberText(value, digits) == numberText(other, digits))
        ++digits;
    return digits;
}

} // namespace tyndall::report
