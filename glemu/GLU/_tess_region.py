"""The region of the GLU tessellator (GLU 1.3 specification, chapter 5): the arrangement of
the contours and the winding rules, in the sweep plane (s, t).

Everything here works on the contours projected into the sweep plane and on vertex ids; the
caller (:mod:`glemu.GLU._tess`) owns the 3-D coordinates and the user's vertex data, and is
asked to create each new vertex (``new_vertex``) and to merge coincident ones (``merge``).

The rules are libGLU's (its tessellator is Eric Veach's sweep; this is an independent
implementation of the same geometry, not of the same sweep):

* vertices with identical (s, t) are one vertex; a vertex lying on another edge splits it; two
  edges crossing at an interior point meet at a new vertex whose data the combine callback
  gives; collinear overlapping edges are one edge, their windings added;
* the winding number of a region is the signed number of times the contours go around it
  (counter-clockwise positive in (s, t)); a region is inside where the winding rule says so;
  the region's boundary is the edges with the inside on one side only.

:mod:`glemu.GLU._tess_triangulate` then covers that region with triangles.
"""
from __future__ import annotations

from typing import Callable

import numpy as np

WINDING_ODD, WINDING_NONZERO, WINDING_POSITIVE, WINDING_NEGATIVE, WINDING_ABS_GEQ_TWO = (
    100130, 100131, 100132, 100133, 100134)

#: crossings closer than this (as a fraction of either segment) to a segment's end are taken
#: to pass through that end: they come from the rounding of a split point of an earlier round.
_SNAP = 1e-10

#: the most rounds of edge splitting; each round splits at the crossings the previous round's
#: (rounded) split points made.  One round suffices unless three edges cross near one point.
_MAX_ROUNDS = 8

def inside(winding: np.ndarray, rule: int) -> np.ndarray:
    """GLU 1.3, section 5.4 (GLU_TESS_WINDING_RULE): which winding numbers are inside."""
    if rule == WINDING_ODD:
        return (winding & 1) == 1
    if rule == WINDING_NONZERO:
        return winding != 0
    if rule == WINDING_POSITIVE:
        return winding > 0
    if rule == WINDING_NEGATIVE:
        return winding < 0
    return np.abs(winding) >= 2


def orient(a, b, c) -> float:
    """Twice the signed area of the triangle a, b, c (positive counter-clockwise)."""
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def lex_less(p, q) -> bool:
    """libGLU's sweep order: by s, then by t."""
    return p[0] < q[0] or (p[0] == q[0] and p[1] < q[1])


class Arrangement:
    """The contours cut into non-crossing edges between arrangement vertices.

    ``points`` is the (s, t) list of all vertices (input ones first, then the intersections);
    ``edges`` maps (a, b) with a < b to the net number of times the contours run a -> b.
    """

    def __init__(self, points: list[tuple[float, float]], contours: list[list[int]],
                 merge: Callable[[int, int], None],
                 new_vertex: Callable[[int, tuple[float, float], tuple[int, int, int, int],
                                       tuple[float, float, float, float]], None]) -> None:
        self.points = list(points)
        self._new_vertex = new_vertex
        self._made: list[tuple[tuple[float, float], int]] = []
        segments = self._segments(contours, merge)
        self.edges = self._cut(segments)

    def _segments(self, contours, merge) -> list[tuple[int, int]]:
        """Coincident vertices become one (the first given; ``merge`` tells the caller), and
        each contour its closed list of non-degenerate segments."""
        canon: dict[tuple[float, float], int] = {}
        segments = []
        for contour in contours:
            ids = []
            for v in contour:
                key = self.points[v]
                c = canon.setdefault(key, v)
                if c != v:
                    merge(c, v)
                if not ids or ids[-1] != c:
                    ids.append(c)
            while len(ids) > 1 and ids[0] == ids[-1]:
                ids.pop()
            if len(ids) > 1:
                segments += [(ids[k - 1], ids[k]) for k in range(len(ids))]
        return segments

    def _cut(self, segments: list[tuple[int, int]]) -> dict[tuple[int, int], int]:
        """Split until no segment has a vertex on its interior and no two cross: vertices
        on segments first (so that collinear overlaps become shared edges, whose crossings
        are then computed once), then crossings."""
        edges = self._merged((a, b, 1) for a, b in segments)
        for _ in range(_MAX_ROUNDS):
            if len(edges) < 2:
                break
            keys = list(edges)
            splits = self._on_segments(keys) or self._crossings(keys)
            if not splits:
                break
            pieces = []
            for k, (a, b) in enumerate(keys):
                inner = splits.get(k)
                if not inner:
                    pieces.append((a, b, edges[(a, b)]))
                    continue
                pa, pb = self.points[a], self.points[b]
                dx, dy = pb[0] - pa[0], pb[1] - pa[1]
                order = sorted(set(inner), key=lambda v: (self.points[v][0] - pa[0]) * dx
                               + (self.points[v][1] - pa[1]) * dy)
                chain = [a, *order, b]
                pieces += [(chain[i], chain[i + 1], edges[(a, b)])
                           for i in range(len(chain) - 1) if chain[i] != chain[i + 1]]
            edges = self._merged(pieces)
        # edges run as often both ways bound nothing (they still cut the others, as in
        # libGLU: their crossings are vertices of the region's boundary)
        return {k: w for k, w in edges.items() if w}

    @staticmethod
    def _merged(pieces) -> dict[tuple[int, int], int]:
        """Edges keyed (a, b), a < b, with the net number of times the contours run a -> b."""
        edges: dict[tuple[int, int], int] = {}
        for a, b, w in pieces:
            key, w = ((a, b), w) if a < b else ((b, a), -w)
            edges[key] = edges.get(key, 0) + w
        return edges

    def _arrays(self, keys):
        P = np.asarray(self.points, dtype=np.float64)
        S = np.asarray(keys, dtype=np.int64)
        return P, S, P[S[:, 0]], P[S[:, 1]]

    def _on_segments(self, keys) -> dict[int, list[int]]:
        """Vertices lying on a segment's interior (T-junctions, collinear overlaps)."""
        P, S, A, B = self._arrays(keys)
        vids = np.unique(S)
        V = P[vids]
        lo, hi = np.minimum(A, B), np.maximum(A, B)
        order = np.argsort(V[:, 0], kind="stable")
        vs = V[order, 0]
        k, j = _ranges(np.searchsorted(vs, lo[:, 0], "left"),
                       np.searchsorted(vs, hi[:, 0], "right"))
        j = order[j]
        D = (B - A)[k]
        rel = V[j] - A[k]
        cross = D[:, 0] * rel[:, 1] - D[:, 1] * rel[:, 0]
        dot = D[:, 0] * rel[:, 0] + D[:, 1] * rel[:, 1]
        on = (cross == 0) & (dot > 0) & (dot < (D * D).sum(axis=1))
        on &= (vids[j] != S[k, 0]) & (vids[j] != S[k, 1])
        splits: dict[int, list[int]] = {}
        for kk, v in zip(k[on].tolist(), vids[j[on]].tolist()):
            splits.setdefault(kk, []).append(v)
        return splits

    def _crossings(self, keys) -> dict[int, list[int]]:
        """Pairs of segments crossing at a point interior to both."""
        P, S, A, B = self._arrays(keys)
        lo, hi = np.minimum(A, B), np.maximum(A, B)
        # candidate pairs: overlapping boxes (sorted on s; nearly collinear pieces can pass
        # the sign tests by rounding, so the boxes must overlap too)
        order = np.argsort(lo[:, 0], kind="stable")
        first = np.searchsorted(lo[order, 0], hi[order, 0], "right")
        after = np.arange(1, len(order) + 1)
        a, b = _ranges(after, np.maximum(first, after))
        ii, jj = order[a], order[b]
        keep = (lo[ii, 1] <= hi[jj, 1]) & (lo[jj, 1] <= hi[ii, 1])
        # segments sharing an end meet there (rounding cannot make them cross)
        keep &= ((S[ii, 0] != S[jj, 0]) & (S[ii, 0] != S[jj, 1])
                 & (S[ii, 1] != S[jj, 0]) & (S[ii, 1] != S[jj, 1]))
        ii, jj = ii[keep], jj[keep]

        def orient(p, q, r):
            return ((q[:, 0] - p[:, 0]) * (r[:, 1] - p[:, 1])
                    - (q[:, 1] - p[:, 1]) * (r[:, 0] - p[:, 0]))

        o1, o2 = orient(A[ii], B[ii], A[jj]), orient(A[ii], B[ii], B[jj])
        o3, o4 = orient(A[jj], B[jj], A[ii]), orient(A[jj], B[jj], B[ii])
        hit = (o1 * o2 < 0) & (o3 * o4 < 0)
        ii, jj, o1, o2, o3, o4 = ii[hit], jj[hit], o1[hit], o2[hit], o3[hit], o4[hit]
        splits: dict[int, list[int]] = {}
        if not len(ii):
            return splits
        canon: dict[tuple[float, float], int] = {}
        for v, p in enumerate(self.points):
            canon.setdefault(p, v)
        u = o3 / (o3 - o4)  # where the crossing lies along i (0 .. 1)
        t = o1 / (o1 - o2)  # and along j
        for i, j, ui, tj in zip(ii.tolist(), jj.tolist(), u.tolist(), t.tolist()):
            # a crossing at an end of one segment (rounding of an earlier round's split
            # point) makes that end a vertex on the other segment
            if min(ui, 1.0 - ui) < _SNAP:
                splits.setdefault(j, []).append(keys[i][0 if ui < 0.5 else 1])
            elif min(tj, 1.0 - tj) < _SNAP:
                splits.setdefault(i, []).append(keys[j][0 if tj < 0.5 else 1])
            else:
                v = self._crossing(keys[i], keys[j], canon)
                splits.setdefault(i, []).append(v)
                splits.setdefault(j, []).append(v)
        return splits

    def _crossing(self, e1, e2, canon) -> int:
        """The vertex where segments ``e1`` and ``e2`` cross (an existing one when the crossing
        falls on it).  The combine data are libGLU's: the right and left ends of the upper
        edge, then of the lower edge, each pair weighted by the L1 distances of the crossing
        from the other end (weights summing to 1/2 per edge)."""
        P = self.points
        # the same point however the two segments are given (direction, order)
        (a, b), (c, d) = sorted((tuple(sorted((P[e1[0]], P[e1[1]]))),
                                 tuple(sorted((P[e2[0]], P[e2[1]])))))
        oa, ob = orient(c, d, a), orient(c, d, b)
        u = oa / (oa - ob) if oa != ob else 0.5
        x = (a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]))
        # keep the point inside both segments' bounding boxes
        lo_s = max(min(a[0], b[0]), min(c[0], d[0]))
        hi_s = min(max(a[0], b[0]), max(c[0], d[0]))
        lo_t = max(min(a[1], b[1]), min(c[1], d[1]))
        hi_t = min(max(a[1], b[1]), max(c[1], d[1]))
        x = (min(max(x[0], lo_s), hi_s), min(max(x[1], lo_t), hi_t))
        if x in canon:
            return canon[x]
        # three or more edges through one point: one vertex, whichever pair found it
        tol = _SNAP * (abs(b[0] - a[0]) + abs(b[1] - a[1]) + abs(d[0] - c[0]) + abs(d[1] - c[1]))
        for y, v in self._made:
            if abs(y[0] - x[0]) + abs(y[1] - x[1]) <= tol:
                return v

        def ends(e):
            p, q = e
            return (q, p) if lex_less(P[p], P[q]) else (p, q)  # (right, left)

        r1, l1 = ends(e1)
        r2, l2 = ends(e2)
        # upper edge: the one above the other just left of the crossing
        if lex_less(P[l1], P[l2]):
            second_upper = orient(P[l1], P[r1], P[l2]) > 0
        else:
            second_upper = not orient(P[l2], P[r2], P[l1]) > 0
        if second_upper:
            (r1, l1), (r2, l2) = (r2, l2), (r1, l1)
        weights = []
        for org, dst in ((r1, l1), (r2, l2)):
            t1 = abs(P[org][0] - x[0]) + abs(P[org][1] - x[1])
            t2 = abs(P[dst][0] - x[0]) + abs(P[dst][1] - x[1])
            total = t1 + t2
            weights += [0.5 * t2 / total, 0.5 * t1 / total] if total else [0.25, 0.25]
        v = len(self.points)
        self.points.append(x)
        self._new_vertex(v, x, (r1, l1, r2, l2), tuple(weights))
        canon[x] = v
        self._made.append((x, v))
        return v


def _ranges(starts: np.ndarray, ends: np.ndarray):
    """(k, j) for every k and every j in range(starts[k], ends[k])."""
    counts = np.maximum(ends - starts, 0)
    k = np.repeat(np.arange(len(starts)), counts)
    offsets = np.cumsum(counts) - counts
    j = np.arange(int(counts.sum())) - np.repeat(offsets, counts) + np.repeat(starts, counts)
    return k, j


def side_windings(points, edges: dict[tuple[int, int], int]):
    """The winding numbers on the left and right of each edge a -> b (a < b), by counting the
    signed crossings of a ray from the edge's midpoint (half-open in t, so rays through
    vertices count once).  Returns (keys, w, left, right) as arrays."""
    keys = np.asarray(list(edges), dtype=np.int64).reshape(-1, 2)
    w = np.fromiter(edges.values(), dtype=np.int64, count=len(edges))
    P = np.asarray(points, dtype=np.float64)
    A, B = P[keys[:, 0]], P[keys[:, 1]]
    horizontal = A[:, 1] == B[:, 1]
    # rays along +s; for horizontal edges along +t (the plane turned by -90 degrees)
    excluded = _ray_crossings(A, B, w, (A + B) * 0.5)
    if horizontal.any():
        rot = np.array([[0.0, -1.0], [1.0, 0.0]])  # (s, t) -> (t, -s)
        Ar, Br = A @ rot, B @ rot
        excluded_h = _ray_crossings(Ar, Br, w, (Ar + Br) * 0.5)
        excluded = np.where(horizontal, excluded_h, excluded)
        A = np.where(horizontal[:, None], Ar, A)
        B = np.where(horizontal[:, None], Br, B)
    up = B[:, 1] > A[:, 1]
    # just left of an upward edge its ray crosses the edge itself
    left = np.where(up, excluded + w, excluded)
    right = left - w
    return keys, w, left, right


def _ray_crossings(A, B, w, M):
    """For each point M[i], the signed count of edges j != i crossed by the ray M[i] + (x, 0),
    x > 0 (each edge counts +w going up, -w going down)."""
    up = B[:, 1] > A[:, 1]
    lo = np.where(up[:, None], A, B)
    hi = np.where(up[:, None], B, A)
    c = np.where(up, w, -w)
    mt = M[:, 1][:, None]
    spans = (lo[None, :, 1] <= mt) & (mt < hi[None, :, 1])
    o = ((hi[None, :, 0] - lo[None, :, 0]) * (mt - lo[None, :, 1])
         - (hi[None, :, 1] - lo[None, :, 1]) * (M[:, 0][:, None] - lo[None, :, 0]))
    hit = spans & (o > 0)
    np.fill_diagonal(hit, False)
    return (hit * c[None, :]).sum(axis=1)


def region(points, edges, rule: int):
    """The directed boundary edges of the inside region (inside on their left)."""
    if not edges:
        return []
    keys, w, left, right = side_windings(points, edges)
    inl, inr = inside(left, rule), inside(right, rule)
    boundary = []
    for (a, b), l_in, r_in in zip(keys.tolist(), inl.tolist(), inr.tolist()):
        if l_in and not r_in:
            boundary.append((a, b))
        elif r_in and not l_in:
            boundary.append((b, a))
    return boundary
