"""``OpenGL.extensions``: extension queries against the current glemu context."""
from __future__ import annotations


def _names(raw) -> list[str]:
    if raw is None:
        return []
    if isinstance(raw, bytes):
        raw = raw.decode("latin-1")
    return str(raw).split()


def hasGLExtension(name) -> bool:
    """Whether the current context's GL_EXTENSIONS lists ``name``."""
    from glemu.GL import GL_EXTENSIONS, glGetString

    if isinstance(name, bytes):
        name = name.decode("latin-1")
    return str(name) in _names(glGetString(GL_EXTENSIONS))


def hasGLUExtension(name) -> bool:
    """Whether gluGetString(GLU_EXTENSIONS) lists ``name``."""
    from glemu.GLU import GLU_EXTENSIONS, gluGetString

    if isinstance(name, bytes):
        name = name.decode("latin-1")
    return str(name) in _names(gluGetString(GLU_EXTENSIONS))


hasExtension = hasGLExtension
