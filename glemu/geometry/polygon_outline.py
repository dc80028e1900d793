"""The boundary of the polygon each triangle of a decomposed polygon belongs to - what
antialiased polygons (GL_POLYGON_SMOOTH, GL 2.1 specification section 3.5.6) need to compute a
fragment's coverage by the whole polygon rather than by the one triangle that produced it.

Decomposition (glemu.geometry.primitives) turns a quad or polygon into consecutive triangles
whose shared diagonals carry edge flag False; a triangle drawn as such (GL_TRIANGLES, strips,
fans) is a polygon of its own, all three edges flagged.  Consecutive triangles sharing an edge
that both flag False are parts of one polygon.
"""
from __future__ import annotations

import numpy as np


def boundary_neighbours(tri: np.ndarray, flags: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For triangles ``tri`` (n, 3) vertex indices and ``flags`` (n, 3), the edge flag of edge
    k -> k + 1 of each, return per corner (n, 3) the previous and the next vertex along the
    boundary of the corner's polygon (the boundary edges prev -> v and v -> next).  A vertex on
    no boundary edge of its polygon (every edge at it flagged False) is its own neighbour."""
    tri = np.asarray(tri, dtype=np.int64).reshape(-1, 3)
    flags = np.asarray(flags, dtype=bool).reshape(-1, 3)
    n = len(tri)
    if n == 0:
        empty = np.zeros((0, 3), dtype=np.int64)
        return empty, empty
    a = tri
    b = np.roll(tri, -1, axis=1)  # edge k runs from a[:, k] to b[:, k]
    # Undirected keys of the interior edges; -1 / -2 where the edge is a boundary, so that
    # boundary slots never match each other.
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    span = int(tri.max()) + 1
    key = lo * span + hi
    key_this = np.where(flags, -1, key)
    key_other = np.where(flags, -2, key)
    shares = (key_this[:-1, :, None] == key_other[1:, None, :]).any(axis=(1, 2))
    polygon = np.concatenate([[0], np.cumsum(~shares)])
    # Directed boundary edges keyed by (polygon, from) and (polygon, to).
    pa = polygon[:, None] * span + a
    pb = polygon[:, None] * span + b
    from_keys, to_vertex = pa[flags], b[flags]
    to_keys, from_vertex = pb[flags], a[flags]
    corner_keys = pa  # corner k of a triangle is vertex a[:, k]
    nxt = _lookup(from_keys, to_vertex, corner_keys, a)
    prv = _lookup(to_keys, from_vertex, corner_keys, a)
    return prv, nxt


def _lookup(keys: np.ndarray, values: np.ndarray, query: np.ndarray,
            default: np.ndarray) -> np.ndarray:
    if len(keys) == 0:
        return default.copy()
    order = np.argsort(keys, kind="stable")
    keys, values = keys[order], values[order]
    pos = np.clip(np.searchsorted(keys, query), 0, len(keys) - 1)
    return np.where(keys[pos] == query, values[pos], default)
