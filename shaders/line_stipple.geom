// Line stipple, GL 2.1 specification section 3.5.2: hands the fragment stage what it needs to
// find a fragment's place along its segment.  Mesa's draw module cuts each stippled segment
// into pieces one pixel long along the major axis (piece k from p0 + k to p0 + k + 1, stipple
// counter c + k) and rasterizes the "on" pieces; the fragment stage finds the piece that
// produced a fragment from where the segment leaves the fragment's diamond (section 3.4.1's
// diamond-exit rule).
#include "blocks.glsl"
#include "varyings.glsl"

layout(lines) in;
layout(line_strip, max_vertices = 2) out;

in Varyings { GLEMU_VARYINGS } v_in[];
in float g_edge[];          // the stipple counter at the segment's first vertex
out Varyings { GLEMU_VARYINGS } v_out;
// x: the first vertex's major window coordinate, y: the minor coordinate at major = 0 ...
// see glemu_stipple_params; z: the slope d(minor)/d(major), w: the counter.
flat out vec4 g_stipple;
flat out float g_stipple_axis;  // +-1: x-major (sign: direction), +-2: y-major

#if CLIP_PLANE_MASK != 0
in gl_PerVertex { vec4 gl_Position; float gl_PointSize; float gl_ClipDistance[8]; } gl_in[];
out float gl_ClipDistance[8];
#endif

void emit(int i, vec4 stipple, float axis) {
#include "copy_varyings.glsl"
    g_stipple = stipple;
    g_stipple_axis = axis;
    EmitVertex();
}

void main() {
    vec2 a = gl_in[0].gl_Position.xy / gl_in[0].gl_Position.w * u_viewport.zw + u_viewport.xy;
    vec2 b = gl_in[1].gl_Position.xy / gl_in[1].gl_Position.w * u_viewport.zw + u_viewport.xy;
    vec2 d = b - a;
    bool x_major = abs(d.x) >= abs(d.y);
    vec2 pm = x_major ? vec2(a.x, a.y) : vec2(a.y, a.x);      // (major, minor) of the start
    vec2 dm = x_major ? d : d.yx;
    float slope = dm.x != 0.0 ? dm.y / dm.x : 0.0;
    float s = dm.x < 0.0 ? -1.0 : 1.0;
    vec4 stipple = vec4(pm.x, pm.y, slope, g_edge[0]);
    float axis = x_major ? s : 2.0 * s;
    emit(0, stipple, axis);
    emit(1, stipple, axis);
    EndPrimitive();
}
