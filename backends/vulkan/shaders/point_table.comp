#version 450
#extension GL_GOOGLE_include_directive : require
// The point-light table (sdk/src/lights/point_light.h): per phase term i of the medium,
//   G_i(β, τ) = ∫_0^β 2 p_i(cos 2β') e^{-τ tan β'} dβ',
// at the nodes β = (π/2) x, x = i_dir / 127 (the image's x), and y = √τ / (1 + √τ) = j / 63 (its
// y; row 63 is τ = ∞, where G = 0). Texel (i_dir, j) = (G_0, G_1, G_2, G_3), unused terms 0.
//
// Decomposition: one workgroup per distance row j, one invocation per direction node i_dir. The
// invocation integrates the node interval [β_{i_dir-1}, β_{i_dir}] for every term (invocation 0
// has none: G(0, τ) = 0 exactly), and a prefix sum over the workgroup (Hillis-Steele, 7 steps in
// shared memory) turns the interval integrals into G at every node. Rather than one invocation
// per (row, term) stepping along β: the latency is one interval's quadrature instead of 127
// (8192 invocations, not 256, which fills a GPU), the trigonometry and the exponential are shared
// by the terms, and each node's sum is a tree of depth 7, so its rounding is at most
// 7 · 2^-24 · G (127 · 2^-24 · G for a running sum along the row).
//
// Quadrature: 6-point Gauss-Legendre (exact to degree 11) on every interval. The integrand is
// smooth on the interior intervals for every phase function the SDK has: Mie-murky's forward
// peak, c^32 = cos^64 β, is about 0.13 rad wide (ten intervals); a Henyey-Greenstein lobe of
// width β0 = (1 - |g|) / (2 √|g|) (0.005 rad at |g| = 0.99) peaks at an end, β = 0 (g > 0) or
// β = π/2 (g < 0), so on interval k from that end its poles lie about k widths away and the rule
// converges like 5.8^-12. What it cannot integrate in one piece lies in the two end intervals:
// the lobe itself, the fall of e^{-τ tan β} ≈ e^{-τ β} at β → 0 when τ is large (width 1/τ,
// 1/47 of an interval on row 62) and its onset e^{-τ / (π/2 - β)} at β → π/2 when τ is small
// (width τ, 1/47 of an interval on row 1, under the backward lobe when g < 0). So the first and
// the last interval are graded toward their outer end: pieces [1/2, 1], [1/4, 1/2], ...,
// [2^-10, 2^-9] and [0, 2^-10] of the interval, 6 points each; a feature of width w then meets
// pieces no narrower than about w, down to w = h / 1024 (h the interval, 0.0124 rad). With 6
// levels instead of 10 the onset under the lobe of g = -0.999 on row 1 was off by 2e-5.
// Measured in double precision (the same rule against one of 20 points, 20 levels and 4 graded
// intervals at each end, which agrees with the core's reference to 1e-15 where both were run),
// in units of the row's G(π/2, τ): the truncation is at most 2.5e-9 (4 % of 2^-24) for
// isotropic, Rayleigh, Henyey-Greenstein at g = 0.5, -0.3, ±0.95, ±0.99, ±0.999, Mie-hazy and
// Mie-murky. The shader itself, in fp32 on lavapipe, is within 3.7 to 6.2 · 2^-24 of G(π/2, τ)
// of the core's table at every node (isotropic 4.0, Rayleigh 4.4, Henyey-Greenstein 0.5, -0.3
// and 0.95 4.4, 4.4 and 5.0, Mie-hazy 3.7, Mie-murky 6.2; point_table_tests.cpp prints them).
//
// Evaluation: β and s = π/2 - β are both formed from the interval's index and the local
// coordinate (s never cancels near π/2), and tan β = sin β / sin s, 1 - cos 2β = 2 sin² β,
// 1 + cos 2β = 2 sin² s, so the Henyey-Greenstein lobes are evaluated without cancellation
// (scattering.glsl's PhaseAngle). sin and cos are Taylor polynomials on [0, π/4] (relative error
// below 3e-9 there): GLSL's sin and cos promise only 2^-11 absolute, which near s = 0 would be
// no digits of sin s at all. τ = 0 (row 0) gives e^0 = 1 at every node: s > 0 at every
// Gauss point, so tan β stays finite.
//
// Compiled with TYNDALL_FALLOFF_MOMENTS, the same pass fills the Fixed spot falloff's six moment
// tables instead (sdk/src/lights/falloff_table.h): G_k with the integrand times m_k(β) = C, S,
// C², C S, C³, C² S (C = sin 2β, S = −cos 2β, from the same sin β and cos β), moment k in rows
// 64 (k − 1) + j of the image; the same quadrature, six prefix sums one after the other.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_POINT_TABLE_STORE
#include "scattering.glsl"

layout(local_size_x = 128) in;

const int kDirections = 128;  // kPointLutDirections
const int kDistances = 64;    // kPointLutDistances
const int kIntervals = kDirections - 1;
const float kStep = 1.5707963267948966 / 127.0; // h = (π/2) / 127, radians
const int kLevels = 10; // graded pieces of an end interval: [2^-(k+1), 2^-k], k < 10, and [0, 2^-10]

// 6-point Gauss-Legendre on [0, 1]: nodes 0.5 ± 0.5 x_k, weights w_k / 2.
const float kNodes[3] = float[3](0.2386191860831969, 0.6612093864662645, 0.9324695142031521);
const float kWeights[3] = float[3](0.4679139345726910, 0.3607615730481386, 0.1713244923791704);

shared vec4 scan[2][kDirections];

// sin a and cos a for a in [0, π/4], Taylor series to a^11 and a^10: truncation below 3e-9
// relative at a = π/4.
void sinCos(float a, out float sine, out float cosine) {
    float a2 = a * a;
    sine = a * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0 * (1.0 - a2 / 72.0 *
                (1.0 - a2 / 110.0)))));
    cosine = 1.0 - a2 / 2.0 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0 * (1.0 - a2 / 56.0 *
                (1.0 - a2 / 90.0))));
}

#ifdef TYNDALL_FALLOFF_MOMENTS
const int kMoments = 6;
#else
const int kMoments = 1;
#endif

// 2 p_k(cos 2β) e^{-τ tan β} of the first `count` terms (the others 0), at β and s = π/2 - β;
// `moments` the falloff moments m_1 ... m_6 at β (unused without TYNDALL_FALLOFF_MOMENTS).
vec4 integrand(float beta, float s, float tau, int count, out float moments[6]) {
    float small, large;
    sinCos(min(beta, s), small, large);
    float sinBeta = beta <= s ? small : large;
    float sinS = beta <= s ? large : small; // cos β
    PhaseAngle angle;
    angle.oneMinusCos = 2.0 * sinBeta * sinBeta;
    angle.onePlusCos = 2.0 * sinS * sinS;
    angle.cosTheta = clamp(sinS * sinS - sinBeta * sinBeta, -1.0, 1.0);
    float attenuation = exp(-tau * (sinBeta / sinS)); // 1 at τ = 0; s > 0 at every node
    float c = 2.0 * sinBeta * sinS, sn = (sinBeta - sinS) * (sinBeta + sinS); // sin 2β, −cos 2β
    moments[0] = c;
    moments[1] = sn;
    moments[2] = c * c;
    moments[3] = c * sn;
    moments[4] = c * c * c;
    moments[5] = c * c * sn;
    vec4 values = vec4(0.0);
    for (int k = 0; k < count; ++k)
        values[k] = 2.0 * phaseFunction(view.phaseScattering[k].w, angle, view.phaseParams[k].x) *
                    attenuation;
    return values;
}

// ∫ over the part [lo, hi] of interval `interval` (1 ... 127: [β_{interval-1}, β_interval]),
// lo and hi measured in units of h from its left end (fromLeft) or from its right end.
// The point table's integrand, or with TYNDALL_FALLOFF_MOMENTS moment m's (0 ... 5).
vec4 piece(int interval, float lo, float hi, bool fromLeft, float tau, int count, int moment) {
    vec4 sum = vec4(0.0);
    float middle = 0.5 * (lo + hi), half_ = 0.5 * (hi - lo);
    for (int k = 0; k < 6; ++k) {
        float t = k < 3 ? middle - half_ * kNodes[k] : middle + half_ * kNodes[k - 3];
        float w = kWeights[k < 3 ? k : k - 3];
        // x from the left end, u = 1 - x from the right end: the small one is exact.
        float x = fromLeft ? t : 1.0 - t;
        float u = fromLeft ? 1.0 - t : t;
        float beta = kStep * (float(interval - 1) + x);
        float s = kStep * (float(kIntervals - interval) + u);
        float moments[6];
        vec4 base = integrand(beta, s, tau, count, moments);
#ifdef TYNDALL_FALLOFF_MOMENTS
        base *= moments[moment];
#endif
        sum += w * base;
    }
    return sum * (half_ * kStep);
}

vec4 intervalIntegral(int interval, float tau, int count, int moment) {
    bool first = interval == 1, last = interval == kIntervals;
    if (!first && !last) return piece(interval, 0.0, 1.0, true, tau, count, moment);
    // Smallest pieces last: they add the least.
    vec4 sum = vec4(0.0);
    float hi = 1.0;
    for (int k = 0; k < kLevels; ++k) {
        sum += piece(interval, 0.5 * hi, hi, first, tau, count, moment);
        hi *= 0.5;
    }
    return sum + piece(interval, 0.0, hi, first, tau, count, moment);
}

void main() {
    int node = int(gl_LocalInvocationID.x);
    int row = int(gl_WorkGroupID.x);
    if (row >= kDistances - 1) { // τ = ∞
        for (int m = 0; m < kMoments; ++m)
            imageStore(pointTableStore, ivec2(node, row + kDistances * m), vec4(0.0));
        return;
    }
    float q = float(row) / float(kDistances - 1 - row); // √τ = y / (1 - y)
    float tau = q * q;
    int count = clamp(int(view.mediumParams.x + 0.5), 0, 4);
    for (int m = 0; m < kMoments; ++m) {
        scan[0][node] = node == 0 ? vec4(0.0) : intervalIntegral(node, tau, count, m);
        barrier();
        // Inclusive prefix sum: after the step of `offset`, scan[.][n] holds the sum of the
        // 2 · offset intervals ending at n.
        int source = 0;
        for (int offset = 1; offset < kDirections; offset *= 2) {
            vec4 sum = scan[source][node];
            if (node >= offset) sum += scan[source][node - offset];
            scan[1 - source][node] = sum;
            barrier();
            source = 1 - source;
        }
        imageStore(pointTableStore, ivec2(node, row + kDistances * m), scan[source][node]);
        barrier(); // every invocation has read scan before the next moment overwrites it
    }
}
