#version 450
// The sky: a gradient from the horizon's colour to the zenith's, and the sun's disc and glow.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(location = 0) in vec2 inNdc;
layout(location = 0) out vec4 outColor;
void main() {
    vec4 far = frame.inverseViewProjection * vec4(inNdc, 1.0, 1.0);
    vec3 dir = normalize(far.xyz / far.w - frame.eye.xyz);
    float up = clamp(dir.y, 0.0, 1.0);
    vec3 sky = mix(frame.skyHorizon.rgb, frame.skyZenith.rgb, pow(up, 0.5));
    vec3 toSun = -normalize(frame.sunDirection.xyz);
    float c = max(dot(dir, toSun), 0.0);
    vec3 sunColour = frame.sunIrradiance.rgb / max(frame.sunIrradiance.r, 1e-3);
    sky += sunColour * (pow(c, 400.0) * 40.0 + pow(c, 12.0) * 0.6);
    outColor = vec4(sky, 1.0);
}
