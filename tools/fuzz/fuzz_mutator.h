// Turns fuzz bytes into descriptor fields: starting from a valid value, each field is kept or
// replaced by an edge case (0, -0, NaN, ±Inf, the type's extremes, a neighbour of the value, raw
// bits). Keeping is the most likely choice, and an exhausted input keeps everything, so inputs
// reach past the first check into the code behind it instead of all failing at one field.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <fuzzer/FuzzedDataProvider.h>

#include "tyndall/types.h"

namespace tyndall::fuzz {

class Mutator {
  public:
    explicit Mutator(FuzzedDataProvider& bytes) : bytes_(bytes) {}

    FuzzedDataProvider& bytes() { return bytes_; }

    float real(float value) {
        const uint8_t op = bytes_.ConsumeIntegral<uint8_t>();
        if (op < kKeep) return value;
        switch (op % 12) {
        case 0: return 0.0f;
        case 1: return -0.0f;
        case 2: return std::numeric_limits<float>::quiet_NaN();
        case 3: return std::numeric_limits<float>::infinity();
        case 4: return -std::numeric_limits<float>::infinity();
        case 5: return std::numeric_limits<float>::max();
        case 6: return std::numeric_limits<float>::denorm_min();
        case 7: return -value;
        case 8: return value * 1024.0f;
        case 9: return value / 1024.0f;
        case 10: return std::nextafter(value, std::numeric_limits<float>::infinity());
        default: {
            const uint32_t bits = bytes_.ConsumeIntegral<uint32_t>();
            float raw;
            std::memcpy(&raw, &bits, sizeof raw);
            return raw;
        }
        }
    }
    Float3 real3(Float3 v) { return {real(v.x), real(v.y), real(v.z)}; }
    void matrix(Float4x4* m) {
        for (float& x : m->m) x = real(x);
    }

    uint32_t integer(uint32_t value) {
        const uint8_t op = bytes_.ConsumeIntegral<uint8_t>();
        if (op < kKeep) return value;
        switch (op % 6) {
        case 0: return 0;
        case 1: return 1;
        case 2: return value + 1;
        case 3: return value - 1;
        case 4: return std::numeric_limits<uint32_t>::max();
        default: return bytes_.ConsumeIntegral<uint32_t>();
        }
    }
    // Any 32-bit value, out-of-range enumerators included (an engine's bad cast).
    template <class Enum> Enum enumeration(Enum value) {
        return static_cast<Enum>(integer(static_cast<uint32_t>(value)));
    }
    bool flag(bool value) {
        return bytes_.ConsumeIntegral<uint8_t>() < kKeep ? value : !value;
    }

    // A value in [lo, hi] for building a valid starting point.
    float pick(float lo, float hi) { return bytes_.ConsumeFloatingPointInRange(lo, hi); }
    uint32_t pick(uint32_t lo, uint32_t hi) { return bytes_.ConsumeIntegralInRange(lo, hi); }
    Float3 pick3(float lo, float hi) { return {pick(lo, hi), pick(lo, hi), pick(lo, hi)}; }

  private:
    // Out of 256: about 7 % of fields change.
    static constexpr uint8_t kKeep = 238;
    FuzzedDataProvider& bytes_;
};

} // namespace tyndall::fuzz
