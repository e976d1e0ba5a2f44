// A LightInput validated once and converted to the double-precision form every ray uses.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "tyndall/truth/integrator.h"

namespace tyndall::truth::internal {

// One shadow-map element: its world → clip matrix and where its texels are in the image.
struct ShadowElement {
    glm::dmat4 viewProjection{1.0};
    uint32_t width = 0, height = 0; // texels
    const float* texels = nullptr;  // texel (0, 0) of the element, channel 0
    size_t rowStride = 0;           // floats from one texel row to the next
    size_t texelStride = 0;         // floats from one texel to the next in a row

    double texel(uint32_t i, uint32_t j) const {
        return double(texels[j * rowStride + i * texelStride]);
    }
};

struct PreparedLight {
    LightType type = LightType::Directional;
    double intensity[3] = {0.0, 0.0, 0.0};
    glm::dvec3 direction{0.0, -1.0, 0.0}; // directional: propagation, unit
    // Local lights.
    glm::dvec3 position{0.0};
    double zFar = 0.0;
    AttenuationMode attenuation = AttenuationMode::None;
    double attenuationFactors[3] = {1.0, 0.0, 0.0};
    // Spots.
    glm::dvec3 spotAxis{0.0, -1.0, 0.0}; // unit
    double cosOuter = 0.0;
    SpotFalloffMode falloff = SpotFalloffMode::None;
    double falloffPower = 1.0;

    Visibility visibility = Visibility::None;
    // ShadowMap mode.
    std::vector<ShadowElement> elements;
    bool reversedDepth = false;
    double depthBias = 0.0;
    // Analytic mode.
    const scene::Scene* scene = nullptr;
    const scene::SceneLight* sceneLight = nullptr;
    double analyticFeature = 0.0; // smallest primitive feature, metres; 0: none

    bool isLocal() const { return type != LightType::Directional; }
};

// Checks `input` (the same rules integrate() applies) and fills *light. Returns false and sets
// *error naming the field otherwise.
bool prepareLight(const LightInput& input, PreparedLight* light, std::string* error);

} // namespace tyndall::truth::internal
