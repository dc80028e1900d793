// Included inside a geometry stage's emit function: copies input vertex i's varyings to the
// output (interface blocks cannot be assigned whole).
    v_out.front = v_in[i].front;
    v_out.back = v_in[i].back;
    v_out.front2 = v_in[i].front2;
    v_out.back2 = v_in[i].back2;
    v_out.texcoord = v_in[i].texcoord;
    v_out.fogcoord = v_in[i].fogcoord;
    v_out.eye_pos = v_in[i].eye_pos;
    v_out.eye_normal = v_in[i].eye_normal;
    v_out.facing = v_in[i].facing;
#if defined(POINT_ATTENUATION) && defined(POINT_SMOOTH)
    v_out.point_size = v_in[i].point_size;
#endif
#if defined(PHONG) && defined(PER_VERTEX_MATERIAL)
    v_out.mat_front = v_in[i].mat_front;
    v_out.mat_front_shininess = v_in[i].mat_front_shininess;
#ifdef TWO_SIDE
    v_out.mat_back = v_in[i].mat_back;
    v_out.mat_back_shininess = v_in[i].mat_back_shininess;
#endif
#endif
    gl_Position = gl_in[i].gl_Position;
    gl_PointSize = gl_in[i].gl_PointSize;
#if CLIP_PLANE_MASK != 0
    for (int k = 0; k < 8; ++k) gl_ClipDistance[k] = gl_in[i].gl_ClipDistance[k];
#endif
