// The shared scattering math (docs/conventions.md). Needs `view` (TYNDALL_DECLARE_VIEW) and, for
// sceneDistance, `sceneDepth` (TYNDALL_DECLARE_SCENE_DEPTH) declared before inclusion.

const float kPi = 3.14159265358979;
const float kInv4Pi = 0.0795774715459477; // 1 / (4 pi)

// The angle theta between the light's propagation direction and the direction toward the eye,
// in the forms the phase functions need: cos theta, and 1 - cos theta and 1 + cos theta without
// cancellation, from the half angle: for unit a, b, |a - b|^2 / 2 = 1 - cos theta and
// |a + b|^2 / 2 = 1 + cos theta. Vectors of length 1 + e (fp32 normalize) change these by about
// 2e relative, where 1 - dot(a, b) would be off by e absolute: all of 1 - cos theta near
// theta = 0.
struct PhaseAngle {
    float cosTheta;
    float oneMinusCos;
    float onePlusCos;
};

PhaseAngle phaseAngle(vec3 propagation, vec3 towardEye) {
    vec3 difference = propagation - towardEye, sum = propagation + towardEye;
    PhaseAngle a;
    a.cosTheta = clamp(dot(propagation, towardEye), -1.0, 1.0);
    a.oneMinusCos = 0.5 * dot(difference, difference);
    a.onePlusCos = 0.5 * dot(sum, sum);
    return a;
}

// Henyey-Greenstein, (1 - g^2) / (4 pi (1 + g^2 - 2 g cos theta)^{3/2}). The denominator is
// written so that both of its terms are >= 0: (1 - g)^2 + 2 g (1 - cos theta) for g >= 0,
// (1 + g)^2 - 2 g (1 + cos theta) for g < 0. As 1 + g^2 - 2 g cos theta it cancels toward
// (1 - |g|)^2 where the lobe peaks: 2e-3 relative at |g| = 0.99, 23 % at 0.999 (measured,
// scattering_math_tests.cpp). 1 - g and 1 + g are exact in fp32 for |g| >= 0.5 (Sterbenz), so
// the error stays a few roundings at every |g| < 1.
float henyeyGreenstein(PhaseAngle a, float g) {
    float denom = g >= 0.0 ? (1.0 - g) * (1.0 - g) + 2.0 * g * a.oneMinusCos
                           : (1.0 + g) * (1.0 + g) - 2.0 * g * a.onePlusCos;
    return (1.0 - g) * (1.0 + g) * kInv4Pi / (denom * sqrt(denom));
}

// p(theta) of one phase term, 1/sr; each integrates to 1 over the sphere. `kind` is the
// PhaseFunction enum stored as a float (0 isotropic, 1 Rayleigh, 2 Henyey-Greenstein,
// 3 Mie-hazy, 4 Mie-murky).
float phaseFunction(float kind, PhaseAngle angle, float g) {
    int k = int(kind + 0.5);
    float cosTheta = angle.cosTheta;
    if (k == 1) return 3.0 / (16.0 * kPi) * (1.0 + cosTheta * cosTheta);
    if (k == 2) return henyeyGreenstein(angle, g);
    if (k == 3 || k == 4) {
        float c = 0.5 * (1.0 + cosTheta);
        float c2 = c * c, c4 = c2 * c2, c8 = c4 * c4;
        if (k == 3) return kInv4Pi * (0.5 + 4.5 * c8);
        float c16 = c8 * c8;
        return kInv4Pi * (0.5 + 16.5 * c16 * c16);
    }
    return kInv4Pi;
}

// sum_i sigma_s,i p_i(theta) per channel, 1/(m sr).
vec3 scatteringPhase(PhaseAngle angle) {
    vec3 sum = vec3(0.0);
    int count = int(view.mediumParams.x + 0.5);
    for (int i = 0; i < count && i < 4; ++i)
        sum += view.phaseScattering[i].rgb *
               phaseFunction(view.phaseScattering[i].w, angle, view.phaseParams[i].x);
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
