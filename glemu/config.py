"""Process-wide switches, as PyOpenGL has them on its top-level ``OpenGL`` module."""

#: Raise GLError from the call that set the GL error flag (PyOpenGL's default).  When False the
#: error is only recorded, for glGetError to return.
ERROR_CHECKING = True
