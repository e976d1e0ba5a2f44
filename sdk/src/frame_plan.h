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
GpuLightConstants makeLightConstants(const LightDesc& light, const ShadowMapDesc* shadowDesc,
                                     uint32_t element, const VolumeDesc& volume, const Float3& eye,
                                     LightSolver solver = LightSolver::Analytic);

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
