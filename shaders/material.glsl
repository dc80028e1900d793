// The material of one face for the lighting equation: the uniform material (or the per-vertex
// material of glMaterial calls inside glBegin/glEnd), with the parameters GL_COLOR_MATERIAL
// tracks replaced by the current colour (GL 2.1 specification, section 2.14.3).

Material glemu_apply_color_material(Material m, bool back, vec4 color) {
    if (!back) {
#ifdef CM_FRONT_AMBIENT
        m.ambient = color;
#endif
#ifdef CM_FRONT_DIFFUSE
        m.diffuse = color;
#endif
#ifdef CM_FRONT_SPECULAR
        m.specular = color;
#endif
#ifdef CM_FRONT_EMISSION
        m.emission = color;
#endif
    } else {
#ifdef CM_BACK_AMBIENT
        m.ambient = color;
#endif
#ifdef CM_BACK_DIFFUSE
        m.diffuse = color;
#endif
#ifdef CM_BACK_SPECULAR
        m.specular = color;
#endif
#ifdef CM_BACK_EMISSION
        m.emission = color;
#endif
    }
    return m;
}
