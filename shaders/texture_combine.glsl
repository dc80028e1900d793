// GL_COMBINE texture environments, GL 2.1 specification section 3.8.13 (Tables 3.23 - 3.25):
// per unit three arguments, each a source (this unit's texel, the environment colour, the
// primary colour, the previous unit's result, or unit n's texel - the crossbar) taken through
// an operand, combined by one function for RGB and one for alpha, scaled, clamped.
//
// The codes (glemu/commands/texture_combine.py combiner_codes) are compile-time constants,
// 16 per unit in TEX_COMBINE_CODES: the RGB and alpha functions (1 REPLACE 2 MODULATE 3 ADD
// 4 ADD_SIGNED 5 INTERPOLATE 6 SUBTRACT 7 DOT3_RGB 8 DOT3_RGBA), three RGB sources, three alpha
// sources (0 TEXTURE 1 CONSTANT 2 PRIMARY_COLOR 3 PREVIOUS, 10 + n TEXTUREn), three RGB
// operands, three alpha operands (0 SRC_COLOR 1 ONE_MINUS_SRC_COLOR 2 SRC_ALPHA
// 3 ONE_MINUS_SRC_ALPHA), the RGB and alpha scales.

const int TEX_COMBINE_CODES[TEX_UNITS * 16] = int[TEX_UNITS * 16](TEX_COMBINES);

// Every texturing unit's texel, looked up before the chain runs (a crossbar source may name a
// later unit).  A unit that does not texture reads as zero.
vec4 g_texel[TEX_UNITS];

vec4 glemu_combine_source(int unit, int source, vec4 previous, vec4 primary) {
    if (source == 0) return glemu_texel_colour(unit, g_texel[unit]);
    if (source == 1) return glemu_env_color(unit);
    if (source == 2) return primary;
    if (source == 3) return previous;
    int n = source - 10;
    if (n >= TEX_UNITS || TEX_ENV[n] == 0) return vec4(0.0);
    return glemu_texel_colour(n, g_texel[n]);
}

vec3 glemu_combine_operand_rgb(vec4 a, int operand) {
    if (operand == 0) return a.rgb;
    if (operand == 1) return 1.0 - a.rgb;
    if (operand == 2) return vec3(a.a);
    return vec3(1.0 - a.a);
}

float glemu_combine_operand_alpha(vec4 a, int operand) {
    return operand == 2 ? a.a : 1.0 - a.a;
}

vec4 glemu_combine_function(int fn, vec4 a0, vec4 a1, vec4 a2) {
    if (fn == 1) return a0;
    if (fn == 2) return a0 * a1;
    if (fn == 3) return a0 + a1;
    if (fn == 4) return a0 + a1 - 0.5;
    if (fn == 5) return a0 * a2 + a1 * (1.0 - a2);
    if (fn == 6) return a0 - a1;
    return vec4(4.0 * dot(a0.rgb - 0.5, a1.rgb - 0.5));  // DOT3_RGB(A)
}

vec4 glemu_texture_combine(int unit, vec4 previous, vec4 primary) {
    int k = 16 * unit;
    int fn_rgb = TEX_COMBINE_CODES[k];
    int fn_alpha = TEX_COMBINE_CODES[k + 1];
    vec4 rgb_args[3];
    vec4 alpha_args[3];
    for (int i = 0; i < 3; ++i) {
        vec4 s = glemu_combine_source(unit, TEX_COMBINE_CODES[k + 2 + i], previous, primary);
        rgb_args[i] = vec4(glemu_combine_operand_rgb(s, TEX_COMBINE_CODES[k + 8 + i]), 0.0);
        vec4 sa = glemu_combine_source(unit, TEX_COMBINE_CODES[k + 5 + i], previous, primary);
        alpha_args[i] = vec4(glemu_combine_operand_alpha(sa, TEX_COMBINE_CODES[k + 11 + i]));
    }
    vec3 rgb = glemu_combine_function(fn_rgb, rgb_args[0], rgb_args[1], rgb_args[2]).rgb;
    float alpha = fn_rgb == 8 ? rgb.r
        : glemu_combine_function(fn_alpha, alpha_args[0], alpha_args[1], alpha_args[2]).a;
    return clamp(vec4(rgb * float(TEX_COMBINE_CODES[k + 14]),
                      alpha * float(TEX_COMBINE_CODES[k + 15])), 0.0, 1.0);
}
