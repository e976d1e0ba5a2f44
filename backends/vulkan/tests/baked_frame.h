// A test frame from a baked analytic scene: its camera, medium, depth and first light with its
// baked shadow map (the backend tests that use the CPU baker).
#pragma once

#include "test_support.h"
#include "tyndall/scene/baker.h"
#include "tyndall/scene/scene.h"

namespace tyndall::test {

inline Frame bakedFrame(const scene::Scene& s, const scene::BakedScene& baked) {
    Frame frame;
    frame.viewer = baked.viewer;
    frame.medium = s.medium;
    frame.depth = baked.depth;
    frame.light = s.lights[0].light;
    frame.shadowed = true;
    frame.shadowDesc = baked.lights[0].shadowDesc;
    frame.shadowMap = baked.lights[0].shadowMap;
    return frame;
}

} // namespace tyndall::test
