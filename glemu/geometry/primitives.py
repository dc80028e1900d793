"""Decomposition of the ten GL 1.x primitive types into points, lines and triangles.

GL 2.1 specification, section 2.6.1 (begin/end objects) and Table 2.12 (provoking vertices).
Every primitive becomes an indexed list of one of three base types, drawn with the core profile's
last-vertex convention, so the provoking vertex of each output primitive is its last index:

* line strips and loops: segment i is (i, i+1), provoked by i+1; the closing segment of a loop is
  (n-1, 0), provoked by vertex 0, as the table says.
* triangle strips: triangle i is (i, i+1, i+2) for even i and (i+1, i, i+2) for odd i (the
  winding is kept), provoked by i+2.  Fans: (0, i+1, i+2), provoked by i+2.
* quads (v0 v1 v2 v3): (v0, v1, v3) and (v1, v2, v3), provoked by the quad's last vertex v3;
  quad strips: quad i is (2i, 2i+1, 2i+3, 2i+2) and is provoked by vertex 2i+3 - split the same
  way Mesa's draw module splits them, so Gouraud interpolation matches across the diagonal.
* polygons: a fan (i, i+1, 0) ordered so that the first vertex is last and provokes, as GL
  requires for GL_POLYGON, with the polygon's winding unchanged.

Incomplete primitives (a trailing vertex that does not close a triangle, a quad of three ...)
are dropped, as section 2.6.1 specifies.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP = 0, 1, 2, 3
GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN = 4, 5, 6
GL_QUADS, GL_QUAD_STRIP, GL_POLYGON = 7, 8, 9

PRIMITIVE_MODES = frozenset(range(10))
#: Base type each GL primitive is drawn as.
BASE = {
    GL_POINTS: GL_POINTS,
    GL_LINES: GL_LINES, GL_LINE_LOOP: GL_LINES, GL_LINE_STRIP: GL_LINES,
    GL_TRIANGLES: GL_TRIANGLES, GL_TRIANGLE_STRIP: GL_TRIANGLES, GL_TRIANGLE_FAN: GL_TRIANGLES,
    GL_QUADS: GL_TRIANGLES, GL_QUAD_STRIP: GL_TRIANGLES, GL_POLYGON: GL_TRIANGLES,
}
#: Modes whose consecutive begin/end blocks can be merged into one (they restart every k vertices).
MERGEABLE = {GL_POINTS: 1, GL_LINES: 2, GL_TRIANGLES: 3, GL_QUADS: 4}


@lru_cache(maxsize=512)
def _indices_cached(mode: int, count: int) -> np.ndarray:
    idx = _indices(mode, count)
    idx.setflags(write=False)
    return idx


def indices(mode: int, count: int) -> np.ndarray:
    """Indices (int32) of the base primitives that ``count`` vertices of ``mode`` make."""
    if count <= 4096:
        return _indices_cached(mode, count)
    return _indices(mode, count)


def _indices(mode: int, n: int) -> np.ndarray:
    i32 = np.int32
    if mode == GL_POINTS:
        return np.arange(n, dtype=i32)
    if mode == GL_LINES:
        return np.arange(n - n % 2, dtype=i32)
    if mode == GL_LINE_STRIP:
        if n < 2:
            return np.empty(0, i32)
        a = np.arange(n - 1, dtype=i32)
        return np.stack([a, a + 1], axis=1).ravel()
    if mode == GL_LINE_LOOP:
        if n < 2:
            return np.empty(0, i32)
        a = np.arange(n, dtype=i32)
        return np.stack([a, (a + 1) % n], axis=1).ravel()
    if mode == GL_TRIANGLES:
        return np.arange(n - n % 3, dtype=i32)
    if mode == GL_TRIANGLE_STRIP:
        if n < 3:
            return np.empty(0, i32)
        a = np.arange(n - 2, dtype=i32)
        odd = (a & 1).astype(bool)
        first = np.where(odd, a + 1, a)
        second = np.where(odd, a, a + 1)
        return np.stack([first, second, a + 2], axis=1).ravel()
    if mode == GL_TRIANGLE_FAN:
        if n < 3:
            return np.empty(0, i32)
        a = np.arange(1, n - 1, dtype=i32)
        return np.stack([np.zeros_like(a), a, a + 1], axis=1).ravel()
    if mode == GL_QUADS:
        q = np.arange(n // 4, dtype=i32) * 4
        return np.stack([q, q + 1, q + 3, q + 1, q + 2, q + 3], axis=1).ravel()
    if mode == GL_QUAD_STRIP:
        if n < 4:
            return np.empty(0, i32)
        q = np.arange((n - 2) // 2, dtype=i32) * 2
        return np.stack([q + 2, q, q + 3, q, q + 1, q + 3], axis=1).ravel()
    if mode == GL_POLYGON:
        if n < 3:
            return np.empty(0, i32)
        a = np.arange(1, n - 1, dtype=i32)
        return np.stack([a, a + 1, np.zeros_like(a)], axis=1).ravel()
    raise ValueError(f"not a primitive mode: {mode}")


def polygon_edges(mode: int, n: int) -> np.ndarray | None:
    """For polygon primitives, per output-triangle corner, whether the edge it starts is a real
    boundary edge of the GL polygon (True) or a diagonal introduced by the decomposition.

    Shape (triangles, 3): corner k of a triangle flags the edge from corner k to corner k+1.
    Used for glPolygonMode(GL_LINE / GL_POINT), which outlines the original polygons.
    Returns None for non-polygon modes.
    """
    if BASE.get(mode) != GL_TRIANGLES:
        return None
    if mode in (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN):
        t = len(indices(mode, n)) // 3
        return np.ones((t, 3), dtype=bool)
    if mode in (GL_QUADS, GL_QUAD_STRIP):
        t = len(indices(mode, n)) // 3
        pattern = np.array([[True, False, True], [True, True, False]], dtype=bool)
        return np.tile(pattern, (t // 2, 1))
    # polygon: triangle (i, i+1, 0): edge i->i+1 is real; i+1 -> 0 only for the last triangle;
    # 0 -> i only for the first.
    t = max(n - 2, 0)
    flags = np.zeros((t, 3), dtype=bool)
    if t:
        flags[:, 0] = True
        flags[-1, 1] = True
        flags[0, 2] = True
    return flags


@lru_cache(maxsize=512)
def _quad_alt_cached(count: int) -> np.ndarray:
    q = np.arange(count // 4, dtype=np.int32) * 4
    idx = np.stack([q, q + 1, q + 2, q, q + 2, q + 3], axis=1).ravel()
    idx.setflags(write=False)
    return idx


def smooth_quad_indices(count: int) -> np.ndarray:
    """GL_QUADS split along v0-v2: (v0, v1, v2), (v0, v2, v3).

    Mesa's llvmpipe splits a quad this way when no vertex of the draw needs clipping, and along
    v1-v3 (the split :func:`indices` gives, whose last vertex v3 provokes both triangles) when
    one does.  The choice changes smooth-shaded colours inside the quad, never flat ones, so the
    renderer uses this split for smooth shading of unclipped draws.
    """
    if count <= 4096:
        return _quad_alt_cached(count)
    return _quad_alt_cached.__wrapped__(count)


class SegmentBuilder:
    """Consecutive GL primitive runs -> segments of one base type each, in order.

    A segment is ``(base, indices, edges, alt)``: int32 indices of base primitives; for
    triangles, per-corner polygon edge flags (see :func:`polygon_edges`); ``alt``, when the
    segment holds GL_QUADS, the same indices with the quads split along v0-v2 (see
    :func:`smooth_quad_indices`), else None.
    """

    def __init__(self) -> None:
        self.segments: list = []

    def add(self, mode: int, count: int, first: int = 0, edge_flags: np.ndarray | None = None,
            remap: np.ndarray | None = None) -> None:
        """Add ``count`` vertices of ``mode`` starting at vertex ``first`` (or, with ``remap``,
        the vertices ``remap[0:count]``); ``edge_flags``: per vertex, glEdgeFlag values."""
        base = BASE[mode]
        local = indices(mode, count)
        if not len(local):
            return
        edges = polygon_edges(mode, count)
        if edges is not None and edge_flags is not None:
            edges = edges & edge_flags[local.reshape(-1, 3)]
        alt_local = smooth_quad_indices(count) if mode == GL_QUADS else None
        if remap is not None:
            idx = remap[local].astype(np.int32)
            alt = remap[alt_local].astype(np.int32) if alt_local is not None else None
        else:
            idx = local + np.int32(first)
            alt = alt_local + np.int32(first) if alt_local is not None else None
        if self.segments and self.segments[-1][0] == base:
            pbase, pidx, pedges, palt = self.segments[-1]
            if palt is not None or alt is not None:
                palt = pidx if palt is None else palt
                alt = idx if alt is None else alt
                alt = np.concatenate((palt, alt))
            merged_edges = np.vstack((pedges, edges)) if base == GL_TRIANGLES else None
            self.segments[-1] = (base, np.concatenate((pidx, idx)), merged_edges, alt)
        else:
            self.segments.append((base, np.ascontiguousarray(idx, dtype=np.int32), edges, alt))
