// Time of day: the sun sinks from the afternoon to the scene's sunset and stays there, its light
// reddening as it goes; the sky follows.
#pragma once

#include "tyndall/types.h"

namespace engine {

struct Sun {
    tyndall::Float3 direction;  // propagation (from the sun into the scene), unit
    tyndall::Float3 irradiance; // W/m^2 on a plane facing the sun
    tyndall::Float3 skyHorizon, skyZenith, ambient;
};

// `sunset` is the scene file's light (direction and irradiance) and sky: reached at kSunsetTime
// seconds and held for the rest of each kDayPeriod; at 0 the sun stands kAfternoonElevation
// degrees high, whiter and brighter.
constexpr float kSunsetTime = 8.0f;
constexpr float kDayPeriod = 16.0f;
constexpr float kAfternoonElevation = 26.0f;
Sun sunAt(const tyndall::Float3& sunsetDirection, const tyndall::Float3& sunsetIrradiance,
          const tyndall::Float3& sunsetSky, const tyndall::Float3& sunsetAmbient, float seconds);

} // namespace engine
