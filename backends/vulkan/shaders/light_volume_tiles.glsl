// The tiled light-volume grid (VolumeMesh::TiledHeightfield in sdk/include/tyndall/backend.h):
// grid lines, stored depths, tiles, levels and the edge stitching, shared by the classification
// pass (light_volume_classify.comp) and the mesh's vertex stage (shadow_volume_mesh.vert), so
// both see the same grid. Needs `light` (TYNDALL_DECLARE_LIGHT), `shadowMap`
// (TYNDALL_DECLARE_SHADOW_MAP) and `tiles` (TYNDALL_DECLARE_VOLUME_TILES) declared before.

const int kTileCells = 16;            // kVolumeTileCells
const int kTileLevels = 5;            // kVolumeTileLevels
const uint kCulled = 0xffffffffu;     // tileLevel of a tile that is not drawn
const int kFarQuadDraw = kTileLevels; // draws[kFarQuadDraw]: the far quads of inner tiles

ivec2 gridCells() { return ivec2(light.meshParams.xy + 0.5); }
ivec2 elementTexels() { return ivec2(light.shadowRect.zw + 0.5); }
ivec2 tileCount() { return (gridCells() + kTileCells - 1) / kTileCells; }
int tileTotal() { ivec2 t = tileCount(); return t.x * t.y; }
bool reversedShadowDepth() { return light.shadowParams.z > 0.5; }
float farDepth() { return reversedShadowDepth() ? 0.0 : 1.0; }

// Grid line j in [0, cells] along an axis of `texels` texels: its clip coordinate and its position
// in texel-centre space, s = i0 + f (texel i0's centre at s = i0). Lines j < denominator and
// `cells` lie on the border (clamped to the outermost centres); interior line j at
// s = min((j - denominator) stride, texels - 1), stride = meshParams.z / meshParams.w =
// numerator / denominator (backend.h: a half-texel grid's line 1 doubles line 0, so its even
// lines are the texel centres). Integer arithmetic keeps s exact.
void gridLine(int j, int cells, int texels, out float clip, out int i0, out float f) {
    int numerator = int(light.meshParams.z + 0.5), denominator = int(light.meshParams.w + 0.5);
    if (j < denominator || j >= cells) {
        clip = j < denominator ? -1.0 : 1.0;
        i0 = j < denominator ? 0 : texels - 1;
        f = 0.0;
        return;
    }
    int n = min((j - denominator) * numerator, (texels - 1) * denominator);
    i0 = n / denominator;
    f = float(n - i0 * denominator) / float(denominator);
    clip = (float(i0) + f + 0.5) / float(texels) * 2.0 - 1.0;
}

// The texel's stored depth plus the bias, clamped to the element's depth range: what the mesh's
// vertices interpolate.
float biasedTexel(ivec2 texel) {
#ifdef TYNDALL_SHADOW_ARRAY
    float stored = texelFetch(shadowMap, ivec3(ivec2(light.shadowRect.xy + 0.5) + texel,
                                               int(light.shadowSplit.z + 0.5)), 0).r;
#else
    float stored = texelFetch(shadowMap, ivec2(light.shadowRect.xy + 0.5) + texel, 0).r;
#endif
    float bias = light.shadowParams.x;
    return reversedShadowDepth() ? max(stored - bias, 0.0) : min(stored + bias, 1.0);
}

bool paraboloidElement() { return light.localParams.z > 0.5 && light.localParams.z < 1.5; }

// A paraboloid's stored depth, linear in the distance r, as 1 / r: what its canonical visibility
// interpolates (docs/conventions.md), and back.
float inverseDistance(float depth) {
    float standard = reversedShadowDepth() ? 1.0 - depth : depth;
    return 1.0 / mix(light.localParams.x, light.localParams.y, standard);
}
float depthOfInverseDistance(float q) {
    float standard = (1.0 / q - light.localParams.x) / (light.localParams.y - light.localParams.x);
    return reversedShadowDepth() ? 1.0 - standard : standard;
}

float biasedDepth(int iu, float fu, int iv, float fv) {
    ivec2 texels = elementTexels();
    ivec2 p0 = ivec2(iu, iv);
    ivec2 p1 = min(p0 + 1, texels - 1);
    float d00 = biasedTexel(p0);
    if (fu == 0.0 && fv == 0.0) return d00;
    float d10 = biasedTexel(ivec2(p1.x, p0.y));
    float d01 = biasedTexel(ivec2(p0.x, p1.y));
    float d11 = biasedTexel(p1);
    // (Four equal texels give that depth exactly: an empty region stays on the far plane.)
    if (paraboloidElement() && (d00 != d10 || d00 != d01 || d00 != d11))
        return depthOfInverseDistance(mix(mix(inverseDistance(d00), inverseDistance(d10), fu),
                                          mix(inverseDistance(d01), inverseDistance(d11), fu), fv));
    return mix(mix(d00, d10, fu), mix(d01, d11, fu), fv);
}

// The tent-filtered depth around texel centre (iu, iv) for a whole stride N >= 2: weights
// (N - |k|) / N per axis over |k| < N, edge-clamped (backend.h, meshLod.z).
float prefilteredDepth(int iu, int iv, int stride) {
    ivec2 texels = elementTexels();
    float sum = 0.0;
    for (int kv = 1 - stride; kv < stride; ++kv)
        for (int ku = 1 - stride; ku < stride; ++ku) {
            ivec2 t = clamp(ivec2(iu + ku, iv + kv), ivec2(0), texels - 1);
            sum += float((stride - abs(ku)) * (stride - abs(kv))) * biasedTexel(t);
        }
    return sum / float(stride * stride * stride * stride);
}

// Grid vertex (column, row) in element clip space: on the surface, or on the far plane.
vec3 gridVertex(ivec2 line, bool onFarPlane) {
    ivec2 cells = gridCells(), texels = elementTexels();
    vec3 p;
    int iu, iv;
    float fu, fv;
    gridLine(line.x, cells.x, texels.x, p.x, iu, fu);
    gridLine(line.y, cells.y, texels.y, p.y, iv, fv);
    int stride = int(light.meshParams.z + 0.5) / int(light.meshParams.w + 0.5);
    bool prefilter = light.meshLod.z > 0.5 && stride >= 2;
    p.z = onFarPlane   ? farDepth()
          : prefilter ? prefilteredDepth(iu, iv, stride)
                      : biasedDepth(iu, fu, iv, fv);
    return p;
}

// The grid lines a tile spans: first (inclusive) and last (inclusive) column and row.
void tileLines(ivec2 tile, out ivec2 first, out ivec2 last) {
    first = tile * kTileCells;
    last = min(first + kTileCells, gridCells());
}

// Line i of a tile drawn at `step` grid cells per cell, clamped onto its last line.
int latticeLine(int first, int last, int i, int step) { return min(first + i * step, last); }
int latticeCells(int first, int last, int step) { return (last - first + step - 1) / step; }

// A grid vertex in the camera-relative world. Perspective and orthographic elements: the
// projection's inverse; the far plane closes the columns, flat, and for a local light at least
// zFar from it (ShadowMapDesc validation), so beyond the range. A dual-paraboloid element: its
// mapping inverted, direction (2x, 2y, 1 - x² - y²) / (1 + x² + y²) of (x, y) = (v.x, v.y) /
// (|v| + v.z), distance zNear + depth (zFar - zNear); its far "plane" is a sphere, which the
// planar faces between the columns' caps (a far quad spans a whole tile) would cut into, so the
// caps (`cap`: the walls' far ends, far quads and fans) lie at meshLod.w zFar instead (meshLod.w
// = 1 / cos of a tile's half-diagonal angle: the chords then keep zFar from the light), while
// surface vertices, an empty texel's too, stay on the canonical surface: an edge from an occluder
// to an empty texel interpolates as the canonical visibility does (an empty region's surface
// triangles are chords of the zFar sphere, inside it by zFar (1 - cos(δ/2)) for cells of angle
// δ: about 1e-4 zFar for a 64² map's half-texel cells). An empty column is then a thin shell at the
// range, not flat: the classification keeps it (its faces close the neighbours').
vec4 elementToWorld(vec3 clip, bool cap) {
    if (paraboloidElement()) {
        float depth = reversedShadowDepth() ? 1.0 - clip.z : clip.z;
        float s = dot(clip.xy, clip.xy);
        vec3 direction = vec3(2.0 * clip.xy, 1.0 - s) / (1.0 + s);
        float r = cap ? light.meshLod.w * light.localParams.y
                      : mix(light.localParams.x, light.localParams.y, depth);
        vec4 w = light.shadowInverseViewProjection * vec4(r * direction, 1.0);
        return vec4(w.xyz / w.w, 1.0);
    }
    vec4 w = light.shadowInverseViewProjection * vec4(clip, 1.0);
    return vec4(w.xyz / w.w, 1.0);
}
