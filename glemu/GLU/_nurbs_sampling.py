"""How many samples libGLU takes of a Bezier segment or patch (GLU 1.3 specification,
section 7.6, GLU_SAMPLING_METHOD), and its culling test (GLU_CULLING).

The rules are those of the SGI sample implementation that Mesa's libGLU is:

* GLU_PATH_LENGTH / GLU_OBJECT_PATH_LENGTH: the control points are taken to sampling space
  (window pixels from the modelview, projection and viewport - x and y only, or object space);
  the largest first partial derivative of the Bezier form over the patch, ``m``, gives a step of
  ``tolerance / (2 m)`` for surfaces and ``tolerance / m`` for curves, and the largest
  derivative along each edge the step along that edge (its "side step");
* GLU_PARAMETRIC_ERROR / GLU_OBJECT_PARAMETRIC_ERROR: the same from the second partials;
* GLU_DOMAIN_DISTANCE: GLU_U_STEP / GLU_V_STEP samples per unit of parameter.

Steps are in parameter units and are never larger than the piece.  Values are float32 (libGLU's
``REAL``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

F = np.float32

# libGLU's internal sampling methods (nurbsconsts.h's N_* values are not needed, only kinds)
PATH_LENGTH, PARAMETRIC_ERROR, DOMAIN_DISTANCE, OBJECT_PATH, OBJECT_PARAMETRIC = range(5)


@dataclass
class Mapdesc:
    """The sampling properties of the vertex map (libGLU keeps one per map type; only the
    vertex maps sample)."""

    method: int = PATH_LENGTH
    pixel_tolerance: float = 50.0
    error_tolerance: float = 0.5
    s_steps: float = 100.0
    t_steps: float = 100.0
    culling: bool = False
    smat: np.ndarray | None = None  # 4x4 row-vector sampling matrix
    cmat: np.ndarray | None = None  # 4x4 row-vector culling matrix


def sampling_matrix(vmat: np.ndarray, viewport) -> np.ndarray:
    """libGLU's sampling matrix: modelview x projection (row-vector form), x and y scaled to
    half the viewport size in pixels, z dropped."""
    s = np.array(vmat, dtype=F).copy()
    s[:, 0] = s[:, 0] * F(0.5 * float(viewport[2]))
    s[:, 1] = s[:, 1] * F(0.5 * float(viewport[3]))
    s[:, 2] = 0.0
    return s


def transform(mat: np.ndarray, pts: np.ndarray, rational: bool) -> np.ndarray:
    """Control points (..., 3 or 4) to homogeneous sampling or culling space (..., 4): row
    vectors times ``mat``; a non-rational point has w = 1."""
    p = np.asarray(pts, dtype=np.float64)
    m = np.asarray(mat, dtype=np.float64)
    if not rational:
        p = np.concatenate([p[..., :3], np.ones(p.shape[:-1] + (1,))], axis=-1)
    return (p @ m).astype(F)


def project(h: np.ndarray) -> np.ndarray | None:
    """Homogeneous to inhomogeneous points; None when the w's differ in sign (the control
    points cross infinity)."""
    w = h[..., 3]
    s = np.sign(w.flat[0])
    if np.any(np.sign(w) != s):
        return None
    return (h[..., :3] / w[..., None]).astype(F)


def _partial(p: np.ndarray, sp: int, tp: int, srange: float, trange: float):
    """Largest magnitude of the (sp, tp) partial of the Bezier patch ``p`` (nr, nc, 3) over
    its control net, and the largest along the first / last column (``cols``) and the first /
    last row (``rows``)."""
    d = p.astype(F)
    for _ in range(sp):
        d = (d[1:] - d[:-1]).astype(F)
    for _ in range(tp):
        d = (d[:, 1:] - d[:, :-1]).astype(F)
    mag = np.sum(d.astype(F) * d.astype(F), axis=-1, dtype=F)
    nr, nc = p.shape[:2]
    fac = 1.0
    for s in range(nr - 1, nr - 1 - sp, -1):
        fac *= s * (1.0 / float(srange))
    for t in range(nc - 1, nc - 1 - tp, -1):
        fac *= t * (1.0 / float(trange))
    fac = float(F(fac))
    if mag.size == 0:  # an order too low for this partial: it is zero
        return 0.0, (0.0, 0.0), (0.0, 0.0)

    def norm(m) -> float:
        return float(F(fac * math.sqrt(float(m.max()))))

    return norm(mag), (norm(mag[:, 0]), norm(mag[:, -1])), (norm(mag[0, :]), norm(mag[-1, :]))


@dataclass
class Steps:
    """Per parameter direction: the interior step, the steps along its two edges (the
    t = lo / t = hi edges for s; s = lo / s = hi for t), and the smallest step allowed."""

    s: float
    t: float
    s_side: tuple[float, float]
    t_side: tuple[float, float]
    s_min: float = 0.0
    t_min: float = 0.0


def _uniform(count: float, rng: float) -> tuple[float, float]:
    step = float(F(rng / count)) if count >= 1.0 else rng
    return abs(step), abs(step)


def patch_steps(md: Mapdesc, pts: np.ndarray, rational: bool, srange: float,
                trange: float) -> Steps:
    """Patch::getstepsize: the steps for one Bezier patch (pts: (sorder, torder, dim))."""
    srange, trange = float(F(srange)), float(F(trange))
    if md.method == DOMAIN_DISTANCE:
        s, s_min = _uniform(md.s_steps * srange, srange)
        t, t_min = _uniform(md.t_steps * trange, trange)
        return Steps(s, t, (s, s), (t, t), s_min, t_min)
    proj = project(transform(md.smat, pts, rational))
    if proj is None:
        s, s_min = _uniform(md.s_steps, srange)
        t, t_min = _uniform(md.t_steps, trange)
        return Steps(s, t, (s, s), (t, t), s_min, t_min)
    s_min = float(F(srange / md.s_steps)) if md.s_steps > 0 else 0.0
    t_min = float(F(trange / md.t_steps)) if md.t_steps > 0 else 0.0
    if md.method in (PATH_LENGTH, OBJECT_PATH):
        t1 = float(F(md.pixel_tolerance))
        ms, msv, _ = _partial(proj, 1, 0, srange, trange)
        mt, _, mtv = _partial(proj, 0, 1, srange, trange)

        def side(v: float, rng: float) -> float:
            return float(F(t1 / v)) if v * rng > t1 else rng

        if ms != 0.0 and mt != 0.0:
            ds, dt = float(F(t1 / (2.0 * ms))), float(F(t1 / (2.0 * mt)))
            s, t = min(ds, srange), min(dt, trange)
        elif ms != 0.0:
            s = float(F(t1 / ms)) if t1 < ms * srange else srange
            return Steps(s, trange, (side(msv[0], srange), side(msv[1], srange)),
                         (trange, trange), s_min, t_min)
        elif mt != 0.0:
            t = float(F(t1 / mt)) if t1 < mt * trange else trange
            return Steps(srange, t, (srange, srange),
                         (side(mtv[0], trange), side(mtv[1], trange)), s_min, t_min)
        else:
            return Steps(srange, trange, (srange, srange), (trange, trange), s_min, t_min)
        return Steps(s, t, (side(msv[0], srange), side(msv[1], srange)),
                     (side(mtv[0], trange), side(mtv[1], trange)), s_min, t_min)
    # parametric error
    t2 = float(F(md.error_tolerance))
    ss, ssv, _ = _partial(proj, 2, 0, srange, trange)
    st, _, _ = _partial(proj, 1, 1, srange, trange)
    tt, _, ttv = _partial(proj, 0, 2, srange, trange)
    sq = lambda x: float(F(math.sqrt(x)))  # noqa: E731

    def sides(v, rng):
        cutoff = 2.0 * t2 / (rng * rng)
        return tuple(sq(2.0 * t2 / x) if x > cutoff else rng for x in v)

    if ss != 0.0 and tt != 0.0:
        ttq, ssq = sq(ss), sq(tt)
        ds = sq(4 * t2 * ttq / (ss * ttq + st * ssq))
        dt = sq(4 * t2 * ssq / (tt * ssq + st * ttq))
        return Steps(min(ds, srange), min(dt, trange), sides(ssv, srange), sides(ttv, trange),
                     s_min, t_min)
    if ss != 0.0:
        x = trange * st
        ds = float(F((math.sqrt(x * x + 8.0 * t2 * ss) - x) / ss))
        return Steps(min(ds, srange), trange, sides(ssv, srange), (trange, trange),
                     s_min, t_min)
    if tt != 0.0:
        x = srange * st
        dt = float(F((math.sqrt(x * x + 8.0 * t2 * tt) - x) / tt))
        return Steps(srange, min(dt, trange), (srange, srange), sides(ttv, trange),
                     s_min, t_min)
    if 4.0 * t2 > st * srange * trange:
        return Steps(srange, trange, (srange, srange), (trange, trange), s_min, t_min)
    area = 4.0 * t2 / st
    ds, dt = sq(area * srange / trange), sq(area * trange / srange)
    return Steps(min(ds, srange), min(dt, trange), (srange, srange), (trange, trange),
                 s_min, t_min)


def curve_step(md: Mapdesc, pts: np.ndarray, rational: bool, rng: float) -> tuple[float, float]:
    """Curve::getstepsize: (step, smallest step) for one Bezier segment (pts: (order, dim))."""
    rng = float(F(rng))
    if md.method == DOMAIN_DISTANCE:
        return _uniform(md.s_steps * rng, rng)
    proj = project(transform(md.smat, pts, rational))
    if proj is None or md.method not in (PATH_LENGTH, PARAMETRIC_ERROR):
        # libGLU's curves sample the object-space methods at GLU_U_STEP per segment
        return _uniform(md.s_steps, rng)
    t = float(F(md.pixel_tolerance))
    smin = float(F(rng / md.s_steps)) if md.s_steps > 0 else 0.0
    p = proj[:, None, :]
    if md.method == PARAMETRIC_ERROR:
        # libGLU's curves take the sampling (pixel) tolerance for the parametric error too
        d, _, _ = _partial(p, 2, 0, rng, 1.0)
        return (float(F(math.sqrt(8.0 * t / d))) if d > 0.0 else rng), smin
    d, _, _ = _partial(p, 1, 0, rng, 1.0)
    return (float(F(t / d)) if d > 0.0 else rng), smin


def culled(md: Mapdesc, pts: np.ndarray, rational: bool) -> bool:
    """Mapdesc::cullCheck: True (trivially rejected) when every control point, in clip
    coordinates, lies outside one and the same clip plane."""
    if not md.culling:
        return False
    h = transform(md.cmat, pts, rational).reshape(-1, 4).astype(np.float64)
    inside_any = np.zeros(6, dtype=bool)
    for x, y, z, w in h:
        if w == 0.0:
            return False
        if w > 0.0:
            bits = (x >= -w, x <= w, y >= -w, y <= w, z >= -w, z <= w)
        else:
            bits = (x >= w, x <= -w, y >= w, y <= -w, z >= w, z <= -w)
        inside_any |= np.array(bits)
    return not inside_any.all()
