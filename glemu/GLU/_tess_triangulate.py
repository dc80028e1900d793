"""Triangles for the GLU tessellator's region (GLU 1.3 specification, chapter 5), and its
boundary loops (GLU_TESS_BOUNDARY_ONLY).

The region comes from :mod:`glemu.GLU._tess_region` as directed boundary edges (the inside on
their left) between arrangement vertices in the sweep plane (s, t).  The output covers exactly
that region, with triangles counter-clockwise in (s, t), using only those vertices (no new
points): monotone decomposition by a plane sweep in libGLU's order (s, then t), helpers at
merge and split vertices, then each monotone face by the classic stack walk.
"""
from __future__ import annotations

import functools
import math

from glemu.GLU._tess_region import lex_less as _lex_less
from glemu.GLU._tess_region import orient as _orient

def _angle_key(points, v):
    """Sort key: counter-clockwise angle of v -> n from the +s axis, exact (half-plane, then
    the sign of the cross product), so that it agrees with the orientation tests."""
    pv = points[v]

    def half(n):
        dx, dy = points[n][0] - pv[0], points[n][1] - pv[1]
        return 0 if (dy > 0 or (dy == 0 and dx > 0)) else 1

    def cmp(m, n):
        hm, hn = half(m), half(n)
        if hm != hn:
            return hm - hn
        o = _orient(pv, points[m], points[n])
        return -1 if o > 0 else (1 if o < 0 else 0)

    return functools.cmp_to_key(cmp)


class _Star:
    """The edges at each vertex in counter-clockwise order, and the face walk on them."""

    def __init__(self, points, undirected: list[tuple[int, int]]) -> None:
        nbrs: dict[int, list[int]] = {}
        for a, b in undirected:
            nbrs.setdefault(a, []).append(b)
            nbrs.setdefault(b, []).append(a)
        self.order: dict[int, list[int]] = {}
        self.index: dict[tuple[int, int], int] = {}
        for v, ns in nbrs.items():
            ns = sorted(set(ns), key=_angle_key(points, v))
            self.order[v] = ns
            for k, n in enumerate(ns):
                self.index[(v, n)] = k

    def next(self, u: int, v: int) -> int:
        """After u -> v, the next edge of the face on the left leaves v clockwise-next from
        v -> u."""
        ns = self.order[v]
        return ns[self.index[(v, u)] - 1]

    def cycles(self, half_edges) -> list[list[int]]:
        todo = set(half_edges)
        out = []
        for h in half_edges:
            if h not in todo:
                continue
            cycle = []
            u, v = h
            while (u, v) in todo:
                todo.discard((u, v))
                cycle.append(u)
                u, v = v, self.next(u, v)
            out.append(cycle)
        return out


def boundary_loops(points, boundary: list[tuple[int, int]]) -> list[list[int]]:
    """GLU_TESS_BOUNDARY_ONLY: the region's boundary as closed loops, inside on the left
    (outer contours counter-clockwise, holes clockwise in (s, t))."""
    star = _Star(points, boundary)
    return star.cycles(boundary)


def _monotone_diagonals(points, boundary: list[tuple[int, int]]) -> list[tuple[int, int]]:
    """Diagonals cutting the region into faces monotone in the sweep order (s, then t): the
    plane sweep keeps the boundary edges crossing the sweep line in order, each edge with the
    inside above it holding its helper (the last vertex seen in the face above it); split
    vertices connect to their helper, and merge vertices are connected by the next vertex
    that meets their face."""
    P = points
    left_of: dict[int, list[int]] = {}   # edges ending at v (coming from the left), by id
    right_of: dict[int, list[int]] = {}  # edges starting at v
    edges = []  # (left vertex, right vertex, inside above)
    for a, b in boundary:
        if _lex_less(P[a], P[b]):
            edges.append((a, b, True))
        else:
            edges.append((b, a, False))
        k = len(edges) - 1
        right_of.setdefault(edges[k][0], []).append(k)
        left_of.setdefault(edges[k][1], []).append(k)
    verts = sorted({v for e in edges for v in e[:2]}, key=lambda v: P[v])
    active: list[int] = []  # edge ids bottom to top
    helper: dict[int, tuple[int, bool]] = {}
    diagonals: list[tuple[int, int]] = []

    def below(k: int, v: int) -> bool:
        """Edge k passes below vertex v."""
        a, b, _ = edges[k]
        return _orient(P[a], P[b], P[v]) > 0

    for v in verts:
        pv = P[v]
        ending = left_of.get(v, [])
        for k in ending:
            h = helper.pop(k, None)
            if h is not None and h[1]:
                diagonals.append((h[0], v))
        if ending:
            gone = set(ending)
            active = [k for k in active if k not in gone]
        # the active edges below v: binary search
        lo, hi = 0, len(active)
        while lo < hi:
            mid = (lo + hi) // 2
            if below(active[mid], v):
                lo = mid + 1
            else:
                hi = mid
        pos = lo
        eb = active[pos - 1] if pos > 0 else None
        starting = right_of.get(v, [])
        if eb is not None and edges[eb][2]:  # v lies in (or on) a face above eb
            h = helper[eb]
            if not ending or h[1]:
                diagonals.append((h[0], v))
            et = active[pos] if pos < len(active) else None
            inside_above = et is not None and not edges[et][2]
            helper[eb] = (v, bool(ending) and not starting and inside_above)
        if starting:
            new = sorted(starting, key=lambda k: math.atan2(P[edges[k][1]][1] - pv[1],
                                                            P[edges[k][1]][0] - pv[0]))
            active[pos:pos] = new
            for k in new:
                if edges[k][2]:
                    helper[k] = (v, False)
    return diagonals


def _triangulate_monotone(P, cycle: list[int], out: list[tuple[int, int, int]]) -> bool:
    """Triangulate a face monotone in the sweep order (counter-clockwise ``cycle``); False
    when the face is not monotone."""
    n = len(cycle)
    if n < 3:
        return True
    keys = [P[v] for v in cycle]
    i0 = min(range(n), key=lambda k: keys[k])
    i1 = max(range(n), key=lambda k: keys[k])
    # counter-clockwise from the leftmost vertex runs along the lower chain
    lower, upper = [], []
    k = i0
    while k != i1:
        lower.append(cycle[k])
        k = (k + 1) % n
    k = i0
    while k != i1:
        k = (k - 1) % n
        if k != i1:
            upper.append(cycle[k])
    for chain in (lower, upper):
        for a, b in zip(chain, chain[1:]):
            if not P[a] < P[b]:
                return False
    chain_of = {v: 0 for v in lower}
    chain_of.update({v: 1 for v in upper})
    first, last = cycle[i0], cycle[i1]
    order = sorted(cycle, key=lambda v: P[v])
    if order[0] != first or order[-1] != last or len(set(cycle)) != n:
        return False

    def emit(a, b, c):
        o = _orient(P[a], P[b], P[c])
        if o > 0:
            out.append((a, b, c))
        elif o < 0:
            out.append((a, c, b))

    stack = [order[0], order[1]]
    for u in order[2:-1]:
        cu = chain_of[u]
        if cu != chain_of.get(stack[-1], -1):
            for a, b in zip(stack, stack[1:]):
                emit(u, a, b)
            stack = [stack[-1], u]
        else:
            top = stack.pop()
            while stack:
                o = _orient(P[u], P[top], P[stack[-1]])
                # the diagonal u - stack[-1] is inside when the turn is convex
                if (o < 0) if cu == 0 else (o > 0):
                    emit(u, top, stack[-1])
                    top = stack.pop()
                else:
                    break
            stack += [top, u]
    for a, b in zip(stack, stack[1:]):
        emit(last, a, b)
    return True


def _ear_clip(P, cycle: list[int], out: list[tuple[int, int, int]]) -> None:
    """Fallback for a face the sweep left non-monotone (degenerate input): ear clipping."""
    poly = list(cycle)
    guard = 0
    while len(poly) > 3 and guard < 10 * len(cycle) * len(cycle):
        guard += 1
        n = len(poly)
        for k in range(n):
            a, b, c = poly[k - 1], poly[k], poly[(k + 1) % n]
            o = _orient(P[a], P[b], P[c])
            if o < 0:
                continue
            if o > 0 and any(
                    _orient(P[a], P[b], P[x]) >= 0 and _orient(P[b], P[c], P[x]) >= 0
                    and _orient(P[c], P[a], P[x]) >= 0
                    for x in poly if x not in (a, b, c) and P[x] not in (P[a], P[b], P[c])):
                continue
            if o > 0:
                out.append((a, b, c))
            del poly[k]
            break
        else:
            break
    if len(poly) == 3 and _orient(P[poly[0]], P[poly[1]], P[poly[2]]) > 0:
        out.append(tuple(poly))


def triangulate(points, boundary: list[tuple[int, int]]) -> list[tuple[int, int, int]]:
    """Triangles (counter-clockwise in (s, t)) covering exactly the region bounded by the
    directed ``boundary`` edges (inside on their left)."""
    if not boundary:
        return []
    P = [tuple(p) for p in points]
    diagonals = _monotone_diagonals(P, boundary)
    diagonals = [(a, b) for a, b in diagonals if a != b]
    star = _Star(P, boundary + diagonals)
    half = boundary + diagonals + [(b, a) for a, b in diagonals]
    tris: list[tuple[int, int, int]] = []
    for cycle in star.cycles(half):
        if not _triangulate_monotone(P, cycle, tris):
            _ear_clip(P, cycle, tris)
    return tris
