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

Float4x4 toFloat4x4(const glm::dmat4& m) {
    Float4x4 out;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            out.m[c * 4 + r] = float(m[c][r]);
    return out;
}

glm::dmat4 toGlm(const Float4x4& m) {
    glm::dmat4 out;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            out[c][r] = double(m.m[c * 4 + r]);
    return out;
}

ViewerDesc makeViewer(glm::dvec3 eye, glm::dvec3 target, double fovYDegrees, uint32_t width,
                      uint32_t height, double zNear, double zFar) {
    glm::dmat4 projection = glm::perspectiveRH_ZO(glm::radians(fovYDegrees),
                                                  double(width) / double(height), zNear, zFar);
    projection[1][1] = -projection[1][1]; // Vulkan: y down
    const glm::dmat4 view = glm::lookAtRH(eye, target, glm::dvec3(0, 1, 0));
    ViewerDesc v;
    v.projection = toFloat4x4(projection);
    v.viewProjection = toFloat4x4(projection * view);
    v.eyePosition = {float(eye.x), float(eye.y), float(eye.z)};
    v.viewport = {0, 0, width, height};
    v.zNear = float(zNear);
    v.zFar = float(zFar);
    return v;
}

image::Image planeDepth(const ViewerDesc& viewer, glm::dvec3 normal, double offset) {
    const uint32_t w = viewer.viewport.width, h = viewer.viewport.height;
    const glm::dmat4 vp = toGlm(viewer.viewProjection);
    const glm::dmat4 inv = glm::inverse(vp);
    const glm::dvec3 eye(viewer.eyePosition.x, viewer.eyePosition.y, viewer.eyePosition.z);
    image::Image depth(w, h, 1, 1.0f);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const glm::dvec2 ndc((x + 0.5) / w * 2 - 1, (y + 0.5) / h * 2 - 1);
            const glm::dvec4 far = inv * glm::dvec4(ndc, 1.0, 1.0);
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
    const glm::dmat4 inv = glm::inverse(toGlm(viewer.viewProjection));
    const double w = viewer.viewport.width, h = viewer.viewport.height;
    const glm::dvec4 p =
        inv * glm::dvec4((x + 0.5) / w * 2 - 1, (y + 0.5) / h * 2 - 1, depth.at(x, y), 1.0);
    const glm::dvec3 eye(viewer.eyePosition.x, viewer.eyePosition.y, viewer.eyePosition.z);
    const glm::dvec3 offset = glm::dvec3(p) / p.w - eye;
    const double d = glm::length(offset);
    return {offset / d, d};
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

Renderer::Renderer(Gpu& gpu, uint32_t width, uint32_t height) : gpu_(gpu) {
    vk::InitInfo info = gpu.initInfo();
    info.messageCallback = MessageLog::callback;
    info.messageUserData = &log;
    REQUIRE(vk::createBackend(info, &backend_) == Status::Ok);
    ContextDesc desc;
    desc.framebufferWidth = width;
    desc.framebufferHeight = height;
    desc.backend = backend_;
    desc.messageCallback = MessageLog::callback;
    desc.messageUserData = &log;
    REQUIRE(createContext(desc, &context_) == Status::Ok);
}

Renderer::~Renderer() {
    destroyContext(context_);
    vk::destroyBackend(&backend_);
}

image::Image Renderer::render(const Frame& frame, const image::Image& scene) {
    using namespace vk::headless;
    Device& device = gpu_.device;
    std::string error;
    DeviceImage depth, shadow, target;
    REQUIRE(createDepthImage(device, frame.depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                             &depth, &error));
    if (frame.shadowed)
        REQUIRE(createDepthImage(device, frame.shadowMap, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                 &shadow, &error));
    REQUIRE(createColorTarget(device, scene, &target, &error));

    Status statuses[4] = {};
    REQUIRE(device.submitAndWait(
        [&](VkCommandBuffer cmd) {
            statuses[0] =
                beginAccumulation(context_, cmd, &depth.texture, frame.viewer, frame.medium);
            statuses[1] = renderVolume(context_, cmd, frame.shadowed ? &shadow.texture : nullptr,
                                       frame.shadowDesc, frame.light, frame.volume);
            statuses[2] = endAccumulation(context_, cmd);
            statuses[3] =
                applyLighting(context_, cmd, &target.texture, &depth.texture, frame.postprocess);
        },
        &error));
    image::Image result;
    const bool read = readback(device, target, 3, &result, &error);
    destroyImage(device, &target);
    destroyImage(device, &shadow);
    destroyImage(device, &depth);
    INFO((log.errors.empty() ? std::string() : log.errors.back()));
    for (Status s : statuses)
        REQUIRE(s == Status::Ok);
    REQUIRE(read);
    return result;
}

FrameTimings Renderer::timings() {
    FrameTimings t;
    REQUIRE(getFrameTimings(context_, &t) == Status::Ok);
    return t;
}

Separated renderSeparated(Renderer& renderer, const Frame& frame) {
    const uint32_t w = frame.depth.width, h = frame.depth.height;
    Separated out;
    out.inScatter = renderer.render(frame, image::Image(w, h, 3, 0.0f));
    out.transmittance = renderer.render(frame, image::Image(w, h, 3, 1.0f));
    for (size_t i = 0; i < out.transmittance.data.size(); ++i)
        out.transmittance.data[i] -= out.inScatter.data[i];
    return out;
}

} // namespace tyndall::test
