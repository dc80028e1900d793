"""Pixel storage modes (GL 2.1 specification, section 3.6.1)."""
from __future__ import annotations

from glemu import _enums as E
from glemu.commands.errors import GL_INVALID_ENUM, GL_INVALID_VALUE
from glemu.GL._immediate import _ctx

_PIXEL_STORE = {int(getattr(E, n)): n for n in (
    "GL_PACK_SWAP_BYTES", "GL_PACK_LSB_FIRST", "GL_PACK_ROW_LENGTH", "GL_PACK_SKIP_ROWS",
    "GL_PACK_SKIP_PIXELS", "GL_PACK_ALIGNMENT", "GL_UNPACK_SWAP_BYTES", "GL_UNPACK_LSB_FIRST",
    "GL_UNPACK_ROW_LENGTH", "GL_UNPACK_SKIP_ROWS", "GL_UNPACK_SKIP_PIXELS",
    "GL_UNPACK_ALIGNMENT", "GL_PACK_IMAGE_HEIGHT", "GL_PACK_SKIP_IMAGES",
    "GL_UNPACK_IMAGE_HEIGHT", "GL_UNPACK_SKIP_IMAGES")}
_ALIGNMENTS = (int(E.GL_PACK_ALIGNMENT), int(E.GL_UNPACK_ALIGNMENT))


def glPixelStorei(pname, param):
    """Recorded for glGet.  glemu's pixel paths take numpy arrays and PyOpenGL-style Python
    data, which carry their own layout, so only the default row layout is supported: any other
    value of the row / skip modes raises NotEmulatedError."""
    ctx = _ctx()
    p = int(pname)
    if p not in _PIXEL_STORE:
        return ctx.set_error(GL_INVALID_ENUM, "glPixelStorei", (pname, param))
    v = int(param)
    if p in _ALIGNMENTS and v not in (1, 2, 4, 8):
        return ctx.set_error(GL_INVALID_VALUE, "glPixelStorei", (pname, param))
    if v < 0:
        return ctx.set_error(GL_INVALID_VALUE, "glPixelStorei", (pname, param))
    if p not in _ALIGNMENTS and v != 0:
        from glemu.error import NotEmulatedError

        raise NotEmulatedError(f"glPixelStorei({_PIXEL_STORE[p]}, {v})")
    ctx.pixel_store[p] = v


def pixel_store_value(ctx, pname: int) -> int:
    """The current value of a glPixelStore parameter: 4 for the alignments, else 0."""
    p = int(pname)
    return ctx.pixel_store.get(p, 4 if p in _ALIGNMENTS else 0)


glPixelStoref = glPixelStorei
