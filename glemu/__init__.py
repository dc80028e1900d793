"""glemu: the OpenGL 1.x fixed-function pipeline, emulated on GLSL shaders with moderngl.

New code uses the object API::

    import glemu
    from glemu.GL import *

    ctx = glemu.Context(320, 240)   # headless: EGL, else OSMesa
    glClear(GL_COLOR_BUFFER_BIT)
    ...
    ctx.save("frame.png")

Legacy PyOpenGL programs run unchanged with ``glemu run script.py`` (or ``glemu.install()``).
"""
from __future__ import annotations

__version__ = "0.1.0"

from glemu.error import BackendUnavailable, GLError, NotEmulatedError  # noqa: E402


def __getattr__(name: str):
    # Lazy, so that importing glemu (e.g. for its pytest plugin) starts no GL backend.
    if name == "Context":
        from glemu.context import Context

        return Context
    if name == "install":
        from glemu.runner.importhook import install

        return install
    raise AttributeError(f"module 'glemu' has no attribute {name!r}")


__all__ = ["Context", "GLError", "NotEmulatedError", "BackendUnavailable", "install",
           "__version__"]
