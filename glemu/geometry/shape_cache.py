"""Tessellated library shapes (GLU quadrics, GLUT solids), built once and drawn from GPU buffers.

The C libraries issue a shape as glBegin/glEnd blocks (libGLU) or glDrawArrays/glDrawElements
calls (freeglut) every time it is drawn.  Their output is a pure function of the parameters, so
glemu builds it once per parameter set and per context: the ``list[Primitive]`` of
:mod:`glemu.shapes` becomes one interleaved vertex array in glemu's layout
(:mod:`glemu.geometry.vertices`) and the base-primitive segments of
:mod:`glemu.geometry.primitives` (section 2.6.1 of the GL 2.1 specification: the same
decomposition and provoking vertices immediate mode uses), uploaded once as a display-list
geometry item and replayed by the same machinery display lists use.

Attributes a shape does not set (the colour always; the normal with GLU_NONE or before the first
glNormal; the texture coordinates without GLU texturing) are stored as NaN and take the current
value at draw time (:func:`glemu.geometry.display_lists.fill_inherited`), as they would in GL.

The decomposition is fixed when the shape is built, which is right for every mode the libraries
use (no shape is drawn with GL_QUADS, whose split a renderer may choose per draw).

Inside glNewList the item is appended to the list being compiled (its own buffers: deleting the
list must not free the cache's); between glBegin and glEnd the draw is GL_INVALID_OPERATION
(section 2.6.3: the library's glBegin / glDrawArrays would be).  The cache is a per-context LRU,
bounded in entries and in vertices, so per-frame parameter changes cannot make it grow without
limit.
"""
from __future__ import annotations

import weakref
from collections import OrderedDict
from collections.abc import Hashable
from dataclasses import dataclass
from typing import Callable

import numpy as np

from glemu.context import GL_INVALID_OPERATION, RECORDER, Context, current
from glemu.geometry import display_lists as DL
from glemu.geometry import primitives as P
from glemu.geometry.vertices import NRM, STRIDE, TEX
from glemu.shapes.primitive import Primitive

#: Most shapes one context keeps, and most vertices they may hold together (~60 bytes each).
MAX_ENTRIES = 128
MAX_VERTICES = 1 << 20


@dataclass
class Geometry:
    """A shape in glemu's vertex layout, before upload."""

    vertices: np.ndarray  # (n, STRIDE) float32, NaN where the attribute is inherited
    segments: list  # as glemu.geometry.primitives.SegmentBuilder makes them
    after: dict  # current values the shape leaves behind: "normal", "texcoord" (GL order)

    @property
    def count(self) -> int:
        return int(self.vertices.shape[0])


def build(prims: list[Primitive]) -> Geometry:
    """Vertices and segments of ``prims``, in their order (consecutive primitives of one base
    type share a segment: one draw call, same result as separate ones)."""
    n = sum(p.count for p in prims)
    v = np.full((n, STRIDE), np.nan, dtype=np.float32)
    v[:, 3] = 1.0
    builder = P.SegmentBuilder()
    after: dict = {}
    first = 0
    for p in prims:
        k = p.count
        rows = slice(first, first + k)
        v[rows, 0:3] = p.positions
        if p.normals is not None:
            v[rows, NRM] = p.normals
            if k and not np.isnan(p.normals[-1, 0]):
                after["normal"] = tuple(float(x) for x in p.normals[-1])
        if p.texcoords is not None:
            v[rows, TEX.start:TEX.start + 2] = p.texcoords
            v[rows, TEX.start + 2] = 0.0
            v[rows, TEX.start + 3] = 1.0
            if k:
                s, t = (float(x) for x in p.texcoords[-1])
                after["texcoord"] = (s, t, 0.0, 1.0)
        builder.add(p.mode, k, first)
        first += k
    return Geometry(v, builder.segments, after)


class Entry:
    """One cached shape: its geometry and, when it has any, the uploaded display-list item."""

    def __init__(self, ctx: Context, geometry: Geometry) -> None:
        self.geometry = geometry
        self.item: DL.GeometryItem | None = None
        self.no_edges: list | None = None
        if geometry.segments:
            self.item = ctx._make_geometry(geometry.vertices, None, geometry.segments)

    def segments_without_edges(self) -> list:
        """The item's segments with every polygon edge flagged off (glEdgeFlag(GL_FALSE) before
        the shape: section 3.5.4, polygon-mode outlines and points draw no such edge)."""
        if self.no_edges is None:
            self.no_edges = [(b, f, c, e if e is None or b == 1 else np.zeros_like(e))
                             for b, f, c, e in self.item.segments]  # 1: GL_LINES
        return self.no_edges

    def release(self) -> None:
        if self.item is not None:
            self.item.source.release()
            self.item = None


class ShapeCache:
    """A context's tessellated shapes, least recently used first out."""

    def __init__(self, ctx: Context, max_entries: int = MAX_ENTRIES,
                 max_vertices: int = MAX_VERTICES) -> None:
        self._ctx = weakref.ref(ctx)
        self.max_entries = max_entries
        self.max_vertices = max_vertices
        self._entries: OrderedDict[Hashable, Entry] = OrderedDict()
        self.vertices = 0
        self.builds = 0
        self.hits = 0
        self.evictions = 0

    def __len__(self) -> int:
        return len(self._entries)

    def __contains__(self, key: Hashable) -> bool:
        return key in self._entries

    def get(self, key: Hashable, generate: Callable[[], list[Primitive]]) -> Entry:
        """The entry for ``key``, generated (``generate()`` -> primitives) on a miss.  Errors
        from ``generate`` propagate and nothing is cached."""
        entry = self._entries.get(key)
        if entry is not None:
            self._entries.move_to_end(key)
            self.hits += 1
            return entry
        geometry = build(generate())
        entry = Entry(self._ctx(), geometry)
        self.builds += 1
        self._entries[key] = entry
        self.vertices += geometry.count
        while len(self._entries) > 1 and (len(self._entries) > self.max_entries
                                          or self.vertices > self.max_vertices):
            _, old = self._entries.popitem(last=False)
            self.vertices -= old.geometry.count
            old.release()
            self.evictions += 1
        return entry

    def release(self) -> None:
        for entry in self._entries.values():
            entry.release()
        self._entries.clear()
        self.vertices = 0


_caches: weakref.WeakKeyDictionary[Context, ShapeCache] = weakref.WeakKeyDictionary()


def cache_for(ctx: Context) -> ShapeCache:
    """The shape cache of ``ctx`` (created on first use, freed with the context)."""
    cache = _caches.get(ctx)
    if cache is None:
        cache = _caches[ctx] = ShapeCache(ctx)
        ctx.release_hooks.append(cache.release)
    return cache


def draw(name: str, key: Hashable, generate: Callable[[], list[Primitive]],
         set_current: bool = True) -> Entry | None:
    """Draw the shape ``key`` (built by ``generate`` on a miss) as GL function ``name`` would.

    Outside a display list: the pending immediate batch is drawn first, then the shape with the
    current colour / normal / texture coordinates filling what it does not set; afterwards, with
    ``set_current``, the current normal and texture coordinates are the last ones the shape set
    (what glNormal3f / glTexCoord2f leave in libGLU; freeglut's vertex arrays leave them
    unchanged, section 2.8).  Inside glNewList the shape is compiled into the list instead.
    Returns the cache entry, or None when nothing was issued (GL_INVALID_OPERATION inside
    glBegin/glEnd).
    """
    ctx = current()
    entry = cache_for(ctx).get(key, generate)
    if RECORDER.active:
        ctx.set_error(GL_INVALID_OPERATION, name, (), f"{name} between glBegin and glEnd")
        return None
    after = entry.geometry.after if set_current else {}
    if ctx.compiling is not None:
        ctx.close_list_chunk()
        g = entry.geometry
        if g.segments:
            ctx.compiling.items.append(("geometry", ctx._make_geometry(g.vertices, None,
                                                                       g.segments)))
        if after:
            ctx.compiling.items.append(("current", dict(after)))
        if not ctx.compiling.executes:
            return entry
    item = entry.item
    if item is not None and not ctx.join_geometry(item):
        if RECORDER.open:
            ctx.flush()
        if ctx.state.current.edge_flag:
            ctx._draw_geometry_item(item)
        else:
            segments = item.segments
            item.segments = entry.segments_without_edges()
            try:
                ctx._draw_geometry_item(item)
            finally:
                item.segments = segments
    ctx.set_current(normal=after.get("normal"), texcoord=after.get("texcoord"))
    return entry
