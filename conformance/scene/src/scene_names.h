// The words of the scene file format for each enumeration, shared by the parser and the writer so
// the two cannot drift apart.
#pragma once

#include <cstddef>
#include <string>

#include "tyndall/light.h"
#include "tyndall/medium.h"
#include "tyndall/shadow_map.h"
#include "tyndall/viewer.h"

namespace tyndall::scene {

template <class Enum> struct NamedValue {
    const char* name;
    Enum value;
};

inline constexpr NamedValue<PhaseFunction> kPhaseNames[] = {
    {"isotropic", PhaseFunction::Isotropic}, {"rayleigh", PhaseFunction::Rayleigh},
    {"hg", PhaseFunction::HenyeyGreenstein}, {"mie_hazy", PhaseFunction::MieHazy},
    {"mie_murky", PhaseFunction::MieMurky},
};
inline constexpr NamedValue<LightType> kLightTypeNames[] = {
    {"directional", LightType::Directional}, {"spot", LightType::Spot}, {"omni", LightType::Omni}};
inline constexpr NamedValue<AttenuationMode> kAttenuationNames[] = {
    {"none", AttenuationMode::None},
    {"inv_polynomial", AttenuationMode::InvPolynomial},
    {"polynomial", AttenuationMode::Polynomial}};
inline constexpr NamedValue<SpotFalloffMode> kFalloffNames[] = {
    {"none", SpotFalloffMode::None},
    {"fixed", SpotFalloffMode::Fixed},
    {"variable", SpotFalloffMode::Variable}};
inline constexpr NamedValue<ShadowDepth> kDepthNames[] = {{"standard", ShadowDepth::Standard},
                                                          {"reversed", ShadowDepth::Reversed}};
inline constexpr NamedValue<ShadowMapLayout> kLayoutNames[] = {
    {"single", ShadowMapLayout::Single},
    {"atlas", ShadowMapLayout::CascadedAtlas},
    {"array", ShadowMapLayout::CascadedArray},
    {"paraboloid", ShadowMapLayout::DualParaboloid},
    {"cube", ShadowMapLayout::Cube}};
inline constexpr NamedValue<DepthConvention> kCameraDepthNames[] = {
    {"standard", DepthConvention::Standard},
    {"reversed", DepthConvention::Reversed},
    {"reversed_infinite", DepthConvention::ReversedInfinite},
    {"standard_infinite", DepthConvention::StandardInfinite}};
inline constexpr NamedValue<bool> kBoolNames[] = {{"true", true}, {"false", false}};

template <class Enum, size_t N> const char* nameOf(const NamedValue<Enum> (&table)[N], Enum value) {
    for (const NamedValue<Enum>& entry : table)
        if (entry.value == value) return entry.name;
    return "?";
}

template <class Enum, size_t N>
bool valueOf(const NamedValue<Enum> (&table)[N], const std::string& name, Enum* value) {
    for (const NamedValue<Enum>& entry : table) {
        if (name == entry.name) {
            *value = entry.value;
            return true;
        }
    }
    return false;
}

template <class Enum, size_t N> std::string namesOf(const NamedValue<Enum> (&table)[N]) {
    std::string names;
    for (const NamedValue<Enum>& entry : table)
        names += (names.empty() ? "" : ", ") + std::string(entry.name);
    return names;
}

// Shortest decimal text that reads back as exactly `value`.
std::string formatFloat(float value);

} // namespace tyndall::scene
