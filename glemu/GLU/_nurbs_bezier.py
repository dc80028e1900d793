"""NURBS knot vectors and their Bezier decomposition (GLU 1.3 specification, section 7.3:
a NURBS curve or surface is "converted" to the piecewise Bezier form that the GL evaluators
draw, one Bezier segment or patch per non-empty knot interval).

Pure numpy, no GL.  Values are computed in float64 and handed on as float32, the precision of
libGLU's ``REAL``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: libGLU's largest supported order (MAXORDER); gluNurbsCurve/Surface of a higher order is
#: GLU_NURBS_ERROR1 ("spline order un-supported").
MAX_ORDER = 8


class KnotError(ValueError):
    """A knot vector libGLU rejects; ``code`` is the GLU_NURBS_ERRORn number (1 ..)."""

    def __init__(self, code: int, message: str) -> None:
        super().__init__(message)
        self.code = code


#: libGLU's knot comparison tolerance: knots closer than this are one knot (TOLERANCE).
KNOT_TOLERANCE = 1.0e-5


def check_knots(knots: np.ndarray, order: int) -> None:
    """The knot vector rules of GLU 1.3 section 7.3 in libGLU's order, with its error numbers:
    order 1 .. MAX_ORDER (error 1), at least 2 * order knots (2), a valid range
    knots[order-1] .. knots[n-order] longer than the knot tolerance (3), non-decreasing (4), no
    multiplicity above the order (5)."""
    n = len(knots)
    k = [float(x) for x in knots]
    if order < 1 or order > MAX_ORDER:
        raise KnotError(1, f"order {order} is not 1 .. {MAX_ORDER}")
    if n < 2 * order:
        raise KnotError(2, f"{n} knots for order {order}")
    if k[n - order] - k[order - 1] < KNOT_TOLERANCE:
        raise KnotError(3, "valid knot range is empty")
    if any(b < a for a, b in zip(k[:-1], k[1:])):
        raise KnotError(4, "decreasing knot sequence")
    run = 1
    for a, b in zip(k[:-1], k[1:]):
        run = run + 1 if b - a < KNOT_TOLERANCE else 1
        if run > order:
            raise KnotError(5, "knot multiplicity greater than order")


def breakpoints(knots: np.ndarray, order: int) -> np.ndarray:
    """The distinct knot values of the valid range knots[order-1] .. knots[n-order] (the ends
    of the Bezier pieces), as float32."""
    k = np.asarray(knots, dtype=np.float32)
    inner = k[order - 1:len(k) - order + 1]
    return np.unique(inner)


def _blossom(t: list[float], p: np.ndarray, order: int, span: int, args) -> np.ndarray:
    """The blossom of the B-spline piece on knot span ``span`` at ``args`` (order - 1
    parameters): de Boor's recurrence with one argument per level."""
    d = [p[span - order + 1 + r].copy() for r in range(order)]
    for r in range(1, order):
        u = args[r - 1]
        for j in range(order - 1, r - 1, -1):
            i = span - order + 1 + j
            den = t[i + order - r] - t[i]
            a = (u - t[i]) / den if den != 0.0 else 0.0
            d[j] = (1.0 - a) * d[j - 1] + a * d[j]
    return d[order - 1]


def decompose(knots: np.ndarray, order: int, cpts: np.ndarray) -> list[np.ndarray]:
    """The Bezier control points (order, ...) of each knot interval [a, b] of the valid range,
    in increasing parameter order, along axis 0 of ``cpts`` (n, ...): the blossom values
    P(a, .., a, b, .., b) (knot insertion to full multiplicity, in closed form)."""
    t = [float(x) for x in np.asarray(knots, dtype=np.float32)]
    p = np.asarray(cpts, dtype=np.float64)
    n = p.shape[0]
    bps = [float(x) for x in breakpoints(knots, order)]
    out = []
    for a, b in zip(bps[:-1], bps[1:]):
        span = max(i for i in range(order - 1, n) if t[i] <= a)
        pts = [_blossom(t, p, order, span, [a] * (order - 1 - j) + [b] * j)
               for j in range(order)]
        out.append(np.array(pts, dtype=np.float64))
    return out


@dataclass
class BezierCurve:
    lo: float
    hi: float
    points: np.ndarray  # (order, dim) float32


@dataclass
class BezierPatch:
    s_lo: float
    s_hi: float
    t_lo: float
    t_hi: float
    points: np.ndarray  # (sorder, torder, dim) float32


def curve_pieces(knots: np.ndarray, order: int, cpts: np.ndarray) -> list[BezierCurve]:
    """The Bezier segments of a NURBS curve (cpts: (n, dim))."""
    bps = breakpoints(knots, order)
    segs = decompose(knots, order, cpts)
    return [BezierCurve(float(bps[i]), float(bps[i + 1]), segs[i].astype(np.float32))
            for i in range(len(segs))]


def surface_pieces(sknots, tknots, sorder: int, torder: int,
                   cpts: np.ndarray) -> list[list[BezierPatch]]:
    """The Bezier patches of a NURBS surface (cpts: (ns, nt, dim)), as [s interval][t
    interval]."""
    sb, tb = breakpoints(sknots, sorder), breakpoints(tknots, torder)
    cp = np.asarray(cpts, dtype=np.float64)
    # decompose along s for the whole (ns, nt*dim) array, then each piece along t
    ns, nt, dim = cp.shape
    s_segs = decompose(sknots, sorder, cp.reshape(ns, nt * dim))
    rows = []
    for i, seg in enumerate(s_segs):
        seg = seg.reshape(sorder, nt, dim).transpose(1, 0, 2).reshape(nt, sorder * dim)
        t_segs = decompose(tknots, torder, seg)
        row = []
        for j, tseg in enumerate(t_segs):
            pts = tseg.reshape(torder, sorder, dim).transpose(1, 0, 2)
            row.append(BezierPatch(float(sb[i]), float(sb[i + 1]), float(tb[j]),
                                   float(tb[j + 1]), pts.astype(np.float32)))
        rows.append(row)
    return rows
