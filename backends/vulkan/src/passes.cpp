// recordPass: one PassDesc into the engine's command buffer. Every pass follows the same steps:
// check its inputs, timestamp, update the constant blocks it reads, make the engine's images and
// the accumulation ready (barriers), draw, timestamp.
#include <algorithm>
#include <string>

#include "backend_state.h"
#include "barriers.h"
#include "pipeline/recording.h"
#include "lights/directional.h"
#include "volume/light_volume.h"

namespace tyndall::vk::detail {
namespace {

constexpr VkPipelineStageFlags2 kShaderStages = VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                                               VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                                               VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 kAttachmentStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkAccessFlags2 kAttachmentAccess =
    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;

const char* passName(PassKind kind) {
    switch (kind) {
    case PassKind::BeginAccumulation:
        return "BeginAccumulation";
    case PassKind::ScatteringToSceneDepth:
        return "ScatteringToSceneDepth";
    case PassKind::ShadowVolumeMesh:
        return "ShadowVolumeMesh";
    case PassKind::EndAccumulation:
        return "EndAccumulation";
    case PassKind::Composite:
        return "Composite";
    case PassKind::TemporalFilter:
        return "TemporalFilter";
    }
    return "unknown pass";
}

// Collects a pass's checks so every failure names the pass and the field.
struct Checker {
    const Backend& b;
    const PassDesc& pass;
    bool ok = true;
    bool require(bool condition, const std::string& what) {
        if (!condition && ok)
            b.report(Severity::Error,
                     std::string("vulkan backend, ") + passName(pass.kind) + ": " + what);
        ok = ok && condition;
        return condition;
    }
};

bool isReadableDepthLayout(VkImageLayout layout) {
    return layout == VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL ||
           layout == VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL ||
           layout == VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL ||
           layout == VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL || layout == VK_IMAGE_LAYOUT_GENERAL;
}

const Texture* checkDepthTexture(Checker& c, TextureHandle handle, const char* name) {
    const auto* t = static_cast<const Texture*>(handle);
    if (!c.require(t != nullptr, std::string(name) + " must not be null")) return nullptr;
    c.require(t->image && t->view, std::string(name) + ": image and view must be set");
    c.require(isReadableDepthLayout(t->layout),
              std::string(name) + ".layout must be DEPTH_STENCIL_READ_ONLY_OPTIMAL, "
                                  "DEPTH_READ_ONLY_OPTIMAL, SHADER_READ_ONLY_OPTIMAL, "
                                  "READ_ONLY_OPTIMAL or GENERAL");
    return t;
}

void checkSceneDepth(Checker& c, const Texture* depth) {
    if (!depth) return;
    c.require(depth->width >= c.b.framebufferWidth && depth->height >= c.b.framebufferHeight,
              "sceneDepth must cover the framebuffer (" + std::to_string(c.b.framebufferWidth) +
                  " x " + std::to_string(c.b.framebufferHeight) + " pixels)");
}

// The viewer's viewport, clamped to the framebuffer (the accumulation has its size).
VkRect2D viewportRect(const Backend& b, const GpuViewConstants& view) {
    const auto clampTo = [](float v, uint32_t hi) {
        return v <= 0.0f ? 0u : v >= float(hi) ? hi : uint32_t(v);
    };
    VkRect2D r;
    r.offset.x = int32_t(clampTo(view.viewport[0], b.framebufferWidth));
    r.offset.y = int32_t(clampTo(view.viewport[1], b.framebufferHeight));
    r.extent.width = clampTo(view.viewport[2], b.framebufferWidth - uint32_t(r.offset.x));
    r.extent.height = clampTo(view.viewport[3], b.framebufferHeight - uint32_t(r.offset.y));
    return r;
}

void writeTimestamp(Backend& b, VkCommandBuffer cmd, uint32_t slot) {
    if (slot == kNoTimestamp || !b.queryPool) return;
    // ALL_COMMANDS: the stamp is taken once all earlier work has finished, so consecutive slots
    // bracket exactly the work recorded between them.
    b.vk.vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, b.queryPool,
                              b.frameIndex * kTimestampSlots + slot);
    b.frames[b.frameIndex].writtenSlots |= 1u << slot;
}

// The constant blocks the pass reads, uploaded in the command buffer. The barrier before waits
// for every earlier reader (in this or any earlier submitted command buffer) of the buffer; the
// one after makes the new contents visible to the shaders.
void updateConstants(Backend& b, VkCommandBuffer cmd, const PassDesc& pass) {
    const VkBufferMemoryBarrier2 before =
        bufferBarrier(b.constants, kShaderStages, 0, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                      VK_ACCESS_2_TRANSFER_WRITE_BIT);
    pipelineBarrier(b.vk, cmd, &before, 1, nullptr, 0);
    if (pass.view)
        b.vk.vkCmdUpdateBuffer(cmd, b.constants, kViewOffset, sizeof(GpuViewConstants), pass.view);
    if (pass.light)
        b.vk.vkCmdUpdateBuffer(cmd, b.constants, kLightOffset, sizeof(GpuLightConstants),
                               pass.light);
    if (pass.composite)
        b.vk.vkCmdUpdateBuffer(cmd, b.constants, kCompositeOffset, sizeof(GpuCompositeConstants),
                               pass.composite);
}

VkBufferMemoryBarrier2 constantsReadable(const Backend& b) {
    return bufferBarrier(b.constants, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, kShaderStages,
                         VK_ACCESS_2_UNIFORM_READ_BIT);
}

// Prior writes to an engine image, by anything earlier in submission order, become visible to
// `dstStage`; the image stays in its layout.
VkImageMemoryBarrier2 engineImageBarrier(const Texture& t, VkPipelineStageFlags2 dstStage,
                                         VkAccessFlags2 dstAccess) {
    return imageBarrier(t.image, aspectsOf(t.format), VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                        VK_ACCESS_2_MEMORY_WRITE_BIT, t.layout, dstStage, dstAccess, t.layout);
}

// Earlier blends into the accumulation (another rendering instance) before this pass blends.
VkImageMemoryBarrier2 accumulationAttachmentBarrier(const Backend& b) {
    return imageBarrier(accumulationRenderImage(b), VK_IMAGE_ASPECT_COLOR_BIT, kAttachmentStage,
                        VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                        VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kAttachmentStage,
                        kAttachmentAccess, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
}

void beginRendering(const Backend& b, VkCommandBuffer cmd, VkImageView view, VkImageLayout layout,
                    VkAttachmentLoadOp load, const VkRect2D& area) {
    VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    attachment.imageView = view;
    attachment.imageLayout = layout;
    attachment.loadOp = load;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = area;
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &attachment;
    b.vk.vkCmdBeginRendering(cmd, &info);
}

Status beginAccumulation(Backend& b, VkCommandBuffer cmd, const PassDesc& pass) {
    Checker c{b, pass};
    c.require(pass.view != nullptr, "view constants must be set");
    const Texture* depth = checkDepthTexture(c, pass.sceneDepth, "sceneDepth");
    checkSceneDepth(c, depth);
    if (!c.ok) return Status::InvalidArgument;
    // A new ring entry: this frame's slots are reset before anything writes them.
    b.frameIndex = (b.frameIndex + 1) % b.info.framesInFlight;
    b.frames[b.frameIndex] = {++b.frameSerial, 0};
    if (b.queryPool)
        b.vk.vkCmdResetQueryPool(cmd, b.queryPool, b.frameIndex * kTimestampSlots, kTimestampSlots);
    writeTimestamp(b, cmd, pass.timestampBefore);
    updateConstants(b, cmd, pass);
    const VkBufferMemoryBarrier2 constants = constantsReadable(b);
    const VkImageMemoryBarrier2 depthRead = engineImageBarrier(
        *depth, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    pipelineBarrier(b.vk, cmd, &constants, 1, &depthRead, 1);
    recordDepthCopy(b, cmd, pass, *depth, viewportRect(b, *pass.view));
    // The previous frame's contents are discarded (UNDEFINED) once its composite read them.
    const VkImageMemoryBarrier2 toAttachment =
        imageBarrier(accumulationRenderImage(b), VK_IMAGE_ASPECT_COLOR_BIT,
                     kAttachmentStage | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     kAttachmentStage, kAttachmentAccess, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    pipelineBarrier(b.vk, cmd, nullptr, 0, &toAttachment, 1);
    const VkRect2D all{{0, 0}, {b.low.width, b.low.height}};
    beginRendering(b, cmd, accumulationRenderView(b), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_ATTACHMENT_LOAD_OP_CLEAR, all);
    b.vk.vkCmdEndRendering(cmd);
    b.accumulationState = AccumulationState::Accumulating;
    writeTimestamp(b, cmd, pass.timestampAfter);
    return Status::Ok;
}

// The mesh's facing rule relies on this (shadow_volume_mesh.vert): +1 when a triangle whose
// winding normal cross(W1 - W0, W2 - W0) faces the eye is front-facing for this view, the viewport
// of accumulationViewport (pipeline/; positive height: framebuffer y grows with NDC y) and the
// pipeline's VK_FRONT_FACE_COUNTER_CLOCKWISE, -1 when it is back-facing;
// 0 for a view so degenerate that the test triangle cannot tell. For a projection whose rays start
// at the eye (the clip x, y, w rows vanish at the eye) the answer is the same for every triangle's
// part in front of the eye, the only part clipping keeps (depth clamping drops the z planes, not
// -w <= x, y <= w): its framebuffer winding is a sign fixed by the matrix and the viewport times
// the side of the triangle's plane the eye lies on. So one test triangle, straight ahead at mid
// depth, decides it: un-projected from NDC, projected back with view.viewProjection, mapped to
// framebuffer coordinates as the rasterizer maps it, its signed area (Vulkan's a, which
// VK_FRONT_FACE_COUNTER_CLOCKWISE calls front-facing when positive) compared with
// dot(N, eye - W0). In double precision, so the test is never the weak link.
float eyeFacingIsFront(const GpuViewConstants& view, const VkViewport& viewport) {
    const auto mul = [](const float* m, const double p[4], double out[4]) {
        for (int r = 0; r < 4; ++r)
            out[r] = double(m[r]) * p[0] + double(m[4 + r]) * p[1] + double(m[8 + r]) * p[2] +
                     double(m[12 + r]) * p[3];
    };
    const double ndc[3][2] = {{-0.25, -0.25}, {0.25, -0.25}, {-0.25, 0.25}};
    double world[3][3], framebuffer[3][2];
    for (int i = 0; i < 3; ++i) {
        const double p[4] = {ndc[i][0], ndc[i][1], 0.5, 1.0};
        double w[4], clip[4];
        mul(view.inverseViewProjection, p, w);
        if (!(w[3] != 0.0)) return 0.0f;
        const double h[4] = {w[0] / w[3], w[1] / w[3], w[2] / w[3], 1.0};
        mul(view.viewProjection, h, clip);
        if (!(clip[3] > 0.0)) return 0.0f; // not in front of the eye
        for (int k = 0; k < 3; ++k)
            world[i][k] = h[k];
        framebuffer[i][0] = viewport.x + 0.5 * viewport.width * (1.0 + clip[0] / clip[3]);
        framebuffer[i][1] = viewport.y + 0.5 * viewport.height * (1.0 + clip[1] / clip[3]);
    }
    double area = 0.0; // Vulkan's a = -1/2 sum x_i y_(i+1) - x_(i+1) y_i
    for (int i = 0; i < 3; ++i) {
        const int n = (i + 1) % 3;
        area -=
            0.5 * (framebuffer[i][0] * framebuffer[n][1] - framebuffer[n][0] * framebuffer[i][1]);
    }
    double e1[3], e2[3], toEye[3];
    for (int k = 0; k < 3; ++k) {
        e1[k] = world[1][k] - world[0][k];
        e2[k] = world[2][k] - world[0][k];
        toEye[k] = double(view.eyePosition[k]) - world[0][k];
    }
    const double facing = (e1[1] * e2[2] - e1[2] * e2[1]) * toEye[0] +
                          (e1[2] * e2[0] - e1[0] * e2[2]) * toEye[1] +
                          (e1[0] * e2[1] - e1[1] * e2[0]) * toEye[2];
    if (!(area != 0.0) || !(facing != 0.0)) return 0.0f;
    return (area > 0.0) == (facing > 0.0) ? 1.0f : -1.0f;
}

Status accumulate(Backend& b, VkCommandBuffer cmd, const PassDesc& pass) {
    Checker c{b, pass};
    c.require(b.accumulationState == AccumulationState::Accumulating,
              "recorded outside BeginAccumulation ... EndAccumulation");
    c.require(pass.view && pass.light, "view and light constants must be set");
    // The scene distance comes from BeginAccumulation's depth copy (pipeline/), not sceneDepth.
    const Texture* depth = &b.low.accumulationDistanceTexture;
    const bool mesh = pass.kind == PassKind::ShadowVolumeMesh;
    const Texture* shadow = nullptr;
    if (mesh) {
        shadow = checkDepthTexture(c, pass.shadowMap, "shadowMap");
        c.require(pass.shadowLayout == ShadowMapLayout::Single ||
                      pass.shadowLayout == ShadowMapLayout::CascadedAtlas,
                  "only Single and CascadedAtlas shadow maps are implemented");
        const MeshPlan& m = pass.mesh;
        c.require(m.mesh == VolumeMesh::TiledHeightfield, "mesh.mesh must be TiledHeightfield");
        c.require(m.cellsU >= 2 && m.cellsV >= 2 && m.cellsU <= kMaxVolumeMeshCells &&
                      m.cellsV <= kMaxVolumeMeshCells,
                  "mesh cells must be in [2, kMaxVolumeMeshCells]");
        c.require(m.tilesU == (m.cellsU + kVolumeTileCells - 1) / kVolumeTileCells &&
                      m.tilesV == (m.cellsV + kVolumeTileCells - 1) / kVolumeTileCells,
                  "mesh.tilesU, tilesV must be the cells / kVolumeTileCells, rounded up");
        c.require(m.strideNumerator >= 1 && m.strideDenominator >= 1,
                  "mesh.strideNumerator and strideDenominator must be >= 1");
        if (pass.light && c.ok) {
            const float* p = pass.light->meshParams;
            const float* rect = pass.light->shadowRect;
            c.require(p[0] == float(m.cellsU) && p[1] == float(m.cellsV) &&
                          p[2] == float(m.strideNumerator) && p[3] == float(m.strideDenominator),
                      "light.meshParams must match mesh.cellsU, cellsV, strideNumerator, "
                      "strideDenominator");
            c.require(rect[0] >= 0.0f && rect[1] >= 0.0f && rect[2] >= 1.0f && rect[3] >= 1.0f &&
                          shadow && rect[0] + rect[2] <= float(shadow->width) &&
                          rect[1] + rect[3] <= float(shadow->height),
                      "light.shadowRect must lie inside the shadow map");
        }
    }
    VkViewport viewport{};
    VkRect2D rect{};
    if (c.ok) accumulationViewport(b, *pass.view, &viewport, &rect);
    const float facing = mesh && c.ok ? eyeFacingIsFront(*pass.view, viewport) : 0.0f;
    if (mesh && c.ok)
        c.require(facing != 0.0f, "view.viewProjection and view.inverseViewProjection do not "
                                  "project a triangle ahead of the eye (degenerate view)");
    if (!c.ok) return Status::InvalidArgument;
    if (pass.light->intensity[3] != float(LightType::Directional)) {
        b.report(Severity::Error, std::string("vulkan backend, ") + passName(pass.kind) +
                                      ": only directional lights are implemented");
        return Status::Unsupported;
    }

    writeTimestamp(b, cmd, pass.timestampBefore);
    updateConstants(b, cmd, pass);
    const VkBufferMemoryBarrier2 constants = constantsReadable(b);
    VkImageMemoryBarrier2 images[2] = {accumulationAttachmentBarrier(b)};
    if (shadow)
        images[1] = engineImageBarrier(
            *shadow, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    pipelineBarrier(b.vk, cmd, &constants, 1, images, shadow ? 2 : 1);
    // The light's per-pixel factor, before its first accumulation pass (the core always records
    // ScatteringToSceneDepth first); the mesh pass of the same light reads it too.
    if (!mesh) recordDirectionalFactor(b, cmd, viewportRect(b, *pass.view));
    if (mesh) classifyLightVolume(b, cmd, pass, *shadow);

    const VkRect2D all{{0, 0}, {b.low.width, b.low.height}};
    beginRendering(b, cmd, accumulationRenderView(b), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_ATTACHMENT_LOAD_OP_LOAD, all);
    b.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                           mesh ? b.volumePipeline : b.scatteringPipeline);
    pushDescriptors(b, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass, depth, shadow, false, mesh, true);
    b.vk.vkCmdSetViewport(cmd, 0, 1, &viewport);
    b.vk.vkCmdSetScissor(cmd, 0, 1, &rect);
    if (mesh) {
        drawLightVolume(b, cmd, pass.mesh, facing);
    } else {
        b.vk.vkCmdDraw(cmd, 3, 1, 0, 0);
    }
    b.vk.vkCmdEndRendering(cmd);
    writeTimestamp(b, cmd, pass.timestampAfter);
    return Status::Ok;
}

Status endAccumulation(Backend& b, VkCommandBuffer cmd, const PassDesc& pass) {
    Checker c{b, pass};
    if (!c.require(b.accumulationState == AccumulationState::Accumulating,
                   "recorded without BeginAccumulation"))
        return Status::InvalidState;
    writeTimestamp(b, cmd, pass.timestampBefore);
    recordResolve(b, cmd);
    b.accumulationState = AccumulationState::Readable;
    writeTimestamp(b, cmd, pass.timestampAfter);
    return Status::Ok;
}

Status composite(Backend& b, VkCommandBuffer cmd, const PassDesc& pass) {
    Checker c{b, pass};
    if (!c.require(b.accumulationState == AccumulationState::Readable,
                   "recorded before EndAccumulation"))
        return Status::InvalidState;
    c.require(pass.view && pass.composite, "view and composite constants must be set");
    // The composite un-projects its own pixels' depth (T and fog exact per pixel).
    const Texture* depth = checkDepthTexture(c, pass.sceneDepth, "sceneDepth");
    checkSceneDepth(c, depth);
    const auto* target = static_cast<const Texture*>(pass.sceneTarget);
    if (c.require(target != nullptr, "sceneTarget must not be null")) {
        c.require(target->image && target->view, "sceneTarget: image and view must be set");
        c.require(target->layout == VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL ||
                      target->layout == VK_IMAGE_LAYOUT_ATTACHMENT_OPTIMAL ||
                      target->layout == VK_IMAGE_LAYOUT_GENERAL,
                  "sceneTarget.layout must be COLOR_ATTACHMENT_OPTIMAL, ATTACHMENT_OPTIMAL or "
                  "GENERAL");
        c.require(target->width >= b.framebufferWidth && target->height >= b.framebufferHeight,
                  "sceneTarget must cover the framebuffer");
    }
    if (!c.ok) return Status::InvalidArgument;
    VkPipeline pipeline = VK_NULL_HANDLE;
    const auto quality = UpsampleQuality(uint32_t(pass.composite->upsample[0] + 0.5f));
    if (Status s = compositePipeline(b, target->format, quality, &pipeline); s != Status::Ok)
        return s;

    writeTimestamp(b, cmd, pass.timestampBefore);
    updateConstants(b, cmd, pass);
    const VkBufferMemoryBarrier2 constants = constantsReadable(b);
    const VkImageMemoryBarrier2 images[2] = {
        engineImageBarrier(*target, kAttachmentStage, kAttachmentAccess),
        engineImageBarrier(*depth, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                           VK_ACCESS_2_SHADER_SAMPLED_READ_BIT)};
    pipelineBarrier(b.vk, cmd, &constants, 1, images, 2);
    recordComposite(b, cmd, pass, pipeline, *target, *depth, viewportRect(b, *pass.view));
    writeTimestamp(b, cmd, pass.timestampAfter);
    return Status::Ok;
}

Status temporalFilter(Backend& b, VkCommandBuffer cmd, const PassDesc& pass) {
    Checker c{b, pass};
    if (!c.require(b.accumulationState == AccumulationState::Readable,
                   "recorded before EndAccumulation"))
        return Status::InvalidState;
    c.require(b.low.temporal, "the context's resources were created without temporalHistory");
    c.require(pass.view && pass.composite, "view and composite constants must be set");
    if (!c.ok) return Status::InvalidArgument;
    writeTimestamp(b, cmd, pass.timestampBefore);
    updateConstants(b, cmd, pass);
    const VkBufferMemoryBarrier2 constants = constantsReadable(b);
    pipelineBarrier(b.vk, cmd, &constants, 1, nullptr, 0);
    recordTemporalFilter(b, cmd, pass);
    writeTimestamp(b, cmd, pass.timestampAfter);
    return Status::Ok;
}

} // namespace

void pushDescriptors(const Backend& b, VkCommandBuffer cmd, VkPipelineBindPoint bindPoint,
                     const PassDesc& pass, const Texture* sceneDepth, const Texture* shadowMap,
                     bool accumulation, bool volumeTiles, bool lightFactor) {
    Descriptors d;
    if (pass.view) d.view(b);
    if (pass.light) d.light(b);
    if (pass.composite) d.composite(b);
    if (sceneDepth) d.image(kBindingSceneDepth, sceneDepth->view, sceneDepth->layout);
    if (shadowMap) d.image(kBindingShadowMap, shadowMap->view, shadowMap->layout);
    if (accumulation) d.shaderRead(kBindingAccumulation, b.accumulationView);
    if (lightFactor) d.shaderRead(kBindingLightFactor, b.lightFactor.view);
    if (volumeTiles)
        d.buffer(b.volumeTiles, kBindingVolumeTiles, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 0,
                 VK_WHOLE_SIZE);
    d.push(b, cmd, bindPoint);
}

Status recordPass(void* userData, CommandList cmdList, const PassDesc& pass) {
    Backend& b = *static_cast<Backend*>(userData);
    auto cmd = static_cast<VkCommandBuffer>(cmdList);
    Checker c{b, pass};
    c.require(b.resourcesCreated, "recordPass before createResources");
    c.require(cmd != VK_NULL_HANDLE, "the command list must not be null");
    c.require(pass.timestampBefore == kNoTimestamp || pass.timestampBefore < kTimestampSlots,
              "timestampBefore must be < kTimestampSlots or kNoTimestamp");
    c.require(pass.timestampAfter == kNoTimestamp || pass.timestampAfter < kTimestampSlots,
              "timestampAfter must be < kTimestampSlots or kNoTimestamp");
    if (!c.ok) return b.resourcesCreated ? Status::InvalidArgument : Status::InvalidState;
    switch (pass.kind) {
    case PassKind::BeginAccumulation:
        return beginAccumulation(b, cmd, pass);
    case PassKind::ScatteringToSceneDepth:
    case PassKind::ShadowVolumeMesh:
        return accumulate(b, cmd, pass);
    case PassKind::EndAccumulation:
        return endAccumulation(b, cmd, pass);
    case PassKind::Composite:
        return composite(b, cmd, pass);
    case PassKind::TemporalFilter:
        return temporalFilter(b, cmd, pass);
    }
    b.report(Severity::Error,
             "vulkan backend: unknown PassKind " + std::to_string(uint32_t(pass.kind)));
    return Status::InvalidArgument;
}

} // namespace tyndall::vk::detail
