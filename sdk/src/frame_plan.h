// Turns validated descriptors into what a backend executes: GPU constant blocks and mesh plans.
// Pure functions of their inputs, so every number a backend receives is testable on the CPU.
#pragma once

#include "tyndall/backend.h"
#include "tyndall/context.h"
#include "tyndall/light.h"
#include "tyndall/medium.h"
#include "tyndall/postprocess.h"
#include "tyndall/shadow_map.h"
#include "tyndall/viewer.h"
#include "tyndall/volume.h"

#include "shadows/shadow_elements.h"

namespace tyndall::detail {

GpuViewConstants makeViewConstants(const ViewerDesc& viewer, const MediumDesc& medium);

// `element` indexes shadowDesc.elements; shadowDesc may be null (unshadowed light). `eye` is the
// viewer's eye: positions and matrices come out in the camera-relative frame (backend.h).
// `solver`: the local light's (localParams.w); directional lights take LightSolver::Analytic.
// `fillFallbackFactor`: the context's fill fallback (1: none); `fillBoundViews`:
// VolumeDesc::fillBudget as a fill in views of this frame's accumulation (fillBoundViews), 0 for
// none; a directional light gets the bound in meshRefine.z only with both.
GpuLightConstants makeLightConstants(const LightDesc& light, const ShadowMapDesc* shadowDesc,
                                     uint32_t element, const VolumeDesc& volume, const Float3& eye,
                                     LightSolver solver = LightSolver::Analytic,
                                     uint32_t fillFallbackFactor = 1, float fillBoundViews = 0.0f);

// VolumeDesc::fillBudget (millions of fragments) as a fill in views: divided by the pixels of the
// viewport at the accumulation's resolution (viewport / factor per side); 0 for no budget.
float fillBoundViews(float fillBudget, const Viewport& viewport, uint32_t accumulationFactor);

// The viewer's forward axis (the direction clip w grows in; unit), the same in world and in the
// camera-relative frame.
Float3 viewForwardAxis(const Float4x4& viewProjection);
// The largest angle (radians) between `viewAxis` and the rays through the viewport's corners.
double viewHalfDiagonal(const GpuViewConstants& view, const Float3& viewAxis);

// The split range of the element a ShadowVolumeMesh pass renders (GpuLightConstants::shadowSplit,
// viewAxis).
void setShadowSplit(GpuLightConstants* constants, const ShadowElement& element,
                    const Float3& viewAxis);

// +1 or -1: the sign that turns the generated mesh's element-space winding into outward world
// normals (the sign of the Jacobian determinant of the element's clip → world map).
float shadowOrientation(const Float4x4& inverseViewProjection);

GpuCompositeConstants makeCompositeConstants(const PostprocessDesc& postprocess,
                                             uint32_t accumulationWidth,
                                             uint32_t accumulationHeight);

Float4x4 inverse(const Float4x4& matrix);

} // namespace tyndall::detail
