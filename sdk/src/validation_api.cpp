// The public face of the descriptor checks (tyndall/validation.h): the Validator the per-frame
// calls use, with the caller's callback in place of a context's.
#include "tyndall/validation.h"

#include "validation.h"

namespace tyndall {
namespace {

Status statusOf(const detail::Validator& v) {
    return v.ok() ? Status::Ok : Status::InvalidArgument;
}

} // namespace

Status validateViewer(const ViewerDesc& viewer, uint32_t framebufferWidth,
                      uint32_t framebufferHeight, MessageCallback callback, void* userData) {
    const detail::Diagnostics diagnostics{callback, userData};
    detail::Validator v(diagnostics);
    detail::validate(v, viewer, framebufferWidth, framebufferHeight);
    return statusOf(v);
}

Status validateMedium(const MediumDesc& medium, MessageCallback callback, void* userData) {
    const detail::Diagnostics diagnostics{callback, userData};
    detail::Validator v(diagnostics);
    detail::validate(v, medium);
    return statusOf(v);
}

Status validateLight(const LightDesc& light, const ShadowMapDesc* shadowMap,
                     MessageCallback callback, void* userData) {
    const detail::Diagnostics diagnostics{callback, userData};
    detail::Validator v(diagnostics);
    detail::validate(v, light, shadowMap);
    return statusOf(v);
}

Status validateLightForViewer(const LightDesc& light, const ShadowMapDesc* shadowMap,
                              const ViewerDesc& viewer, MessageCallback callback, void* userData) {
    const detail::Diagnostics diagnostics{callback, userData};
    detail::Validator v(diagnostics);
    detail::validate(v, light, shadowMap);
    if (v.ok()) detail::validateCameraRelative(v, shadowMap, viewer.eyePosition);
    return statusOf(v);
}

} // namespace tyndall
