#include "test_support.h"

#include <cmath>

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "tyndall/medium_model.h"

namespace tyndall::test {

void MessageLog::callback(Severity severity, const char* text, void* user) {
    auto* log = static_cast<MessageLog*>(user);
    if (severity == Severity::Error) log->errors.emplace_back(text);
    log->messages.emplace_back(text);
}

bool MessageLog::mentions(const std::string& needle) const {
    for (const std::string& m : messages)
        if (m.find(needle) != std::string::npos) return true;
    return false;
}

Gpu::Gpu(const vk::headless::DeviceOptions& options) {
    std::string error;
    INFO(error);
    REQUIRE(device.create(options, &error));
}

void Gpu::finish() {
    device.destroy();
    REQUIRE(device.validationMessages == 0);
}

ViewerDesc makeViewer(glm::dvec3 eye, glm::dvec3 target, double fovYDegrees, uint32_t width,
                      uint32_t height, double zNear, double zFar, DepthConvention convention) {
    const bool reversed = isReversed(convention);
    glm::dmat4 projection =
        glm::perspectiveRH_ZO(glm::radians(fovYDegrees), double(width) / double(height),
                              reversed ? zFar : zNear, reversed ? zNear : zFar);
    if (isInfinite(convention)) { // z = zNear / D, or 1 - zNear / D, at view depth D
        projection[2][2] = reversed ? 0.0 : -1.0;
        projection[3][2] = reversed ? zNear : -zNear;
    }
    projection[1][1] = -projection[1][1]; // Vulkan: y down
    const glm::dmat4 view = glm::lookAtRH(eye, target, glm::dvec3(0, 1, 0));
    ViewerDesc v;
    v.projection = toFloat4x4(projection);
    v.viewProjection = toFloat4x4(projection * view);
    v.eyePosition = {float(eye.x), float(eye.y), float(eye.z)};
    v.viewport = {0, 0, width, height};
    v.zNear = float(zNear);
    v.zFar = float(zFar);
    v.depthConvention = convention;
    return v;
}

bool isReversed(DepthConvention c) {
    return c == DepthConvention::Reversed || c == DepthConvention::ReversedInfinite;
}

bool isInfinite(DepthConvention c) {
    return c == DepthConvention::ReversedInfinite || c == DepthConvention::StandardInfinite;
}

image::Image planeDepth(const ViewerDesc& viewer, glm::dvec3 normal, double offset) {
    const uint32_t w = viewer.viewport.width, h = viewer.viewport.height;
    const glm::dmat4 vp = toGlm(viewer.viewProjection);
    const glm::dmat4 inv = glm::inverse(vp);
    const glm::dvec3 eye(viewer.eyePosition.x, viewer.eyePosition.y, viewer.eyePosition.z);
    image::Image depth(w, h, 1, isReversed(viewer.depthConvention) ? 0.0f : 1.0f);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const glm::dvec2 ndc((x + 0.5) / w * 2 - 1, (y + 0.5) / h * 2 - 1);
            const glm::dvec4 far = inv * glm::dvec4(ndc, 0.5, 1.0);
            const glm::dvec3 dir = glm::normalize(glm::dvec3(far) / far.w - eye);
            const double denom = glm::dot(normal, dir);
            if (std::abs(denom) < 1e-12) continue;
            const double t = (offset - glm::dot(normal, eye)) / denom;
            if (t <= 0) continue;
            const glm::dvec4 clip = vp * glm::dvec4(eye + t * dir, 1.0);
            const double z = clip.z / clip.w;
            if (z >= 0.0 && z <= 1.0) depth.at(x, y) = float(z);
        }
    return depth;
}

ShadowMapDesc orthoShadow(glm::dvec3 direction, glm::dvec3 centre, double halfExtent,
                          double depthRange, uint32_t resolution, bool reversed) {
    const glm::dvec3 l = glm::normalize(direction);
    const glm::dvec3 up = std::abs(l.y) > 0.9 ? glm::dvec3(0, 0, -1) : glm::dvec3(0, 1, 0);
    const glm::dvec3 eye = centre - l * (depthRange / 2);
    const glm::dmat4 view = glm::lookAtRH(eye, eye + l, up);
    glm::dmat4 projection =
        glm::orthoRH_ZO(-halfExtent, halfExtent, -halfExtent, halfExtent, 0.0, depthRange);
    if (reversed) {
        glm::dmat4 flip(1.0); // z' = w - z
        flip[2][2] = -1.0;
        flip[3][2] = 1.0;
        projection = flip * projection;
    }
    ShadowMapDesc desc;
    desc.layout = ShadowMapLayout::Single;
    desc.width = desc.height = resolution;
    desc.depth = reversed ? ShadowDepth::Reversed : ShadowDepth::Standard;
    desc.elementCount = 1;
    desc.elements[0].viewProjection = toFloat4x4(projection * view);
    desc.elements[0].width = desc.elements[0].height = resolution;
    return desc;
}

Ray pixelRay(const ViewerDesc& viewer, const image::Image& depth, uint32_t x, uint32_t y) {
    const glm::dmat4 vp = toGlm(viewer.viewProjection), inv = glm::inverse(vp);
    const double w = viewer.viewport.width, h = viewer.viewport.height;
    const glm::dvec2 ndc((x + 0.5) / w * 2 - 1, (y + 0.5) / h * 2 - 1);
    const glm::dvec3 eye(viewer.eyePosition.x, viewer.eyePosition.y, viewer.eyePosition.z);
    const DepthConvention convention = viewer.depthConvention;
    const double z = depth.at(x, y), farDepth = isReversed(convention) ? 0.0 : 1.0;
    if (!isInfinite(convention) || z != farDepth) {
        const glm::dvec4 p = inv * glm::dvec4(ndc, z, 1.0);
        const glm::dvec3 offset = glm::dvec3(p) / p.w - eye;
        const double d = glm::length(offset);
        if (!isInfinite(convention)) return {offset / d, d};
    }
    // With an infinite far plane the medium ends at view depth zFar: the sky plane, measured
    // along the axis where clip w grows, caps every distance.
    const glm::dvec4 mid = inv * glm::dvec4(ndc, 0.5, 1.0);
    const glm::dvec3 dir = glm::normalize(glm::dvec3(mid) / mid.w - eye);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(vp[0][3], vp[1][3], vp[2][3]));
    double d = double(viewer.zFar) / glm::dot(dir, axis);
    if (z != farDepth) {
        const glm::dvec4 p = inv * glm::dvec4(ndc, z, 1.0);
        d = std::min(d, glm::length(glm::dvec3(p) / p.w - eye));
    }
    return {dir, d};
}

glm::dvec3 directionalF(const MediumDesc& medium, const LightDesc& light, glm::dvec3 rayDir,
                        double d) {
    const glm::dvec3 l =
        glm::normalize(glm::dvec3(light.directional.direction.x, light.directional.direction.y,
                                  light.directional.direction.z));
    const Rgb s = scatteringPhase(medium, glm::dot(l, -rayDir));
    const Rgb t = extinction(medium);
    const auto g = [d](double sigma) { return sigma > 0 ? -std::expm1(-sigma * d) / sigma : d; };
    return {light.intensity.x * s.r * g(t.r), light.intensity.y * s.g * g(t.g),
            light.intensity.z * s.b * g(t.b)};
}

MediumDesc hazyMedium() {
    MediumDesc m;
    m.absorption = {0.01f, 0.012f, 0.015f};
    m.phaseTermCount = 2;
    m.phaseTerms[0].function = PhaseFunction::Rayleigh;
    m.phaseTerms[0].density = {0.01f, 0.02f, 0.04f};
    m.phaseTerms[1].function = PhaseFunction::HenyeyGreenstein;
    m.phaseTerms[1].density = {0.03f, 0.03f, 0.03f};
    m.phaseTerms[1].eccentricity = 0.6f;
    return m;
}

LightDesc testSun() {
    LightDesc l;
    l.type = LightType::Directional;
    l.intensity = {10.0f, 9.0f, 8.0f};
    l.directional.direction = {0.3f, -1.0f, 0.2f};
    return l;
}

Renderer::Renderer(Gpu& gpu, uint32_t width, uint32_t height) {
    ContextDesc desc;
    desc.framebufferWidth = width;
    desc.framebufferHeight = height;
    std::string error;
    INFO(error);
    REQUIRE(renderer_.create(gpu.device, desc, &error));
}

Renderer::Renderer(Gpu& gpu, const ContextDesc& desc) {
    std::string error;
    INFO(error);
    REQUIRE(renderer_.create(gpu.device, desc, &error));
}

namespace {

vk::headless::FrameInputs frameInputs(const Frame& frame) {
    vk::headless::FrameInputs in;
    in.viewer = frame.viewer;
    in.medium = frame.medium;
    in.depth = &frame.depth;
    vk::headless::FrameLight light;
    light.light = frame.light;
    if (frame.shadowed) light.shadowMap = &frame.shadowMap, light.shadowDesc = frame.shadowDesc;
    in.lights.push_back(light);
    in.volume = frame.volume;
    in.postprocess = frame.postprocess;
    return in;
}

} // namespace

image::Image Renderer::render(const Frame& frame, const image::Image& scene) {
    image::Image result;
    std::string error;
    const bool ok = renderer_.render(frameInputs(frame), scene, &result, &error);
    INFO(error);
    REQUIRE(ok);
    return result;
}

FrameTimings Renderer::timings() {
    FrameTimings t;
    std::string error;
    REQUIRE(renderer_.timings(&t, &error));
    return t;
}

Separated renderSeparated(Renderer& renderer, const Frame& frame) {
    vk::headless::FrameOutputs out;
    std::string error;
    const bool ok = renderer.frames().renderSeparated(frameInputs(frame), &out, &error);
    INFO(error);
    REQUIRE(ok);
    return {out.inScatter, out.transmittance};
}

Outputs renderOutputs(Renderer& renderer, const Frame& frame, const image::Image* scene) {
    Outputs out;
    std::string error;
    const bool ok = renderer.frames().renderOutputs(frameInputs(frame), scene, &out.composite,
                                                    &out.inScatter, &out.transmittance, &error);
    INFO(error);
    REQUIRE(ok);
    return out;
}

} // namespace tyndall::test
