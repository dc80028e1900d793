// The plain-moderngl baseline: one light, Gouraud, the GL 2.1 lighting equation (section 2.14.1)
// for a non-attenuated light and a distant viewer - what a hand-written core-profile program
// drawing the same scene would do.  Not used by glemu.
#version 330 core
in vec3 in_position;
in vec3 in_normal;
uniform mat4 u_projection;
uniform mat4 u_modelview;
uniform vec4 u_light_position;   // eye space
uniform vec4 u_mat_ambient;
uniform vec4 u_mat_diffuse;
uniform vec4 u_mat_specular;
uniform float u_mat_shininess;
out vec4 v_color;

void main() {
    vec4 eye = u_modelview * vec4(in_position, 1.0);
    gl_Position = u_projection * eye;
    vec3 N = normalize(mat3(u_modelview) * in_normal);
    vec3 L = u_light_position.w == 0.0 ? normalize(u_light_position.xyz)
                                       : normalize(u_light_position.xyz - eye.xyz);
    float nl = max(dot(N, L), 0.0);
    vec3 H = normalize(L + vec3(0.0, 0.0, 1.0));
    float spec = nl > 0.0 ? pow(max(dot(N, H), 0.0), u_mat_shininess) : 0.0;
    vec3 c = 0.2 * u_mat_ambient.rgb + u_mat_diffuse.rgb * nl + u_mat_specular.rgb * spec;
    v_color = vec4(clamp(c, 0.0, 1.0), u_mat_diffuse.a);
}
