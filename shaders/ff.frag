// Fragment stage: face selection for two-sided lighting, per-fragment lighting (GL_PHONG_WIN),
// texture environment (section 3.8.13), colour sum (3.9), fog (3.10), alpha test (4.1.4).
#include "blocks.glsl"
#include "material.glsl"
#include "lighting.glsl"
#include "varyings.glsl"

in Varyings { GLEMU_VARYINGS } v_in;
out vec4 frag_color;

#ifdef TEXTURE_2D
uniform sampler2D u_texture0;
#endif

bool glemu_front_facing() {
#ifdef USE_GEOMETRY
    return v_in.facing > 0.5;
#else
    return gl_FrontFacing;
#endif
}

#ifdef TEXTURE_2D
// Texture functions of Table 3.22 (GL 2.1).  TEX_FORMAT: 1 ALPHA, 2 LUMINANCE, 3
// LUMINANCE_ALPHA, 4 INTENSITY, 5 RGB, 6 RGBA.  TEX_ENV: 1 REPLACE, 2 MODULATE, 3 DECAL,
// 4 BLEND, 5 ADD.
vec4 glemu_texture_env(vec4 cf, vec4 t) {
    vec3 ct; float at;
    bool has_rgb = TEX_FORMAT != 1;
    bool has_alpha = TEX_FORMAT == 1 || TEX_FORMAT == 3 || TEX_FORMAT == 4 || TEX_FORMAT == 6;
    if (TEX_FORMAT == 1) { ct = vec3(0.0); at = t.a; }
    else if (TEX_FORMAT == 2) { ct = t.rrr; at = 1.0; }
    else if (TEX_FORMAT == 3) { ct = t.rrr; at = t.a; }
    else if (TEX_FORMAT == 4) { ct = t.rrr; at = t.r; }
    else if (TEX_FORMAT == 5) { ct = t.rgb; at = 1.0; }
    else { ct = t.rgb; at = t.a; }
    vec3 c = cf.rgb; float a = cf.a;
#if TEX_ENV == 1
    if (has_rgb) c = ct;
    if (has_alpha) a = at;
#elif TEX_ENV == 2
    if (has_rgb) c = cf.rgb * ct;
    if (has_alpha) a = cf.a * at;
#elif TEX_ENV == 3
    if (TEX_FORMAT == 5) c = ct;
    else if (TEX_FORMAT == 6) c = mix(cf.rgb, ct, at);
#elif TEX_ENV == 4
    if (has_rgb) c = mix(cf.rgb, u_tex_env_color.rgb, ct);
    if (TEX_FORMAT == 4) a = mix(cf.a, u_tex_env_color.a, at);
    else if (has_alpha) a = cf.a * at;
#elif TEX_ENV == 5
    if (has_rgb) c = clamp(cf.rgb + ct, 0.0, 1.0);
    if (TEX_FORMAT == 4) a = clamp(cf.a + at, 0.0, 1.0);
    else if (has_alpha) a = cf.a * at;
#endif
    return vec4(c, a);
}
#endif

void main() {
    bool front = glemu_front_facing();
    vec4 primary;
    vec4 secondary = vec4(0.0);
#if defined(LIGHTING) && defined(PHONG)
    vec3 N = normalize(v_in.eye_normal);
    Material m = u_material[0];
#ifdef TWO_SIDE
    if (!front) { N = -N; m = u_material[1]; }
    m = glemu_apply_color_material(m, !front, v_in.front);
#else
    m = glemu_apply_color_material(m, false, v_in.front);
#endif
    glemu_lighting(v_in.eye_pos, N, m, primary, secondary);
#else
#ifdef TWO_SIDE
    primary = front ? v_in.front : v_in.back;
    secondary = front ? v_in.front2 : v_in.back2;
#else
    primary = v_in.front;
    secondary = v_in.front2;
#endif
#endif
    vec4 color = primary;
#ifdef TEXTURE_2D
    color = glemu_texture_env(color, textureProj(u_texture0, v_in.texcoord));
#endif
#ifdef SEPARATE_SPECULAR
    color.rgb = clamp(color.rgb + secondary.rgb, 0.0, 1.0);
#endif
#if FOG_MODE != 0
    float z = v_in.fogcoord;
#if FOG_MODE == 1
    float f = (u_fog.y - z) * u_fog.w;
#elif FOG_MODE == 2
    float f = exp(-u_fog.z * z);
#else
    float dz = u_fog.z * z;
    float f = exp(-dz * dz);
#endif
    f = clamp(f, 0.0, 1.0);
    color.rgb = mix(u_fog_color.rgb, color.rgb, f);
#endif
#if ALPHA_FUNC != 0
    // Section 4.1.4: the reference value is converted to fixed point; the fragment's alpha is
    // compared in the colour buffer's 8 bits too, rounded as the buffer write rounds it (to
    // nearest even), as Mesa's llvmpipe compares them.
    float a = roundEven(clamp(color.a, 0.0, 1.0) * 255.0);
    float r = roundEven(u_alpha_ref.x * 255.0);
#if ALPHA_FUNC == 1
    discard;
#elif ALPHA_FUNC == 2
    if (!(a < r)) discard;
#elif ALPHA_FUNC == 3
    if (!(a == r)) discard;
#elif ALPHA_FUNC == 4
    if (!(a <= r)) discard;
#elif ALPHA_FUNC == 5
    if (!(a > r)) discard;
#elif ALPHA_FUNC == 6
    if (!(a != r)) discard;
#elif ALPHA_FUNC == 7
    if (!(a >= r)) discard;
#endif
#endif
    frag_color = color;
}
