// The descriptor checks of the per-frame calls, callable without a context: the same rules and the
// same messages ("<field>: <problem>", the field by its full path, e.g. "LightDesc.local.zNear")
// that beginAccumulation and renderVolume apply, so a tool that writes descriptors (a scene
// parser, an editor, a fuzzer) can refuse what the SDK would refuse before any work is done.
//
// Each call returns Status::Ok, or Status::InvalidArgument after reporting every failed check to
// `callback` (Severity::Error; may be null: then only the status says so). Nothing is allocated,
// nothing throws; thread-safe (no state).
#pragma once

#include <cstdint>

#include "tyndall/light.h"
#include "tyndall/medium.h"
#include "tyndall/shadow_map.h"
#include "tyndall/status.h"
#include "tyndall/viewer.h"

namespace tyndall {

// beginAccumulation's checks of the viewer, for a context of framebufferWidth × framebufferHeight
// (ContextDesc::framebufferWidth/Height, each [1, 16384]).
Status validateViewer(const ViewerDesc& viewer, uint32_t framebufferWidth,
                      uint32_t framebufferHeight, MessageCallback callback, void* userData);
// beginAccumulation's checks of the medium.
Status validateMedium(const MediumDesc& medium, MessageCallback callback, void* userData);
// renderVolume's checks of a light and, when shadowMap is not null, of its shadow map's
// descriptor and of the pair (a layout the light's type cannot have). An unshadowed light passes
// null: renderVolume ignores the descriptor of a null shadow map.
Status validateLight(const LightDesc& light, const ShadowMapDesc* shadowMap,
                     MessageCallback callback, void* userData);
// validateLight's checks and what renderVolume adds once the frame's viewer is known: each shadow
// element's view-projection and its inverse, rebased to viewer.eyePosition as the shaders take
// them (camera-relative), within float. `viewer` is taken
// as validateViewer accepts it; only its eye is used.
Status validateLightForViewer(const LightDesc& light, const ShadowMapDesc* shadowMap,
                              const ViewerDesc& viewer, MessageCallback callback, void* userData);

} // namespace tyndall
