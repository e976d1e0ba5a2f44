#version 450
#extension GL_GOOGLE_include_directive : require
// Light-volume tile classification (VolumeMesh::TiledHeightfield, backend.h): one invocation per
// tile decides its level or culls it, and appends it to its level's draw. The draws' instance
// counts start at 0 (the backend resets them before the dispatch); a tile of level l adds the
// kTileCells >> l rows it is drawn with, so draws[l] draws one triangle-strip instance per row.
// With light.meshRefine.x > 0 (VolumeDesc::twistTolerance) a half-texel grid's tiles keep their
// midpoints (level 0) only where their cells' twist is seen, and only while the light volume's
// estimated fill stays within light.meshRefine.y (VolumeDesc::twistFillBudget); elsewhere they
// are drawn at level 1 or coarser, on the texel centres alone. The fill is known only once every
// tile is classified, so such a tile is left as a candidate (kCandidate, not yet appended) and a
// second dispatch of this shader compiled with TYNDALL_REFINE_PASS decides it.
// With light.meshRefine.z below kUnlimitedFillBudget (VolumeDesc::fillBudget) a third dispatch,
// compiled with TYNDALL_GATE_PASS, sends a light whose estimated fill is over that bound to the
// fill fallback: it moves the light's draws to the fallback's slots (constants.glsl).
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_SHADOW_MAP
TYNDALL_DECLARE_VOLUME_TILES
#include "light_volume_tiles.glsl"

layout(local_size_x = 64) in;
// The fill rules: the twist rule with its fill budget and the fill bound (light.meshRefine).
// Compiled in only for the pipeline that uses them (volume/light_volume.cpp), since a CPU
// rasterizer runs even a branch no lane takes.
layout(constant_id = 0) const bool kFillRules = false;

// A tile waiting for the refine pass (tiles.data[index] between the two dispatches).
const uint kCandidate = 0xfffffffeu;
// The fill counter: the light's estimated fill in units of 1 / kFillUnits of the view, and a flag
// set when the sum wrapped (the host's reset zeroes both).
const float kFillUnits = 1024.0;
#define FILL_SUM tiles.draws[TYNDALL_CONTROL_SLOT].vertexCount
#define FILL_WRAPPED tiles.draws[TYNDALL_CONTROL_SLOT].instanceCount

// The fill bound (VolumeDesc::fillBudget, light.meshRefine.z): the light's volume goes to the
// fallback, at 1/k of the accumulation's resolution (k = light.meshRefine.w), when its whole
// estimated fill is over it. Read once every tile is summed.
bool overFillBound() {
    return light.meshRefine.z < 3.0e38 &&
           (FILL_WRAPPED != 0u || float(FILL_SUM) > light.meshRefine.z * kFillUnits);
}

// Appends a drawn tile to its level's draw (kTileCells >> level rows) and an inner one to the far
// quads'.
void appendRows(int index, uint level) {
    uint rows = uint(kTileCells) >> level;
    uint slot = atomicAdd(tiles.draws[level].instanceCount, rows) / rows;
    tiles.data[tileTotal() * (1 + int(level)) + int(slot)] = uint(index);
}
void appendFarQuad(int index) {
    uint farSlot = atomicAdd(tiles.draws[kFarQuadDraw].instanceCount, 1u);
    tiles.data[tileTotal() * (1 + kTileLevels) + int(farSlot)] = uint(index);
}

#if defined(TYNDALL_REFINE_PASS)
// The refine pass: every candidate keeps its midpoints (level 0) when the whole light's estimated
// fill is within the budget, else goes to level 1. Its far quad was appended by the first pass.
// The budget is in the pixels of the target the volume is drawn into: a light over its fill
// bound is drawn at 1/k of the resolution, k² fewer fragments for the same fill.
void main() {
    int index = int(gl_GlobalInvocationID.x);
    if (index >= tileTotal() || tiles.data[index] != kCandidate) return;
    float scale = overFillBound() ? light.meshRefine.w * light.meshRefine.w : 1.0;
    bool within =
        FILL_WRAPPED == 0u && float(FILL_SUM) <= light.meshRefine.y * scale * kFillUnits;
    uint level = within ? 0u : 1u;
    tiles.data[index] = level;
    appendRows(index, level);
}
#elif defined(TYNDALL_GATE_PASS)
// The gate pass, one invocation (of a single group) after every append: a light over its fill
// bound moves its draws to the fallback's slots, sets the factor its fragments scale their pixel
// by, moves its scene term there too (minus it in the accumulation, plus it at the fallback's
// rays), and switches the frame's composite to the one that adds the fallback back.
void main() {
    if (gl_GlobalInvocationID.x != 0u || !overFillBound()) return;
    for (int i = 0; i < TYNDALL_MESH_DRAWS; ++i) {
        tiles.draws[TYNDALL_MESH_DRAWS + i] = tiles.draws[i];
        tiles.draws[i].instanceCount = 0u;
    }
    uint k = uint(light.meshRefine.w + 0.5);
    tiles.draws[TYNDALL_CONTROL_SLOT].firstVertex = k;
    tiles.draws[TYNDALL_NEGATE_SCENE_SLOT].instanceCount = 1u;
    tiles.draws[TYNDALL_FALLBACK_SCENE_SLOT].instanceCount = 1u;
    tiles.draws[TYNDALL_COMPOSITE_SLOT].instanceCount = 0u;
    tiles.draws[TYNDALL_FALLBACK_COMPOSITE_SLOT].instanceCount = 1u;
}
#else

// True when all 8 corners lie strictly outside one side plane of the view (through the eye): no
// view ray meets the box. The corners' convex hull contains the box's image (a projective map
// keeps planes), so the whole box is then invisible. Not the near plane: depth clamping draws the
// volume between the eye and it. Nor the sky plane (view depth zFar, where every scene distance
// ends): a view ray does meet a column beyond it, and its faces there, each ±F(d), are what
// closes the ray's count (their signs sum to minus "the point at d is shadowed"); a column is
// open toward its neighbours, so culling it alone would leave a neighbour's entry beyond d
// unpaired, +F(d) too much.
bool outsideView(vec4 clip[8]) {
    bool right = true, left = true, below = true, above = true;
    for (int i = 0; i < 8; ++i) {
        vec4 c = clip[i];
        right = right && c.x > c.w;
        left = left && c.x < -c.w;
        below = below && c.y > c.w;
        above = above && c.y < -c.w;
    }
    return right || left || below || above;
}

// The area, in NDC units, a triangle of clip-space corners covers on the view: clipped to
// w >= 1e-6 (the part ahead of the eye), projected, its vertices clamped to the view's rectangle
// (a coarse stand-in for the side planes' clip, enough for an estimate).
float viewArea(vec4 a, vec4 b, vec4 c) {
    const float kNear = 1e-6;
    if (min(a.w, min(b.w, c.w)) >= kNear) { // wholly ahead: no clip (the common case)
        vec2 pa = clamp(a.xy / a.w, -1.0, 1.0), pb = clamp(b.xy / b.w, -1.0, 1.0),
             pc = clamp(c.xy / c.w, -1.0, 1.0);
        vec2 e = pb - pa, g = pc - pa;
        return 0.5 * abs(e.x * g.y - e.y * g.x);
    }
    vec4 corners[3] = vec4[3](a, b, c);
    vec2 polygon[4];
    int n = 0;
    for (int i = 0; i < 3; ++i) {
        vec4 p = corners[i], q = corners[(i + 1) % 3];
        bool pIn = p.w >= kNear, qIn = q.w >= kNear;
        if (pIn) polygon[n++] = clamp(p.xy / p.w, -1.0, 1.0);
        if (pIn != qIn) {
            vec4 r = mix(p, q, (kNear - p.w) / (q.w - p.w));
            polygon[n++] = clamp(r.xy / max(r.w, kNear), -1.0, 1.0);
        }
    }
    float twice = 0.0;
    for (int i = 0; i < n; ++i) {
        vec2 p = polygon[i], q = polygon[(i + 1) % n];
        twice += p.x * q.y - p.y * q.x;
    }
    return 0.5 * abs(twice);
}

// Element clip (u, v, stored depth) to the view's clip space: a texel's position on screen.
mat4 elementToViewClip() { return view.viewProjection * light.shadowInverseViewProjection; }

// The twist and the fill of the texel cells of [u0, u1] × [v0, v1] (reach is 0 on a half-texel
// grid), for a tile that is drawn and not flat.
// Twist (VolumeDesc::twistTolerance): the largest |r00 + r11 - r10 - r01| over the cells, each
// texel's depth measured as a distance along the light: from the point at depth 0 on the tile's
// centre column to the point at the texel's depth on it (exact for orthographic elements; for
// perspective ones the centre column stands for its texels').
// Fill (VolumeDesc::twistFillBudget): the projected area of the cells, each as two triangles on
// its texel centres (what the texel-centre grid draws), in NDC units: the fragments the tile's
// surface makes, over the view's NDC area of 4.
void twistAndFill(int u0, int u1, int v0, int v1, vec2 centre, out float twist, out float fill) {
    ivec2 texels = elementTexels();
    vec4 columnOrigin = light.shadowInverseViewProjection * vec4(centre, 0.0, 1.0);
    vec4 columnStep = light.shadowInverseViewProjection[2];
    vec3 columnStart = columnOrigin.xyz / columnOrigin.w;
    // A texel's clip position, affine in (u, v, depth).
    mat4 texelToClip = elementToViewClip();
    vec2 texelStep = 2.0 / vec2(texels);
    vec4 rowStart = texelToClip * vec4((vec2(u0, v0) + 0.5) * texelStep - 1.0, 0.0, 1.0);
    vec4 stepU = texelToClip[0] * texelStep.x, stepV = texelToClip[1] * texelStep.y;
    vec4 stepDepth = texelToClip[2];
    // The previous row's values; the current row's left and the previous row's up-left ones.
    float previousRow[kTileCells + 2];
    vec4 previousClip[kTileCells + 2];
    for (int k = 0; k < kTileCells + 2; ++k) {
        previousRow[k] = 0.0;
        previousClip[k] = vec4(0.0);
    }
    float left = 0.0, upLeft = 0.0;
    vec4 leftClip = vec4(0.0), upLeftClip = vec4(0.0);
    twist = 0.0;
    fill = 0.0;
    for (int v = v0; v <= v1; ++v) {
        for (int u = u0; u <= u1; ++u) {
            float d = biasedTexel(ivec2(u, v));
            vec4 w = columnOrigin + d * columnStep;
            float r = distance(w.xyz / w.w, columnStart);
            vec4 c = rowStart + float(u - u0) * stepU + d * stepDepth;
            int k = min(u - u0, kTileCells + 1);
            float up = previousRow[k];
            vec4 upClip = previousClip[k];
            // The cell from (u - 1, v - 1) to (u, v).
            if (u > u0 && v > v0) {
                twist = max(twist, abs(upLeft + r - up - left));
                fill += viewArea(upLeftClip, upClip, c) + viewArea(upLeftClip, c, leftClip);
            }
            upLeft = up;
            left = r;
            previousRow[k] = r;
            upLeftClip = upClip;
            leftClip = c;
            previousClip[k] = c;
        }
        rowStart += stepV;
    }
}

void main() {
    int index = int(gl_GlobalInvocationID.x);
    ivec2 count = tileCount();
    if (index >= count.x * count.y) return;
    ivec2 tile = ivec2(index % count.x, index / count.x);
    ivec2 first, last;
    tileLines(tile, first, last);
    ivec2 cells = gridCells(), texels = elementTexels();

    // The texels whose bilinear surface the tile's vertices sample: from the texel at or below
    // its first line to the one at or above its last.
    float clipLo, clipHi, f;
    int u0, u1, v0, v1;
    vec2 clipMin, clipMax;
    gridLine(first.x, cells.x, texels.x, clipMin.x, u0, f);
    gridLine(last.x, cells.x, texels.x, clipMax.x, u1, f);
    u1 = min(u1 + (f > 0.0 ? 1 : 0), texels.x - 1);
    gridLine(first.y, cells.y, texels.y, clipMin.y, v0, f);
    gridLine(last.y, cells.y, texels.y, clipMax.y, v1, f);
    v1 = min(v1 + (f > 0.0 ? 1 : 0), texels.y - 1);
    // A pre-filtered grid's vertices also read the stride - 1 texels beyond (prefilteredDepth).
    int stride = int(light.meshParams.z + 0.5) / int(light.meshParams.w + 0.5);
    int reach = light.meshLod.z > 0.5 && stride >= 2 ? stride - 1 : 0;
    u0 = max(u0 - reach, 0);
    v0 = max(v0 - reach, 0);
    u1 = min(u1 + reach, texels.x - 1);
    v1 = min(v1 + reach, texels.y - 1);

    // Range and flatness: the plane through three corner texels, every texel within tolerance.
    float d00 = biasedTexel(ivec2(u0, v0));
    float du = u1 > u0 ? (biasedTexel(ivec2(u1, v0)) - d00) / float(u1 - u0) : 0.0;
    float dv = v1 > v0 ? (biasedTexel(ivec2(u0, v1)) - d00) / float(v1 - v0) : 0.0;
    float lo = d00, hi = d00, deviation = 0.0;
    for (int v = v0; v <= v1; ++v)
        for (int u = u0; u <= u1; ++u) {
            float d = biasedTexel(ivec2(u, v));
            lo = min(lo, d);
            hi = max(hi, d);
            deviation = max(deviation, abs(d - (d00 + du * float(u - u0) + dv * float(v - v0))));
        }
    float tolerance = light.meshLod.y;
    bool border = first.x == 0 || first.y == 0 || last.x == cells.x || last.y == cells.y;
    bool planar = border ? hi - lo <= tolerance : deviation <= tolerance;

    uint level = 0u;
    bool reversed = reversedShadowDepth();
    if ((reversed ? hi <= 0.0 : lo >= 1.0) && !paraboloidElement()) {
        level = kCulled; // every vertex on the far plane: the column is empty (and flat)
    } else {
        // The shadowed column under the tile (surface to far plane), and the surface's own box.
        vec2 columnZ = reversed ? vec2(0.0, hi) : vec2(lo, 1.0);
        vec4 column[8], surface[8];
        // A cascade's faces before its slab (view depth < splitNear) add exactly 0
        // (shadow_volume_mesh.frag): a column wholly before it, with a margin of 1e-3 of the
        // split for the fp32 depths of corners and fragments, is culled. Not one beyond the slab:
        // its faces add ±(F(b) - F(a)), which pair with the neighbours' (see outsideView).
        float farthestDepth = -3.0e38;
        for (int i = 0; i < 8; ++i) {
            vec2 uv = vec2((i & 1) != 0 ? clipMax.x : clipMin.x, (i & 2) != 0 ? clipMax.y : clipMin.y);
            bool top = (i & 4) != 0;
            // The column's far end is its cap (elementToWorld).
            vec4 world = elementToWorld(vec3(uv, top ? columnZ.y : columnZ.x),
                                        top != reversed);
            farthestDepth = max(farthestDepth, dot(world.xyz, light.viewAxis.xyz));
            column[i] = view.viewProjection * world;
            surface[i] = view.viewProjection * elementToWorld(vec3(uv, top ? hi : lo), false);
        }
        bool beforeSlab = light.shadowSplit.x > 0.0 &&
                          farthestDepth < light.shadowSplit.x * (1.0 - 1e-3);
        // A paraboloid's mapping is not projective: its corners' hull need not hold the column.
        if ((outsideView(column) && !paraboloidElement()) || beforeSlab) {
            level = kCulled;
        } else if (planar) {
            level = uint(kTileLevels - 1);
        } else if (light.meshLod.x > 0.0) {
            // The screen length of the tile's sides, measured on its shallowest and its deepest
            // surface plane: cells are cut along u and v, never along the depth, so a column seen
            // along its length (a low sun ahead) is measured by its cross-section, not by its
            // depth extent. Any corner near or behind the eye: full detail.
            vec2 pixel[8];
            bool ahead = true;
            for (int i = 0; i < 8; ++i) {
                ahead = ahead && surface[i].w > 1e-4 * abs(surface[i].z) + 1e-6;
                pixel[i] = surface[i].xy / max(surface[i].w, 1e-6) * 0.5 * view.viewport.zw;
            }
            if (ahead) {
                float side = 0.0;
                for (int plane = 0; plane < 8; plane += 4)
                    side = max(side, max(max(distance(pixel[plane], pixel[plane + 1]),
                                             distance(pixel[plane + 2], pixel[plane + 3])),
                                         max(distance(pixel[plane], pixel[plane + 2]),
                                             distance(pixel[plane + 1], pixel[plane + 3]))));
                // Cells the tile needs so that none looks longer than the target.
                float wanted = side / light.meshLod.x;
                int l = 0;
                while (l < kTileLevels - 1 && float(kTileCells >> (l + 1)) >= wanted) ++l;
                level = uint(l);
            }
        }
    }
    // The twist and the fill, for the tiles drawn: the fill where a budget or the bound reads it.
    bool twistWanted = kFillRules && light.meshRefine.x > 0.0;
    vec2 centre = 0.5 * (clipMin + clipMax);
    float twist = 0.0, fill = 0.0;
    bool budgeted = light.meshRefine.y < 3.0e38;
    bool fillWanted = kFillRules && ((twistWanted && budgeted) || light.meshRefine.z < 3.0e38);
    if (level != kCulled && (fillWanted || (twistWanted && level == 0u))) {
        if (planar) {
            // One quad: its two triangles on the corner texels.
            mat4 texelToClip = elementToViewClip();
            vec4 corner[4];
            for (int i = 0; i < 4; ++i) {
                ivec2 t = ivec2((i & 1) != 0 ? u1 : u0, (i & 2) != 0 ? v1 : v0);
                corner[i] = texelToClip * vec4((vec2(t) + 0.5) / vec2(texels) * 2.0 - 1.0,
                                               biasedTexel(t), 1.0);
            }
            fill = viewArea(corner[0], corner[1], corner[3]) +
                   viewArea(corner[0], corner[3], corner[2]);
        } else {
            twistAndFill(u0, u1, v0, v1, centre, twist, fill);
        }
    }
    // Midpoints where the twist is seen. A twisted cell drawn on its four texel centres departs
    // from the bilinear surface by up to a quarter of its twist along the light; across a steep
    // face (a silhouette a low sun stretches along the map) that moves the face sideways by about
    // a quarter texel, a sliver a view ray at angle a to the light runs inside for
    // min(twist / 4, texel / (4 sin a)): the ray's in-scattering is off by that length's share.
    // The tile keeps its midpoints (a sixteenth of the twist) when that run exceeds
    // twistTolerance times its nearest view depth (the least over its surface box's corners, a
    // lower bound over the box, view depth being linear in it; a corner at or behind the eye keeps
    // them for any twist), a at the least over the box's corners and centre.
    // A loop of at most one pass, not an if: a CPU rasterizer leaves a loop no lane needs, so a
    // pipeline with the rules compiled in for the fill bound alone does not run this.
    for (int once = 0; once < 1 && level == 0u && twistWanted; ++once) {
        bool seen = false;
        if (twist > 0.0 && hi > lo) {
            vec4 nearW = elementToWorld(vec3(centre, lo), false);
            vec4 farW = elementToWorld(vec3(centre, hi), false);
            vec3 along = normalize(farW.xyz - nearW.xyz); // the light's direction here
            // A texel's side, the larger along u and v and at the surface's two depths.
            vec2 texelClip = 2.0 / vec2(texels);
            float texel = 0.0;
            for (int z = 0; z < 2; ++z) {
                float depth = z == 0 ? lo : hi;
                vec3 base = (z == 0 ? nearW : farW).xyz;
                for (int axis = 0; axis < 2; ++axis) {
                    vec2 step = axis == 0 ? vec2(texelClip.x, 0.0) : vec2(0.0, texelClip.y);
                    vec3 neighbour = elementToWorld(vec3(centre + step, depth), false).xyz;
                    texel = max(texel, distance(neighbour, base));
                }
            }
            float nearest = 3.0e38, sinAngle = 1.0;
            for (int i = 0; i < 9; ++i) {
                vec2 uv = vec2((i & 1) != 0 ? clipMax.x : clipMin.x,
                               (i & 2) != 0 ? clipMax.y : clipMin.y);
                vec4 world = i == 8 ? 0.5 * (nearW + farW)
                                    : elementToWorld(vec3(uv, (i & 4) != 0 ? hi : lo), false);
                vec3 toPoint = world.xyz - view.eyePosition.xyz;
                if (i < 8) nearest = min(nearest, dot(toPoint, light.viewAxis.xyz));
                float l = length(toPoint);
                if (l > 0.0) sinAngle = min(sinAngle, length(cross(toPoint / l, along)));
            }
            float run = min(0.25 * twist, 0.25 * texel / max(sinAngle, 1e-6));
            seen = run > light.meshRefine.x * max(nearest, 0.0) && light.meshRefine.x < 0.99;
        }
        if (!seen) level = 1u;
        else if (budgeted) level = kCandidate; // the refine pass decides
    }
    if (fillWanted && level != kCulled) {
        // Up to 2^20 units (1024 views) a tile; a sum that wraps is flagged (over any budget).
        uint units = uint(min(0.25 * fill * kFillUnits, 1048576.0) + 0.5);
        uint before = atomicAdd(FILL_SUM, units);
        if (before + units < before) atomicOr(FILL_WRAPPED, 1u);
    }
    tiles.data[index] = level;
    if (level == kCulled) return;
    if (level != kCandidate) appendRows(index, level);
    if (!border) appendFarQuad(index);
}
#endif
