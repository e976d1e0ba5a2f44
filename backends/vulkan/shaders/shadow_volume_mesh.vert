#version 450
#extension GL_GOOGLE_include_directive : require
// ShadowVolumeMesh, vertex stage: generates VolumeMesh::ShadowHeightfield (backend.h) from
// gl_VertexIndex, with no vertex buffer. Triangles, in draw order:
//   [0, 2 cu cv)            the heightfield: two per grid cell, cell = column i + row k * cu
//   next 2 cu, then 2 cu    walls along the element's top (v = 0) and bottom (v = 1) border
//   next 2 cv, then 2 cv    walls along the left (u = 0) and right (u = 1) border
//   last 2                  the far-plane quad
// i.e. 6 (cu cv + 2 (cu + cv) + 1) vertices. Walls reach from the heightfield's border down to
// the far plane (depth 1, or 0 with reversed shadow depth).
//
// Stored depth at a grid vertex: the canonical visibility surface, bilinear between texel centres
// and clamped to the outermost ones (edge texels extend to the border), plus the depth bias; on a
// texel centre (every interior vertex when cells = texels + 1) it is that texel, fetched exactly.
//
// Winding rule (the contract with the core's shadowParams.y = orientation): the triangles below
// are ordered so that, with standard shadow depth and orientation = +1, cross(P1 - P0, P2 - P0)
// computed in the element's clip space (x right, y down, z = depth increasing away from the
// light) points out of the shadowed region: the heightfield's normals point toward decreasing
// depth (toward the light), the walls' away from the element's centre, the far plane's toward
// increasing depth. With reversed shadow depth this shader flips its normals itself (the region
// then lies toward decreasing z). The world normal is
//   n = orientation * (reversed ? -1 : 1) * cross(W1 - W0, W2 - W0),   Wi = un-projected Pi,
// so the core sets orientation = sign of the Jacobian determinant of the element's clip -> world
// map: sign(det(shadowInverseViewProjection)) (for an orthographic element, the sign of the
// determinant of its 3x3 linear part).
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_SHADOW_MAP

layout(location = 0) out vec3 outWorld;
layout(location = 1) flat out vec3 outNormal;

// Grid line j in [0, cells] along an axis of `texels` texels: its clip coordinate and its position
// in texel-centre space, s = i0 + f (texel i0's centre at s = i0). Lines 0 and `cells` lie on the
// border (clamped to the outermost centres); the interior lines are evenly spaced from the first
// to the last texel centre (a single interior line lies midway). Integer arithmetic keeps s exact
// on texel centres.
void gridLine(int j, int cells, int texels, out float clip, out int i0, out float f) {
    if (j <= 0 || j >= cells) {
        clip = j <= 0 ? -1.0 : 1.0;
        i0 = j <= 0 ? 0 : texels - 1;
        f = 0.0;
        return;
    }
    int span = max(cells - 2, 1);
    int numerator = cells == 2 ? texels - 1 : (j - 1) * (texels - 1);
    int denominator = cells == 2 ? 2 : span;
    i0 = numerator / denominator;
    f = float(numerator - i0 * denominator) / float(denominator);
    clip = (float(i0) + f + 0.5) / float(texels) * 2.0 - 1.0;
}

float storedDepth(ivec2 base, int iu, float fu, int iv, float fv, ivec2 texels) {
    ivec2 p0 = base + ivec2(iu, iv);
    ivec2 p1 = base + min(ivec2(iu, iv) + 1, texels - 1);
    float d00 = texelFetch(shadowMap, p0, 0).r;
    if (fu == 0.0 && fv == 0.0) return d00;
    float d10 = texelFetch(shadowMap, ivec2(p1.x, p0.y), 0).r;
    float d01 = texelFetch(shadowMap, ivec2(p0.x, p1.y), 0).r;
    float d11 = texelFetch(shadowMap, p1, 0).r;
    return mix(mix(d00, d10, fu), mix(d01, d11, fu), fv);
}

// Corner (column j, row k); onFarPlane: the wall's or far quad's bottom instead of the surface.
vec3 elementClipPosition(ivec3 corner) {
    ivec2 cells = ivec2(light.meshParams.xy + 0.5);
    ivec2 texels = ivec2(light.shadowRect.zw + 0.5);
    ivec2 base = ivec2(light.shadowRect.xy + 0.5);
    bool reversed = light.shadowParams.z > 0.5;
    vec3 p;
    int iu, iv;
    float fu, fv;
    gridLine(corner.x, cells.x, texels.x, p.x, iu, fu);
    gridLine(corner.y, cells.y, texels.y, p.y, iv, fv);
    if (corner.z != 0) {
        p.z = reversed ? 0.0 : 1.0;
    } else {
        float stored = storedDepth(base, iu, fu, iv, fv, texels);
        float bias = light.shadowParams.x;
        p.z = reversed ? max(stored - bias, 0.0) : min(stored + bias, 1.0);
    }
    return p;
}

vec3 toWorld(vec3 clip) {
    vec4 w = light.shadowInverseViewProjection * vec4(clip, 1.0);
    return w.xyz / w.w;
}

void main() {
    ivec2 cells = ivec2(light.meshParams.xy + 0.5);
    int cu = cells.x, cv = cells.y;
    int triangle = gl_VertexIndex / 3;
    int which = triangle & 1; // first or second triangle of its quad
    // Corners as (column, row, onFarPlane). Quad corners: a = (i, k), b = (i+1, k), c = (i, k+1),
    // d = (i+1, k+1); T = on the surface, B = on the far plane.
    int heightfieldEnd = 2 * cu * cv;
    int rowWallsEnd = heightfieldEnd + 4 * cu;
    int columnWallsEnd = rowWallsEnd + 4 * cv;
    ivec3 c0, c1, c2;
    if (triangle < heightfieldEnd) {
        int cell = triangle >> 1;
        int i = cell % cu, k = cell / cu;
        ivec3 a = ivec3(i, k, 0), b = ivec3(i + 1, k, 0), c = ivec3(i, k + 1, 0),
              d = ivec3(i + 1, k + 1, 0);
        if (which == 0) c0 = a, c1 = c, c2 = b; // (a, c, b): normal toward -z
        else c0 = b, c1 = c, c2 = d;            // (b, c, d)
    } else if (triangle < rowWallsEnd) {
        int t = triangle - heightfieldEnd;
        bool bottom = t >= 2 * cu;
        int i = (t >> 1) % cu;
        int k = bottom ? cv : 0;
        ivec3 t0 = ivec3(i, k, 0), t1 = ivec3(i + 1, k, 0);
        ivec3 b0 = ivec3(i, k, 1), b1 = ivec3(i + 1, k, 1);
        if (!bottom) { // y = -1, normal toward -y
            if (which == 0) c0 = t0, c1 = t1, c2 = b0;
            else c0 = t1, c1 = b1, c2 = b0;
        } else { // y = +1, normal toward +y
            if (which == 0) c0 = t0, c1 = b0, c2 = t1;
            else c0 = t1, c1 = b0, c2 = b1;
        }
    } else if (triangle < columnWallsEnd) {
        int t = triangle - rowWallsEnd;
        bool right = t >= 2 * cv;
        int k = (t >> 1) % cv;
        int i = right ? cu : 0;
        ivec3 t0 = ivec3(i, k, 0), t1 = ivec3(i, k + 1, 0);
        ivec3 b0 = ivec3(i, k, 1), b1 = ivec3(i, k + 1, 1);
        if (!right) { // x = -1, normal toward -x
            if (which == 0) c0 = t0, c1 = b0, c2 = t1;
            else c0 = t1, c1 = b0, c2 = b1;
        } else { // x = +1, normal toward +x
            if (which == 0) c0 = t0, c1 = t1, c2 = b0;
            else c0 = t1, c1 = b1, c2 = b0;
        }
    } else { // far plane, normal toward +z
        ivec3 a = ivec3(0, 0, 1), b = ivec3(cu, 0, 1), c = ivec3(0, cv, 1), d = ivec3(cu, cv, 1);
        if (which == 0) c0 = a, c1 = b, c2 = c;
        else c0 = b, c1 = d, c2 = c;
    }

    vec3 w0 = toWorld(elementClipPosition(c0));
    vec3 w1 = toWorld(elementClipPosition(c1));
    vec3 w2 = toWorld(elementClipPosition(c2));
    float flip = light.shadowParams.y * (light.shadowParams.z > 0.5 ? -1.0 : 1.0);
    outNormal = flip * cross(w1 - w0, w2 - w0);
    int corner = gl_VertexIndex - 3 * triangle;
    outWorld = corner == 0 ? w0 : corner == 1 ? w1 : w2;
    gl_Position = view.viewProjection * vec4(outWorld, 1.0);
}
