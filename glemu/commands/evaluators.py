"""Evaluators (GL 2.1 specification, section 5.1): maps, grids, and the evaluation itself.

The maps are evaluated in numpy float32, operation for operation as Mesa evaluates them
(src/mesa/math/m_eval.c): the Horner scheme for a point, and for a GL_MAP2_VERTEX point whose
normal GL_AUTO_NORMAL generates, de Casteljau's algorithm for the point and the two partial
derivative directions.  The parameter is mapped to [0, 1] as ``(u - u1) * (1 / (u2 - u1))``.
"""
from __future__ import annotations

import numpy as np

from glemu import _enums as E
from glemu.commands.errors import invalid_enum, invalid_value
from glemu.state.evaluators import MAP1_TARGETS, MAP2_TARGETS, MAX_EVAL_ORDER, Map

F = np.float32
_INV = [F(0.0)] + [F(1.0) / F(i) for i in range(1, MAX_EVAL_ORDER + 1)]

GL_COEFF, GL_ORDER, GL_DOMAIN = 0x0A00, 0x0A01, 0x0A02
_MAP1_VERTEX_3, _MAP1_VERTEX_4 = int(E.GL_MAP1_VERTEX_3), int(E.GL_MAP1_VERTEX_4)
_MAP1_NORMAL, _MAP1_COLOR_4 = int(E.GL_MAP1_NORMAL), int(E.GL_MAP1_COLOR_4)
_MAP1_TEX = [int(getattr(E, f"GL_MAP1_TEXTURE_COORD_{i}")) for i in (4, 3, 2, 1)]
_OFS2 = 0x20  # GL_MAP2_x = GL_MAP1_x + 0x20


# -- glMap1 / glMap2 ----------------------------------------------------------------------------
def _control_points(points, offsets, k: int) -> np.ndarray:
    """Gather k values per control point at the given flat ``offsets`` (the strides applied)."""
    flat = np.asarray(points, dtype=np.float64).ravel().astype(np.float32)
    idx = np.asarray(offsets, dtype=np.int64)[..., None] + np.arange(k)
    if idx.size and idx.max() >= flat.size:
        raise invalid_value("control points outside the array")
    return flat[idx]


def _check_order(name: str, order: int) -> None:
    if order < 1 or order > MAX_EVAL_ORDER:
        raise invalid_value(f"{name}(order {order})")


def _components(name: str, targets: dict[int, int], target: int, strides) -> int:
    k = targets.get(int(target))
    if k is None:
        raise invalid_enum(f"{name}(target 0x{int(target):X})")
    for stride in strides:
        if stride < k:
            raise invalid_value(f"{name}(stride {stride} < {k})")
    return k


def map1(ctx, target: int, u1: float, u2: float, stride: int, order: int, points) -> None:
    """glMap1 (section 5.1), with Mesa's order of checks."""
    if u1 == u2:
        raise invalid_value("glMap1(u1 == u2)")
    _check_order("glMap1", order)
    k = _components("glMap1", MAP1_TARGETS, target, (stride,))
    pts = _control_points(points, np.arange(order) * stride, k)
    ctx.state.maps.maps[int(target)] = Map(pts, float(F(u1)), float(F(u2)))


def map2(ctx, target: int, u1, u2, ustride: int, uorder: int, v1, v2, vstride: int,
         vorder: int, points) -> None:
    """glMap2 (section 5.1), with Mesa's order of checks."""
    if u1 == u2:
        raise invalid_value("glMap2(u1 == u2)")
    if v1 == v2:
        raise invalid_value("glMap2(v1 == v2)")
    _check_order("glMap2", uorder)
    _check_order("glMap2", vorder)
    k = _components("glMap2", MAP2_TARGETS, target, (ustride, vstride))
    offs = np.arange(uorder)[:, None] * ustride + np.arange(vorder)[None, :] * vstride
    pts = _control_points(points, offs, k)
    ctx.state.maps.maps[int(target)] = Map(pts, float(F(u1)), float(F(u2)),
                                           float(F(v1)), float(F(v2)))


def map_grid1(ctx, un: int, u1: float, u2: float) -> None:
    if un < 1:
        raise invalid_value(f"glMapGrid1(un {un})")
    ctx.state.eval.grid1 = (int(un), float(F(u1)), float(F(u2)))


def map_grid2(ctx, un: int, u1, u2, vn: int, v1, v2) -> None:
    if un < 1 or vn < 1:
        raise invalid_value(f"glMapGrid2(un {un}, vn {vn})")
    ctx.state.eval.grid2 = (int(un), float(F(u1)), float(F(u2)), int(vn), float(F(v1)),
                            float(F(v2)))


def get_map(ctx, target: int, query: int) -> list[float]:
    """glGetMap (section 6.1.8): the coefficients, orders or domain, as floats."""
    m = ctx.state.maps.maps.get(int(target))
    if m is None:
        raise invalid_enum(f"glGetMap(target 0x{int(target):X})")
    q = int(query)
    if q == GL_COEFF:
        return [float(x) for x in m.points.ravel()]
    if q == GL_ORDER:
        return [float(n) for n in m.points.shape[:-1]]
    if q == GL_DOMAIN:
        return [m.u1, m.u2] if m.dims == 1 else [m.u1, m.u2, m.v1, m.v2]
    raise invalid_enum(f"glGetMap(query 0x{q:X})")


# -- evaluation ---------------------------------------------------------------------------------
def horner(cp: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Mesa's _math_horner_bezier_curve for n parameters at once: ``cp`` (1 or n, order, dim),
    ``t`` (n,) float32 -> (n, dim) float32."""
    order = cp.shape[1]
    n = t.shape[0]
    if order == 1:
        return np.broadcast_to(cp[:, 0], (n, cp.shape[2])).astype(F)
    t = t[:, None]
    s = F(1.0) - t
    bincoeff = F(order - 1)
    out = s * cp[:, 0] + (bincoeff * t) * cp[:, 1]
    powert = t * t
    for i in range(2, order):
        bincoeff = bincoeff * F(order - i)
        bincoeff = bincoeff * _INV[i]
        out = s * out + (bincoeff * powert) * cp[:, i]
        powert = powert * t
    return out


def horner_surf(cn: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Mesa's _math_horner_bezier_surf: ``cn`` (uorder, vorder, dim) -> (n, dim)."""
    uo, vo, dim = cn.shape
    n = u.shape[0]
    if vo > uo:
        if uo >= 2:  # a curve in u per column j gives the control polygon in v
            cp = horner(cn.reshape(1, uo, vo * dim), u).reshape(n, vo, dim)
            return horner(cp, v)
        return horner(cn[0][None], v)
    if vo > 1:  # a curve in v per row i gives the control polygon in u
        cp = horner(cn.transpose(1, 0, 2).reshape(1, vo, uo * dim), v).reshape(n, uo, dim)
        return horner(cp, u)
    return horner(cn[:, 0][None], u)


def de_casteljau_surf(cn: np.ndarray, u: np.ndarray, v: np.ndarray):
    """Point and (unscaled) partial derivative directions, as _math_de_casteljau_surf: linear
    steps in u then v down to a bilinear patch, then the last bilinear step."""
    uo, vo = cn.shape[:2]
    if uo == 1:
        cn = np.concatenate((cn, cn), axis=0)
    if vo == 1:
        cn = np.concatenate((cn, cn), axis=1)
    us, vs = (F(1.0) - u)[:, None, None, None], (F(1.0) - v)[:, None, None, None]
    uu, vv = u[:, None, None, None], v[:, None, None, None]
    P = np.broadcast_to(cn[None], (u.shape[0],) + cn.shape)
    while P.shape[1] > 2 or P.shape[2] > 2:
        if P.shape[1] > 2:
            P = us * P[:, :-1] + uu * P[:, 1:]
        if P.shape[2] > 2:
            P = vs * P[:, :, :-1] + vv * P[:, :, 1:]
    us, vs, uu, vv = us[:, 0, 0], vs[:, 0, 0], uu[:, 0, 0], vv[:, 0, 0]
    p00, p01, p10, p11 = P[:, 0, 0], P[:, 0, 1], P[:, 1, 0], P[:, 1, 1]
    du = vs * (p10 - p00) + vv * (p11 - p01)
    dv = us * (p01 - p00) + uu * (p11 - p10)
    out = us * (vs * p00 + vv * p01) + uu * (vs * p10 + vv * p11)
    return out, du, dv


def _auto_normal(vertex, du, dv):
    if vertex.shape[1] == 4:
        w = vertex[:, 3:4]
        du = du[:, :3] * w - du[:, 3:4] * vertex[:, :3]
        dv = dv[:, :3] * w - dv[:, 3:4] * vertex[:, :3]
    n = np.stack((du[:, 1] * dv[:, 2] - du[:, 2] * dv[:, 1],
                  du[:, 2] * dv[:, 0] - du[:, 0] * dv[:, 2],
                  du[:, 0] * dv[:, 1] - du[:, 1] * dv[:, 0]), axis=1)
    ln = n[:, 0] * n[:, 0] + n[:, 1] * n[:, 1] + n[:, 2] * n[:, 2]
    with np.errstate(divide="ignore"):
        inv = np.where(ln != 0, F(1.0) / np.sqrt(ln), F(1.0)).astype(F)
    return n * inv[:, None]


def _pad4(a: np.ndarray, default=(0.0, 0.0, 0.0, 1.0)) -> np.ndarray:
    out = np.empty((a.shape[0], 4), dtype=F)
    out[:] = default
    out[:, :a.shape[1]] = a
    return out


def _param(m: Map, t, which: str) -> np.ndarray:
    t1, t2 = (m.u1, m.u2) if which == "u" else (m.v1, m.v2)
    d = F(1.0) / (F(t2) - F(t1))
    return (np.asarray(t, dtype=F) - F(t1)) * d


def _active(ctx, offset: int) -> dict[str, int]:
    """The maps evaluation uses (section 5.1: the highest-dimension vertex and texture map)."""
    en = ctx.state.eval.enabled
    act = {}
    for t in _MAP1_TEX:
        if en[t + offset]:
            act["tex"] = t + offset
            break
    if en[_MAP1_COLOR_4 + offset]:
        act["color"] = _MAP1_COLOR_4 + offset
    if en[_MAP1_NORMAL + offset]:
        act["normal"] = _MAP1_NORMAL + offset
    if en[_MAP1_VERTEX_4 + offset]:
        act["vertex"] = _MAP1_VERTEX_4 + offset
    elif en[_MAP1_VERTEX_3 + offset]:
        act["vertex"] = _MAP1_VERTEX_3 + offset
    return act


def has_vertex_map(ctx, dims: int) -> bool:
    return "vertex" in _active(ctx, 0 if dims == 1 else _OFS2)


def evaluate1(ctx, u) -> dict[str, np.ndarray]:
    """EvalCoord1 at the parameters ``u``: {"vertex": (n,4), "normal": (n,3), "color": (n,4),
    "tex": (n,4)} for the enabled maps (a GL_MAP1_INDEX map has no effect in RGBA mode)."""
    u = np.atleast_1d(np.asarray(u, dtype=F))
    maps = ctx.state.maps.maps
    out = {}
    for kind, target in _active(ctx, 0).items():
        m = maps[target]
        r = horner(m.points[None], _param(m, u, "u"))
        out[kind] = r if kind == "normal" else _pad4(r)
    return out


def evaluate2(ctx, u, v) -> dict[str, np.ndarray]:
    """EvalCoord2 at the parameter pairs (u, v), as :func:`evaluate1`; with GL_AUTO_NORMAL the
    normal is cross(dP/du, dP/dv) normalized (section 5.1), replacing a GL_MAP2_NORMAL map."""
    u = np.atleast_1d(np.asarray(u, dtype=F))
    v = np.atleast_1d(np.asarray(v, dtype=F))
    maps = ctx.state.maps.maps
    out = {}
    for kind, target in _active(ctx, _OFS2).items():
        m = maps[target]
        uu, vv = _param(m, u, "u"), _param(m, v, "v")
        if kind == "vertex" and ctx.state.eval.auto_normal:
            r, du, dv = de_casteljau_surf(m.points, uu, vv)
            out["normal"] = _auto_normal(r, du, dv)
        else:
            r = horner_surf(m.points, uu, vv)
        out[kind] = r if kind == "normal" else _pad4(r)
    return out


# -- grids (glEvalMesh, glEvalPoint) ---------------------------------------------------------------
def grid_values(start: float, step, i1: int, i2: int) -> np.ndarray:
    """Mesa's grid parameters: ``t = t1 + i1 * dt``, then ``t += dt`` per point, in float."""
    n = max(i2 - i1 + 1, 0)
    out = np.empty(n, dtype=F)
    t = F(start) + F(i1) * F(step)
    for i in range(n):
        out[i] = t
        t = F(t + F(step))
    return out


def grid1_step(ctx):
    un, u1, u2 = ctx.state.eval.grid1
    return u1, (F(u2) - F(u1)) / F(un), un, u2


def grid2_steps(ctx):
    un, u1, u2, vn, v1, v2 = ctx.state.eval.grid2
    return (u1, (F(u2) - F(u1)) / F(un)), (v1, (F(v2) - F(v1)) / F(vn))
