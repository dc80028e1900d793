"""``OpenGL.GL.shaders``: PyOpenGL's shader helpers.  glemu emulates the fixed-function
pipeline only, so compiling a program's own shaders is not emulated: the helpers raise
NotEmulatedError naming themselves (the GL 2.0 shader entry points raise it too)."""
from glemu.error import NotEmulatedError
from glemu.GL import *

_DETAIL = "glemu emulates the fixed-function pipeline; programs' own shaders are not run"


class ShaderCompilationError(RuntimeError):
    """PyOpenGL's shader compile error type (never raised by glemu)."""


class ShaderLinkError(RuntimeError):
    """PyOpenGL's program link error type (never raised by glemu)."""


class ShaderValidationError(RuntimeError):
    """PyOpenGL's program validation error type (never raised by glemu)."""


def compileShader(source, shaderType):
    raise NotEmulatedError("compileShader", _DETAIL)


def compileProgram(*shaders, **named):
    raise NotEmulatedError("compileProgram", _DETAIL)


class ShaderProgram(int):
    def __new__(cls, *args, **kwargs):
        raise NotEmulatedError("ShaderProgram", _DETAIL)
