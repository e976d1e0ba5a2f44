#version 450
#extension GL_GOOGLE_include_directive : require
// Composite, the one full-screen pass at framebuffer resolution, dual-source blending, colour
// blend (ONE, SRC1_COLOR):
//   result = out0 + scene * out1 = blend (L + fog) + scene ((1 - blend) + blend T)
// (composite.glsl computes both factors).
#include "composite.glsl"

layout(location = 0, index = 0) out vec4 outRadiance;
layout(location = 0, index = 1) out vec4 outTransmittance;

void main() { compositeFactors(ivec2(gl_FragCoord.xy), outRadiance, outTransmittance); }
