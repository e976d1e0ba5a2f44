#version 450
#extension GL_GOOGLE_include_directive : require
// Light-volume tile classification (VolumeMesh::TiledHeightfield, backend.h): one invocation per
// tile decides its level or culls it, and appends it to its level's draw. The draws' instance
// counts start at 0 (the backend resets them before the dispatch); a tile of level l adds the
// kTileCells >> l rows it is drawn with, so draws[l] draws one triangle-strip instance per row.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_SHADOW_MAP
TYNDALL_DECLARE_VOLUME_TILES
#include "light_volume_tiles.glsl"

layout(local_size_x = 64) in;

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
    tiles.data[index] = level;
    if (level == kCulled) return;
    uint rows = uint(kTileCells) >> level;
    uint slot = atomicAdd(tiles.draws[level].instanceCount, rows) / rows;
    tiles.data[tileTotal() * (1 + int(level)) + int(slot)] = uint(index);
    if (!border) {
        uint farSlot = atomicAdd(tiles.draws[kFarQuadDraw].instanceCount, 1u);
        tiles.data[tileTotal() * (1 + kTileLevels) + int(farSlot)] = uint(index);
    }
}
