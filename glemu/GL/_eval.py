"""Evaluator commands (GL 2.1 specification, section 5.1), with PyOpenGL's signatures.

glEvalCoord issues what the equivalent glNormal / glColor / glTexCoord / glVertex calls would
record, except that (as the spec says, and as Mesa restores them) the evaluated values do not
become the current values.  glEvalMesh and glEvalPoint are defined by the spec in terms of
glBegin / glEvalCoord / glEnd and are emitted that way; glEvalMesh follows Mesa's loops (grid
parameters accumulated in float, GL_FILL as one GL_TRIANGLE_STRIP per row).

Display lists: glEvalMesh and glEvalPoint outside glBegin are compiled as commands and
evaluated when the list is executed.  glEvalCoord (and glEvalPoint inside glBegin) is
evaluated when compiled, with the maps current then; Mesa evaluates it at execution, which
differs only where a list is executed under other maps than it was compiled under.
"""
from __future__ import annotations

import numpy as np

from glemu.commands import evaluators as EV
from glemu.commands.errors import GL_INVALID_ENUM, GL_INVALID_OPERATION
from glemu.context import RECORDER
from glemu.geometry.immediate import REC_STRIDE
from glemu.GL import _immediate as IM
from glemu.GL._immediate import _ctx

_rec = RECORDER
_GL_POINT, _GL_LINE, _GL_FILL = 0x1B00, 0x1B01, 0x1B02
_GL_POINTS, _GL_LINE_STRIP, _GL_TRIANGLE_STRIP = 0, 3, 5


# -- maps ------------------------------------------------------------------------------------------
def _map1(name, dtype):
    def glMap1(target, u1, u2, points):
        """PyOpenGL's glMap1(target, u1, u2, points[order][stride]): order and stride from
        the array's first two dimensions."""
        arr = np.asarray(points, dtype=dtype)
        if arr.ndim < 2:
            raise IndexError("glMap1 takes a points[order][stride] array")
        return _ctx().call(name, EV.map1, target, float(u1), float(u2), int(arr.shape[1]),
                           int(arr.shape[0]), arr)
    glMap1.__name__ = name
    return glMap1


def _map2(name, dtype):
    def glMap2(target, u1, u2, v1, v2, points):
        """PyOpenGL's glMap2(target, u1, u2, v1, v2, points[uorder][vorder][vstride]):
        ustride = vstride * vorder."""
        arr = np.asarray(points, dtype=dtype)
        if arr.ndim < 3:
            raise ValueError("glMap2 takes a points[uorder][vorder][vstride] array")
        uorder, vorder, vstride = (int(n) for n in arr.shape[:3])
        return _ctx().call(name, EV.map2, target, float(u1), float(u2), vstride * vorder,
                           uorder, float(v1), float(v2), vstride, vorder, arr)
    glMap2.__name__ = name
    return glMap2


glMap1f = _map1("glMap1f", np.float32)
glMap1d = _map1("glMap1d", np.float64)
glMap2f = _map2("glMap2f", np.float32)
glMap2d = _map2("glMap2d", np.float64)


def glMapGrid1f(un, u1, u2):
    return _ctx().call("glMapGrid1f", EV.map_grid1, int(un), float(u1), float(u2))


def glMapGrid2f(un, u1, u2, vn, v1, v2):
    return _ctx().call("glMapGrid2f", EV.map_grid2, int(un), float(u1), float(u2), int(vn),
                       float(v1), float(v2))


glMapGrid1d = glMapGrid1f
glMapGrid2d = glMapGrid2f


def _get_map(name, dtype, conv):
    def glGetMap(target, query, v=None):
        """glGetMap*v(target, query[, v]): the values as an array (also written into ``v``
        when one is passed, as PyOpenGL's raw binding requires)."""
        vals = _ctx().call(name, EV.get_map, target, query, compiled=False)
        if vals is None:
            return None
        out = np.array([conv(x) for x in vals], dtype=dtype)
        if v is not None:
            np.asarray(v).reshape(-1)[:out.size] = out
        return out
    glGetMap.__name__ = name
    return glGetMap


def _iround(x: float) -> int:
    return int(np.floor(x + 0.5)) if x >= 0 else -int(np.floor(0.5 - x))


glGetMapfv = _get_map("glGetMapfv", np.float32, float)
glGetMapdv = _get_map("glGetMapdv", np.float64, float)
glGetMapiv = _get_map("glGetMapiv", np.int32, _iround)


# -- evaluation into the immediate-mode recorder -----------------------------------------------------
def _emit(ev: dict) -> None:
    """Record the evaluated vertices (inside glBegin) as the equivalent glNormal / glColor /
    glTexCoord / glVertex calls would, then put back the attributes that were current."""
    pos = ev.get("vertex")
    if pos is None or not _rec.active:
        return  # no vertex map: no vertex (section 5.1); outside glBegin a vertex is ignored
    verts = _rec.verts
    n = pos.shape[0]
    base = len(verts)
    at = np.arange(base, base + REC_STRIDE * n, REC_STRIDE, dtype=np.float64)[:, None]
    restore = []
    # colour and texture events are flat: the float count of ``verts`` at the call, then the
    # values; the normal is recorded with each vertex (the current one where no map gives it)
    for kind, events, last in (("color", _rec.color_ev, _rec.last_color),
                               ("tex", _rec.tex_ev, _rec.last_tex)):
        a = ev.get(kind)
        if a is not None:
            restore.append((events, last()))
            events.extend(np.hstack((at, a.reshape(n, -1))).ravel().tolist())
    normals = ev.get("normal")
    if normals is None:
        normals = np.broadcast_to(np.asarray(_rec.normal[0], dtype=np.float64), (n, 3))
    verts.extend(np.hstack((pos.reshape(n, 4), normals.reshape(n, 3))).ravel().tolist())
    end = len(verts)
    for events, prev in restore:
        events.extend((end, *prev))


def glEvalCoord1f(u):
    _emit(EV.evaluate1(_ctx(), u))


def glEvalCoord2f(u, v):
    _emit(EV.evaluate2(_ctx(), u, v))


def glEvalCoord1fv(u):
    glEvalCoord1f(u[0])


def glEvalCoord2fv(uv):
    glEvalCoord2f(uv[0], uv[1])


glEvalCoord1d = glEvalCoord1f
glEvalCoord2d = glEvalCoord2f
glEvalCoord1dv = glEvalCoord1fv
glEvalCoord2dv = glEvalCoord2fv


def _uncompiled(ctx, body) -> None:
    """Run ``body`` as immediate mode even while a list is compiled (a compiled glEvalMesh
    executing under GL_COMPILE_AND_EXECUTE must not also add its geometry to the list)."""
    saved = ctx.compiling
    if saved is None:
        return body()
    ctx.compiling = None
    try:
        body()
        ctx.flush()
    finally:
        ctx.compiling = saved


def _strip(mode: int, ev: dict) -> None:
    IM.glBegin(mode)
    _emit(ev)
    IM.glEnd()


def _mesh1(ctx, mode: int, i1: int, i2: int) -> None:
    if not EV.has_vertex_map(ctx, 1):
        return  # Mesa: no effect without a vertex map
    u1, du, _un, _u2 = EV.grid1_step(ctx)
    u = EV.grid_values(u1, du, i1, i2)
    prim = _GL_POINTS if mode == _GL_POINT else _GL_LINE_STRIP
    _uncompiled(ctx, lambda: _strip(prim, EV.evaluate1(ctx, u)))


def _mesh2(ctx, mode: int, i1: int, i2: int, j1: int, j2: int) -> None:
    if not EV.has_vertex_map(ctx, 2):
        return
    (u1, du), (v1, dv) = EV.grid2_steps(ctx)
    us = EV.grid_values(u1, du, i1, i2)
    vs = EV.grid_values(v1, dv, j1, j2)

    def body():
        if mode == _GL_POINT:
            uu, vv = np.meshgrid(us, vs)
            _strip(_GL_POINTS, EV.evaluate2(ctx, uu.ravel(), vv.ravel()))
        elif mode == _GL_LINE:
            for v in vs:
                _strip(_GL_LINE_STRIP, EV.evaluate2(ctx, us, np.full_like(us, v)))
            for u in us:
                _strip(_GL_LINE_STRIP, EV.evaluate2(ctx, np.full_like(vs, u), vs))
        else:
            for j in range(len(vs) - 1):
                v, v_next = vs[j], np.float32(vs[j] + dv)  # Mesa: (u, v) then (u, v + dv)
                uu = np.repeat(us, 2)
                vv = np.tile(np.array([v, v_next], dtype=np.float32), len(us))
                _strip(_GL_TRIANGLE_STRIP, EV.evaluate2(ctx, uu, vv))

    _uncompiled(ctx, body)


def glEvalMesh1(mode, i1, i2):
    ctx = _ctx()
    m = int(mode)
    if m not in (_GL_POINT, _GL_LINE):
        if _rec.active:
            return ctx.set_error(GL_INVALID_OPERATION, "glEvalMesh1", (mode, i1, i2))
        return ctx.set_error(GL_INVALID_ENUM, "glEvalMesh1", (mode, i1, i2), f"mode 0x{m:X}")
    return ctx.call("glEvalMesh1", _mesh1, m, int(i1), int(i2))


def glEvalMesh2(mode, i1, i2, j1, j2):
    ctx = _ctx()
    m = int(mode)
    if m not in (_GL_POINT, _GL_LINE, _GL_FILL):
        if _rec.active:
            return ctx.set_error(GL_INVALID_OPERATION, "glEvalMesh2", (mode, i1, i2, j1, j2))
        return ctx.set_error(GL_INVALID_ENUM, "glEvalMesh2", (mode, i1, i2, j1, j2),
                             f"mode 0x{m:X}")
    return ctx.call("glEvalMesh2", _mesh2, m, int(i1), int(i2), int(j1), int(j2))


def _point1(ctx, i: int) -> None:
    u1, du, _un, _u2 = EV.grid1_step(ctx)
    u = np.float32(np.float32(i) * du + np.float32(u1))
    _emit(EV.evaluate1(ctx, u))


def _point2(ctx, i: int, j: int) -> None:
    (u1, du), (v1, dv) = EV.grid2_steps(ctx)
    u = np.float32(np.float32(i) * du + np.float32(u1))
    v = np.float32(np.float32(j) * dv + np.float32(v1))
    _emit(EV.evaluate2(ctx, u, v))


def glEvalPoint1(i):
    """glEvalPoint1 (section 5.1): EvalCoord1 at the grid point i (u = i * du + u1, as Mesa);
    legal between glBegin and glEnd like glEvalCoord."""
    _point1(_ctx(), int(i))


def glEvalPoint2(i, j):
    _point2(_ctx(), int(i), int(j))


__all__ = [n for n in dir() if n.startswith("gl")]
