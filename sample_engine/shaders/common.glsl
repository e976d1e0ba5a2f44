// The per-frame constants the forward pass and the sky read (renderer.cpp: FrameConstants, the
// same layout, std140).
#define MAX_LAMPS 2
struct Lamp {
    vec4 positionRange;  // xyz world position, w range (LocalLight::zFar)
    vec4 intensity;      // rgb W/sr, a: 1 on, 0 off
    // Cube: world -> clip of the faces +x, -x, +y, -y, +z, -z. DualParaboloid: faces[0], faces[1]
    // world -> the hemispheres' view spaces (element 0 left, element 1 right in the texture).
    mat4 faces[6];
    vec4 shadow;         // x: 0 Cube, 1 DualParaboloid; y, z: zNear, zFar; w: element texels
};
layout(std140, set = 0, binding = 0) uniform Frame {
    mat4 viewProjection;
    mat4 inverseViewProjection;
    vec4 eye;             // xyz
    vec4 viewAxis;        // xyz unit: view depth = dot(p - eye, viewAxis)
    vec4 sunDirection;    // xyz propagation direction (from the sun into the scene)
    vec4 sunIrradiance;   // rgb W/m^2
    vec4 ambient;         // rgb
    vec4 skyHorizon;      // rgb
    vec4 skyZenith;       // rgb
    vec4 cascadeSplits;   // splitFar of cascades 0..3
    mat4 cascades[4];     // world -> clip of each cascade
    vec4 cascadeRects[4]; // texel rectangle (offsetX, offsetY, width, height) of each cascade
    vec4 cascadeLayers;   // array layer of each cascade (0 for every one of an atlas)
    Lamp lamps[MAX_LAMPS];
    vec4 spotPositionRange;
    vec4 spotIntensity;   // a: 1 on
    vec4 spotDirectionCos; // xyz axis, w cosOuter
    mat4 spotMatrix;
    vec4 cameraRight;     // xyz: the transparent pass's billboards face the camera
    vec4 cameraUp;
    vec4 extinction;      // rgb: the medium's sigma_t, m^-1 (the halos' own attenuation)
} frame;
