// Descriptor validation. Every check that fails reports one message naming the field by its full
// path (e.g. "MediumDesc.phaseTerms[1].eccentricity") with the offending value and the valid range,
// so a caller can fix the input from the message alone. Validation runs before any work is
// recorded.
#pragma once

#include <cstddef>
#include <cstdint>

#include "diagnostics.h"
#include "tyndall/context.h"

namespace tyndall::detail {

// A field's path, written out only when a check fails (so validating allocates and formats
// nothing): a name ("ViewerDesc.zNear"), or an indexed name with a member
// ("MediumDesc.phaseTerms", 1, ".density" → "MediumDesc.phaseTerms[1].density").
struct Field {
    const char* name;
    int64_t index = -1;
    const char* member = "";
    Field(const char* fieldName) : name(fieldName) {} // NOLINT: implicit from a literal
    Field(const char* arrayName, uint32_t element, const char* memberName = "")
        : name(arrayName), index(element), member(memberName) {}
    // The path into out (size > 0).
    void write(char* out, size_t size) const;
};

class Validator {
public:
    explicit Validator(const Diagnostics& diagnostics) : diagnostics_(diagnostics) {}

    bool ok() const { return ok_; }
    // "<field>: <problem>", the problem printf-style.
    void fail(const Field& field, const char* format, ...) TYNDALL_CORE_PRINTF(3, 4);

    void finite(const Field& field, float value);
    void nonNegative(const Field& field, float value);         // finite and >= 0
    void positive(const Field& field, float value);            // finite and > 0
    void range(const Field& field, float value, float lo, float hi, bool loOpen, bool hiOpen);
    void finite(const Field& field, const Float3& value);
    void nonNegative(const Field& field, const Float3& value);
    void nonZeroDirection(const Field& field, const Float3& value);
    void invertible(const Field& field, const Float4x4& matrix);

private:
    const Diagnostics& diagnostics_;
    bool ok_ = true;
};

void validate(Validator& v, const ContextDesc& desc);
// The viewport must lie inside the context's framebuffer.
void validate(Validator& v, const ViewerDesc& desc, uint32_t framebufferWidth,
              uint32_t framebufferHeight);
void validate(Validator& v, const MediumDesc& desc);
void validate(Validator& v, const LightDesc& desc);
void validate(Validator& v, const ShadowMapDesc& desc);
void validate(Validator& v, const VolumeDesc& desc);
// A light with the descriptor of its shadow map (null: unshadowed): each alone, then the pair.
// renderVolume and tyndall::validateLight share it.
void validate(Validator& v, const LightDesc& light, const ShadowMapDesc* shadowMap);
// What renderVolume adds once the frame's eye is known (a valid light and shadow map): each shadow
// element's view-projection (and inverse) in the camera-relative frame the shaders take, within
// float.
void validateCameraRelative(Validator& v, const ShadowMapDesc* shadowMap, const Float3& eye);
void validate(Validator& v, const PostprocessDesc& desc);

// Largest |det| / Π|column| below which a matrix counts as singular (Hadamard's bound makes the
// ratio 1 for orthogonal columns, scale-free, so view and shadow matrices of any extent pass).
constexpr double kSingularRatio = 1e-12;
double determinantRatio(const Float4x4& matrix);

} // namespace tyndall::detail
