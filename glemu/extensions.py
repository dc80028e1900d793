"""glemu's own GL tokens.  Values lie above every block the Khronos registry has assigned or
reserved (its highest block ends at 0x1A9C7), so they collide with no Khronos enum; a test
checks this against gl.xml."""
from glemu._constant import Constant as _C

#: glLightModeli pname: which vector the specular term uses.
GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU = _C("GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU", 0x7A6E0)
#: Blinn: N . H with the halfway vector H (OpenGL's rule, the default).
GL_HALFWAY_VECTOR_GLEMU = _C("GL_HALFWAY_VECTOR_GLEMU", 0x7A6E1)
#: Phong: R . V with R the light direction mirrored about N (the textbook model).
GL_REFLECTION_VECTOR_GLEMU = _C("GL_REFLECTION_VECTOR_GLEMU", 0x7A6E2)

__all__ = ["GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU", "GL_HALFWAY_VECTOR_GLEMU",
           "GL_REFLECTION_VECTOR_GLEMU"]
