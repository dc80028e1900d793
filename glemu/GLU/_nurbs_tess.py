"""The domain tessellation of one untrimmed Bezier patch, as libGLU's OpenGL backend issues
it (GLU 1.3 specification, section 7.6: the sampling method sets the density; the pattern is
the sample implementation's).

The patch's rectangle is bounded by four piecewise-linear edges, each sampled at its own
"side step"; its interior by a grid at the interior steps.  The grid is drawn by the GL
evaluator mesh (glMapGrid2 + glEvalMesh2) and the band between grid and edges by triangle fans
of glEvalCoord2 points; a patch too thin for an interior grid is filled from its edges alone.

Everything is float32 arithmetic, accumulated as libGLU accumulates it, so the parameter values
handed to glEvalCoord2f are the same bits.  The result is a list of operations:
``("fan", [(u, v), ...])``, ``("qstrip", [...])``, ``("grid", nu, u0, u1, nv, v0, v1)``,
``("mesh", i1, i2, j1, j2)``.
"""
from __future__ import annotations

import numpy as np

F = np.float32
Pt = tuple  # (u, v) float32 pair


def _nsteps(large, small, rate) -> int:
    return max(1, 1 + int(F(F(large) - F(small)) / F(rate)))


def _edge(fixed, a, b, rate, along_u: bool, fill_from_end: bool) -> list[Pt]:
    """One edge from parameter ``a`` to ``b`` at ``fixed``: libGLU's pwl_bottom / pwl_right
    (accumulated from ``a``) and pwl_top / pwl_left (accumulated from ``b`` backwards)."""
    lo, hi = (b, a) if fill_from_end else (a, b)
    n = _nsteps(hi, lo, rate)
    step = F(F(F(hi) - F(lo)) / F(n))
    vals = [F(0)] * (n + 1)
    if fill_from_end:
        x = F(b)
        for i in range(n, 0, -1):
            vals[i] = x
            x = F(x + step)
        vals[0] = F(a)
    else:
        x = F(a)
        for i in range(n):
            vals[i] = x
            x = F(x + step)
        vals[n] = F(b)
    f = F(fixed)
    return [(v, f) if along_u else (f, v) for v in vals]


def border(s0, s1, t0, t1, s_side, t_side) -> dict[str, list[Pt]]:
    """The four edges of the patch [s0, s1] x [t0, t1], counter-clockwise: bottom (t = t0,
    s rising, at the s step of that edge), right, top (s falling), left (t falling)."""
    return {
        "bot": _edge(t0, s0, s1, s_side[0], True, False),
        "right": _edge(s1, t0, t1, t_side[1], False, False),
        "top": _edge(t1, s1, s0, s_side[1], True, True),
        "left": _edge(s0, t1, t0, t_side[0], False, True),
    }


# -- strips between a grid line and an edge (OpenGLSurfaceEvaluator::evalUStrip/evalVStrip) --
def _strip(n_a, a_fixed, a_vals, n_b, b_fixed, b_vals, pt) -> list:
    """Fans joining the sample row ``a`` (above / left) to the row ``b``, scanning in
    increasing parameter; ``pt(value, fixed)`` makes the domain point."""
    ops = []
    if a_vals[0] <= b_vals[0]:
        i, j, most = 1, 0, pt(a_vals[0], a_fixed)
    else:
        i, j, most = 0, 1, pt(b_vals[0], b_fixed)
    while True:
        if i >= n_a:
            if j < n_b - 1:
                ops.append(("fan", [most] + [pt(b_vals[k], b_fixed) for k in range(j, n_b)]))
            break
        if j >= n_b:
            if i < n_a - 1:
                ops.append(("fan", [most] + [pt(a_vals[k], a_fixed)
                                             for k in range(n_a - 1, i - 1, -1)]))
            break
        if a_vals[i] <= b_vals[j]:
            k = i
            while k < n_a and not a_vals[k] > b_vals[j]:
                k += 1
            k -= 1
            ops.append(("fan", [pt(b_vals[j], b_fixed)]
                        + [pt(a_vals[m], a_fixed) for m in range(k, i - 1, -1)] + [most]))
            i = k + 1
            most = pt(a_vals[k], a_fixed)
        else:
            fan = [pt(a_vals[i], a_fixed), most]
            k = j
            while k < n_b and not b_vals[k] >= a_vals[i]:
                fan.append(pt(b_vals[k], b_fixed))
                k += 1
            ops.append(("fan", fan))
            j = k
            most = pt(b_vals[j - 1], b_fixed)
    return ops


def _ustrip(n_up, v_up, up, n_lo, v_lo, lo) -> list:
    return _strip(n_up, v_up, up, n_lo, v_lo, lo, lambda u, v: (u, v))


def _vstrip(n_l, u_l, left, n_r, u_r, right) -> list:
    return _strip(n_l, u_l, left, n_r, u_r, right, lambda v, u: (u, v))


def _rect_gen(arcs, n_u: int, n_v: int) -> list:
    """triangulateRectGen: an interior grid of n_u x n_v lines, stitched to the four edges."""
    top, bot, left, right = arcs["top"], arcs["bot"], arcs["left"], arcs["right"]
    du = F(F(right[0][0] - left[0][0]) / F(n_u + 1))
    dv = F(F(top[0][1] - bot[0][1]) / F(n_v + 1))
    u_val, x = [], F(left[0][0] + du)
    for _ in range(n_u):
        u_val.append(x)
        x = F(x + du)
    v_val, x = [], F(bot[0][1] + dv)
    for _ in range(n_v):
        v_val.append(x)
        x = F(x + dv)
    ops = []
    ops += _ustrip(len(top), top[0][1], [p[0] for p in reversed(top)], n_u, v_val[-1], u_val)
    ops += _ustrip(n_u, v_val[0], u_val, len(bot), bot[0][1], [p[0] for p in bot])
    ops += _vstrip(len(left), left[0][0], [p[1] for p in reversed(left)], n_v, u_val[0],
                   v_val)
    ops += _vstrip(n_v, u_val[-1], v_val, len(right), right[0][0], [p[1] for p in right])
    if n_u > 1 and n_v > 1:
        ops.append(("grid", n_u - 1, u_val[0], u_val[-1], n_v - 1, v_val[-1], v_val[0]))
        ops.append(("mesh", 0, n_u - 1, 0, n_v - 1))
    return ops


def _rect_aux(top, bot, left, right) -> list:
    """triangulateRectAux: a rectangle from its four edges alone (no interior samples)."""
    ops = []
    if len(top) == 2:
        ops.append(("fan", [top[0]] + left + bot[1:len(bot) - 1]))
        ops.append(("fan", [bot[-2]] + right))
        return ops
    if len(bot) == 2:
        ops.append(("fan", [bot[0]] + right + top[1:len(top) - 1]))
        ops.append(("fan", [top[-2]] + left))
        return ops
    d = len(left) // 2
    ops.append(("fan", [top[-2]] + left[:d + 1]))
    ops.append(("fan", [bot[1], top[-2]] + left[d:]))
    d = len(right) // 2
    if d < len(right) - 1:
        ops.append(("fan", [top[1]] + right[d:]))
    ops.append(("fan", [bot[-2]] + right[:d + 1] + [top[1]]))
    topd_left, topd_right = len(top) - 2, 1
    botd_left, botd_right = 1, len(bot) - 2
    if len(top) < len(bot):
        delta = len(bot) - len(top)
        u = delta // 2
        botd_left = 1 + u
        botd_right = len(bot) - 2 - (delta - u)
        if botd_left > 1:
            ops.append(("fan", [top[-2]] + bot[1:botd_left + 1]))
        if botd_right < len(bot) - 2:
            ops.append(("fan", [top[1]] + bot[botd_right:len(bot) - 1]))
    elif len(top) > len(bot):
        delta = len(top) - len(bot)
        u = delta // 2
        topd_left = len(top) - 2 - u
        topd_right = 1 + delta - u
        if topd_left < len(top) - 2:
            ops.append(("fan", [bot[1]] + top[topd_left:len(top) - 1]))
        if topd_right > 1:
            ops.append(("fan", [bot[-2]] + top[1:topd_right + 1]))
    if topd_left <= topd_right:
        return ops
    strip = []
    j = botd_left
    for i in range(topd_left, topd_right - 1, -1):
        strip += [top[i], bot[j]]
        j += 1
    ops.append(("qstrip", strip))
    return ops


def tessellate_patch(s0, s1, t0, t1, steps, ulinear: bool, vlinear: bool) -> list:
    """Slicer::slice for the untrimmed patch [s0, s1] x [t0, t1]: the edges at the side steps
    and, where the interior steps leave room for at least one interior line each way, a grid
    (the two directions round differently, as in libGLU)."""
    arcs = border(s0, s1, t0, t1, steps.s_side, steps.t_side)
    du, dv = abs(F(steps.s)), abs(F(steps.t))
    su, sv = F(F(s1) - F(s0)), F(F(t1) - F(t0))
    if su == 0:
        return []
    n_u = 2 if du > su else 3 + int(F(su / du))
    n_v = 2 if dv >= sv else 2 + int(F(sv / dv))
    if n_u <= 2 or n_v <= 2:
        top, bot, left, right = arcs["top"], arcs["bot"], arcs["left"], arcs["right"]
        if vlinear:
            return _rect_aux(top, bot, left, right)
        if ulinear:
            return _rect_aux(left, right, bot, top)
        if len(top) + len(bot) < len(left) + len(right):
            return _rect_aux(left, right, bot, top)
        return _rect_aux(top, bot, left, right)
    return _rect_gen(arcs, n_u - 2, n_v - 2)


def outline_starts_left(n: int, j: int) -> bool:
    """Whether libGLU's outline of the patch in t interval ``j`` (of ``n``) starts at its left
    edge (else its right one).  libGLU outlines the arcs of the patch's bin from the first one,
    and which arc is first follows from how the bin was split (Subdivider::splitInT halves the
    breakpoint range recursively; each partition re-stacks the arcs): a split below the patch
    puts the right edge first, a real split above it the left edge, and a split at the last
    breakpoint swaps them.  (Measured on libGLU for 1 .. 11 intervals, all patches.)"""
    left, start, end = False, 0, n + 1
    while start != end:
        i = start + (end - start) // 2
        if j + 1 <= i:
            left, end = False, i
        else:
            left, start = (True if 0 < i < n else not left), i + 1
    return left


def outline_patch(s0, s1, t0, t1, steps, starts_left: bool) -> list:
    """GLU_OUTLINE_PATCH: the four edges as line strips, each from its end to its start,
    clockwise (left, top, right, bottom) from the left or the right edge (libGLU's
    Subdivider::outline / Slicer::outline)."""
    arcs = border(s0, s1, t0, t1, steps.s_side, steps.t_side)
    order = ("left", "top", "right", "bot") if starts_left else ("right", "bot", "left", "top")
    return [("strip", list(reversed(arcs[k]))) for k in order]
