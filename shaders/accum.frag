// glAccum (GL 2.1 section 4.2.4) on an accumulation buffer that holds, in a float texture, the
// integer values of Mesa's 16-bit signed fixed-point one (value * 32767): each operation rounds
// as Mesa's main/accum.c does (a C cast to GLshort truncates towards zero, sums wrap at 16 bits),
// so the colours glAccum(GL_RETURN) writes are Mesa's.
//
// u_op: ACCUM_OP_* below.  u_value is prepared on the CPU in float32, as Mesa computes it:
//   ACCUM, LOAD: value * 32767       MULT: value
//   ADD: (GLshort)(value * 32767)    RETURN: value / 32767
#define ACCUM_OP_ACCUM 0
#define ACCUM_OP_LOAD 1
#define ACCUM_OP_MULT 2
#define ACCUM_OP_ADD 3
#define ACCUM_OP_RETURN 4

uniform int u_op;
uniform float u_value;
uniform sampler2D u_accum;  // the accumulation buffer (a copy of it when it is also written)
uniform sampler2D u_color;  // the read colour buffer (ACCUM, LOAD)

out vec4 frag_color;

// A 16-bit signed integer's wrap-around (exact: the divisions are by powers of two).
vec4 wrap16(vec4 v) {
    return mod(v + 32768.0, 65536.0) - 32768.0;
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 acc = texelFetch(u_accum, p, 0);
    if (u_op == ACCUM_OP_RETURN) {
        // The colour buffer's fixed-point conversion clamps to [0, 1].
        frag_color = acc * u_value;
    } else if (u_op == ACCUM_OP_ACCUM) {
        frag_color = wrap16(acc + trunc(texelFetch(u_color, p, 0) * u_value));
    } else if (u_op == ACCUM_OP_LOAD) {
        frag_color = wrap16(trunc(texelFetch(u_color, p, 0) * u_value));
    } else if (u_op == ACCUM_OP_MULT) {
        frag_color = wrap16(trunc(acc * u_value));
    } else {
        frag_color = wrap16(acc + u_value);
    }
}
