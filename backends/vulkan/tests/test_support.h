// Shared pieces of the backend tests: a validated headless device, a context on the Vulkan
// backend, frames rendered through the public API, and the CPU side of the closed forms.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "tyndall/context.h"
#include "tyndall/detail/matrix_conversion.h"
#include "tyndall/image/image.h"
#include "tyndall/vulkan/backend_vulkan.h"
#include "tyndall/vulkan/frame_renderer.h"
#include "tyndall/vulkan/headless.h"

namespace tyndall::test {

struct MessageLog {
    std::vector<std::string> errors;   // Severity::Error
    std::vector<std::string> messages; // every severity
    static void callback(Severity severity, const char* text, void* user);
    bool mentions(const std::string& needle) const;
};

// A headless device with the validation layer. finish() destroys it and requires that the layer
// reported nothing (leaks included); the destructor only destroys.
class Gpu {
  public:
    explicit Gpu(const vk::headless::DeviceOptions& options = {});
    vk::InitInfo initInfo() const { return device.initInfo(); }
    void finish();
    vk::headless::Device device;
};

// The core's conversions (GLM double <-> the API's float matrices).
inline Float4x4 toFloat4x4(const glm::dmat4& m) { return detail::fromGlm(m); }
using detail::toGlm;
bool isReversed(DepthConvention convention); // 1 at the near plane
bool isInfinite(DepthConvention convention); // no far plane: zFar is the sky distance

// A right-handed camera at `eye` looking at `target`, Vulkan clip space (y down, z in [0, 1] by
// `convention`; with an infinite one zFar is the sky distance).
ViewerDesc makeViewer(glm::dvec3 eye, glm::dvec3 target, double fovYDegrees, uint32_t width,
                      uint32_t height, double zNear, double zFar,
                      DepthConvention convention = DepthConvention::Standard);
// Camera clip depth of a scene made of the plane dot(normal, p) = offset (the far plane's depth
// where the ray misses it or, with a finite convention, meets it beyond the far plane), per
// pixel centre.
image::Image planeDepth(const ViewerDesc& viewer, glm::dvec3 normal, double offset);

// A directional light's orthographic shadow element: a box `halfExtent` across around `centre`,
// depth 0 at `centre - direction * depthRange / 2`, 1 at the opposite face.
ShadowMapDesc orthoShadow(glm::dvec3 direction, glm::dvec3 centre, double halfExtent,
                          double depthRange, uint32_t resolution, bool reversed);

// Per pixel centre: the normalized view ray (eye -> scene) and the scene distance, in double:
// up to the surface, and at most (sky pixels, surfaces beyond) to the plane at view depth zFar
// (docs/conventions.md).
struct Ray {
    glm::dvec3 direction;
    double distance;
};
Ray pixelRay(const ViewerDesc& viewer, const image::Image& depth, uint32_t x, uint32_t y);

// F(d) of a directional light in double (expm1: exact as σt -> 0), with the core's phase
// functions.
glm::dvec3 directionalF(const MediumDesc& medium, const LightDesc& light, glm::dvec3 rayDir,
                        double d);

// The frame tests' medium (a hazy mix of Rayleigh and Henyey-Greenstein, g = 0.6) and sun (from
// above and to the side, irradiance (10, 9, 8)).
MediumDesc hazyMedium();
LightDesc testSun();

// One frame's inputs.
struct Frame {
    ViewerDesc viewer;
    MediumDesc medium;
    image::Image depth; // 1 channel
    LightDesc light;
    bool shadowed = false;
    ShadowMapDesc shadowDesc; // when shadowed
    image::Image shadowMap;   // when shadowed
    VolumeDesc volume;
    PostprocessDesc postprocess;
};

// A context on the Vulkan backend, sized for the frames it renders; fails the test on any error.
class Renderer {
  public:
    Renderer(Gpu& gpu, uint32_t width, uint32_t height);
    // With the low-resolution pipeline's settings (downsample, msaaSamples, temporalFilter) of
    // `desc`, which also gives the size.
    Renderer(Gpu& gpu, const ContextDesc& desc);
    // Renders `frame` onto a target holding `scene` (3 channels) and returns the composite.
    image::Image render(const Frame& frame, const image::Image& scene);
    FrameTimings timings();
    vk::headless::FrameRenderer& frames() { return renderer_; }

  private:
    vk::headless::FrameRenderer renderer_;
};

// In-scattering L and transmittance T of a frame (FrameRenderer::renderSeparated).
struct Separated {
    image::Image inScatter, transmittance;
};
Separated renderSeparated(Renderer& renderer, const Frame& frame);

// A frame of a context with ContextDesc::separateOutputs (FrameRenderer::renderOutputs): the
// composite onto `scene` (null: no scene target, composite left empty) and the output textures
// read back, 4 channels each.
struct Outputs {
    image::Image composite, inScatter, transmittance;
};
Outputs renderOutputs(Renderer& renderer, const Frame& frame, const image::Image* scene);

} // namespace tyndall::test
