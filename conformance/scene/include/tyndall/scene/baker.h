// The deterministic CPU baker: ray-casts an analytic scene into the inputs every backend gets —
// camera depth, scene colour and one shadow map per light — so all of them see identical data.
#pragma once

#include <vector>

#include "tyndall/image/image.h"
#include "tyndall/scene/scene.h"

namespace tyndall::scene {

struct BakedLight {
    ShadowMapDesc shadowDesc; // elementCount == 0 when the light casts no shadow
    image::Image
        shadowMap; // 1 channel, element depth per texel centre (1 = nothing; 0 when reversed)
};

struct BakedScene {
    ViewerDesc viewer;
    image::Image
        depth; // 1 channel, camera clip depth z/w per pixel centre (far plane: 1, or 0 reversed)
    image::Image colour;            // 3 channels, linear scene radiance
    std::vector<BakedLight> lights; // parallel to Scene::lights
};

// Deterministic: same scene, same bytes, whatever the thread count. Uses up to `threads` threads
// (0: hardware concurrency).
BakedScene bake(const Scene& scene, unsigned threads = 0);

} // namespace tyndall::scene
