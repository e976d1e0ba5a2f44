#version 450
#extension GL_GOOGLE_include_directive : require
// WriteOutputs: the composite's two factors (composite.glsl) written, not blended, to the
// context's output textures, so that scene * outTransmittance + outInScatter is what
// composite.frag blends onto the engine's target.
#include "composite.glsl"

layout(location = 0) out vec4 outInScatter;
layout(location = 1) out vec4 outTransmittance;

void main() { compositeFactors(ivec2(gl_FragCoord.xy), outInScatter, outTransmittance); }
