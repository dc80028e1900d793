// What the vertex stage hands on (to the geometry stage for polygon modes, else the fragment
// stage).  SHADE is `flat` under glShadeModel(GL_FLAT), else `smooth`.
#define GLEMU_VARYINGS \
    SHADE vec4 front;       /* lit front colour, or the vertex colour when unlit */ \
    SHADE vec4 back;        /* lit back colour (two-sided lighting) */ \
    SHADE vec4 front2;      /* separate specular colour, front */ \
    SHADE vec4 back2;       /* separate specular colour, back */ \
    vec4 texcoord; \
    float fogcoord; \
    vec3 eye_pos;           /* GL_PHONG_WIN */ \
    vec3 eye_normal;        /* GL_PHONG_WIN */ \
    flat float facing;      /* set by the geometry stage: 1 front, 0 back */
