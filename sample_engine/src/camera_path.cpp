#include "camera_path.h"

#include <cmath>

namespace engine {

tyndall::scene::Camera cameraAt(const tyndall::scene::Camera& start, float seconds) {
    // s runs 0 -> 1 -> 0 over a period (ease in and out at both ends), so the loop has no cut.
    const float phase = std::fmod(seconds, kPathPeriod) / kPathPeriod;
    const float s = 0.5f - 0.5f * std::cos(6.2831853f * phase);
    tyndall::scene::Camera c = start;
    c.eye.z = start.eye.z + 8.0f * s; // 8 m up the street, short of the tree and the boulder
    c.eye.x = start.eye.x + 1.6f * std::sin(3.14159265f * s);
    c.eye.y = start.eye.y + 0.04f * std::sin(40.0f * s); // the walk's gentle bob
    c.target.x = start.target.x - 2.0f * std::sin(3.14159265f * s);
    c.target.y = start.target.y - 1.5f * s;
    return c;
}

} // namespace engine
