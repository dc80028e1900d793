"""Decomposition of the ten GL 1.x primitive types into points, lines and triangles.

GL 2.1 specification, section 2.6.1 (begin/end objects) and Table 2.12 (provoking vertices).
Every primitive becomes an indexed list of one of three base types, drawn with the core profile's
last-vertex convention, so the provoking vertex of each output primitive is its last index:

* line strips and loops: segment i is (i, i+1), provoked by i+1; the closing segment of a loop is
  (n-1, 0), provoked by vertex 0, as the table says.
* triangle strips: triangle i is (i, i+1, i+2) for even i and (i+1, i, i+2) for odd i (the
  winding is kept), provoked by i+2.  Fans: (0, i+1, i+2), provoked by i+2.
* quads (v0 v1 v2 v3): (v0, v1, v3) and (v1, v2, v3), provoked by the quad's last vertex v3.
  Mesa (llvmpipe) splits smooth-shaded quads of non-indexed draws that it passes straight to
  its rasterizer along the other diagonal, (v0, v1, v2) and (v0, v2, v3); see
  :func:`mesa_pass_through_quads` and :func:`quad_indices`.
* quad strips: quad i is (2i, 2i+1, 2i+3, 2i+2) and is provoked by vertex 2i+3, drawn as
  (2i, 2i+1, 2i+3) then (2i+2, 2i, 2i+3): Mesa's diagonal and triangle order (the order decides
  which colour wins where the quads of a folded strip overlap).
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


#: Modes whose indices are 0, 1, 2 ... (the vertices in order): they can be drawn unindexed.
IDENTITY = {GL_POINTS: 1, GL_LINES: 2, GL_TRIANGLES: 3}
_ARANGES: list[np.ndarray] = []  # read-only 0, 1, 2 ...; grown by doubling, old ones kept


def identity(first: int, count: int) -> np.ndarray:
    """first, first + 1 ... first + count - 1 (int32), as a read-only view of a shared range,
    so that :func:`identity_first` recognises it and the renderer can skip the index buffer."""
    end = first + count
    if not _ARANGES or len(_ARANGES[-1]) < end:
        size = 1 << max(12, (end - 1).bit_length())
        a = np.arange(size, dtype=np.int32)
        a.setflags(write=False)
        _ARANGES.append(a)
    return _ARANGES[-1][first:end]


def identity_first(idx: np.ndarray) -> int | None:
    """The first vertex when ``idx`` came from :func:`identity` (a contiguous run of vertices),
    else None."""
    base = idx.base
    if base is None or not len(idx):
        return None
    for a in _ARANGES:
        if base is a:
            return int(idx[0])
    return None


def run_indices(mode: int, first: int, count: int) -> np.ndarray:
    """The indices of ``count`` vertices of ``mode`` that start at vertex ``first``."""
    k = IDENTITY.get(mode)
    if k is not None:
        return identity(first, count - count % k)
    return indices(mode, count) + np.int32(first)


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
        return np.stack([q, q + 1, q + 3, q + 2, q, q + 3], axis=1).ravel()
    if mode == GL_POLYGON:
        if n < 3:
            return np.empty(0, i32)
        a = np.arange(1, n - 1, dtype=i32)
        return np.stack([a, a + 1, np.zeros_like(a)], axis=1).ravel()
    raise ValueError(f"not a primitive mode: {mode}")


#: Vertices per chunk Mesa's draw module processes at once (its vertex split segment, measured:
#: one clipped vertex sends exactly the 4096-vertex chunk it is in down the clipping pipeline).
MESA_DRAW_CHUNK = 4096


def mesa_pass_through_quads(inside: np.ndarray) -> np.ndarray:
    """Which quads of a GL_QUADS run Mesa's draw module would hand to llvmpipe unclipped.

    ``inside``: per vertex of the run, whether it lies inside the clip volume (and on the kept
    side of every enabled clip plane).  Mesa tests whole chunks of ``MESA_DRAW_CHUNK``
    vertices: one vertex outside sends its chunk through the clipping pipeline, which splits
    quads as (v0, v1, v3), (v1, v2, v3); chunks that need no clipping go to llvmpipe's own
    quad setup, which (for smooth shading) splits them as (v0, v1, v2), (v0, v2, v3).
    Returns one bool per complete quad: True where the second split applies.
    """
    n = len(inside) - len(inside) % 4
    if n == 0:
        return np.zeros(0, dtype=bool)
    chunk = np.arange(n) // MESA_DRAW_CHUNK
    clipped = np.bincount(chunk, weights=~inside[:n], minlength=int(chunk[-1]) + 1) > 0
    return ~clipped[chunk[::4]]


_QUAD_013 = np.array([0, 1, 3, 1, 2, 3], dtype=np.int32)
_QUAD_012 = np.array([0, 1, 2, 0, 2, 3], dtype=np.int32)
_QUAD_EDGES_013 = np.array([[True, False, True], [True, True, False]], dtype=bool)
_QUAD_EDGES_012 = np.array([[True, True, False], [False, True, True]], dtype=bool)
_QUAD_STRIP_EDGES = np.array([[True, True, False], [True, False, True]], dtype=bool)


def quad_indices(along_02: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Indices and polygon edge flags of GL_QUADS whose quad q is split along its v0-v2
    diagonal where ``along_02[q]`` (else along v1-v3, as :func:`indices` splits them).

    The v0-v2 split does not end a quad's triangles with v3, so it is only right where the
    provoking vertex does not matter (smooth shading), which is where Mesa uses it."""
    q = len(along_02)
    base = (np.arange(q, dtype=np.int32) * 4)[:, None]
    idx = np.where(along_02[:, None], _QUAD_012, _QUAD_013) + base
    edges = np.where(along_02[:, None, None], _QUAD_EDGES_012, _QUAD_EDGES_013)
    return idx.reshape(-1).astype(np.int32), edges.reshape(-1, 3)


def polygon_edges(mode: int, n: int) -> np.ndarray | None:
    """For polygon primitives, per output-triangle corner, whether the edge it starts is a real
    boundary edge of the GL polygon (True) or a diagonal introduced by the decomposition.

    Shape (triangles, 3): corner k of a triangle flags the edge from corner k to corner k+1.
    Used for glPolygonMode(GL_LINE / GL_POINT), which outlines the original polygons.
    Returns None for non-polygon modes.  The array is read-only (shared between calls).
    """
    if BASE.get(mode) != GL_TRIANGLES:
        return None
    if n <= 4096:
        return _polygon_edges_cached(mode, n)
    return _polygon_edges(mode, n)


@lru_cache(maxsize=512)
def _polygon_edges_cached(mode: int, n: int) -> np.ndarray:
    e = _polygon_edges(mode, n)
    e.setflags(write=False)
    return e


def _polygon_edges(mode: int, n: int) -> np.ndarray:
    if mode in (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN):
        t = len(indices(mode, n)) // 3
        return np.ones((t, 3), dtype=bool)
    if mode in (GL_QUADS, GL_QUAD_STRIP):
        t = len(indices(mode, n)) // 3
        pattern = _QUAD_EDGES_013 if mode == GL_QUADS else _QUAD_STRIP_EDGES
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


def line_stipple_resets(mode: int, n: int) -> np.ndarray | None:
    """For line primitives, per output segment, whether the line stipple counter restarts at
    it (section 3.5.2: at every segment of GL_LINES, at the first one of a strip or loop)."""
    if BASE.get(mode) != GL_LINES:
        return None
    count = len(indices(mode, n)) // 2
    if mode == GL_LINES:
        return np.ones(count, dtype=bool)
    resets = np.zeros(count, dtype=bool)
    resets[:1] = True
    return resets


class SegmentBuilder:
    """Consecutive GL primitive runs -> segments of one base type each, in order.

    A segment is ``(base, indices, edges)``: int32 indices of base primitives and, for
    triangles, per-corner polygon edge flags (see :func:`polygon_edges`); for lines, per line,
    whether the stipple counter restarts there (:func:`line_stipple_resets`).  Consecutive runs
    of one base type share a segment: one draw call, the same result as separate ones.
    """

    def __init__(self) -> None:
        self.segments: list = []

    def add(self, mode: int, count: int, first: int = 0, edge_flags: np.ndarray | None = None,
            remap: np.ndarray | None = None, along_02: np.ndarray | None = None) -> None:
        """Add ``count`` vertices of ``mode`` from vertex ``first`` on (or, with ``remap``, the
        vertices ``remap[0:count]``).  ``edge_flags``: per vertex, the glEdgeFlag values;
        ``along_02``: for GL_QUADS, per quad, whether to split it along v0-v2
        (:func:`quad_indices`)."""
        base = BASE[mode]
        if along_02 is not None and along_02.any():
            local, edges = quad_indices(along_02)
        else:
            local = indices(mode, count)
            edges = polygon_edges(mode, count)
            if base == GL_LINES:
                edges = line_stipple_resets(mode, count)
        if not len(local):
            return
        if remap is not None:
            idx = remap[local].astype(np.int32)
        elif mode in IDENTITY:  # the vertices in order: a shared range the renderer draws
            idx = identity(first, len(local))  # unindexed
        else:
            idx = local + np.int32(first)
        if base == GL_TRIANGLES and edges is not None and edge_flags is not None:
            # with ``remap`` the flags are per element of the run, else per batch vertex
            at = local if remap is not None else idx
            edges = edges & edge_flags[at.reshape(-1, 3)]
        if self.segments and self.segments[-1][0] == base:
            _, pidx, pedges = self.segments[-1]
            if base == GL_TRIANGLES:
                merged_edges = np.vstack((pedges, edges))
            elif base == GL_LINES:
                merged_edges = np.concatenate((pedges, edges))
            else:
                merged_edges = None
            self.segments[-1] = (base, np.concatenate((pidx, idx)), merged_edges)
        else:
            self.segments.append((base, np.ascontiguousarray(idx, dtype=np.int32), edges))
