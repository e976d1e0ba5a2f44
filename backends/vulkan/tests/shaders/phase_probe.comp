#version 450
#extension GL_GOOGLE_include_directive : require
// The math tests' probe of scattering.glsl's phase functions on given inputs: one invocation per
// probe evaluates phaseFunction for a propagation direction, a direction toward the eye and g,
// exactly as directional_factor.frag does for its ray.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW // read by scattering.glsl's medium sums, not by this probe
#include "scattering.glsl"

layout(local_size_x = 64) in;

struct Probe {
    vec4 propagation; // xyz, w = PhaseFunction (as scattering.glsl takes it)
    vec4 towardEye;   // xyz, w = g
    vec4 result;      // x = p, written here
};
layout(std430, set = 0, binding = 1) buffer Probes { Probe probes[]; };
layout(push_constant) uniform ProbeCount { uint count; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= count) return;
    Probe probe = probes[i];
    PhaseAngle angle = phaseAngle(probe.propagation.xyz, probe.towardEye.xyz);
    float p = phaseFunction(probe.propagation.w, angle, probe.towardEye.w);
    probes[i].result = vec4(p, 0.0, 0.0, 0.0);
}
