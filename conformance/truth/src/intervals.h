// Interval lists along a ray: sorted, disjoint [begin, end] pieces, and the per-thread scratch
// memory the visibility searches reuse so that no ray allocates once the buffers have grown.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "quadrature.h"
#include "tyndall/truth/detail/ray.h"

namespace tyndall::truth::internal {

using detail::Interval;

// A view ray, double precision: origin + t·direction, direction unit, t in [0, length].
struct RayD {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, 1.0};
    double length = 0.0;

    glm::dvec3 at(double t) const { return origin + t * direction; }
};

// Appends [begin, end] to a sorted list, merging it with the last piece when they touch.
inline void appendInterval(std::vector<Interval>* list, double begin, double end) {
    if (!(end > begin)) return;
    if (!list->empty() && begin <= list->back().end) {
        if (end > list->back().end) list->back().end = end;
        return;
    }
    list->push_back({begin, end});
}

// Sorts a handful of values in place (std::sort's unrolled paths trip array-bounds diagnostics on
// small fixed arrays).
inline void sortSmall(double* values, size_t count) {
    for (size_t i = 1; i < count; ++i)
        for (size_t j = i; j > 0 && values[j] < values[j - 1]; --j)
            std::swap(values[j], values[j - 1]);
}

struct Scratch {
    std::vector<Interval> mask, lit, pieces;
    std::vector<double> sLines, tLines, cells;
    std::vector<Subinterval> quadrature;
};

} // namespace tyndall::truth::internal
