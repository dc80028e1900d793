// Vertex stage of pixel rectangles (glBitmap, glDrawPixels; GL 2.1 sections 3.6.4 and 3.7): a
// quad over the window rectangle u_rect (x0, y0, x1, y1), drawn with a viewport covering the
// window (u_window: its size), carrying the raster colour and raster texture coordinates.  The
// fragment stage (ff.frag with PIXEL_RECT) reads the bitmap or image and sets the depth.
#include "varyings.glsl"

uniform vec4 u_rect;
uniform vec2 u_window;
uniform vec4 u_raster_color;
#ifdef TEXTURE
uniform vec4 u_raster_texcoord[TEX_UNITS];  // each unit's raster texture coordinates
#else
uniform vec4 u_raster_texcoord;
#endif

out Varyings { GLEMU_VARYINGS } v_out;
out vec2 v_pixel_uv;  // 0 .. 1 over the rectangle, as Mesa's quad's texture coordinates

void main() {
    // A fan from the rectangle's origin corner, the vertex order of Mesa's st_draw_quad: the
    // plane equations of the image coordinate, so its rounding at texel edges under a
    // fractional zoom, are then Mesa's.
    vec2 corner = vec2(vec4(0.0, 1.0, 1.0, 0.0)[gl_VertexID], vec4(0.0, 0.0, 1.0, 1.0)[gl_VertexID]);
    vec2 win = mix(u_rect.xy, u_rect.zw, corner);
    gl_Position = vec4(win / u_window * 2.0 - 1.0, 0.0, 1.0);
    v_pixel_uv = corner;
    vec4 c = clamp(u_raster_color, 0.0, 1.0);
    v_out.front = c;
    v_out.back = c;
    v_out.front2 = vec4(0.0);
    v_out.back2 = vec4(0.0);
#ifdef TEXTURE
    for (int unit = 0; unit < TEX_UNITS; ++unit) v_out.texcoord[unit] = u_raster_texcoord[unit];
#else
    v_out.texcoord = u_raster_texcoord;
#endif
    v_out.fogcoord = 0.0;  // Mesa's fog coordinate for pixel rectangles
    v_out.eye_pos = vec3(0.0);
    v_out.eye_normal = vec3(0.0, 0.0, 1.0);
    v_out.facing = 1.0;
}
