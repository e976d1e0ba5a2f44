#version 450
#extension GL_GOOGLE_include_directive : require
// ShadowVolumeMesh, vertex stage: generates VolumeMesh::ShadowHeightfield (backend.h) from
// gl_VertexIndex and gl_InstanceIndex, with no vertex or index buffer. The draw is a triangle
// strip per instance (MeshPlan: instanceCount = cv + 5 strips of vertexCount = 2 (max(cu, cv) + 1)
// vertices each); vertex 2 j + r of a strip is the j-th corner pair's r-th corner:
//   instance k in [0, cv)   grid row k: corner (column j, row k + r) on the surface
//   cv, cv + 1              walls along the top (v = 0) and bottom (v = 1) border: (j, 0 or cv),
//                           r = 0 on the surface, r = 1 on the far plane
//   cv + 2, cv + 3          walls along the left (u = 0) and right (u = 1) border: (0 or cu, j)
//   cv + 4                  the far-plane quad: corners (j cu, r cv) on the far plane
// A strip of L < vertexCount vertices (rows and walls along the shorter axis, the far quad) sends
// its surplus vertices to its last one: the surplus triangles repeat a vertex, have zero area and
// rasterize nothing. Walls reach from the heightfield's border down to the far plane (depth 1, or
// 0 with reversed shadow depth).
//
// Each invocation computes its own corner only. A strip's triangle n is (n, n+1, n+2) for even n
// and (n, n+2, n+1) for odd n, so cell (i, k) of a row, a = (i, k), b = (i+1, k), c = (i, k+1),
// d = (i+1, k+1), is split along b-c into (a, c, b) and (c, d, b); every wall quad is split
// along the diagonal from the surface corner of its higher column (or row) to the far-plane
// corner of its lower one, and the far quad along (cu, 0)-(0, cv). These are the triangulation and
// the windings the mesh has always had; only the draw order changed.
//
// Stored depth at a grid vertex: the canonical visibility surface, bilinear between texel centres
// and clamped to the outermost ones (edge texels extend to the border), plus the depth bias; on a
// texel centre (every interior vertex when cells = texels + 1) it is that texel, fetched exactly.
//
// Facing (the contract with the core's shadowParams.y = orientation and the backend's push
// constant). For a triangle's corners in the order above, cross(P1 - P0, P2 - P0) in the
// element's clip space (x right, y down, z = depth increasing away from the light) points, with
// standard shadow depth, out of the shadowed region for the grid rows (toward the light) and the
// bottom and left walls; the strips of the top and right walls and of the far quad wind the other
// way (stripSign = -1). With N = cross(W1 - W0, W2 - W0), Wi = un-projected Pi, the world's outward
// normal is
//   n = orientation * (reversed ? -1 : 1) * stripSign * N,
// so the core sets orientation = sign of the Jacobian determinant of the element's clip -> world
// map: sign(det(shadowInverseViewProjection)) (for an orthographic element, the sign of the
// determinant of its 3x3 linear part); reversed shadow depth puts the region toward decreasing z.
// The ray enters the region where n faces the eye. The backend pushes eyeFacingIsFront = +1 when
// "N faces the eye" means front-facing for this pass's view and its viewport / frontFace
// convention, -1 when it means back-facing (recordPass derives it every pass from
// view.viewProjection), so a fragment enters where gl_FrontFacing == (frontSign > 0):
//   frontSign = eyeFacingIsFront * orientation * (reversed ? -1 : 1) * stripSign.
#include "constants.glsl"
TYNDALL_DECLARE_VIEW
TYNDALL_DECLARE_LIGHT
TYNDALL_DECLARE_SHADOW_MAP

layout(push_constant) uniform MeshPushConstants {
    float eyeFacingIsFront; // +1 or -1, see above
} meshPush;

layout(location = 0) out vec3 outWorld;
layout(location = 1) flat out float outFrontSign; // the strip's frontSign, see above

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
    int strip = gl_InstanceIndex;
    // Corner pairs along the strip: cv + 1 for the left and right walls, 2 for the far quad,
    // cu + 1 otherwise.
    int pairs = strip == cv + 4 ? 2 : strip >= cv + 2 ? cv + 1 : cu + 1;
    int vertex = min(gl_VertexIndex, 2 * pairs - 1);
    int j = vertex >> 1, r = vertex & 1;
    // (column, row, onFarPlane)
    ivec3 corner;
    float stripSign = 1.0;
    if (strip < cv) {
        corner = ivec3(j, strip + r, 0);
    } else if (strip < cv + 2) {
        bool top = strip == cv;
        corner = ivec3(j, top ? 0 : cv, r);
        stripSign = top ? -1.0 : 1.0;
    } else if (strip < cv + 4) {
        bool left = strip == cv + 2;
        corner = ivec3(left ? 0 : cu, j, r);
        stripSign = left ? 1.0 : -1.0;
    } else {
        corner = ivec3(j * cu, r * cv, 1);
        stripSign = -1.0;
    }

    float flip = light.shadowParams.y * (light.shadowParams.z > 0.5 ? -1.0 : 1.0);
    outFrontSign = meshPush.eyeFacingIsFront * flip * stripSign;
    outWorld = toWorld(elementClipPosition(corner));
    gl_Position = view.viewProjection * vec4(outWorld, 1.0);
}
