// GL_POLYGON_SMOOTH, GL 2.1 specification section 3.5.6: an antialiased polygon produces a
// fragment wherever its interior intersects the fragment's square, and each fragment's alpha is
// multiplied by its coverage (section 3.12; ff.frag computes it from the edges handed on here).
//
// Each triangle of a decomposed polygon is widened across its boundary edges (edge flags of the
// original polygon) by half a pixel in the edge's worst direction, so that every pixel whose
// square the polygon touches is rasterized; its interior edges stay where they are, so the
// pixels along them are shaded once, by the triangle holding their centre.  The attributes of
// the moved corners are extended linearly from the triangle's own (perspective-correct).
// The coverage is that of the polygon: the fragment's square is clipped by the polygon's
// boundary edges at the triangle's three corners (each vertex carries its neighbours along the
// boundary, glemu.geometry.polygon_outline), which near the triangle are all the edges of a
// convex polygon - as GL_POLYGON and GL_QUADS polygons must be (section 2.6.1).
// A triangle with a vertex at or behind the eye (w <= 0) is drawn as it is, its edges sharp.
#include "blocks.glsl"
#include "varyings.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in Varyings { GLEMU_VARYINGS } v_in[];
in float g_edge[];
in vec4 g_prev_clip[];
in vec4 g_next_clip[];
out Varyings { GLEMU_VARYINGS } v_out;
// The polygon's boundary edges at the triangle's corners in window coordinates, for the
// coverage computation: (n, c), inside where dot(n, p) >= c, n of unit length; (0, 0, -1) for
// no edge.
flat out vec3 g_smooth_edge[6];

uniform vec4 u_poly_state;  // x: 1 if front faces are CCW

#if CLIP_PLANE_MASK != 0
in gl_PerVertex { vec4 gl_Position; float gl_PointSize; float gl_ClipDistance[8]; } gl_in[];
out float gl_ClipDistance[8];
#endif

vec3 g_edges[6];
float g_facing;

void emit(vec3 w) {
#include "blend_varyings.glsl"
#ifdef FLAT
    v_out.front = v_in[2].front;
    v_out.back = v_in[2].back;
    v_out.front2 = v_in[2].front2;
    v_out.back2 = v_in[2].back2;
#endif
    v_out.facing = g_facing;
    for (int k = 0; k < 6; ++k) g_smooth_edge[k] = g_edges[k];
    EmitVertex();
}

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

vec2 window(vec4 clip) { return clip.xy / clip.w * u_viewport.zw + u_viewport.xy; }

// The line through window points a -> b with the polygon (orientation s) on its inner side.
vec3 edge_line(vec2 a, vec2 b, float s) {
    vec2 d = b - a;
    if (dot(d, d) < 1e-12) return vec3(0.0, 0.0, -1.0);
    vec2 n = s * normalize(vec2(-d.y, d.x));
    return vec3(n, dot(n, a));
}

void main() {
    vec4 c[3] = vec4[3](gl_in[0].gl_Position, gl_in[1].gl_Position, gl_in[2].gl_Position);
    vec2 p[3];
    for (int i = 0; i < 3; ++i)
        p[i] = window(c[i]);
    float area = cross2(p[1] - p[0], p[2] - p[0]);
    g_facing = ((area > 0.0) == (u_poly_state.x > 0.5)) ? 1.0 : 0.0;
    bool sharp = min(c[0].w, min(c[1].w, c[2].w)) <= 0.0 || area == 0.0;
    vec3 corner[3] = vec3[3](vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0), vec3(0.0, 0.0, 1.0));
    for (int i = 0; i < 6; ++i) g_edges[i] = vec3(0.0, 0.0, -1.0);
    if (!sharp) {
        // Inward unit normals of the edges i -> i + 1, and the widened lines.
        float s = area > 0.0 ? 1.0 : -1.0;
        vec2 n[3];
        float off[3];
        for (int i = 0; i < 3; ++i) {
            vec2 d = p[(i + 1) % 3] - p[i];
            n[i] = s * normalize(vec2(-d.y, d.x));
            float cst = dot(n[i], p[i]);
            off[i] = cst;
            if (g_edge[i] > 0.5) off[i] = cst - 0.5 * (abs(n[i].x) + abs(n[i].y));
            if (g_prev_clip[i].w > 0.0)
                g_edges[2 * i] = edge_line(window(g_prev_clip[i]), p[i], s);
            if (g_next_clip[i].w > 0.0)
                g_edges[2 * i + 1] = edge_line(p[i], window(g_next_clip[i]), s);
        }
        // Corner i moves to where the widened edges i - 1 and i meet; its clip-space weights
        // follow from its window-space barycentric coordinates.
        vec3 wts[3];
        for (int i = 0; i < 3; ++i) {
            int a = (i + 2) % 3;
            float det = cross2(n[a], n[i]);
            vec2 q = vec2(off[a] * n[i].y - n[a].y * off[i], n[a].x * off[i] - off[a] * n[i].x)
                / det;
            vec3 l = vec3(cross2(p[1] - q, p[2] - q), cross2(p[2] - q, p[0] - q),
                          cross2(p[0] - q, p[1] - q)) / area;
            vec3 b = l / vec3(c[0].w, c[1].w, c[2].w);
            float sum = b.x + b.y + b.z;
            if (!(sum > 0.0)) { sharp = true; break; }
            wts[i] = b / sum;
        }
        if (!sharp) corner = wts;
        else for (int i = 0; i < 6; ++i) g_edges[i] = vec3(0.0, 0.0, -1.0);
    }
    for (int i = 0; i < 3; ++i) emit(corner[i]);
    EndPrimitive();
}
