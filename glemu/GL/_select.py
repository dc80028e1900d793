"""glSelectBuffer, glFeedbackBuffer, glRenderMode, the name stack and glPassThrough, with
PyOpenGL's conventions (OpenGL/GL/pointers.py, selection.py, feedback.py):

* ``glSelectBuffer(size)`` returns a new uint32 array of ``size`` that selection writes into
  (or fills the ``buffer`` passed); ``glFeedbackBuffer(size, type)`` a float32 one.
* ``glRenderMode(mode)`` leaving GL_RENDER returns GL's int; leaving GL_SELECT it returns the
  hit records as :class:`GLSelectRecord` (near, far as floats: the stored value / (2^32 - 1),
  names), leaving GL_FEEDBACK the parsed records (``(token, Vertex, ...)``,
  ``(GL_POLYGON_TOKEN, Vertex, ...)``, ``(GL_PASS_THROUGH_TOKEN, value)``); an overflowed
  buffer (GL returns -1) raises GLError(GL_STACK_OVERFLOW) as PyOpenGL does.
"""
from __future__ import annotations

import numpy as np

from glemu.commands import select as S
from glemu.error import GLError
from glemu.GL._immediate import _ctx
from glemu.render import feedback as F

GL_STACK_OVERFLOW = 0x0503


class GLSelectRecord:
    """One hit record, as PyOpenGL's OpenGL.GL.selection.GLSelectRecord."""

    DISTANCE_DIVISOR = float((2 ** 32) - 1)
    __slots__ = ("far", "names", "near")

    def __init__(self, near: int, far: int, names: list) -> None:
        self.near = int(near) / self.DISTANCE_DIVISOR
        self.far = int(far) / self.DISTANCE_DIVISOR
        self.names = names

    def __getitem__(self, key):
        if isinstance(key, int):
            return (self.near, self.far, self.names)[key]
        if key in ("near", "far", "names"):
            return getattr(self, key)
        raise KeyError(key)

    def __len__(self) -> int:
        return 3

    def __repr__(self) -> str:
        return f"GLSelectRecord(near={self.near!r}, far={self.far!r}, names={self.names!r})"


class Vertex:
    """A feedback vertex, as PyOpenGL's OpenGL.GL.feedback.Vertex."""

    __slots__ = ("color", "texture", "vertex")

    def __init__(self, vertex, color=None, texture=None) -> None:
        self.vertex, self.color, self.texture = vertex, color, texture


def _select_records(buf: np.ndarray, total: int) -> list:
    out, k = [], 0
    for _ in range(total):
        if k + 2 >= len(buf):
            break
        count = int(buf[k])
        names = [int(v) for v in buf[k + 3:k + 3 + count]]
        out.append(GLSelectRecord(buf[k + 1], buf[k + 2], names))
        k += 3 + count
    return out


def _feedback_records(buf: np.ndarray, count: int, kind: int) -> list:
    per = F.VALUES_PER_VERTEX[kind]
    pos = {F.GL_2D: 2, F.GL_3D: 3, F.GL_4D_COLOR_TEXTURE: 4}.get(kind, 3)

    def vertex(k):
        v = buf[k:k + pos]
        if kind in (F.GL_2D, F.GL_3D):
            return Vertex(v), k + per
        col = buf[k + pos:k + pos + 4]
        tex = buf[k + pos + 4:k + pos + 8] if per > 7 else None
        return Vertex(v, col, tex), k + per

    out, k = [], 0
    while k < count:
        token = int(buf[k])
        k += 1
        if token in (F.GL_POINT_TOKEN, F.GL_BITMAP_TOKEN, F.GL_DRAW_PIXEL_TOKEN,
                     F.GL_COPY_PIXEL_TOKEN):
            v, k = vertex(k)
            out.append((token, v))
        elif token in (F.GL_LINE_TOKEN, F.GL_LINE_RESET_TOKEN):
            a, k = vertex(k)
            b, k = vertex(k)
            out.append((token, a, b))
        elif token == F.GL_PASS_THROUGH_TOKEN:
            out.append((token, buf[k]))
            k += 1
        elif token == F.GL_POLYGON_TOKEN:
            n = int(buf[k])
            k += 1
            rec = [token]
            for _ in range(n):
                v, k = vertex(k)
                rec.append(v)
            out.append(tuple(rec))
        else:
            raise ValueError(f"Unrecognised token {token!r} in feedback stream")
    return out


def glSelectBuffer(size, buffer=None):
    size = int(size)
    if buffer is None:
        buffer = np.zeros((max(size, 0),), dtype=np.uint32)
    _ctx().call("glSelectBuffer", S.select_buffer, size, buffer, compiled=False)
    return buffer


def glFeedbackBuffer(size, type, buffer=None):
    size = int(size)
    if buffer is None:
        buffer = np.zeros((max(size, 0),), dtype=np.float32)
    _ctx().call("glFeedbackBuffer", S.feedback_buffer, size, int(type), buffer, compiled=False)
    return buffer


def glRenderMode(mode):
    ctx = _ctx()
    sf = ctx.select_feedback
    old = sf.mode
    sel_buf, fb_buf, fb_type = sf.select_buffer, sf.feedback_buffer, sf.feedback_type
    result = ctx.call("glRenderMode", S.render_mode, int(mode), compiled=False)
    if result is None:  # an error recorded with error checking off
        result = 0
    if old == F.GL_RENDER:
        return result
    if result < 0:
        what = "glSelectBuffer" if old == F.GL_SELECT else "glFeedbackBuffer"
        raise GLError(GL_STACK_OVERFLOW, f"{what} too small to hold selection results")
    if old == F.GL_SELECT:
        return _select_records(sel_buf, result)
    return _feedback_records(fb_buf, result, fb_type)


def glInitNames():
    return _ctx().call("glInitNames", S.init_names)


def glLoadName(name):
    return _ctx().call("glLoadName", S.load_name, int(name))


def glPushName(name):
    return _ctx().call("glPushName", S.push_name, int(name))


def glPopName():
    return _ctx().call("glPopName", S.pop_name)


def glPassThrough(token):
    return _ctx().call("glPassThrough", S.pass_through, float(token))


__all__ = ["glFeedbackBuffer", "glInitNames", "glLoadName", "glPassThrough", "glPopName",
           "glPushName", "glRenderMode", "glSelectBuffer"]
