#version 450
#extension GL_GOOGLE_include_directive : require
// ShadowVolumeMesh, vertex stage: generates VolumeMesh::TiledHeightfield (backend.h) from
// gl_VertexIndex, gl_InstanceIndex and the tile buffer the classification pass wrote
// (light_volume_classify.comp), with no vertex or index buffer. One shader, four draws, told apart
// by meshPush.draw:
//   kDrawTileRows   (indirect, one per level l, triangle strips) instance = one row of cells of a
//                   tile of level l, vertex 2 j + r = corner (column j, row + r) of the row;
//   kDrawWalls      (2 tilesU + 2 tilesV instances, strips) the wall under one tile's border edge:
//                   vertex 2 j + r = edge corner j, r = 0 on the surface, 1 on the far plane;
//   kDrawFarQuads   (indirect, strips of 4) the far-plane quad under an inner tile;
//   kDrawBorderFans (2 tilesU + 2 tilesV instances, triangle lists) the far plane under a border
//                   tile: a fan from its centre over its corners and its border-edge vertices,
//                   which the walls share.
// Surplus vertices of a strip repeat its last one, surplus triangles of a fan and everything of a
// culled tile collapse onto one point: zero area, nothing rasterized.
//
// Triangulation and facing are those the mesh has always had. A strip's triangle n is
// (n, n+1, n+2) for even n and (n, n+2, n+1) for odd n, so cell (i, k) of a row, a = (i, k),
// b = (i+1, k), c = (i, k+1), d = (i+1, k+1), is split along b-c into (a, c, b) and (c, d, b).
// For a triangle's corners in this order, cross(P1 - P0, P2 - P0) in the element's clip space (x
// right, y down, z = depth increasing away from the light) points, with standard shadow depth,
// out of the shadowed region for the rows (toward the light), the bottom and left walls and the
// fans; the top and right walls and the far quads wind the other way (stripSign = -1). With
// N = cross(W1 - W0, W2 - W0), Wi = un-projected Pi, the world's outward normal is
//   n = orientation * (reversed ? -1 : 1) * stripSign * N,
// orientation = shadowParams.y, the sign of the Jacobian determinant of the element's clip ->
// world map. The ray enters the region where n faces the eye. The backend pushes
// eyeFacingIsFront = +1 when "N faces the eye" means front-facing for this pass's view and its
// viewport / frontFace convention, -1 when it means back-facing, so a fragment enters where
// gl_FrontFacing == (frontSign > 0):
//   frontSign = eyeFacingIsFront * orientation * (reversed ? -1 : 1) * stripSign.
//
// Watertightness: every vertex is a function of its grid line pair alone (gridVertex), so tiles,
// walls and fans that share a vertex compute it bit for bit alike; a tile's edge toward a coarser
// neighbour snaps onto the neighbour's lattice (stitched), so shared edges have the same vertices.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_SHADOW_MAP
TYNDALL_DECLARE_VOLUME_TILES_READONLY
#include "light_volume_tiles.glsl"

const uint kDrawTileRows = 0u;
const uint kDrawWalls = 1u;
const uint kDrawFarQuads = 2u;
const uint kDrawBorderFans = 3u;

layout(push_constant) uniform MeshPushConstants {
    float eyeFacingIsFront; // +1 or -1, see above
    uint draw;              // kDraw*
    uint level;             // kDrawTileRows: the level of the tiles drawn
} meshPush;

// centroid: with MSAA accumulation a fragment covering only some samples takes its position
// (and so t) on the triangle, not at a pixel centre outside it.
layout(location = 0) centroid out vec3 outWorld;
layout(location = 1) flat out float outFrontSign; // the strip's frontSign, see above, times the
                                                  // fallback factor (emit)

uint tileLevel(ivec2 tile) { return tiles.data[tile.y * tileCount().x + tile.x]; }

// Moves a vertex on one of the tile's edges onto the lattice of a coarser neighbour across that
// edge, rounding toward the tile's first line (the last line is on every lattice).
int snapped(int line, int first, int last, uint neighbourLevel, uint level) {
    if (neighbourLevel == kCulled || neighbourLevel <= level || line == last) return line;
    int step = 1 << neighbourLevel;
    return first + ((line - first) / step) * step;
}

ivec2 stitched(ivec2 line, ivec2 tile, uint level) {
    ivec2 first, last, count = tileCount();
    tileLines(tile, first, last);
    if (line.y == first.y && tile.y > 0)
        line.x = snapped(line.x, first.x, last.x, tileLevel(tile - ivec2(0, 1)), level);
    else if (line.y == last.y && tile.y < count.y - 1)
        line.x = snapped(line.x, first.x, last.x, tileLevel(tile + ivec2(0, 1)), level);
    if (line.x == first.x && tile.x > 0)
        line.y = snapped(line.y, first.y, last.y, tileLevel(tile - ivec2(1, 0)), level);
    else if (line.x == last.x && tile.x < count.x - 1)
        line.y = snapped(line.y, first.y, last.y, tileLevel(tile + ivec2(1, 0)), level);
    return line;
}

// Which tile and border edge wall / fan instance `i` stands for: edge 0 top (v = 0), 1 bottom,
// 2 left (u = 0), 3 right.
void borderInstance(int i, out ivec2 tile, out int edge) {
    ivec2 count = tileCount();
    if (i < count.x) { tile = ivec2(i, 0); edge = 0; }
    else if (i < 2 * count.x) { tile = ivec2(i - count.x, count.y - 1); edge = 1; }
    else if (i < 2 * count.x + count.y) { tile = ivec2(0, i - 2 * count.x); edge = 2; }
    else { tile = ivec2(count.x - 1, i - 2 * count.x - count.y); edge = 3; }
}

// Boundary vertex k of a border tile's far fan, walking top-left -> top-right -> bottom-right ->
// bottom-left: corners, plus the lattice of each edge on the element's border.
ivec2 fanBoundary(int k, ivec2 first, ivec2 last, int step, bvec4 onBorder, out int total) {
    // Cells along each edge in walking order: top, right, bottom, left.
    ivec4 n = ivec4(onBorder.x ? latticeCells(first.x, last.x, step) : 1,
                    onBorder.w ? latticeCells(first.y, last.y, step) : 1,
                    onBorder.y ? latticeCells(first.x, last.x, step) : 1,
                    onBorder.z ? latticeCells(first.y, last.y, step) : 1);
    total = n.x + n.y + n.z + n.w;
    k = k % total;
    if (k < n.x) return ivec2(n.x == 1 ? first.x : latticeLine(first.x, last.x, k, step), first.y);
    k -= n.x;
    if (k < n.y) return ivec2(last.x, n.y == 1 ? first.y : latticeLine(first.y, last.y, k, step));
    k -= n.y;
    // Walking backwards along the bottom and left edges: their lattice from the far end.
    if (k < n.z) return ivec2(n.z == 1 ? last.x : latticeLine(first.x, last.x, n.z - k, step), last.y);
    k -= n.z;
    return ivec2(first.x, n.w == 1 ? last.y : latticeLine(first.y, last.y, n.w - k, step));
}

// `cap`: the vertex closes the column (elementToWorld).
void emit(vec3 clip, float stripSign, bool cap) {
    float flip = light.shadowParams.y * (reversedShadowDepth() ? -1.0 : 1.0);
    // Times the factor the fragments scale their pixel by (shadow_volume_mesh.frag): 1, or the
    // fill fallback's k for a light the gate pass sent there.
    float scale = float(tiles.draws[TYNDALL_CONTROL_SLOT].firstVertex);
    outFrontSign = meshPush.eyeFacingIsFront * flip * stripSign * scale;
    outWorld = elementToWorld(clip, cap).xyz;
    gl_Position = view.viewProjection * vec4(outWorld, 1.0);
}

void emitNothing() {
    outFrontSign = 1.0;
    outWorld = vec3(0.0);
    gl_Position = vec4(0.0, 0.0, 0.5, 1.0);
}

void main() {
    ivec2 count = tileCount();
    int total = count.x * count.y;
    int j = gl_VertexIndex >> 1, r = gl_VertexIndex & 1;

    if (meshPush.draw == kDrawTileRows) {
        uint level = meshPush.level;
        int rowsPerTile = kTileCells >> level, step = 1 << level;
        int slot = gl_InstanceIndex / rowsPerTile, row = gl_InstanceIndex % rowsPerTile;
        int index = int(tiles.data[total * (1 + int(level)) + slot]);
        ivec2 tile = ivec2(index % count.x, index / count.x);
        ivec2 first, last;
        tileLines(tile, first, last);
        int rowFirst = first.y + row * step;
        if (rowFirst >= last.y) { emitNothing(); return; } // beyond a narrow tile's last row
        ivec2 line = ivec2(latticeLine(first.x, last.x, j, step),
                           latticeLine(first.y, last.y, row + r, step));
        emit(gridVertex(stitched(line, tile, level), false), 1.0, false);
        return;
    }

    if (meshPush.draw == kDrawFarQuads) {
        int index = int(tiles.data[total * (1 + kTileLevels) + gl_InstanceIndex]);
        ivec2 tile = ivec2(index % count.x, index / count.x);
        ivec2 first, last;
        tileLines(tile, first, last);
        emit(gridVertex(ivec2(j == 0 ? first.x : last.x, r == 0 ? first.y : last.y), true), -1.0,
             true);
        return;
    }

    ivec2 tile;
    int edge;
    borderInstance(gl_InstanceIndex, tile, edge);
    uint level = tileLevel(tile);
    if (level == kCulled) { emitNothing(); return; }
    ivec2 first, last;
    tileLines(tile, first, last);
    int step = 1 << level;

    if (meshPush.draw == kDrawWalls) {
        // Top and bottom walls run along u, left and right along v; the walls' surface vertices
        // are the tile's border-edge vertices (no neighbour across the border to stitch to).
        bool alongU = edge < 2;
        int line = alongU ? latticeLine(first.x, last.x, j, step) : latticeLine(first.y, last.y, j, step);
        int across = edge == 0 ? 0 : edge == 1 ? gridCells().y : edge == 2 ? 0 : gridCells().x;
        ivec2 corner = alongU ? ivec2(line, across) : ivec2(across, line);
        float stripSign = edge == 0 || edge == 3 ? -1.0 : 1.0;
        emit(gridVertex(corner, r == 1), stripSign, r == 1);
        return;
    }

    // kDrawBorderFans. Each border tile once: the left and right instances skip the top and
    // bottom rows' tiles, the bottom instances a single row.
    if ((edge >= 2 && (tile.y == 0 || tile.y == count.y - 1)) || (edge == 1 && count.y == 1)) {
        emitNothing();
        return;
    }
    bvec4 onBorder = bvec4(tile.y == 0, tile.y == count.y - 1, tile.x == 0, tile.x == count.x - 1);
    int triangle = gl_VertexIndex / 3, corner = gl_VertexIndex % 3;
    int boundaryCount;
    ivec2 firstBoundary = fanBoundary(0, first, last, step, onBorder, boundaryCount);
    if (triangle >= boundaryCount) { emitNothing(); return; }
    if (corner == 0) {
        vec3 a = gridVertex(first, true), b = gridVertex(last, true);
        emit(vec3(0.5 * (a.xy + b.xy), farDepth()), 1.0, true);
        return;
    }
    ivec2 p = fanBoundary(triangle + corner - 1, first, last, step, onBorder, boundaryCount);
    emit(gridVertex(p, true), 1.0, true);
}
