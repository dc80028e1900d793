// The fixed-function lighting equation, GL 2.1 specification section 2.14.1.  One function,
// used by the vertex shader (Gouraud and flat) and by the fragment shader (GL_PHONG_WIN).
//
//   c = e_cm + a_cm * a_cs
//       + sum_i att_i * spot_i * (a_cm * a_cli + max(n . VP_i, 0) * d_cm * d_cli
//                                 + f_i * max(n . h_i, 0)^s_rm * s_cm * s_cli)
//
// with f_i = 1 where n . VP_i > 0, else 0 (Mesa's rule), and s_rm = 0 giving 1.  The
// specular sum goes to `secondary` instead of `primary` under GL_SEPARATE_SPECULAR_COLOR.
// Whether light i is directional, a spotlight or attenuated is a compile-time constant of the
// variant, so the branches below fold away.
//
// LIGHT_PRODUCTS (no GL_COLOR_MATERIAL, no per-vertex material: the material is uniform): the
// products a_cm * a_cli, d_cm * d_cli, s_cm * s_cli and the scene colour e_cm + a_cm * a_cs
// come precomputed per light and face (u_light_product, u_scene_color), as in Mesa.

float glemu_power(float base, float exponent) {
    // x^0 = 1 (also for x = 0); a base <= 0 never reaches pow().
    if (exponent == 0.0) return 1.0;
    return base > 0.0 ? pow(base, exponent) : 0.0;
}

void glemu_add_light(int i, bool directional, bool spot, bool attenuated,
                     vec3 P, vec3 N, vec3 V, int face, Material m,
                     inout vec3 primary, inout vec3 secondary) {
    Light L = u_light[i];
    vec3 VP;
    float att = 1.0;
    if (directional) {
        VP = L.position.xyz;
    } else {
        vec3 d = L.position.xyz - P;
        float dist = length(d);
        VP = d / dist;
        if (attenuated) {
            att = 1.0 / (L.attenuation.x + L.attenuation.y * dist
                         + L.attenuation.z * dist * dist);
        }
    }
    if (spot) {
        float c = dot(-VP, L.spot.xyz);
        att *= c >= L.spot.w ? glemu_power(c, L.attenuation.w) : 0.0;
    }
    float ndotl = dot(N, VP);
#ifdef LIGHT_PRODUCTS
    LightProducts lp = u_light_product[2 * i + face];
    vec3 color = lp.ambient.rgb;
#else
    vec3 color = m.ambient.rgb * L.ambient.rgb;
#endif
    vec3 spec = vec3(0.0);
    if (ndotl > 0.0) {
#ifdef LIGHT_PRODUCTS
        color += ndotl * lp.diffuse.rgb;
#else
        color += ndotl * m.diffuse.rgb * L.diffuse.rgb;
#endif
#ifdef MIRROR_SPECULAR
        float s = dot(reflect(-VP, N), V);
#else
        vec3 h;
#ifdef LOCAL_VIEWER
        h = normalize(VP + V);
#else
        h = directional ? L.half_vector.xyz : normalize(VP + vec3(0.0, 0.0, 1.0));
#endif
        float s = dot(N, h);
#endif
#ifdef LIGHT_PRODUCTS
        spec = glemu_power(s, m.shininess.x) * lp.specular.rgb;
#else
        spec = glemu_power(s, m.shininess.x) * m.specular.rgb * L.specular.rgb;
#endif
    }
    primary += att * color;
#ifdef SEPARATE_SPECULAR
    secondary += att * spec;
#else
    primary += att * spec;
#endif
}

// Lit colour of one face.  P: eye-space position, N: eye-space normal (already facing the side
// being lit), face: 0 front, 1 back, m: that face's material.  Alpha is the diffuse material's
// alpha (section 2.14.1).
void glemu_lighting(vec3 P, vec3 N, int face, Material m, out vec4 primary, out vec4 secondary) {
#ifdef LOCAL_VIEWER
    vec3 V = normalize(-P);
#else
    vec3 V = vec3(0.0, 0.0, 1.0);
#endif
#ifdef LIGHT_PRODUCTS
    vec3 c = u_scene_color[face].rgb;
#else
    vec3 c = m.emission.rgb + m.ambient.rgb * u_model_ambient.rgb;
#endif
    vec3 s = vec3(0.0);
#if LIGHT_COUNT > 0
    glemu_add_light(0, LIGHT0_DIRECTIONAL, LIGHT0_SPOT, LIGHT0_ATTENUATED, P, N, V, face, m, c, s);
#endif
#if LIGHT_COUNT > 1
    glemu_add_light(1, LIGHT1_DIRECTIONAL, LIGHT1_SPOT, LIGHT1_ATTENUATED, P, N, V, face, m, c, s);
#endif
#if LIGHT_COUNT > 2
    glemu_add_light(2, LIGHT2_DIRECTIONAL, LIGHT2_SPOT, LIGHT2_ATTENUATED, P, N, V, face, m, c, s);
#endif
#if LIGHT_COUNT > 3
    glemu_add_light(3, LIGHT3_DIRECTIONAL, LIGHT3_SPOT, LIGHT3_ATTENUATED, P, N, V, face, m, c, s);
#endif
#if LIGHT_COUNT > 4
    glemu_add_light(4, LIGHT4_DIRECTIONAL, LIGHT4_SPOT, LIGHT4_ATTENUATED, P, N, V, face, m, c, s);
#endif
#if LIGHT_COUNT > 5
    glemu_add_light(5, LIGHT5_DIRECTIONAL, LIGHT5_SPOT, LIGHT5_ATTENUATED, P, N, V, face, m, c, s);
#endif
#if LIGHT_COUNT > 6
    glemu_add_light(6, LIGHT6_DIRECTIONAL, LIGHT6_SPOT, LIGHT6_ATTENUATED, P, N, V, face, m, c, s);
#endif
#if LIGHT_COUNT > 7
    glemu_add_light(7, LIGHT7_DIRECTIONAL, LIGHT7_SPOT, LIGHT7_ATTENUATED, P, N, V, face, m, c, s);
#endif
    primary = clamp(vec4(c, m.diffuse.a), 0.0, 1.0);
    secondary = vec4(clamp(s, 0.0, 1.0), 0.0);
}
