"""``OpenGL.extensions``: extension queries against the current glemu context.

As PyOpenGL's: ``hasGLExtension("GL_ARB_window_pos")`` looks the name up in the current
context's ``GL_EXTENSIONS``; ``hasGLExtension("GL_VERSION_GL_1_3")`` compares with its
``GL_VERSION``; with no current context both are False.  ``alternate(glGenBuffers,
glGenBuffersARB)`` is the first of its functions that is available (truth value True).
"""
from __future__ import annotations

_VERSION_PREFIX = "GL_VERSION_GL_"


def _names(raw) -> list[str]:
    if raw is None:
        return []
    if isinstance(raw, bytes):
        raw = raw.decode("latin-1")
    return str(raw).split()


def _text(name) -> str:
    return name.decode("latin-1") if isinstance(name, bytes) else str(name)


def hasGLExtension(name) -> bool:
    """Whether the current context's GL_EXTENSIONS lists ``name`` (``GL_VERSION_GL_x_y``: whether
    its GL_VERSION is x.y or later)."""
    from glemu import _current
    from glemu.GL import GL_EXTENSIONS, GL_VERSION, glGetString

    if _current.ctx is None:
        return False
    name = _text(name).replace(".", "_")
    if name.startswith(_VERSION_PREFIX):
        wanted = [int(x) for x in name[len(_VERSION_PREFIX):].split("_")]
        have = [int(x) for x in _names(glGetString(GL_VERSION))[0].split(".")]
        return have >= wanted
    return name in _names(glGetString(GL_EXTENSIONS))


def hasGLUExtension(name) -> bool:
    """Whether gluGetString(GLU_EXTENSIONS) lists ``name``."""
    from glemu.GLU import GLU_EXTENSIONS, gluGetString

    return _text(name) in _names(gluGetString(GLU_EXTENSIONS))


hasExtension = hasGLExtension


def available(entryPoint) -> bool:
    """PyOpenGL's spelling of ``bool(entryPoint)``: whether glemu emulates it."""
    return bool(entryPoint)


def alternate(name, *functions):
    """The first of ``functions`` that is available; if none is, the first (calling it raises
    NotEmulatedError naming it).  As with PyOpenGL, ``name`` may be the first function."""
    if not isinstance(name, (str, bytes)):
        functions = (name,) + functions
    for function in functions:
        if function:
            return function
    return functions[0]
