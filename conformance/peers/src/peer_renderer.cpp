#include "tyndall/peers/peer_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/glm.hpp>

#include "peer_constants.h"
#include "tyndall/detail/matrix_conversion.h"
#include "tyndall/gpu_constants.h"
#include "tyndall/suite/runner.h"

#include "froxel_apply_comp.h"
#include "froxel_inject_comp.h"
#include "froxel_integrate_comp.h"
#include "ray_march_comp.h"

namespace tyndall::peers {
namespace {

constexpr uint32_t kBindings = 7;
enum Binding : uint32_t {
    View = 0,
    Peer = 1,
    Depth = 2,
    Shadow = 3,
    Result = 4,
    Froxels = 5,
    History = 6, // a 16-byte placeholder; a temporal setting binds its own history's buffer
};

bool fail(std::string* error, const std::string& text, VkResult r = VK_SUCCESS) {
    if (error)
        *error = r == VK_SUCCESS ? text
                                 : text + " failed (VkResult " + std::to_string(int(r)) + ")";
    return false;
}

// The core's conversions, so the peers' matrices are the ones Tyndall's passes get.
using detail::copy;
using detail::toGlm;

void set(float (&dst)[4], double x, double y, double z, double w) {
    dst[0] = float(x), dst[1] = float(y), dst[2] = float(z), dst[3] = float(w);
}

// world → clip rebased to take camera-relative positions, in double so the translation cancels
// before anything is rounded (as the core does for its own constants).
glm::dmat4 cameraRelative(const Float4x4& worldToClip, const Float3& eye) {
    glm::dmat4 translate(1.0);
    translate[3] = glm::dvec4(double(eye.x), double(eye.y), double(eye.z), 1.0);
    return toGlm(worldToClip) * translate;
}

double skyDepth(const ViewerDesc& v) {
    const double ratio = double(v.zNear) / double(v.zFar);
    switch (v.depthConvention) {
    case DepthConvention::Standard: return 1.0;
    case DepthConvention::Reversed: return 0.0;
    case DepthConvention::ReversedInfinite: return ratio;
    case DepthConvention::StandardInfinite: return 1.0 - ratio;
    }
    return 1.0;
}

bool isReversed(DepthConvention c) {
    return c == DepthConvention::Reversed || c == DepthConvention::ReversedInfinite;
}

// The core's view block as its frame plan fills it for a full-resolution frame without jitter:
// the peers include Tyndall's own scattering.glsl, so the phase functions, view rays and scene
// distances are the same code.
GpuViewConstants viewConstants(const ViewerDesc& viewer, const MediumDesc& medium) {
    GpuViewConstants c{};
    const glm::dmat4 viewProjection = cameraRelative(viewer.viewProjection, viewer.eyePosition);
    copy(c.viewProjection, viewProjection);
    copy(c.inverseViewProjection, glm::inverse(viewProjection));
    set(c.viewport, viewer.viewport.x, viewer.viewport.y, viewer.viewport.width,
        viewer.viewport.height);
    set(c.depthParams, viewer.zNear, viewer.zFar, isReversed(viewer.depthConvention) ? 1.0 : 0.0,
        skyDepth(viewer));
    double sigmaT[3] = {medium.absorption.x, medium.absorption.y, medium.absorption.z};
    for (uint32_t i = 0; i < medium.phaseTermCount && i < kMaxPhaseTerms; ++i) {
        const PhaseTerm& t = medium.phaseTerms[i];
        sigmaT[0] += t.density.x, sigmaT[1] += t.density.y, sigmaT[2] += t.density.z;
        set(c.phaseScattering[i], t.density.x, t.density.y, t.density.z, double(t.function));
        set(c.phaseParams[i], t.eccentricity, 0.0, 0.0, 0.0);
    }
    set(c.extinction, sigmaT[0], sigmaT[1], sigmaT[2], 0.0);
    set(c.mediumParams, medium.phaseTermCount, 0.0, 0.0, 0.0);
    set(c.accumulation, 1.0, 1.0, 0.0, 0.0);
    return c;
}

struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;
    VkDeviceSize size = 0;
};

// The i-th point (i >= 0) of the radical-inverse sequence in `base`, wrapped to [-0.5, 0.5):
// point 0 is 0 (the cell's centre, so a reset history's first frame is the single-frame grid's),
// and the first b^k points of each axis cover it evenly.
double haltonOffset(uint32_t index, uint32_t base) {
    const double value = suite::halton(index, base);
    return value < 0.5 ? value : value - 1.0;
}

// The camera a frame was rendered from, as the next frame's reprojection needs it.
struct Camera {
    glm::dmat4 viewProjection{1.0}; // world → clip
    glm::dvec3 eye{0.0};
    glm::dvec3 axis{0.0, 0.0, 1.0}; // unit view axis
};

// One temporal setting's history: the blended injection of its last frame, kept per setting so
// that interleaved settings (the benchmark's rounds) each carry their own.
struct TemporalHistory {
    PeerSetting setting;
    Buffer buffer;
    uint32_t frames = 0; // frames blended into the buffer since the last reset (0: empty)
    uint32_t width = 0, height = 0;
    double zFar = 0.0;
    Camera camera;
};

bool sameGrid(const PeerSetting& a, const PeerSetting& b) {
    return a.tilePixels == b.tilePixels && a.slices == b.slices &&
           a.temporalFrames == b.temporalFrames;
}

} // namespace

std::string unsupportedReason(const std::vector<vk::headless::FrameLight>& lights) {
    if (lights.size() > TYNDALL_PEER_MAX_LIGHTS)
        return std::to_string(lights.size()) + " lights (the peer methods take up to " +
               std::to_string(TYNDALL_PEER_MAX_LIGHTS) + ")";
    for (size_t i = 0; i < lights.size(); ++i) {
        const vk::headless::FrameLight& l = lights[i];
        if (l.shadowMap && l.shadowDesc.elementCount > TYNDALL_PEER_MAX_ELEMENTS)
            return "light " + std::to_string(i) + ": more than " +
                   std::to_string(TYNDALL_PEER_MAX_ELEMENTS) + " shadow elements";
    }
    return "";
}

struct PeerRenderer::State {
    vk::headless::Device* device = nullptr;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkPipeline march = VK_NULL_HANDLE, inject = VK_NULL_HANDLE, integrate = VK_NULL_HANDLE,
               apply = VK_NULL_HANDLE;
    Buffer buffers[kBindings];
    std::vector<TemporalHistory> histories;
    bool descriptorsWritten = false;
    VkBuffer boundHistory = VK_NULL_HANDLE; // binding 6 as last written
    bool hasFrame = false;
    PeerConstants constants{};
    uint32_t width = 0, height = 0;
    double zFar = 0.0;
    Camera camera;

    bool allocate(Buffer& b, VkDeviceSize size, VkBufferUsageFlags usage, std::string* error);
    bool makeBuffer(Binding binding, VkDeviceSize size, std::string* error);
    void freeBuffer(Buffer& b);
    bool pipeline(const uint32_t* code, size_t bytes, VkPipeline* out, std::string* error);
    void writeDescriptors(const Buffer& history);
};

PeerRenderer::PeerRenderer() : state_(std::make_unique<State>()) {}
PeerRenderer::~PeerRenderer() { destroy(); }

bool PeerRenderer::State::makeBuffer(Binding binding, VkDeviceSize size, std::string* error) {
    Buffer& b = buffers[binding];
    size = std::max<VkDeviceSize>(size, 16);
    if (b.buffer != VK_NULL_HANDLE && b.size >= size) return true;
    freeBuffer(b);
    descriptorsWritten = false;
    // The grid is also the source of a temporal history's copy.
    const VkBufferUsageFlags usage =
        binding <= Peer ? VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT
                        : VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                              (binding == Froxels ? VK_BUFFER_USAGE_TRANSFER_SRC_BIT : 0);
    return allocate(b, size, usage, error);
}

bool PeerRenderer::State::allocate(Buffer& b, VkDeviceSize size, VkBufferUsageFlags usage,
                                   std::string* error) {
    const VkDevice d = device->device;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkResult r = vkCreateBuffer(d, &info, nullptr, &b.buffer);
    if (r != VK_SUCCESS) return fail(error, "vkCreateBuffer", r);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(d, b.buffer, &req);
    VkPhysicalDeviceMemoryProperties memory;
    vkGetPhysicalDeviceMemoryProperties(device->physicalDevice, &memory);
    // Host-visible and coherent, device-local where the device has such memory: the inputs are
    // written and the result read through the mapping, no staging copies.
    const VkMemoryPropertyFlags wanted =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    uint32_t type = UINT32_MAX;
    for (int pass = 0; pass < 2 && type == UINT32_MAX; ++pass)
        for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
            const VkMemoryPropertyFlags f = memory.memoryTypes[i].propertyFlags;
            const VkMemoryPropertyFlags need =
                pass == 0 ? wanted | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT : wanted;
            if ((req.memoryTypeBits & (1u << i)) && (f & need) == need) {
                type = i;
                break;
            }
        }
    if (type == UINT32_MAX) return fail(error, "no host-visible coherent memory for a buffer");
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = type;
    r = vkAllocateMemory(d, &alloc, nullptr, &b.memory);
    if (r != VK_SUCCESS)
        return fail(error, "vkAllocateMemory (" + std::to_string(size) + " bytes)", r);
    r = vkBindBufferMemory(d, b.buffer, b.memory, 0);
    if (r != VK_SUCCESS) return fail(error, "vkBindBufferMemory", r);
    r = vkMapMemory(d, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped);
    if (r != VK_SUCCESS) return fail(error, "vkMapMemory", r);
    b.size = size;
    return true;
}

void PeerRenderer::State::freeBuffer(Buffer& b) {
    if (!device) return;
    if (b.buffer) vkDestroyBuffer(device->device, b.buffer, nullptr);
    if (b.memory) vkFreeMemory(device->device, b.memory, nullptr); // unmaps
    b = Buffer{};
}

bool PeerRenderer::State::pipeline(const uint32_t* code, size_t bytes, VkPipeline* out,
                                   std::string* error) {
    return vk::headless::createComputePipeline(*device, code, bytes, pipelineLayout, out, error);
}

void PeerRenderer::State::writeDescriptors(const Buffer& history) {
    if (descriptorsWritten && boundHistory == history.buffer) return;
    VkDescriptorBufferInfo infos[kBindings];
    VkWriteDescriptorSet writes[kBindings];
    for (uint32_t i = 0; i < kBindings; ++i) {
        infos[i] = {i == History ? history.buffer : buffers[i].buffer, 0, VK_WHOLE_SIZE};
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstSet = set;
        writes[i].dstBinding = i;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType =
            i <= Peer ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[i].pBufferInfo = &infos[i];
    }
    vkUpdateDescriptorSets(device->device, kBindings, writes, 0, nullptr);
    descriptorsWritten = true;
    boundHistory = history.buffer;
}

bool PeerRenderer::create(vk::headless::Device& device, std::string* error) {
    destroy();
    State& s = *state_;
    s.device = &device;
    VkDescriptorSetLayoutBinding bindings[kBindings];
    for (uint32_t i = 0; i < kBindings; ++i) {
        bindings[i] = {};
        bindings[i].binding = i;
        bindings[i].descriptorType =
            i <= Peer ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        bindings[i].descriptorCount = 1;
        bindings[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    }
    VkDescriptorSetLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    layoutInfo.bindingCount = kBindings;
    layoutInfo.pBindings = bindings;
    VkResult r = vkCreateDescriptorSetLayout(device.device, &layoutInfo, nullptr, &s.setLayout);
    if (r != VK_SUCCESS) return fail(error, "vkCreateDescriptorSetLayout", r);
    VkPipelineLayoutCreateInfo pipelineInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pipelineInfo.setLayoutCount = 1;
    pipelineInfo.pSetLayouts = &s.setLayout;
    r = vkCreatePipelineLayout(device.device, &pipelineInfo, nullptr, &s.pipelineLayout);
    if (r != VK_SUCCESS) return fail(error, "vkCreatePipelineLayout", r);
    if (device.properties.limits.maxUniformBufferRange < sizeof(PeerConstants))
        return fail(error, "the device's maxUniformBufferRange (" +
                               std::to_string(device.properties.limits.maxUniformBufferRange) +
                               " bytes) is below the peers' constant block (" +
                               std::to_string(sizeof(PeerConstants)) + " bytes)");
    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2},
                                          {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 5}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 2;
    poolInfo.pPoolSizes = sizes;
    r = vkCreateDescriptorPool(device.device, &poolInfo, nullptr, &s.pool);
    if (r != VK_SUCCESS) return fail(error, "vkCreateDescriptorPool", r);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = s.pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &s.setLayout;
    r = vkAllocateDescriptorSets(device.device, &alloc, &s.set);
    if (r != VK_SUCCESS) return fail(error, "vkAllocateDescriptorSets", r);
    if (!s.pipeline(ray_march_comp, sizeof ray_march_comp, &s.march, error) ||
        !s.pipeline(froxel_inject_comp, sizeof froxel_inject_comp, &s.inject, error) ||
        !s.pipeline(froxel_integrate_comp, sizeof froxel_integrate_comp, &s.integrate, error) ||
        !s.pipeline(froxel_apply_comp, sizeof froxel_apply_comp, &s.apply, error))
        return false;
    return s.makeBuffer(View, sizeof(GpuViewConstants), error) &&
           s.makeBuffer(Peer, sizeof(PeerConstants), error) &&
           s.makeBuffer(History, 16, error);
}

void PeerRenderer::destroy() {
    State& s = *state_;
    if (!s.device) return;
    const VkDevice d = s.device->device;
    vkDeviceWaitIdle(d);
    for (Buffer& b : s.buffers)
        s.freeBuffer(b);
    for (TemporalHistory& h : s.histories)
        s.freeBuffer(h.buffer);
    for (VkPipeline* p : {&s.march, &s.inject, &s.integrate, &s.apply}) {
        if (*p) vkDestroyPipeline(d, *p, nullptr);
        *p = VK_NULL_HANDLE;
    }
    if (s.pool) vkDestroyDescriptorPool(d, s.pool, nullptr); // frees the set
    if (s.pipelineLayout) vkDestroyPipelineLayout(d, s.pipelineLayout, nullptr);
    if (s.setLayout) vkDestroyDescriptorSetLayout(d, s.setLayout, nullptr);
    *state_ = State{};
}

bool PeerRenderer::setFrame(const vk::headless::FrameInputs& in, std::string* error) {
    State& s = *state_;
    s.hasFrame = false;
    if (!s.device) return fail(error, "PeerRenderer::setFrame before create");
    if (!in.depth || in.depth->channels != 1 || in.depth->width == 0 || in.depth->height == 0)
        return fail(error, "FrameInputs::depth must be a 1-channel image");
    const std::string reason = unsupportedReason(in.lights);
    if (!reason.empty()) return fail(error, reason);
    const uint32_t w = in.depth->width, h = in.depth->height;

    PeerConstants c{};
    set(c.frame, w, h, double(in.lights.size()), 0.0);
    const glm::dmat4 vp = toGlm(in.viewer.viewProjection);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(vp[0][3], vp[1][3], vp[2][3]));
    set(c.viewAxis, axis.x, axis.y, axis.z, 0.0);
    const Float3& viewerEye = in.viewer.eyePosition;
    const Camera camera{vp, glm::dvec3(viewerEye.x, viewerEye.y, viewerEye.z), axis};
    size_t shadowTexels = 0;
    for (const vk::headless::FrameLight& l : in.lights)
        if (l.shadowMap && l.shadowDesc.elementCount > 0) shadowTexels += l.shadowMap->data.size();
    if (!s.makeBuffer(Depth, VkDeviceSize(w) * h * sizeof(float), error) ||
        !s.makeBuffer(Shadow, VkDeviceSize(shadowTexels) * sizeof(float), error))
        return false;
    std::memcpy(s.buffers[Depth].mapped, in.depth->data.data(), size_t(w) * h * sizeof(float));
    size_t offset = 0;
    for (size_t i = 0; i < in.lights.size(); ++i) {
        const vk::headless::FrameLight& l = in.lights[i];
        PeerLight& g = c.lights[i];
        const bool local = l.light.type != LightType::Directional;
        const Float3& dir = local ? l.light.spot.direction : l.light.directional.direction;
        const glm::dvec3 d = glm::normalize(glm::dvec3(dir.x, dir.y, dir.z));
        const ShadowMapDesc& desc = l.shadowDesc;
        const bool shadowed = l.shadowMap && desc.elementCount > 0;
        const bool cascaded = desc.layout == ShadowMapLayout::CascadedAtlas ||
                              desc.layout == ShadowMapLayout::CascadedArray;
        set(g.intensity, l.light.intensity.x, l.light.intensity.y, l.light.intensity.z,
            shadowed ? desc.elementCount : 0);
        set(g.direction, d.x, d.y, d.z, shadowed && cascaded ? 1.0 : 0.0);
        const Float3& p = l.light.local.position;
        const Float3& eye = in.viewer.eyePosition;
        set(g.position, double(p.x) - eye.x, double(p.y) - eye.y, double(p.z) - eye.z,
            double(l.light.type));
        if (local) {
            const bool spot = l.light.type == LightType::Spot;
            set(g.local, l.light.local.zNear, l.light.local.zFar,
                shadowed && desc.layout == ShadowMapLayout::DualParaboloid ? 1.0 : 0.0,
                double(l.light.local.attenuation));
            set(g.spot, spot ? double(l.light.spot.cosOuter) : -2.0,
                spot ? double(l.light.spot.falloff) : 0.0, l.light.spot.falloffPower, 0.0);
            const float* a = l.light.local.attenuationFactors;
            set(g.attenuation, a[0], a[1], a[2], 0.0);
        }
        if (!shadowed) continue;
        const image::Image& map = *l.shadowMap;
        if (map.channels != 1)
            return fail(error,
                        "light " + std::to_string(i) + ": the shadow map must have 1 channel");
        set(g.shadowImage, map.width, 0.0, desc.depth == ShadowDepth::Reversed ? 1.0 : 0.0,
            double(offset));
        const bool layered = desc.layout == ShadowMapLayout::CascadedArray ||
                             desc.layout == ShadowMapLayout::Cube;
        for (uint32_t e = 0; e < desc.elementCount; ++e) {
            const ShadowMapElement& el = desc.elements[e];
            const double row = layered ? double(el.arrayLayer) * desc.height : double(el.offsetY);
            const double col = layered ? 0.0 : double(el.offsetX);
            if (col + el.width > map.width || row + el.height > map.height)
                return fail(error, "light " + std::to_string(i) + ": shadow element " +
                                       std::to_string(e) + " lies outside its shadow image");
            set(g.elementRect[e], col, row, el.width, el.height);
            set(g.elementSplit[e], el.splitNear, el.splitFar, 0.0, 0.0);
            copy(g.elementMatrix[e], cameraRelative(el.viewProjection, in.viewer.eyePosition));
        }
        std::memcpy(static_cast<float*>(s.buffers[Shadow].mapped) + offset, map.data.data(),
                    map.data.size() * sizeof(float));
        offset += map.data.size();
    }
    const GpuViewConstants view = viewConstants(in.viewer, in.medium);
    std::memcpy(s.buffers[View].mapped, &view, sizeof view);
    s.constants = c;
    s.width = w, s.height = h;
    s.zFar = in.viewer.zFar;
    s.camera = camera;
    s.hasFrame = true;
    return true;
}

void PeerRenderer::resetHistory() {
    for (TemporalHistory& h : state_->histories)
        h.frames = 0;
}

void PeerRenderer::resetHistory(const PeerSetting& setting) {
    for (TemporalHistory& h : state_->histories)
        if (sameGrid(h.setting, setting)) h.frames = 0;
}

bool PeerRenderer::render(const PeerSetting& setting, PeerOutputs* out, std::string* error) {
    State& s = *state_;
    if (!s.hasFrame) return fail(error, "PeerRenderer::render without a frame (setFrame)");
    const std::string settingProblem = settingError(setting);
    if (!settingProblem.empty()) return fail(error, settingProblem);
    PeerConstants c = s.constants;
    uint32_t grid[3] = {1, 1, 1};
    const bool froxel = setting.method == PeerMethod::Froxel;
    set(c.march, setting.steps, 0.0, 0.0, 0.0);
    if (froxel) {
        froxelGrid(setting, s.width, s.height, grid);
        set(c.froxelGrid, grid[0], grid[1], grid[2], setting.tilePixels);
        // Two doublings of (z + x) over the grid: thin slices near the eye, growing
        // exponentially, the last one ending at zFar (the medium's end for every pixel).
        const double perDoubling = double(grid[2]) / 2.0;
        set(c.froxelDepth, s.zFar / (std::exp2(double(grid[2]) / perDoubling) - 1.0), perDoubling,
            0.0, 0.0);
    }
    const VkDeviceSize cells = VkDeviceSize(grid[0]) * grid[1] * grid[2];
    const VkDeviceSize gridBytes = cells * 4 * sizeof(float);
    if (!s.makeBuffer(Result, VkDeviceSize(s.width) * s.height * 2 * 4 * sizeof(float), error) ||
        !s.makeBuffer(Froxels, froxel ? gridBytes : 16, error))
        return false;

    // Temporal: this setting's history, emptied when the frame's grid no longer matches it (a
    // new size or far plane moves every cell).
    TemporalHistory* history = nullptr;
    const bool temporal = froxel && setting.temporalFrames > 0;
    if (temporal) {
        for (TemporalHistory& h : s.histories)
            if (sameGrid(h.setting, setting)) history = &h;
        if (!history) {
            s.histories.push_back({});
            history = &s.histories.back();
            history->setting = setting;
        }
        if (history->buffer.buffer == VK_NULL_HANDLE || history->buffer.size < gridBytes) {
            s.freeBuffer(history->buffer);
            history->frames = 0;
            s.descriptorsWritten = false; // a new buffer may reuse the old handle's value
            if (!s.allocate(history->buffer, gridBytes,
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            error))
                return false;
        }
        if (history->width != s.width || history->height != s.height ||
            history->zFar != s.zFar)
            history->frames = 0;
        const uint32_t n = history->frames;
        set(c.froxelJitter, haltonOffset(n, 2), haltonOffset(n, 3), haltonOffset(n, 5),
            std::min(kHistoryWeight, double(n) / double(n + 1)));
        const glm::dvec3 offset = s.camera.eye - history->camera.eye;
        set(c.historyOffset, offset.x, offset.y, offset.z, 0.0);
        const glm::dvec3& axis = history->camera.axis;
        set(c.historyAxis, axis.x, axis.y, axis.z, 0.0);
        // Previous clip of a point given relative to this frame's eye: the previous world →
        // clip rebased to this eye, in double (the translation cancels before rounding).
        glm::dmat4 translate(1.0);
        translate[3] = glm::dvec4(s.camera.eye, 1.0);
        copy(c.historyViewProjection, history->camera.viewProjection * translate);
    }
    std::memcpy(s.buffers[Peer].mapped, &c, sizeof c);
    s.writeDescriptors(history ? history->buffer : s.buffers[History]);

    const auto groups = [](uint32_t n, uint32_t size) { return (n + size - 1) / size; };
    const auto barrierFrom = [](VkCommandBuffer cmd, VkPipelineStageFlags from,
                                VkAccessFlags written, VkPipelineStageFlags to,
                                VkAccessFlags access) {
        VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        b.srcAccessMask = written;
        b.dstAccessMask = access;
        vkCmdPipelineBarrier(cmd, from, to, 0, 1, &b, 0, nullptr, 0, nullptr);
    };
    const auto barrier = [&](VkCommandBuffer cmd, VkPipelineStageFlags to, VkAccessFlags access) {
        barrierFrom(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT, to,
                    access);
    };
    const auto record = [&](VkCommandBuffer cmd) {
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, s.pipelineLayout, 0, 1, &s.set,
                                0, nullptr);
        if (!froxel) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, s.march);
            vkCmdDispatch(cmd, groups(s.width, 8), groups(s.height, 8), 1);
        } else {
            const VkAccessFlags readWrite = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, s.inject);
            vkCmdDispatch(cmd, groups(grid[0], 4), groups(grid[1], 4), groups(grid[2], 4));
            if (temporal) {
                // The blended injection is the next frame's history: copied out before the
                // integration overwrites the grid in place, and visible to the next frame's
                // injection (a later submission) before it reads it.
                barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
                const VkBufferCopy region{0, 0, gridBytes};
                vkCmdCopyBuffer(cmd, s.buffers[Froxels].buffer, history->buffer.buffer, 1,
                                &region);
                barrierFrom(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                            VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
            }
            barrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, readWrite);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, s.integrate);
            vkCmdDispatch(cmd, groups(grid[0], 8), groups(grid[1], 8), 1);
            barrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, s.apply);
            vkCmdDispatch(cmd, groups(s.width, 8), groups(s.height, 8), 1);
        }
        barrier(cmd, VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
    };
    double hostMs = 0.0;
    if (!s.device->submitAndWait(record, error, &hostMs)) return false;
    if (temporal) {
        out->historyFrames = history->frames;
        history->frames = std::min<uint32_t>(history->frames + 1, UINT32_MAX - 1);
        history->width = s.width, history->height = s.height;
        history->zFar = s.zFar;
        history->camera = s.camera;
    } else {
        out->historyFrames = 0;
    }

    const float* result = static_cast<const float*>(s.buffers[Result].mapped);
    out->inScatter = image::Image(s.width, s.height, 3, 0.0f);
    out->transmittance = image::Image(s.width, s.height, 3, 0.0f);
    const size_t pixels = size_t(s.width) * s.height;
    for (size_t p = 0; p < pixels; ++p)
        for (size_t ch = 0; ch < 3; ++ch) {
            out->inScatter.data[3 * p + ch] = result[8 * p + ch];
            out->transmittance.data[3 * p + ch] = result[8 * p + 4 + ch];
        }
    out->hostMs = hostMs;
    return true;
}

} // namespace tyndall::peers

namespace tyndall::peers {

bool renderMeasured(PeerRenderer& renderer, const PeerSetting& setting, PeerOutputs* out,
                    std::string* error) {
    if (setting.method != PeerMethod::Froxel || setting.temporalFrames == 0)
        return renderer.render(setting, out, error);
    renderer.resetHistory();
    std::vector<double> times;
    for (uint32_t i = 0; i < setting.temporalFrames; ++i) {
        if (!renderer.render(setting, out, error)) return false;
        times.push_back(out->hostMs);
    }
    std::sort(times.begin(), times.end());
    out->hostMs = times[times.size() / 2];
    return true;
}

} // namespace tyndall::peers
