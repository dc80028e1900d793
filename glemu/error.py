"""GL errors as PyOpenGL reports them (``OpenGL.error``).

glemu records the GL error flag exactly as the specification does (section 2.5 of the GL 2.1
specification: the first error is kept until ``glGetError`` reads it) and, like PyOpenGL with its
default ``ERROR_CHECKING = True``, also raises :class:`GLError` from the call that caused it.
"""
from __future__ import annotations

from typing import Any

from glemu import _enums as E

_ERROR_NAMES = {
    int(E.GL_INVALID_ENUM): "invalid enumerant",
    int(E.GL_INVALID_VALUE): "invalid value",
    int(E.GL_INVALID_OPERATION): "invalid operation",
    int(E.GL_STACK_OVERFLOW): "stack overflow",
    int(E.GL_STACK_UNDERFLOW): "stack underflow",
    int(E.GL_OUT_OF_MEMORY): "out of memory",
}


class Error(Exception):
    """Base class of glemu's errors (PyOpenGL: ``OpenGL.error.Error``)."""


class GLError(Error):
    """A GL error raised from the call that set the error flag (PyOpenGL: ``OpenGL.error.GLError``).

    ``err`` is the GL error code, ``baseOperation`` the GL function, ``pyArgs`` its arguments and
    ``description`` the text gluErrorString gives for ``err``.
    """

    def __init__(
        self,
        err: int,
        result: Any = None,
        cArguments: Any = None,
        baseOperation: Any = None,
        pyArgs: Any = None,
        cArgs: Any = None,
        description: str | None = None,
    ) -> None:
        self.err = err
        self.result = result
        self.cArguments = cArguments
        self.baseOperation = baseOperation
        self.pyArgs = pyArgs
        self.cArgs = cArgs
        self.description = description or _ERROR_NAMES.get(int(err), "unknown error")
        super().__init__(err)

    def __str__(self) -> str:
        op = getattr(self.baseOperation, "__name__", self.baseOperation)
        args = "" if self.pyArgs is None else repr(tuple(self.pyArgs))
        detail = f": {self.result}" if self.result else ""
        return f"GLError(err={int(self.err)} ({self.description}), baseOperation={op}{args}){detail}"


class GLUError(Error):
    """Errors raised by GLU functions (PyOpenGL: ``OpenGL.error.GLUError``)."""


class GLUTError(Error):
    """Errors raised by GLUT functions (PyOpenGL: ``OpenGL.error.GLUTError``)."""


class NullFunctionError(Error):
    """A GL entry point that is not available (PyOpenGL raises this for missing functions)."""


class NotEmulatedError(NullFunctionError, NotImplementedError):
    """A GL/GLU/GLUT function that glemu does not emulate.  The message names the function."""

    def __init__(self, name: str, detail: str = "") -> None:
        self.function = name
        msg = f"{name} is not emulated by glemu"
        if detail:
            msg += f" ({detail})"
        super().__init__(msg)


class NoContext(Error):
    """A GL call was made with no current glemu context."""


class BackendUnavailable(Error):
    """No headless or windowed backend could start; the message lists what was tried."""


GLerror = GLError
GLUerror = GLUError
GLUTerror = GLUTError

__all__ = [
    "Error",
    "GLError",
    "GLUError",
    "GLUTError",
    "NullFunctionError",
    "NotEmulatedError",
    "NoContext",
    "BackendUnavailable",
    "GLerror",
    "GLUerror",
    "GLUTerror",
]
