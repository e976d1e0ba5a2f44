#include "low_resolution.h"

#include <cmath>

#include <glm/glm.hpp>

#include "tyndall/detail/matrix_conversion.h"
#include "view_geometry.h"

namespace tyndall::detail {

uint32_t downsampleFactor(DownsampleMode mode) {
    return mode == DownsampleMode::Quarter ? 4 : mode == DownsampleMode::Half ? 2 : 1;
}

uint32_t accumulationSize(uint32_t framebufferSize, DownsampleMode mode) {
    const uint32_t f = downsampleFactor(mode);
    return (framebufferSize + f - 1) / f;
}

double halton(uint32_t index, uint32_t base) {
    double result = 0.0, scale = 1.0;
    while (index > 0) {
        scale /= double(base);
        result += scale * double(index % base);
        index /= base;
    }
    return result;
}

void accumulationJitter(uint32_t index, float* x, float* y) {
    // Points 1 .. kJitterPeriod: point 0 is the origin, a corner, which would bias the first frame
    // after a reset by half a pixel.
    const uint32_t i = index % kJitterPeriod + 1;
    *x = float(halton(i, 2) - 0.5);
    *y = float(halton(i, 3) - 0.5);
}

Float4x4 removeEngineJitter(const Float4x4& viewProjection, const ViewerDesc& viewer) {
    if (viewer.jitterX == 0.0f && viewer.jitterY == 0.0f) return viewProjection;
    glm::dmat4 shift(1.0);
    shift[3][0] = -2.0 * double(viewer.jitterX) / double(viewer.viewport.width);
    shift[3][1] = -2.0 * double(viewer.jitterY) / double(viewer.viewport.height);
    const glm::dmat4 m = shift * toGlm(viewProjection);
    Float4x4 out;
    copy(out.m, m);
    return out;
}

void setAccumulationView(GpuViewConstants* view, DownsampleMode mode, float jitterX, float jitterY,
                         const ViewerDesc& viewer) {
    const float f = float(downsampleFactor(mode));
    view->accumulation[0] = f;
    view->accumulation[1] = 1.0f / f;
    view->accumulation[2] = jitterX;
    view->accumulation[3] = jitterY;
    view->engineJitter[0] = viewer.jitterX;
    view->engineJitter[1] = viewer.jitterY;
    view->engineJitter[2] = view->engineJitter[3] = 0.0f;
}

void beginTemporalFrame(TemporalState* s, bool temporalFilter, const ViewerDesc& viewer,
                        float* jitterX, float* jitterY) {
    *jitterX = *jitterY = 0.0f;
    s->eye[0] = viewer.eyePosition.x, s->eye[1] = viewer.eyePosition.y,
    s->eye[2] = viewer.eyePosition.z;
    s->viewport = viewer.viewport;
    if (!temporalFilter) {
        s->useHistory = false;
        return;
    }
    if (viewer.resetHistory) s->historyValid = false, s->frame = 0;
    s->useHistory = s->historyValid;
    accumulationJitter(s->frame, jitterX, jitterY);
    // Rebased in double like every other matrix: previous clip of a position relative to this
    // frame's eye.
    copy(s->previousViewProjection.m,
         cameraRelative(viewer.previousViewProjection, viewer.eyePosition));
}

void endTemporalFrame(TemporalState* s) {
    s->historyValid = true;
    ++s->frame;
    for (int i = 0; i < 3; ++i) s->previousEye[i] = s->eye[i];
    s->previousViewport = s->viewport;
}

void setPipelineComposite(GpuCompositeConstants* c, const PostprocessDesc& postprocess,
                          DownsampleMode mode, const TemporalState& temporal) {
    c->upsample[0] = float(postprocess.upsampleQuality);
    c->upsample[1] = float(downsampleFactor(mode));
    c->upsample[2] = kBilateralDistanceScale;
    c->upsample[3] = 0.0f;
    copy(c->previousViewProjection, toGlm(temporal.previousViewProjection));
    for (int i = 0; i < 3; ++i) c->history[i] = float(temporal.previousEye[i] - temporal.eye[i]);
    c->history[3] = temporal.useHistory ? 1.0f : 0.0f;
    const Viewport& p = temporal.previousViewport;
    c->previousViewport[0] = float(p.x), c->previousViewport[1] = float(p.y);
    c->previousViewport[2] = float(p.width), c->previousViewport[3] = float(p.height);
}

} // namespace tyndall::detail
