#include "time_of_day.h"

#include <algorithm>
#include <cmath>

namespace engine {
namespace {
tyndall::Float3 mix(const tyndall::Float3& a, const tyndall::Float3& b, float t) {
    return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t};
}
} // namespace

Sun sunAt(const tyndall::Float3& sunsetDirection, const tyndall::Float3& sunsetIrradiance,
          const tyndall::Float3& sunsetSky, const tyndall::Float3& sunsetAmbient, float seconds) {
    const float phase = std::fmod(seconds, kDayPeriod);
    const float x = std::min(phase / kSunsetTime, 1.0f);
    const float t = x * x * (3.0f - 2.0f * x); // 0 afternoon, 1 sunset
    // The sunset direction's azimuth is kept; its elevation rises back to the afternoon's.
    const tyndall::Float3 d = sunsetDirection;
    const float horizontal = std::sqrt(d.x * d.x + d.z * d.z);
    const float sunsetElevation = std::atan2(-d.y, horizontal);
    const float elevation =
        sunsetElevation +
        (1.0f - t) * (kAfternoonElevation * 3.14159265f / 180.0f - sunsetElevation);
    Sun sun;
    sun.direction = {d.x / horizontal * std::cos(elevation), -std::sin(elevation),
                     d.z / horizontal * std::cos(elevation)};
    const float peak = std::max({sunsetIrradiance.x, sunsetIrradiance.y, sunsetIrradiance.z});
    sun.irradiance = mix({peak * 1.1f, peak * 1.0f, peak * 0.85f}, sunsetIrradiance, t);
    sun.skyHorizon = mix({0.55f, 0.6f, 0.7f}, sunsetSky, t);
    sun.skyZenith = mix({0.2f, 0.3f, 0.55f}, {0.12f, 0.13f, 0.22f}, t);
    sun.ambient = mix({sunsetAmbient.x * 1.6f, sunsetAmbient.y * 1.6f, sunsetAmbient.z * 1.8f},
                      sunsetAmbient, t);
    return sun;
}

} // namespace engine
