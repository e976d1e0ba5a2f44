// The camera's walk down the street: a smooth, looping path as a function of time, eye at head
// height, looking up the street toward the low sun.
#pragma once

#include "tyndall/scene/scene.h"

namespace engine {

// The scene's camera moved to time `seconds` along the path (fov, planes and size unchanged).
// The path starts at the scene file's own eye and returns to it every kPathPeriod seconds.
constexpr float kPathPeriod = 16.0f;
tyndall::scene::Camera cameraAt(const tyndall::scene::Camera& start, float seconds);

} // namespace engine
