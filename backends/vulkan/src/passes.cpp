// recordPass: one PassDesc into the engine's command buffer. Every pass follows the same steps:
// check its inputs, timestamp, write the constant blocks it reads into the frame's ring slot (the
// first pass that carries each), make Tyndall's own targets ready (barriers; the engine's images
// are the engine's to synchronize, backend_vulkan.h), draw, timestamp. A pass that passed its
// checks records inside one label region (debug_labels.h), closed on every return.
#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <initializer_list>
#include <cstring>

#include "backend_state.h"
#include "barriers.h"
#include "debug_labels.h"
#include "pipeline/recording.h"
#include "lights/directional.h"
#include "lights/local.h"
#include "lights/point_table.h"
#include "volume/light_volume.h"

namespace tyndall::vk::detail {
namespace {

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
    case PassKind::WriteOutputs:
        return "WriteOutputs";
    case PassKind::PointLightTable:
        return "PointLightTable";
    case PassKind::FalloffTable:
        return "FalloffTable";
    }
    return "unknown pass";
}

// Collects a pass's checks so every failure names the pass and the field. The message (printf
// style) is formatted only when the check fails: a valid pass allocates and formats nothing.
struct Checker {
    const View& v;
    const PassDesc& pass;
    bool ok = true;
    bool require(bool condition, const char* format, ...) TYNDALL_PRINTF(3, 4) {
        if (!condition && ok) {
            char what[kMessageChars];
            va_list arguments;
            va_start(arguments, format);
            std::vsnprintf(what, sizeof what, format, arguments);
            va_end(arguments);
            v.report(Severity::Error, "vulkan backend, %s: %s", passName(pass.kind), what);
        }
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
    if (!c.require(t != nullptr, "%s must not be null", name)) return nullptr;
    c.require(t->image && t->view, "%s: image and view must be set", name);
    c.require(isReadableDepthLayout(t->layout),
              "%s.layout must be DEPTH_STENCIL_READ_ONLY_OPTIMAL, DEPTH_READ_ONLY_OPTIMAL, "
              "SHADER_READ_ONLY_OPTIMAL, READ_ONLY_OPTIMAL or GENERAL",
              name);
    return t;
}

// The engine texture must cover the view's rectangle of the framebuffer.
void checkCovers(Checker& c, const Texture* t, const char* name, const GpuViewConstants* view) {
    if (!t || !view) return;
    const double right = double(view->viewport[0]) + double(view->viewport[2]);
    const double bottom = double(view->viewport[1]) + double(view->viewport[3]);
    c.require(double(t->width) >= right && double(t->height) >= bottom,
              "%s (%u x %u) must cover the viewport (to %u, %u)", name, t->width, t->height,
              uint32_t(right), uint32_t(bottom));
}

bool isDepthFormat(VkFormat format) {
    return (aspectsOf(format) & VK_IMAGE_ASPECT_DEPTH_BIT) != 0;
}

void writeTimestamp(View& v, VkCommandBuffer cmd, uint32_t slot) {
    if (slot == kNoTimestamp || !v.queryPool) return;
    // ALL_COMMANDS: the stamp is taken once all earlier work has finished, so consecutive slots
    // bracket exactly the work recorded between them (a timestamp, not a barrier: nothing waits).
    v.vk.vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, v.queryPool,
                              v.frameIndex * kTimestampSlots + slot);
    v.frames[v.frameIndex].writtenSlots |= 1u << slot;
}

// The pass's constant blocks, each written once per frame into the frame's slot of the ring by
// the host (visible to the GPU at submission; no command, no barrier). The view block is written
// by BeginAccumulation, each light's by its first pass, the composite block by the first pass that
// carries it (PassDesc::lightIndex says the core sends the same blocks to every pass).
void writeConstants(View& v, const PassDesc& pass) {
    ConstantRing& ring = v.constants;
    if (pass.kind == PassKind::BeginAccumulation) {
        ring.frameOffset = ring.frameBytes * v.frameIndex;
        ring.compositeWritten = false;
        ring.lightsWritten = 0;
        std::memcpy(ring.mapped + ring.viewOffset(), pass.view, sizeof(GpuViewConstants));
    }
    if (pass.light) {
        const uint32_t block = ConstantRing::lightBlock(pass.lightIndex, pass.shadowElement);
        if (block >= ring.lightsWritten) {
            std::memcpy(ring.mapped + ring.lightOffset(block), pass.light,
                        sizeof(GpuLightConstants));
            ring.lightsWritten = block + 1;
        }
        ring.currentLight = block;
    }
    if (pass.composite && !ring.compositeWritten) {
        std::memcpy(ring.mapped + ring.compositeOffset(), pass.composite,
                    sizeof(GpuCompositeConstants));
        ring.compositeWritten = true;
    }
}

// Earlier blends into the accumulation (another rendering instance) before this pass blends.
VkImageMemoryBarrier2 accumulationAttachmentBarrier(const View& v) {
    return imageBarrier(accumulationRenderImage(v), VK_IMAGE_ASPECT_COLOR_BIT, kAttachmentStage,
                        VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                        VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kAttachmentStage,
                        kAttachmentAccess, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
}

void beginRendering(const View& v, VkCommandBuffer cmd, VkImageView view, VkImageLayout layout,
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
    v.vk.vkCmdBeginRendering(cmd, &info);
}

Status beginAccumulation(View& v, VkCommandBuffer cmd, const PassDesc& pass) {
    Checker c{v, pass};
    c.require(pass.view != nullptr, "view constants must be set");
    const Texture* depth = checkDepthTexture(c, pass.sceneDepth, "sceneDepth");
    checkCovers(c, depth, "sceneDepth", pass.view);
    if (!c.ok) return Status::InvalidArgument;
    const LabelRegion region(v.vk, cmd, kLabelAccumulation, "Tyndall: begin accumulation");
    // A new ring entry: this frame's slots are reset before anything writes them.
    v.frameIndex = (v.frameIndex + 1) % v.info.framesInFlight;
    v.frames[v.frameIndex] = {++v.frameSerial, 0};
    if (v.queryPool)
        v.vk.vkCmdResetQueryPool(cmd, v.queryPool, v.frameIndex * kTimestampSlots, kTimestampSlots);
    writeTimestamp(v, cmd, pass.timestampBefore);
    writeConstants(v, pass);
    v.low.filtered = false;
    {
        const LabelRegion copy(v.vk, cmd, kLabelAccumulation, "Tyndall: depth copy");
        recordDepthCopy(v, cmd, pass, *depth, viewportRect(v, *pass.view));
    }
    // The previous frame's contents are discarded (UNDEFINED) once its resolve or composite read
    // them.
    const VkImageMemoryBarrier2 toAttachment =
        imageBarrier(accumulationRenderImage(v), VK_IMAGE_ASPECT_COLOR_BIT,
                     kAttachmentStage | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                     VK_IMAGE_LAYOUT_UNDEFINED, kAttachmentStage, kAttachmentAccess,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    pipelineBarrier(v.vk, cmd, nullptr, 0, &toAttachment, 1);
    const VkRect2D all{{0, 0}, {v.low.width, v.low.height}};
    beginRendering(v, cmd, accumulationRenderView(v), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_ATTACHMENT_LOAD_OP_CLEAR, all);
    v.vk.vkCmdEndRendering(cmd);
    beginFillFallback(v, cmd, *depth, viewportRect(v, *pass.view));
    v.accumulationState = AccumulationState::Accumulating;
    writeTimestamp(v, cmd, pass.timestampAfter);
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

Status accumulate(View& v, VkCommandBuffer cmd, const PassDesc& pass) {
    Checker c{v, pass};
    c.require(v.accumulationState == AccumulationState::Accumulating,
              "recorded outside BeginAccumulation ... EndAccumulation");
    c.require(pass.view && pass.light, "view and light constants must be set");
    c.require(pass.shadowElement < kMaxShadowElements &&
                  (pass.kind == PassKind::ShadowVolumeMesh || pass.shadowElement == 0),
              "shadowElement %u must be below kMaxShadowElements (and 0 for "
              "ScatteringToSceneDepth)",
              pass.shadowElement);
    c.require(pass.lightIndex < v.constants.maxLights,
              "lightIndex %u must be below maxLightsPerFrame = %u", pass.lightIndex,
              v.constants.maxLights);
    // The scene distance comes from BeginAccumulation's depth copy (pipeline/), not sceneDepth.
    const Texture* depth = &v.low.accumulationDistanceTexture;
    const bool mesh = pass.kind == PassKind::ShadowVolumeMesh;
    const Texture* shadow = nullptr;
    if (mesh) {
        shadow = checkDepthTexture(c, pass.shadowMap, "shadowMap");
        if (shadow)
            c.require(isDepthFormat(shadow->format),
                      "shadowMap.format must be a depth format (VkFormat %d is not)",
                      int(shadow->format));
        c.require(uint32_t(pass.shadowLayout) <= uint32_t(ShadowMapLayout::Cube),
                  "shadowLayout %u is not a ShadowMapLayout", uint32_t(pass.shadowLayout));
        c.require(pass.light == nullptr ||
                      pass.light->shadowSplit[2] == float(pass.shadowArrayLayer),
                  "light.shadowSplit.z must be shadowArrayLayer %u", pass.shadowArrayLayer);
        const bool layered = pass.shadowLayout == ShadowMapLayout::CascadedArray ||
                             pass.shadowLayout == ShadowMapLayout::Cube;
        if (shadow && layered)
            c.require(pass.shadowArrayLayer < shadow->layers,
                      "shadowArrayLayer %u must be below shadowMap.layers = %u (the 2D-array "
                      "view's layer count; a Cube map is read through a 2D-array view of its "
                      "six faces)",
                      pass.shadowArrayLayer, shadow->layers);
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
        if (pass.light)
            c.require(!(pass.light->meshRefine[2] < kUnlimitedFillBudget) ||
                          (v.low.fallbackFactor > 1 &&
                           pass.light->meshRefine[3] == float(v.low.fallbackFactor)),
                      "light.meshRefine.z (a fill bound) needs a fill fallback, and meshRefine.w "
                      "its factor (BackendResourceDesc::fillFallbackFactor = %u)",
                      v.low.fallbackFactor);
        if (pass.light && pass.light->meshRefine[2] < kUnlimitedFillBudget)
            c.require(!isLocalLight(*pass.light), "a local light takes no fill bound "
                                                  "(light.meshRefine.z)");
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
            // A Single map's element is the whole texture: a description of another size would
            // read the wrong texels.
            if (pass.shadowLayout == ShadowMapLayout::Single && shadow)
                c.require(rect[0] == 0.0f && rect[1] == 0.0f && rect[2] == float(shadow->width) &&
                              rect[3] == float(shadow->height),
                          "ShadowMapDesc (%u x %u texels) must describe the whole Single shadow "
                          "map (%u x %u)",
                          uint32_t(rect[2]), uint32_t(rect[3]), shadow->width, shadow->height);
        }
    }
    VkViewport viewport{};
    VkRect2D rect{};
    if (c.ok) accumulationViewport(v, *pass.view, &viewport, &rect);
    const float facing = mesh && c.ok ? eyeFacingIsFront(*pass.view, viewport) : 0.0f;
    if (mesh && c.ok)
        c.require(facing != 0.0f, "view.viewProjection and view.inverseViewProjection do not "
                                  "project a triangle ahead of the eye (degenerate view)");
    const bool local = c.ok && isLocalLight(*pass.light);
    if (local && mesh)
        c.require(pass.shadowLayout == ShadowMapLayout::Single ||
                      pass.shadowLayout == ShadowMapLayout::Cube ||
                      pass.shadowLayout == ShadowMapLayout::DualParaboloid,
                  "a local light's shadowLayout must be Single, Cube or DualParaboloid");
    if (!local && mesh)
        c.require(pass.shadowLayout == ShadowMapLayout::Single ||
                      pass.shadowLayout == ShadowMapLayout::CascadedAtlas ||
                      pass.shadowLayout == ShadowMapLayout::CascadedArray,
                  "a directional light's shadowLayout must be Single, CascadedAtlas or "
                  "CascadedArray");
    const LocalSolverSlot solver = local ? localSolverSlot(*pass.light) : LocalSolverSlot::Numerical;
    if (local && solver != LocalSolverSlot::Numerical)
        c.require(v.pointTableFrame == v.frameSerial,
                  "a point-table light needs this frame's PointLightTable pass before it");
    if (local && solver == LocalSolverSlot::FalloffTable)
        c.require(v.falloffTableFrame == v.frameSerial,
                  "a falloff-table light needs this frame's FalloffTable pass before it");
    if (!c.ok) return Status::InvalidArgument;

    const LabelRegion region(v.vk, cmd, mesh ? kLabelVolume : kLabelScattering,
                             mesh ? "Tyndall: light %u volume" : "Tyndall: light %u scattering",
                             pass.lightIndex);
    writeTimestamp(v, cmd, pass.timestampBefore);
    writeConstants(v, pass);
    // A local light's passes keep to its screen rectangle (PassDesc::bounds); an empty one draws
    // nothing.
    rect = lightScissor(v, pass, rect);
    // The light's per-pixel factor, before its first accumulation pass (the core always records
    // ScatteringToSceneDepth first); the mesh pass of the same light reads it too.
    if (!mesh) {
        const LabelRegion factor(v.vk, cmd, kLabelScattering, "Tyndall: light factor");
        if (local) recordLocalFactor(v, cmd, rect, solver);
        else recordDirectionalFactor(v, cmd, viewportRect(v, *pass.view));
    } else {
        const LabelRegion classify(v.vk, cmd, kLabelVolume, "Tyndall: tile classification");
        classifyLightVolume(v, cmd, pass, *shadow);
    }
    const VkImageMemoryBarrier2 blendAfter = accumulationAttachmentBarrier(v);
    pipelineBarrier(v.vk, cmd, nullptr, 0, &blendAfter, 1);

    const VkRect2D all{{0, 0}, {v.low.width, v.low.height}};
    beginRendering(v, cmd, accumulationRenderView(v), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_ATTACHMENT_LOAD_OP_LOAD, all);
    const AccumulationPipelines& pipelines = v.pipelines.accumulation;
    VkPipeline pipeline = pipelines.scattering, fan = VK_NULL_HANDLE;
    if (local) {
        const uint32_t s = uint32_t(solver), slot = uint32_t(localVolumeSlot(pass.shadowLayout));
        pipeline = mesh ? pipelines.localVolume[s][slot] : pipelines.localScattering;
        fan = pipelines.localVolumeFan[s][slot];
    } else if (mesh) {
        pipeline = pipelines.volume[uint32_t(volumeVariant(pass.shadowLayout))];
        fan = pipelines.volumeFan[uint32_t(volumeVariant(pass.shadowLayout))];
    }
    v.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    // What each pipeline's shaders read: a local light's scattering only its integral.
    const bool localScattering = local && !mesh;
    pushDescriptors(v, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass, localScattering ? nullptr : depth,
                    shadow, false, mesh, !localScattering,
                    local && mesh && solver != LocalSolverSlot::Numerical, local,
                    local && mesh && solver == LocalSolverSlot::FalloffTable);
    v.vk.vkCmdSetViewport(cmd, 0, 1, &viewport);
    v.vk.vkCmdSetScissor(cmd, 0, 1, &rect);
    const bool bounded = mesh && fillBounded(v, pass);
    const VkDeviceSize drawBytes = sizeof(VkDrawIndirectCommand);
    if (mesh) {
        drawLightVolume(v, cmd, 0, facing, fan);
        // Under a fill bound, minus the scene term a light over it added here (no instance
        // otherwise; the descriptors pushed for the mesh serve it).
        if (bounded) {
            v.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                                   pipelines.scatteringNegate);
            v.vk.vkCmdDrawIndirect(cmd, v.volumeTiles, kNegateSceneDraw * drawBytes, 1,
                                   uint32_t(drawBytes));
        }
    } else {
        v.vk.vkCmdDraw(cmd, 3, 1, 0, 0);
    }
    v.vk.vkCmdEndRendering(cmd);
    // Under a fill bound the same draws again, into the fill fallback: the classification left
    // one of the two sets empty (volume/light_volume.h).
    if (bounded) {
        const Target& fallback = v.low.fillFallback;
        const VkImageMemoryBarrier2 blendFallback =
            imageBarrier(fallback.image, VK_IMAGE_ASPECT_COLOR_BIT, kAttachmentStage,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kAttachmentStage,
                         kAttachmentAccess, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
        pipelineBarrier(v.vk, cmd, nullptr, 0, &blendFallback, 1);
        VkViewport fallbackView{};
        VkRect2D fallbackRect{};
        fallbackViewport(v, viewport, &fallbackView, &fallbackRect);
        beginRendering(v, cmd, fallback.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_ATTACHMENT_LOAD_OP_LOAD, fallbackRect);
        // The twins that read the fallback's own distance (directional lights only: the core
        // bounds no other).
        const uint32_t variant = uint32_t(volumeVariant(pass.shadowLayout));
        v.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                               pipelines.volumeFallback[variant]);
        pushDescriptors(v, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass, depth, shadow, false, true,
                        true);
        v.vk.vkCmdSetViewport(cmd, 0, 1, &fallbackView);
        v.vk.vkCmdSetScissor(cmd, 0, 1, &fallbackRect);
        drawLightVolume(v, cmd, kFallbackDraws, facing, pipelines.volumeFanFallback[variant]);
        // And the scene term at the fallback's rays, so that each of its pixels holds its ray's
        // lit part.
        v.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.scatteringFallback);
        v.vk.vkCmdDrawIndirect(cmd, v.volumeTiles, kFallbackSceneDraw * drawBytes, 1,
                               uint32_t(drawBytes));
        v.vk.vkCmdEndRendering(cmd);
    }
    writeTimestamp(v, cmd, pass.timestampAfter);
    return Status::Ok;
}

Status endAccumulation(View& v, VkCommandBuffer cmd, const PassDesc& pass) {
    Checker c{v, pass};
    if (!c.require(v.accumulationState == AccumulationState::Accumulating,
                   "recorded without BeginAccumulation"))
        return Status::InvalidState;
    const LabelRegion region(v.vk, cmd, kLabelAccumulation, "Tyndall: end accumulation");
    writeTimestamp(v, cmd, pass.timestampBefore);
    if (v.low.multisampled.image) {
        const LabelRegion resolve(v.vk, cmd, kLabelAccumulation, "Tyndall: MSAA resolve");
        recordResolve(v, cmd);
    } else {
        recordResolve(v, cmd);
    }
    endFillFallback(v, cmd);
    v.accumulationState = AccumulationState::Readable;
    writeTimestamp(v, cmd, pass.timestampAfter);
    return Status::Ok;
}

Status composite(View& v, VkCommandBuffer cmd, const PassDesc& pass) {
    Checker c{v, pass};
    if (!c.require(v.accumulationState == AccumulationState::Readable,
                   "recorded before EndAccumulation"))
        return Status::InvalidState;
    c.require(pass.view && pass.composite, "view and composite constants must be set");
    // The composite un-projects its own pixels' depth (T and fog exact per pixel).
    const Texture* depth = checkDepthTexture(c, pass.sceneDepth, "sceneDepth");
    checkCovers(c, depth, "sceneDepth", pass.view);
    const auto* target = static_cast<const Texture*>(pass.sceneTarget);
    VkPipeline pipeline = VK_NULL_HANDLE, fallback = VK_NULL_HANDLE;
    if (c.require(target != nullptr, "sceneTarget must not be null")) {
        c.require(target->image && target->view, "sceneTarget: image and view must be set");
        c.require(target->layout == VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL ||
                      target->layout == VK_IMAGE_LAYOUT_ATTACHMENT_OPTIMAL ||
                      target->layout == VK_IMAGE_LAYOUT_GENERAL,
                  "sceneTarget.layout must be COLOR_ATTACHMENT_OPTIMAL, ATTACHMENT_OPTIMAL or "
                  "GENERAL");
        checkCovers(c, target, "sceneTarget", pass.view);
        // The pipelines were created with the context for InitInfo::sceneTargetFormats.
        uint32_t format = 0;
        while (format < v.compositeFormatCount &&
               v.device->sceneTargetFormats[format] != target->format)
            ++format;
        const uint32_t quality =
            pass.composite ? uint32_t(pass.composite->upsample[0] + 0.5f) : kUpsampleQualities;
        c.require(format < v.compositeFormatCount,
                  "sceneTarget.format (VkFormat %d) is not one of InitInfo::sceneTargetFormats",
                  int(target->format));
        c.require(quality < kUpsampleQualities, "composite.upsample.x is not an UpsampleQuality");
        if (c.ok) {
            pipeline = v.pipelines.composite[format]->byQuality[quality];
            if (v.pipelines.compositeFallback[format])
                fallback = v.pipelines.compositeFallback[format]->byQuality[quality];
        }
    }
    if (!c.ok) return Status::InvalidArgument;

    const LabelRegion region(v.vk, cmd, kLabelComposite, "Tyndall: composite");
    writeTimestamp(v, cmd, pass.timestampBefore);
    writeConstants(v, pass);
    recordComposite(v, cmd, pass, {pipeline, fallback}, *target, *depth,
                    viewportRect(v, *pass.view));
    writeTimestamp(v, cmd, pass.timestampAfter);
    return Status::Ok;
}

Status writeOutputs(View& v, VkCommandBuffer cmd, const PassDesc& pass) {
    Checker c{v, pass};
    if (!c.require(v.accumulationState == AccumulationState::Readable,
                   "recorded before EndAccumulation"))
        return Status::InvalidState;
    if (!c.require(v.pipelines.outputs != nullptr,
                   "the context's resources were created without separateOutputs"))
        return Status::InvalidState;
    c.require(pass.view && pass.composite, "view and composite constants must be set");
    const Texture* depth = checkDepthTexture(c, pass.sceneDepth, "sceneDepth");
    checkCovers(c, depth, "sceneDepth", pass.view);
    const uint32_t quality =
        pass.composite ? uint32_t(pass.composite->upsample[0] + 0.5f) : kUpsampleQualities;
    c.require(quality < kUpsampleQualities, "composite.upsample.x is not an UpsampleQuality");
    if (!c.ok) return Status::InvalidArgument;

    writeTimestamp(v, cmd, pass.timestampBefore);
    writeConstants(v, pass);
    const CompositePipelines* fallback = v.pipelines.outputsFallback;
    recordOutputs(v, cmd,
                  {v.pipelines.outputs->byQuality[quality],
                   fallback ? fallback->byQuality[quality] : VK_NULL_HANDLE},
                  *depth, viewportRect(v, *pass.view));
    writeTimestamp(v, cmd, pass.timestampAfter);
    return Status::Ok;
}

Status temporalFilter(View& v, VkCommandBuffer cmd, const PassDesc& pass) {
    Checker c{v, pass};
    if (!c.require(v.accumulationState == AccumulationState::Readable,
                   "recorded before EndAccumulation"))
        return Status::InvalidState;
    c.require(v.low.temporal, "the context's resources were created without temporalHistory");
    c.require(pass.view && pass.composite, "view and composite constants must be set");
    if (!c.ok) return Status::InvalidArgument;
    const LabelRegion region(v.vk, cmd, kLabelTemporal, "Tyndall: temporal filter");
    writeTimestamp(v, cmd, pass.timestampBefore);
    writeConstants(v, pass);
    recordTemporalFilter(v, cmd, pass);
    writeTimestamp(v, cmd, pass.timestampAfter);
    return Status::Ok;
}

// PointLightTable and FalloffTable: a compute pass in its own label region.
Status lightTable(View& v, VkCommandBuffer cmd, const PassDesc& pass) {
    Checker c{v, pass};
    c.require(v.accumulationState == AccumulationState::Accumulating,
              "recorded outside BeginAccumulation ... EndAccumulation");
    c.require(pass.view != nullptr, "view constants must be set");
    const bool falloff = pass.kind == PassKind::FalloffTable;
    if (falloff)
        c.require(v.pointTableFrame == v.frameSerial,
                  "this frame's PointLightTable pass must come before FalloffTable");
    if (!c.ok) return Status::InvalidArgument;
    writeTimestamp(v, cmd, pass.timestampBefore);
    if (falloff) {
        recordFalloffTable(v, cmd);
        v.falloffTableFrame = v.frameSerial;
    } else {
        recordPointTable(v, cmd);
        v.pointTableFrame = v.frameSerial;
    }
    writeTimestamp(v, cmd, pass.timestampAfter);
    return Status::Ok;
}

} // namespace

void pushDescriptors(const View& v, VkCommandBuffer cmd, VkPipelineBindPoint bindPoint,
                     const PassDesc& pass, const Texture* sceneDepth, const Texture* shadowMap,
                     bool accumulation, bool volumeTiles, bool lightFactor, bool pointTable,
                     bool lightIntegral, bool falloffTable) {
    Descriptors d;
    if (pass.view) d.view(v);
    if (pass.light) d.light(v);
    if (pass.composite) d.composite(v);
    if (sceneDepth) d.image(kBindingSceneDepth, sceneDepth->view, sceneDepth->layout);
    if (shadowMap) d.image(kBindingShadowMap, shadowMap->view, shadowMap->layout);
    if (accumulation) d.shaderRead(kBindingAccumulation, v.accumulationView);
    if (lightFactor) d.shaderRead(kBindingLightFactor, v.lightFactor.view);
    if (pointTable) d.shaderRead(kBindingPointTable, v.pointTable.view);
    if (falloffTable) d.shaderRead(kBindingFalloffTable, v.falloffTable.view);
    if (lightIntegral) d.shaderRead(kBindingLightIntegral, v.lightIntegral.view);
    // The mesh passes' fragment stage declares the fill fallback's distance (a directional light's
    // twins read it; the others do not, but every pipeline of that module uses the binding): the
    // accumulation's distance stands in without a fallback.
    if (volumeTiles && lightFactor)
        d.shaderRead(kBindingFillFallbackDistance,
                     v.low.fillFallbackDistance.image ? v.low.fillFallbackDistance.view
                                                      : v.low.accumulationDistanceTexture.view);
    if (volumeTiles)
        d.buffer(v.volumeTiles, kBindingVolumeTiles, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 0,
                 VK_WHOLE_SIZE);
    d.push(v, cmd, bindPoint);
}

Status recordPass(void*, void* resources, CommandList cmdList, const PassDesc& pass) {
    if (!resources) return Status::InvalidArgument;
    View& v = *static_cast<View*>(resources);
    auto cmd = static_cast<VkCommandBuffer>(cmdList);
    Checker c{v, pass};
    c.require(cmd != VK_NULL_HANDLE, "the command list must not be null");
    c.require(pass.timestampBefore == kNoTimestamp || pass.timestampBefore < kTimestampSlots,
              "timestampBefore must be < kTimestampSlots or kNoTimestamp");
    c.require(pass.timestampAfter == kNoTimestamp || pass.timestampAfter < kTimestampSlots,
              "timestampAfter must be < kTimestampSlots or kNoTimestamp");
    if (!c.ok) return Status::InvalidArgument;
    switch (pass.kind) {
    case PassKind::BeginAccumulation:
        return beginAccumulation(v, cmd, pass);
    case PassKind::ScatteringToSceneDepth:
    case PassKind::ShadowVolumeMesh:
        return accumulate(v, cmd, pass);
    case PassKind::EndAccumulation:
        return endAccumulation(v, cmd, pass);
    case PassKind::Composite:
        return composite(v, cmd, pass);
    case PassKind::TemporalFilter:
        return temporalFilter(v, cmd, pass);
    case PassKind::WriteOutputs:
        return writeOutputs(v, cmd, pass);
    case PassKind::PointLightTable:
    case PassKind::FalloffTable:
        return lightTable(v, cmd, pass);
    }
    v.report(Severity::Error, "vulkan backend: unknown PassKind %u", uint32_t(pass.kind));
    return Status::InvalidArgument;
}

void abandonFrame(void*, void* resources) {
    if (!resources) return;
    View& v = *static_cast<View*>(resources);
    // What was recorded stays consistent (every pass records whole barrier-and-draw sequences);
    // the next BeginAccumulation starts from UNDEFINED contents anyway. Until then nothing of the
    // abandoned frame may be recorded onto.
    v.accumulationState = AccumulationState::Undefined;
    v.low.filtered = false;
}

} // namespace tyndall::vk::detail
