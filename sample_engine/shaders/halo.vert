#version 450
// The transparent pass's halos: one camera-facing quad (6 vertices) around each lamp's head,
// drawn after Tyndall's composite (transparent surfaces come after the scattering, as in
// Fallout 4), additively, depth-tested against the scene but not writing it.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(location = 0) out vec2 outUv;
layout(location = 1) flat out vec3 outColour;
const float kRadius = 0.9; // metres
void main() {
    int light = gl_VertexIndex / 6, corner = gl_VertexIndex % 6;
    const vec2 corners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1),
                                   vec2(-1, 1));
    vec2 uv = corners[corner];
    vec3 centre;
    vec3 colour;
    if (light < MAX_LAMPS) {
        centre = frame.lamps[light].positionRange.xyz;
        colour = frame.lamps[light].intensity.rgb * frame.lamps[light].intensity.a;
    } else {
        centre = frame.spotPositionRange.xyz;
        colour = frame.spotIntensity.rgb * frame.spotIntensity.a;
    }
    // What reaches the eye of the halo's light through the medium: its own transmittance.
    colour *= exp(-frame.extinction.rgb * distance(centre, frame.eye.xyz)) * 0.05;
    vec3 p = centre + (frame.cameraRight.xyz * uv.x + frame.cameraUp.xyz * uv.y) * kRadius;
    outUv = uv;
    outColour = colour;
    gl_Position = frame.viewProjection * vec4(p, 1.0);
}
