// Local lights (spot, omni; docs/backend-contract.md "Local lights", docs/accuracy.md "Local
// lights"): the lit candidate interval of a view ray, and the two solvers of the in-scattering
// over a part [a, t] of it. Needs `view`, `light` and scattering.glsl; the point-table solver
// needs `pointTable` (TYNDALL_DECLARE_POINT_TABLE) and TYNDALL_POINT_TABLE defined, the Fixed
// falloff's table also `falloffTable` (TYNDALL_DECLARE_FALLOFF_TABLE) and TYNDALL_FALLOFF_TABLE.
//
// The eye is the origin of the camera-relative frame; a ray is t v, v unit. With c the light's
// position, b = dot(c, v) is the foot point's ray parameter and h = |c × v| the ray's closest
// distance to the light; β(t) = atan(t − b, h) / 2 + π/4 is half the scattering angle of the
// sample at t (sdk/src/lights/point_light.h).

const float kHalfPi = 1.57079632679489662;
const float kQuarterPi = 0.785398163397448310;

// Rays closer to the light than this (metres, relative to its distance) are moved to it: the
// exact in-scattering of a ray through a point source diverges like 1/h; this keeps it finite.
const float kMinClosestRelative = 1e-5;

// (b, h) of the ray along unit v. h from the cross product: no cancellation near the light.
vec2 footAndClosest(vec3 v) {
    vec3 c = light.position.xyz;
    float b = dot(c, v);
    float h = length(cross(c, v));
    return vec2(b, max(h, kMinClosestRelative * (abs(b) + light.localParams.x)));
}

// The part of `range` where alpha + beta t >= 0.
vec2 clipLinear(vec2 range, float alpha, float beta) {
    if (beta > 0.0) range.x = max(range.x, -alpha / beta);
    else if (beta < 0.0) range.y = min(range.y, -alpha / beta);
    else if (alpha < 0.0) range.y = range.x;
    return range;
}

// The ray's part inside the spot's cone (sdk/src/lights/spot_cone.h, the same algebra in fp32):
// A t² + B t + C >= 0 with w = −c, k = cosOuter, kept to the half space dot(w + t v, a) >= 0.
vec2 clipToCone(vec2 range, vec3 v) {
    vec3 a = light.direction.xyz, w = -light.position.xyz;
    float k2 = light.spotParams.x * light.spotParams.x;
    float va = dot(v, a), wa = dot(w, a), wv = dot(w, v), ww = dot(w, w);
    float qa = va * va - k2, qb = 2.0 * (va * wa - k2 * wv), qc = wa * wa - k2 * ww;
    range = clipLinear(range, wa, va);
    float scale = abs(qa) + abs(qb) + abs(qc);
    if (abs(qa) <= 1e-6 * scale) return clipLinear(range, qc, qb); // parallel to a generator
    float disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0) return qa > 0.0 ? range : vec2(range.x); // no crossing: all or nothing
    float q = -0.5 * (qb + (qb >= 0.0 ? 1.0 : -1.0) * sqrt(disc));
    float r0 = q / qa, r1 = q != 0.0 ? qc / q : 0.0;
    if (r0 > r1) { float s = r0; r0 = r1; r1 = s; }
    if (qa < 0.0) return vec2(max(range.x, r0), min(range.y, r1));
    // Two parts, (−∞, r0] and [r1, ∞): the half space keeps one; take the longer clipped part.
    vec2 lo = vec2(range.x, min(range.y, r0)), hi = vec2(max(range.x, r1), range.y);
    return hi.y - hi.x > lo.y - lo.x ? hi : lo;
}

// The ray's part inside the element's frustum, |x| <= w and |y| <= w of its clip coordinates,
// which are affine along the ray.
vec2 clipToFrustum(vec2 range, vec3 v) {
    vec4 p0 = light.shadowViewProjection[3], p1 = light.shadowViewProjection * vec4(v, 0.0);
    range = clipLinear(range, p0.w - p0.x, p1.w - p1.x);
    range = clipLinear(range, p0.w + p0.x, p1.w + p1.x);
    range = clipLinear(range, p0.w - p0.y, p1.w - p1.y);
    return clipLinear(range, p0.w + p0.y, p1.w + p1.y);
}

// The candidate interval [a, e] of the ray up to the scene distance d: inside the range sphere
// (radius zFar), and for spots inside the cone and (shadowed spots) the shadow frustum, outside
// which nothing is lit (docs/conventions.md). Empty: a == e.
vec2 litCandidate(vec3 v, vec2 bh, float d) {
    float range = light.localParams.y;
    float half2 = (range - bh.y) * (range + bh.y);
    if (!(half2 > 0.0)) return vec2(0.0);
    float halfChord = sqrt(half2);
    vec2 lit = vec2(max(0.0, bh.x - halfChord), min(d, bh.x + halfChord));
    if (light.spotParams.x > -1.0) {
        lit = clipToCone(lit, v);
        if (light.localParams.z < 0.5) lit = clipToFrustum(lit, v);
    }
    return lit.y > lit.x ? lit : vec2(0.0);
}

#ifdef TYNDALL_POINT_TABLE
// G_k(β(t), τ) of every phase term k, bilinear in the table at texel centres: x = β / (π/2) =
// atan(t − b, h) / π + 1/2, y = √τ / (1 + √τ).
vec4 pointTableAt(float x, float tau) {
    float s = sqrt(tau), y = s / (1.0 + s);
    return texture(pointTable, vec2((x * 127.0 + 0.5) / 128.0, (y * 63.0 + 0.5) / 64.0));
}

// L over [a, t] = I e^{-σt b} / h · Σ_k σs,k [G_k(β(t), σt h) − G_k(β(a), σt h)] per channel.
// e^{-σt b} overflows fp32 for a light far behind the eye (σt b < −88) while the difference
// underflows; where σt b < −60 the channel's whole contribution is below e^{-60} of the ray's
// unattenuated in-scattering (t + r >= |c| >= |b| along the ray), and it is dropped.
vec3 pointTableIntegral(vec2 bh, float a, float t) {
    float b = bh.x, h = bh.y;
    vec3 sigmaT = view.extinction.rgb;
    float xa = atan(a - b, h) / kPi + 0.5, xt = atan(t - b, h) / kPi + 0.5;
    vec3 result;
    for (int c = 0; c < 3; ++c) {
        float opticalFoot = sigmaT[c] * b;
        vec4 sigmaS = vec4(view.phaseScattering[0][c], view.phaseScattering[1][c],
                           view.phaseScattering[2][c], view.phaseScattering[3][c]);
        float tau = sigmaT[c] * h;
        float g = dot(sigmaS, pointTableAt(xt, tau) - pointTableAt(xa, tau));
        result[c] = opticalFoot < -60.0 ? 0.0 : light.intensity[c] * exp(-opticalFoot) / h * g;
    }
    return result;
}
#endif

#ifdef TYNDALL_FALLOFF_TABLE
// Σ_k c_k G_k(β(t), τ) − Σ_k c_k G_k(β(a), τ) of every phase term (sdk/src/lights/
// falloff_table.h): G_0 the point table, G_1 ... G_6 the moment tables, rows 64 (k − 1) + j.
vec4 falloffTableDifference(float xa, float xt, float tau, float c[7]) {
    float s = sqrt(tau), y = s / (1.0 + s);
    float u0 = (xa * 127.0 + 0.5) / 128.0, u1 = (xt * 127.0 + 0.5) / 128.0;
    float row = y * 63.0 + 0.5;
    vec4 sum = c[0] * (texture(pointTable, vec2(u1, row / 64.0)) -
                       texture(pointTable, vec2(u0, row / 64.0)));
    for (int k = 1; k < 7; ++k) {
        float v = (row + 64.0 * float(k - 1)) / 384.0;
        sum += c[k] * (texture(falloffTable, vec2(u1, v)) - texture(falloffTable, vec2(u0, v)));
    }
    return sum;
}

// L over [a, t] of a spot with Fixed falloff: cos α = P C + Q S along the ray (P = −a·ŵ, ŵ the
// unit vector from the foot point b v to the light, Q = a·v), the smoothstep's exact expansion
// in the seven moments (fixedFalloffCoefficients), and per channel
// I e^{-σt b} / h · Σ_i σs,i Σ_k c_k ΔG_{i,k}. A grey medium (one σt) looks the tables up once.
vec3 falloffTableIntegral(vec3 v, vec2 bh, float a, float t) {
    float b = bh.x, h = bh.y;
    vec3 w = (light.position.xyz - b * v) / h;
    float m = 1.0 / (1.0 - light.spotParams.x);
    float a0 = -light.spotParams.x * m, a1 = -dot(light.direction.xyz, w) * m,
          a2 = dot(light.direction.xyz, v) * m;
    float c[7];
    c[0] = 3.0 * a0 * a0 + 3.0 * a2 * a2 - 2.0 * a0 * a0 * a0 - 6.0 * a0 * a2 * a2;
    c[1] = 6.0 * a0 * a1 - 6.0 * a0 * a0 * a1 - 6.0 * a1 * a2 * a2;
    c[2] = 6.0 * a0 * a2 - 6.0 * a0 * a0 * a2 - 2.0 * a2 * a2 * a2;
    c[3] = 3.0 * a1 * a1 - 3.0 * a2 * a2 - 6.0 * a0 * a1 * a1 + 6.0 * a0 * a2 * a2;
    c[4] = 6.0 * a1 * a2 - 12.0 * a0 * a1 * a2;
    c[5] = -2.0 * a1 * a1 * a1 + 6.0 * a1 * a2 * a2;
    c[6] = -6.0 * a1 * a1 * a2 + 2.0 * a2 * a2 * a2;
    vec3 sigmaT = view.extinction.rgb;
    float xa = atan(a - b, h) / kPi + 0.5, xt = atan(t - b, h) / kPi + 0.5;
    bool grey = sigmaT.r == sigmaT.g && sigmaT.g == sigmaT.b;
    vec4 shared_ = grey ? falloffTableDifference(xa, xt, sigmaT.r * h, c) : vec4(0.0);
    vec3 result;
    for (int ch = 0; ch < 3; ++ch) {
        float opticalFoot = sigmaT[ch] * b;
        vec4 sigmaS = vec4(view.phaseScattering[0][ch], view.phaseScattering[1][ch],
                           view.phaseScattering[2][ch], view.phaseScattering[3][ch]);
        vec4 d = grey ? shared_ : falloffTableDifference(xa, xt, sigmaT[ch] * h, c);
        result[ch] = opticalFoot < -60.0 ? 0.0
                                         : light.intensity[ch] * exp(-opticalFoot) / h * dot(sigmaS, d);
    }
    return result;
}
#endif

// r² A(r) of the attenuation mode (LightDesc: None 1, InvPolynomial r² / poly, Polynomial
// max(0, poly)), bounded where the 1/r² of the point source is absorbed by the half angle.
float attenuationTimesR2(float r) {
    vec3 f = light.attenuation.xyz;
    float poly = f.x + (f.y + f.z * r) * r;
    int mode = int(light.spotParams.w + 0.5);
    if (mode == 1) return poly > 0.0 ? r * r / poly : 0.0;
    if (mode == 2) return max(0.0, poly);
    return 1.0;
}

// The spot's falloff at cos α to its axis (clamped: the interval is the cone already).
float spotFalloff(float cosAlpha) {
    float k = light.spotParams.x;
    float x = clamp((cosAlpha - k) / (1.0 - k), 0.0, 1.0);
    int mode = int(light.spotParams.y + 0.5);
    if (mode == 1) return x * x * (3.0 - 2.0 * x);
    if (mode == 2) return pow(x, light.spotParams.z);
    return 1.0;
}

// L over [a, t] by composite Simpson in β with light.attenuation.w panels (the CPU reference is
// localLightInScatter, sdk/src/lights/local_light.h): in β the integrand
//   (2 I / h) Σ_k σs,k p_k(cos 2β) e^{-σt (t + r)} r² A(r) S(cos α)
// is bounded (dt / r² = 2 dβ / h), so a fixed rule converges where one in t meets the 1/r² peak.
// `evaluate` false: 0 without a single evaluation (the loop's trip count, not a branch around
// it, so a CPU rasterizer shading 4 x 4 pixels under a mask skips it where none needs it).
vec3 numericalIntegral(vec3 v, vec2 bh, float a, float t, bool evaluate) {
    float b = bh.x, h = bh.y;
    float beta0 = atan(a - b, h) * 0.5 + kQuarterPi, beta1 = atan(t - b, h) * 0.5 + kQuarterPi;
    int n = int(light.attenuation.w + 0.5);
    float step = (beta1 - beta0) / float(n);
    bool spot = light.spotParams.x > -1.0;
    vec3 sigmaT = view.extinction.rgb, sum = vec3(0.0);
    int nodes = evaluate ? n + 1 : 0;
    for (int k = 0; k < nodes; ++k) {
        float beta = beta0 + step * float(k);
        float weight = k == 0 || k == n ? 1.0 : (k & 1) != 0 ? 4.0 : 2.0;
        float sinB = sin(beta), cosB = cos(beta);
        // u = t − b = h tan φ, φ = 2β − π/2: tan φ = −cos 2β / sin 2β; r = h / sin 2β.
        float sin2B = 2.0 * sinB * cosB, cos2B = (cosB - sinB) * (cosB + sinB);
        float r = h / sin2B, tk = b - h * cos2B / sin2B;
        float s = attenuationTimesR2(r);
        if (spot) s *= spotFalloff(dot(tk * v - light.position.xyz, light.direction.xyz) / r);
        PhaseAngle angle;
        angle.cosTheta = cos2B;
        angle.oneMinusCos = 2.0 * sinB * sinB;
        angle.onePlusCos = 2.0 * cosB * cosB;
        sum += (weight * s) * scatteringPhase(angle) * exp(-sigmaT * (tk + r));
    }
    return light.intensity.rgb * sum * (2.0 / h * step / 3.0);
}
