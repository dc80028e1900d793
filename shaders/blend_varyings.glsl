// Included inside a geometry stage's emit function: the output vertex's varyings, clip position
// and clip distances as the weighted sum of the input triangle's, with weights `w` (clip-space
// barycentric coordinates, which may lie outside the triangle: the attributes are extended
// linearly, as perspective-correct interpolation would give them there).
    v_out.front = w.x * v_in[0].front + w.y * v_in[1].front + w.z * v_in[2].front;
    v_out.back = w.x * v_in[0].back + w.y * v_in[1].back + w.z * v_in[2].back;
    v_out.front2 = w.x * v_in[0].front2 + w.y * v_in[1].front2 + w.z * v_in[2].front2;
    v_out.back2 = w.x * v_in[0].back2 + w.y * v_in[1].back2 + w.z * v_in[2].back2;
#ifdef TEXTURE
    for (int k = 0; k < TEX_UNITS; ++k)
        v_out.texcoord[k] = w.x * v_in[0].texcoord[k] + w.y * v_in[1].texcoord[k]
            + w.z * v_in[2].texcoord[k];
#else
    v_out.texcoord = w.x * v_in[0].texcoord + w.y * v_in[1].texcoord + w.z * v_in[2].texcoord;
#endif
    v_out.fogcoord = w.x * v_in[0].fogcoord + w.y * v_in[1].fogcoord + w.z * v_in[2].fogcoord;
    v_out.eye_pos = w.x * v_in[0].eye_pos + w.y * v_in[1].eye_pos + w.z * v_in[2].eye_pos;
    v_out.eye_normal = w.x * v_in[0].eye_normal + w.y * v_in[1].eye_normal
        + w.z * v_in[2].eye_normal;
#if defined(PHONG) && defined(PER_VERTEX_MATERIAL)
    for (int k = 0; k < 4; ++k)
        v_out.mat_front[k] = w.x * v_in[0].mat_front[k] + w.y * v_in[1].mat_front[k]
            + w.z * v_in[2].mat_front[k];
    v_out.mat_front_shininess = w.x * v_in[0].mat_front_shininess
        + w.y * v_in[1].mat_front_shininess + w.z * v_in[2].mat_front_shininess;
#ifdef TWO_SIDE
    for (int k = 0; k < 4; ++k)
        v_out.mat_back[k] = w.x * v_in[0].mat_back[k] + w.y * v_in[1].mat_back[k]
            + w.z * v_in[2].mat_back[k];
    v_out.mat_back_shininess = w.x * v_in[0].mat_back_shininess
        + w.y * v_in[1].mat_back_shininess + w.z * v_in[2].mat_back_shininess;
#endif
#endif
    gl_Position = w.x * gl_in[0].gl_Position + w.y * gl_in[1].gl_Position
        + w.z * gl_in[2].gl_Position;
    gl_PointSize = gl_in[0].gl_PointSize;
#if CLIP_PLANE_MASK != 0
    for (int k = 0; k < 8; ++k)
        gl_ClipDistance[k] = w.x * gl_in[0].gl_ClipDistance[k]
            + w.y * gl_in[1].gl_ClipDistance[k] + w.z * gl_in[2].gl_ClipDistance[k];
#endif
