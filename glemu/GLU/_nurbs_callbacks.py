"""GLU_NURBS_TESSELLATOR mode (GLU 1.3 specification, section 7.7; GLU_EXT_nurbs_tessellator):
the primitives libGLU would draw are handed to the application's callbacks instead.

They are the renderer mode's primitives (:mod:`glemu.GLU._nurbs_tess`) with each domain point
evaluated on the CPU: triangle fans as they are, an evaluator mesh as one GL_QUAD_STRIP per
u column (v rising), a curve segment as one GL_LINE_STRIP.  Per vertex libGLU calls, in this
order and only where the callback exists: GLU_NURBS_TEXTURE_COORD, GLU_NURBS_COLOR,
GLU_NURBS_NORMAL (the normal map's value, else the normalized cross product of the partial
derivatives), GLU_NURBS_VERTEX (a rational surface's points divided by w, a rational curve's
not: libGLU passes x, y, z of the homogeneous point).  A ``*_DATA`` callback, where
set, is called instead of the plain one, with the gluNurbsCallbackData object.

PyOpenGL's conventions: the vertex and normal callbacks get 3-element float arrays, the colour
callback 4, the texture-coordinate callback a raw ``ctypes`` float pointer (PyOpenGL cannot
tell its length either).
"""
from __future__ import annotations

import ctypes

import numpy as np

from glemu.commands import evaluators as EV
from glemu.GLU._constants import (
    GLU_NURBS_BEGIN,
    GLU_NURBS_BEGIN_DATA,
    GLU_NURBS_COLOR,
    GLU_NURBS_COLOR_DATA,
    GLU_NURBS_END,
    GLU_NURBS_END_DATA,
    GLU_NURBS_NORMAL,
    GLU_NURBS_NORMAL_DATA,
    GLU_NURBS_TEXTURE_COORD,
    GLU_NURBS_TEXTURE_COORD_DATA,
    GLU_NURBS_VERTEX,
    GLU_NURBS_VERTEX_DATA,
)

F = np.float32
_GL_LINE_STRIP, _GL_TRIANGLE_FAN, _GL_QUAD_STRIP = 3, 6, 8
_PRIMITIVES = {"fan": _GL_TRIANGLE_FAN, "qstrip": _GL_QUAD_STRIP, "strip": _GL_LINE_STRIP}
_PAIRS = {"begin": (GLU_NURBS_BEGIN, GLU_NURBS_BEGIN_DATA),
          "vertex": (GLU_NURBS_VERTEX, GLU_NURBS_VERTEX_DATA),
          "normal": (GLU_NURBS_NORMAL, GLU_NURBS_NORMAL_DATA),
          "color": (GLU_NURBS_COLOR, GLU_NURBS_COLOR_DATA),
          "tex": (GLU_NURBS_TEXTURE_COORD, GLU_NURBS_TEXTURE_COORD_DATA),
          "end": (GLU_NURBS_END, GLU_NURBS_END_DATA)}
#: every callback but GLU_NURBS_ERROR
CALLBACKS = tuple(int(w) for pair in _PAIRS.values() for w in pair)
# map type -> kind of value (GL_MAP1_* are the GL_MAP2_* values - 0x20)
_KINDS2 = {0xDB0: "color", 0xDB2: "normal", 0xDB3: "tex", 0xDB4: "tex", 0xDB5: "tex",
           0xDB6: "tex", 0xDB7: "vertex", 0xDB8: "vertex"}


def kind_of(map_type: int) -> str | None:
    """"vertex", "normal", "color", "tex" or None (GL_MAP*_INDEX: no callback)."""
    t = int(map_type)
    return _KINDS2.get(t if t >= 0xDB0 else t + 0x20)


class Sink:
    """The application's callbacks of one NURBS object."""

    def __init__(self, callbacks: dict, user_data) -> None:
        self.fns = {}
        for kind, (plain, with_data) in _PAIRS.items():
            if int(with_data) in callbacks:
                self.fns[kind] = (callbacks[int(with_data)], True)
            elif int(plain) in callbacks:
                self.fns[kind] = (callbacks[int(plain)], False)
        self.data = user_data

    def wants(self, kind: str) -> bool:
        return kind in self.fns

    def _call(self, kind: str, *args) -> None:
        fn = self.fns.get(kind)
        if fn is not None:
            fn[0](*args, self.data) if fn[1] else fn[0](*args)

    def primitive(self, mode: int, values: dict[str, np.ndarray]) -> None:
        """One primitive: begin(mode), per vertex its values in libGLU's order, end()."""
        self._call("begin", mode)
        n = values["vertex"].shape[0]
        for i in range(n):
            for kind in ("tex", "color", "normal", "vertex"):
                a = values.get(kind)
                if a is None or not self.wants(kind):
                    continue
                v = np.array(a[i], dtype=F)
                if kind == "tex":
                    buf = (ctypes.c_float * v.size)(*v.tolist())
                    self._call(kind, ctypes.cast(buf, ctypes.POINTER(ctypes.c_float)))
                else:
                    self._call(kind, v)
        self._call("end")


def _vertex(pos: np.ndarray) -> np.ndarray:
    if pos.shape[1] == 4:
        return (pos[:, :3] / pos[:, 3:4]).astype(F)
    return pos[:, :3].astype(F)


def _normalized(t, lo: float, hi: float) -> np.ndarray:
    return ((np.asarray(t, F) - F(lo)) * (F(1.0) / (F(hi) - F(lo)))).astype(F)


def evaluate_patch(maps: dict[int, object], uv: np.ndarray, want_normal: bool) -> dict:
    """The values at the domain points ``uv`` (n, 2) of one patch's maps ({type: patch})."""
    out = {}
    vertex_patch = None
    for t, p in maps.items():
        kind = kind_of(t)
        if kind is None:
            continue
        u = _normalized(uv[:, 0], p.s_lo, p.s_hi)
        v = _normalized(uv[:, 1], p.t_lo, p.t_hi)
        val = EV.horner_surf(p.points.astype(F), u, v)
        if kind == "vertex":
            vertex_patch = (p, u, v)
            out["vertex"] = _vertex(val)
        else:
            out[kind] = val
    if want_normal and "normal" not in out and vertex_patch is not None:
        p, u, v = vertex_patch
        r, du, dv = EV.de_casteljau_surf(p.points.astype(F), u, v)
        out["normal"] = EV._auto_normal(r, du, dv)
    return out


def evaluate_curve(maps: dict[int, object], t: np.ndarray) -> dict:
    """The values at the parameters ``t`` of one segment's maps ({type: segment})."""
    out = {}
    for typ, seg in maps.items():
        kind = kind_of(typ)
        if kind is None:
            continue
        val = EV.horner(seg.points.astype(F)[None], _normalized(t, seg.lo, seg.hi))
        # libGLU hands a curve's homogeneous point over undivided (its first three values)
        out[kind] = val[:, :3] if kind == "vertex" else val
    return out


def patch_primitives(ops: list) -> list[tuple[int, np.ndarray]]:
    """The renderer-mode operations of one patch as (mode, domain points) primitives; the
    grid + mesh pair becomes a quad strip per u column, v rising (libGLU's callback order)."""
    prims = []
    grid = None
    for op in ops:
        if op[0] in _PRIMITIVES:
            prims.append((_PRIMITIVES[op[0]], np.array(op[1], dtype=F)))
        elif op[0] == "grid":
            grid = op[1:]
        else:
            nu, u0, u1, nv, v0, v1 = grid
            du = F(F(F(u1) - F(u0)) / F(nu))
            dv = F(F(F(v1) - F(v0)) / F(nv))
            _, i1, i2, j1, j2 = op
            for i in range(i1, i2):
                ua, ub = F(F(u0) + F(i) * du), F(F(u0) + F(i + 1) * du)
                pts = []
                for j in range(j2, j1 - 1, -1):
                    vj = F(F(v0) + F(j) * dv)
                    pts += [(ua, vj), (ub, vj)]
                prims.append((_GL_QUAD_STRIP, np.array(pts, dtype=F)))
    return prims


def curve_points(lo: float, hi: float, nu: int) -> np.ndarray:
    du = F(F(F(hi) - F(lo)) / F(nu))
    return np.array([F(F(lo) + F(i) * du) for i in range(nu + 1)], dtype=F)
