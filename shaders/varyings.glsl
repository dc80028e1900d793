// What the vertex stage hands on (to the geometry stage for polygon modes, else the fragment
// stage).  SHADE is `flat` under glShadeModel(GL_FLAT), else `smooth`.
//
// GL_PHONG_WIN with glMaterial between glBegin and glEnd: the per-vertex materials are
// interpolated like every other attribute and the fragment stage lights with them
// (GLEMU_MATERIAL_VARYINGS; the back material only with two-sided lighting, which keeps the
// total within GL 3.3's minimum of 64 output components).
#if defined(PHONG) && defined(PER_VERTEX_MATERIAL) && defined(TWO_SIDE)
#define GLEMU_MATERIAL_VARYINGS \
    vec4 mat_front[4];      /* ambient, diffuse, specular, emission */ \
    float mat_front_shininess; \
    vec4 mat_back[4]; \
    float mat_back_shininess;
#elif defined(PHONG) && defined(PER_VERTEX_MATERIAL)
#define GLEMU_MATERIAL_VARYINGS \
    vec4 mat_front[4]; \
    float mat_front_shininess;
#else
#define GLEMU_MATERIAL_VARYINGS
#endif
#if defined(POINT_ATTENUATION) && defined(POINT_SMOOTH)
#define GLEMU_POINT_VARYINGS flat float point_size;  /* the size of this round point */
#else
#define GLEMU_POINT_VARYINGS
#endif
#ifdef TEXTURE
#define GLEMU_TEXCOORD_VARYINGS vec4 texcoord[TEX_UNITS];  /* per texture unit */
#else
#define GLEMU_TEXCOORD_VARYINGS vec4 texcoord;
#endif
#define GLEMU_VARYINGS \
    SHADE vec4 front;       /* lit front colour, or the vertex colour when unlit */ \
    SHADE vec4 back;        /* lit back colour (two-sided lighting) */ \
    SHADE vec4 front2;      /* separate specular colour, front */ \
    SHADE vec4 back2;       /* separate specular colour, back */ \
    GLEMU_TEXCOORD_VARYINGS \
    float fogcoord; \
    vec3 eye_pos;           /* GL_PHONG_WIN */ \
    vec3 eye_normal;        /* GL_PHONG_WIN */ \
    flat float facing;      /* set by the geometry stage: 1 front, 0 back */ \
    GLEMU_POINT_VARYINGS \
    GLEMU_MATERIAL_VARYINGS
