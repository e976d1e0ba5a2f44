// The shared scattering math (docs/conventions.md). Needs `view` (TYNDALL_DECLARE_VIEW) and, for
// sceneDistance, `sceneDepth` (TYNDALL_DECLARE_SCENE_DEPTH) declared before inclusion.

const float kPi = 3.14159265358979;
const float kInv4Pi = 0.0795774715459477; // 1 / (4 pi)

// p(cos theta) of one phase term, 1/sr; each integrates to 1 over the sphere. `kind` is the
// PhaseFunction enum stored as a float (0 isotropic, 1 Rayleigh, 2 Henyey-Greenstein,
// 3 Mie-hazy, 4 Mie-murky).
float phaseFunction(float kind, float cosTheta, float g) {
    int k = int(kind + 0.5);
    if (k == 1) return 3.0 / (16.0 * kPi) * (1.0 + cosTheta * cosTheta);
    if (k == 2) {
        float denom = 1.0 + g * g - 2.0 * g * cosTheta;
        return (1.0 - g * g) * kInv4Pi / (denom * sqrt(denom));
    }
    if (k == 3 || k == 4) {
        float c = 0.5 * (1.0 + cosTheta);
        float c2 = c * c, c4 = c2 * c2, c8 = c4 * c4;
        if (k == 3) return kInv4Pi * (0.5 + 4.5 * c8);
        float c16 = c8 * c8;
        return kInv4Pi * (0.5 + 16.5 * c16 * c16);
    }
    return kInv4Pi;
}

// sum_i sigma_s,i p_i(cos theta) per channel, 1/(m sr).
vec3 scatteringPhase(float cosTheta) {
    vec3 sum = vec3(0.0);
    int count = int(view.mediumParams.x + 0.5);
    for (int i = 0; i < count && i < 4; ++i)
        sum += view.phaseScattering[i].rgb *
               phaseFunction(view.phaseScattering[i].w, cosTheta, view.phaseParams[i].x);
    return sum;
}

// sum_i sigma_s,i per channel, 1/m.
vec3 totalScattering() {
    vec3 sum = vec3(0.0);
    int count = int(view.mediumParams.x + 0.5);
    for (int i = 0; i < count && i < 4; ++i) sum += view.phaseScattering[i].rgb;
    return sum;
}

// (1 - e^{-sigma d}) / sigma for sigma >= 0, d >= 0, accurate as sigma -> 0 (it tends to d).
// With x = sigma d, the direct form loses about ulp(1) / x relative to cancellation in 1 - e^{-x}
// (plus exp's own few ulp): ~3e-7 / x. The 4-term series d (1 - x/2 + x^2/6 - x^3/24) has a
// truncation error of x^4 / 120 relative. The two errors cross near x = 0.13; at the threshold
// 0.125 both are below 3e-6 relative, and each branch is more accurate than that on its own side.
float transmittanceIntegral(float sigma, float d) {
    float x = sigma * d;
    if (x < 0.125) return d * (1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0))));
    return (1.0 - exp(-x)) / sigma;
}

vec3 transmittanceIntegral(vec3 sigma, float d) {
    return vec3(transmittanceIntegral(sigma.r, d), transmittanceIntegral(sigma.g, d),
                transmittanceIntegral(sigma.b, d));
}

// The normalized direction eye -> scene of the view ray through a framebuffer position (pixels,
// not rounded; a pixel centre is (x + 0.5, y + 0.5)). Rays of a perspective view start at the eye,
// so any point of the ray gives it; the far plane's (depth 1, or 0 reversed), kept homogeneous:
// q = w (p, 1) with w > 0 for every point ahead of the eye, so q.xyz - q.w eye points along the
// ray also when the far plane is at infinity (q.w = 0). Not a point near the eye: its
// un-projection cancels digits (a depth of 0.5, 0.2 m ahead, cost far_from_origin 0.11 % SMAPE).
vec3 viewRayThrough(vec2 framebufferPosition) {
    vec2 ndc = (framebufferPosition - view.viewport.xy) / view.viewport.zw * 2.0 - 1.0;
    float farDepth = view.depthParams.z > 0.5 ? 0.0 : 1.0;
    vec4 q = view.inverseViewProjection * vec4(ndc, farDepth, 1.0);
    return normalize(q.xyz - q.w * view.eyePosition.xyz);
}
