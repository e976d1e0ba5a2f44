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

    // Cascades: the view depths [splitNear, splitFar) this element shadows.
    double splitNear = 0.0, splitFar = 3.0e38;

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
    double zNear = 0.0, zFar = 0.0;
    AttenuationMode attenuation = AttenuationMode::None;
    double attenuationFactors[3] = {1.0, 0.0, 0.0};
    // Spots.
    glm::dvec3 spotAxis{0.0, -1.0, 0.0}; // unit
    double cosOuter = 0.0;
    SpotFalloffMode falloff = SpotFalloffMode::None;
    double falloffPower = 1.0;

    Visibility visibility = Visibility::None;
    // ShadowMap mode.
    ShadowMapLayout layout = ShadowMapLayout::Single;
    std::vector<ShadowElement> elements;
    // Cascades: the viewer's view depth of a world point p is dot(viewDepthRow, (p, 1)) (clip w).
    glm::dvec4 viewDepthRow{0.0};
    bool reversedDepth = false;
    double depthBias = 0.0;
    // Analytic mode.
    const scene::Scene* scene = nullptr;
    const scene::SceneLight* sceneLight = nullptr;
    double analyticFeature = 0.0; // smallest primitive feature, metres; 0: none

    bool isLocal() const { return type != LightType::Directional; }
    bool cascaded() const {
        return layout == ShadowMapLayout::CascadedAtlas || layout == ShadowMapLayout::CascadedArray;
    }
};

// Checks `input` (the same rules integrate() applies) and fills *light. Returns false and sets
// *error naming the field otherwise.
// `viewer` stands in for LightInput::viewer where that is null (integrate(): Inputs::viewer).
bool prepareLight(const LightInput& input, PreparedLight* light, std::string* error,
                  const ViewerDesc* viewer = nullptr);

} // namespace tyndall::truth::internal
