// Descriptor validation. Every check that fails reports one message naming the field by its full
// path (e.g. "MediumDesc.phaseTerms[1].eccentricity") with the offending value and the valid range,
// so a caller can fix the input from the message alone. Validation runs before any work is
// recorded.
#pragma once

#include <string>

#include "diagnostics.h"
#include "tyndall/context.h"

namespace tyndall::detail {

class Validator {
public:
    explicit Validator(const Diagnostics& diagnostics) : diagnostics_(diagnostics) {}

    bool ok() const { return ok_; }
    void fail(const std::string& field, const std::string& problem);

    void finite(const std::string& field, float value);
    void nonNegative(const std::string& field, float value);         // finite and >= 0
    void positive(const std::string& field, float value);            // finite and > 0
    void range(const std::string& field, float value, float lo, float hi, bool loOpen, bool hiOpen);
    void finite(const std::string& field, const Float3& value);
    void nonNegative(const std::string& field, const Float3& value);
    void nonZeroDirection(const std::string& field, const Float3& value);
    void invertible(const std::string& field, const Float4x4& matrix);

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
void validate(Validator& v, const PostprocessDesc& desc);

// Largest |det| / Π|column| below which a matrix counts as singular (Hadamard's bound makes the
// ratio 1 for orthogonal columns, scale-free, so view and shadow matrices of any extent pass).
constexpr double kSingularRatio = 1e-12;
double determinantRatio(const Float4x4& matrix);

} // namespace tyndall::detail
