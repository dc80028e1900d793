"""Where PyOpenGL's version and extension modules depart from the Khronos registry: the names its
hand-written wrappers add (PyOpenGL 3.1 / 4.0, ``OpenGL/GL/VERSION/*.py`` and
``OpenGL/GL/ARB/*.py``).  Everything else a module exports is what the registry's <feature> or
<extension> requires (glemu/_registry.py).  The values always come from the registry."""

#: Module key -> the keys whose names it also exports (PyOpenGL's ``GL_1_1`` star-imports
#: ``GL_1_0``; ``GL_1_2`` star-imports ``ARB.imaging``).
INCLUDES = {
    "GL_VERSION_1_1": ("GL_VERSION_1_0",),
    "GL_VERSION_1_2": ("GL_ARB_imaging",),
}

#: Module key -> {PyOpenGL's extra token name: the registry token whose value it has}.
EXTRA_TOKENS = {
    "GL_VERSION_1_1": {
        "GL_DEPTH_BUFFER": "GL_DEPTH", "GL_STENCIL_BUFFER": "GL_STENCIL",
        **{n: n for n in ("GL_MODELVIEW0_EXT", "GL_MODELVIEW0_MATRIX_EXT",
                          "GL_MODELVIEW0_STACK_DEPTH_EXT")},
    },
    "GL_VERSION_1_2": {n: n for n in ("GL_LINE_WIDTH_GRANULARITY", "GL_LINE_WIDTH_RANGE",
                                      "GL_POINT_SIZE_GRANULARITY", "GL_POINT_SIZE_RANGE")},
    "GL_VERSION_1_3": {
        "GL_SRC0_ALPHA": "GL_SOURCE0_ALPHA", "GL_SRC0_RGB": "GL_SOURCE0_RGB",
        "GL_SRC1_ALPHA": "GL_SOURCE1_ALPHA", "GL_SRC1_RGB": "GL_SOURCE1_RGB",
        "GL_SRC2_ALPHA": "GL_SOURCE2_ALPHA", "GL_SRC2_RGB": "GL_SOURCE2_RGB",
    },
    "GL_VERSION_1_4": {
        "GL_FOG_COORD": "GL_FOG_COORDINATE", "GL_FOG_COORD_SRC": "GL_FOG_COORDINATE_SOURCE",
        "GL_CURRENT_FOG_COORD": "GL_CURRENT_FOG_COORDINATE",
        "GL_FOG_COORD_ARRAY": "GL_FOG_COORDINATE_ARRAY",
        "GL_FOG_COORD_ARRAY_POINTER": "GL_FOG_COORDINATE_ARRAY_POINTER",
        "GL_FOG_COORD_ARRAY_STRIDE": "GL_FOG_COORDINATE_ARRAY_STRIDE",
        "GL_FOG_COORD_ARRAY_TYPE": "GL_FOG_COORDINATE_ARRAY_TYPE",
    },
    "GL_VERSION_2_0": {
        "GL_OBJECT_COMPILE_STATUS": "GL_COMPILE_STATUS", "GL_OBJECT_LINK_STATUS": "GL_LINK_STATUS",
        "GL_OBJECT_ACTIVE_UNIFORMS": "GL_ACTIVE_UNIFORMS",
        "GL_OBJECT_ACTIVE_UNIFORM_MAX_LENGTH": "GL_ACTIVE_UNIFORM_MAX_LENGTH",
    },
    "GL_ARB_shader_objects": {"GL_INFO_LOG_LENGTH_ARB": "GL_OBJECT_INFO_LOG_LENGTH_ARB"},
}

#: Module key -> PyOpenGL's extra functions (its typed image helpers, OpenGL/GL/images.py).
EXTRA_COMMANDS = {
    "GL_VERSION_1_2": tuple(f"{base}{suffix}" for base in ("glTexImage3D", "glTexSubImage3D")
                            for suffix in ("b", "f", "i", "s", "ub", "ui", "us")),
}
