// The scene distance of a pixel: the depth texel at the pixel, un-projected at the pixel centre,
// its distance to the eye. Sky pixels (far-plane depth) un-project onto the far plane, so the
// medium is integrated up to it; same formula. Needs scattering.glsl and TYNDALL_DECLARE_SCENE_DEPTH.

// Also returns the normalized ray direction eye -> scene point.
float sceneDistance(ivec2 pixel, out vec3 rayDir) {
    float depth = texelFetch(sceneDepth, pixel, 0).r;
    vec3 offset = unprojectPixel(pixel, depth) - view.eyePosition.xyz;
    float d = length(offset);
    rayDir = offset / d;
    return d;
}
