// The tables' derived error bounds as the solver choice asks for them, memoised. Each bound is a
// pure function of the phase term (function, and g for Henyey-Greenstein) and, for the Fixed
// falloff table, the cone's cosOuter; each costs ~40 ms of one core in release (the quadrature of
// the table's nodes and of its cells' derivatives, point_light.cpp), too much to pay per frame.
// So it is computed when a (term, cone) first appears and kept twice over:
// - per context (TableBoundCache, no lock): the frame's look-ups;
// - per process (a mutex, shared by every context): a re-created context, e.g. on a resize or a
//   preset switch, does not pay again.
// A term whose eccentricity changes every frame (an animated g) still pays it per new value.
#pragma once

#include <cstdint>

#include "tyndall/medium.h"

namespace tyndall::lights {

struct TableBoundKey {
    PhaseFunction function = PhaseFunction::Isotropic;
    float eccentricity = 0.0f; // 0 for every function but Henyey-Greenstein (they ignore it)
    float cosOuter = 0.0f;     // 0: the point table's bound; else the Fixed falloff table's
    bool operator==(const TableBoundKey& o) const {
        return function == o.function && eccentricity == o.eccentricity && cosOuter == o.cosOuter;
    }
};

// A term and cone as the key: g of a function that ignores it does not make a new bound.
TableBoundKey tableBoundKey(const PhaseTerm& term, float cosOuter);

// The most recent bounds of one context, a ring of 8. Trivially constructible: it lives in the
// Context's own allocation.
struct TableBoundCache {
    static constexpr uint32_t kEntries = 8;
    TableBoundKey keys[kEntries] = {};
    double bounds[kEntries] = {};
    uint32_t count = 0, next = 0;
};

// pointLightLutErrorBound (cosOuter 0) or fixedFalloffLutErrorBound at the term's table cells,
// from the context's cache, else the process's, else computed (and stored in both). Thread-safe
// for distinct `cache`s.
double tableBound(TableBoundCache& cache, const PhaseTerm& term, float cosOuter);

// Test support: the process cache's look-ups that had to compute the bound, since start.
uint64_t tableBoundComputations();

} // namespace tyndall::lights
