#include "lights/table_bounds.h"

#include <atomic>
#include <mutex>

#include "lights/falloff_table.h"
#include "lights/point_light.h"

namespace tyndall::lights {
namespace {

// The process's bounds: a ring of 256 (more distinct terms and cones than the scenes of a process
// use, few enough that a linear search under the lock costs microseconds beside a computation's
// ~40 ms).
struct ProcessBounds {
    static constexpr uint32_t kEntries = 256;
    std::mutex mutex;
    TableBoundKey keys[kEntries] = {};
    double bounds[kEntries] = {};
    uint32_t count = 0, next = 0;
};

ProcessBounds& processBounds() {
    static ProcessBounds bounds; // constructed on first use, thread-safe (C++11 statics)
    return bounds;
}

std::atomic<uint64_t> computations{0};

template <class Ring> bool find(const Ring& ring, const TableBoundKey& key, double* bound) {
    for (uint32_t i = 0; i < ring.count; ++i)
        if (ring.keys[i] == key) {
            *bound = ring.bounds[i];
            return true;
        }
    return false;
}

template <class Ring> void store(Ring& ring, const TableBoundKey& key, double bound) {
    ring.keys[ring.next] = key;
    ring.bounds[ring.next] = bound;
    ring.next = (ring.next + 1) % Ring::kEntries;
    if (ring.count < Ring::kEntries) ++ring.count;
}

double compute(const TableBoundKey& key) {
    ++computations;
    if (key.cosOuter == 0.0f) return pointLightLutErrorBound(key.function, key.eccentricity);
    return fixedFalloffLutErrorBound(pointLutCells(key.function, key.eccentricity), key.cosOuter);
}

} // namespace

TableBoundKey tableBoundKey(const PhaseTerm& term, float cosOuter) {
    TableBoundKey key;
    key.function = term.function;
    key.eccentricity =
        term.function == PhaseFunction::HenyeyGreenstein ? term.eccentricity : 0.0f;
    key.cosOuter = cosOuter;
    return key;
}

double tableBound(TableBoundCache& cache, const PhaseTerm& term, float cosOuter) {
    const TableBoundKey key = tableBoundKey(term, cosOuter);
    double bound = 0.0;
    if (find(cache, key, &bound)) return bound;
    ProcessBounds& shared = processBounds();
    bool found;
    {
        std::lock_guard<std::mutex> lock(shared.mutex);
        found = find(shared, key, &bound);
    }
    if (!found) {
        // Outside the lock: two contexts may compute the same bound at once (the same value),
        // rather than one waiting ~40 ms on the other's lock for an unrelated key.
        bound = compute(key);
        std::lock_guard<std::mutex> lock(shared.mutex);
        double stored;
        if (!find(shared, key, &stored)) store(shared, key, bound);
    }
    store(cache, key, bound);
    return bound;
}

uint64_t tableBoundComputations() { return computations.load(); }

} // namespace tyndall::lights
