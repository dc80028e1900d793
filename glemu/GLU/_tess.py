"""The GLU polygon tessellator (GLU 1.3 specification, chapter 5), with PyOpenGL's names and
calling conventions: gluNewTess, gluTessBeginPolygon(tess, data), gluTessVertex(tess,
location, data), gluTessCallback ... and the GLU 1.0 gluBeginPolygon / gluNextContour /
gluEndPolygon.

What libGLU (Mesa's, which tests reach through PyOpenGL) does, and glemu with it:

* the state machine: a call out of order reports GLU_TESS_MISSING_BEGIN_POLYGON,
  _BEGIN_CONTOUR, _END_POLYGON or _END_CONTOUR through the error callback and goes on as if
  the missing calls had been made (a polygon begun again while one is open is discarded);
* gluTessProperty: GLU_TESS_WINDING_RULE (the five rules), GLU_TESS_BOUNDARY_ONLY,
  GLU_TESS_TOLERANCE (0 .. 1, stored; libGLU never uses it); another name is GLU_INVALID_ENUM,
  a value out of range GLU_INVALID_VALUE - and a winding rule that is not one of the five
  falls through to GLU_TESS_BOUNDARY_ONLY, as in libGLU (tess.c: no ``return`` after the
  winding rule switch), setting boundary-only mode without an error;
* the plane: gluTessNormal's, or one computed from the vertices (libGLU's rule: the two
  vertices furthest apart along an axis, the third making the largest triangle), the
  vertices projected on the coordinate plane across the normal's longest axis; with a
  computed normal the sweep plane is turned so that the contours' total signed area is
  positive;
* a single contour of at most 100 vertices, with no edge-flag callback, that is convex as a
  fan from its first vertex is emitted as that fan (GL_TRIANGLE_FAN, GL_TRIANGLES for 3
  vertices, GL_LINE_LOOP in boundary-only mode) - libGLU's fast path, so smooth-shaded
  convex polygons interpolate exactly as with libGLU;
* anything else goes through the arrangement and winding rule of :mod:`._tess_region` and
  the triangulation of :mod:`._tess_triangulate`: GL_TRIANGLES (with edge flags when an
  edge-flag callback is set: TRUE before a vertex whose edge to the next one is on the
  region's boundary), or in boundary-only mode one GL_LINE_LOOP per boundary contour, the
  inside on its left (outer contours counter-clockwise about the normal, holes clockwise);
* crossing edges meet at a new vertex from the combine callback (its coordinates, the four
  end vertices' data and their weights); without one, GLU_TESS_NEED_COMBINE_CALLBACK is
  reported and the polygon draws nothing.  Coincident vertices are merged, the combine
  callback (if any) called with the two data and weights 0.5, 0.5.

The triangulation is glemu's own: it covers exactly libGLU's region, with other triangles
(libGLU's are fans and strips of its sweep's monotone regions), so flat-coloured polygons
and colours affine in position draw the same pixels; other per-vertex data interpolate
differently inside the polygon.
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np

from glemu.GLU import _tess_region as TR
from glemu.GLU import _tess_triangulate as TT
from glemu.GLU._objects import live

__all__ = ["GLUtesselator", "GLUtesselatorObj", "GLUtriangulatorObj", "gluBeginPolygon",
           "gluDeleteTess", "gluEndPolygon", "gluGetTessProperty", "gluNewTess",
           "gluNextContour", "gluTessBeginContour", "gluTessBeginPolygon", "gluTessCallback",
           "gluTessEndContour", "gluTessEndPolygon", "gluTessNormal", "gluTessProperty",
           "gluTessVertex"]

GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_FAN = 0x0002, 0x0004, 0x0006

TESS_BEGIN, TESS_VERTEX, TESS_END, TESS_ERROR, TESS_EDGE_FLAG, TESS_COMBINE = range(100100,
                                                                                    100106)
TESS_BEGIN_DATA, TESS_VERTEX_DATA, TESS_END_DATA, TESS_ERROR_DATA = range(100106, 100110)
TESS_EDGE_FLAG_DATA, TESS_COMBINE_DATA = 100110, 100111
_CALLBACKS = frozenset(range(100100, 100112))

WINDING_RULE, BOUNDARY_ONLY, TOLERANCE = 100140, 100141, 100142
MISSING_BEGIN_POLYGON, MISSING_BEGIN_CONTOUR = 100151, 100152
MISSING_END_POLYGON, MISSING_END_CONTOUR = 100153, 100154
COORD_TOO_LARGE, NEED_COMBINE_CALLBACK = 100155, 100156
INVALID_ENUM, INVALID_VALUE = 100900, 100901
_RULES = (TR.WINDING_ODD, TR.WINDING_NONZERO, TR.WINDING_POSITIVE, TR.WINDING_NEGATIVE,
          TR.WINDING_ABS_GEQ_TWO)

#: GLU_TESS_MAX_COORD: larger coordinates are clamped (and GLU_TESS_COORD_TOO_LARGE reported).
MAX_COORD = 1.0e150
#: libGLU's TESS_MAX_CACHE: the most vertices of a single contour its fast path takes.
_MAX_CACHE = 100

_DORMANT, _IN_POLYGON, _IN_CONTOUR = 0, 1, 2
#: the polygon data of a polygon begun by libGLU itself (C's NULL, not Python's None, which
#: PyOpenGL passes to libGLU as a handle like any other object)
_NULL = object()


class GLUtesselator:
    """A tessellator object (gluNewTess): libGLU's defaults are GLU_TESS_WINDING_ODD, not
    boundary-only, tolerance 0, normal (0, 0, 0) (computed), no callbacks."""

    def __init__(self) -> None:
        self.callbacks: dict[int, Callable[..., Any]] = {}
        self.winding_rule = TR.WINDING_ODD
        self.boundary_only = False
        self.tolerance = 0.0
        self.normal = (0.0, 0.0, 0.0)
        self.state = _DORMANT
        self.polygon_data: Any = _NULL
        self.deleted = False
        self._reset()

    def _reset(self) -> None:
        self.coords: list[tuple[float, float, float]] = []
        self.data: list[Any] = []
        self.contours: list[list[int]] = []

    def __repr__(self) -> str:
        return "<GLUtesselator deleted>" if self.deleted else "<GLUtesselator>"

    # -- callbacks, with PyOpenGL's argument conventions ---------------------------------
    def _pick(self, plain: int, with_data: int):
        """libGLU calls the _DATA callback when one is set, else the plain one."""
        f = self.callbacks.get(with_data)
        if f is not None:
            return lambda *args: f(*args, self._data())
        return self.callbacks.get(plain)

    def _data(self):
        """The polygon data as PyOpenGL's wrappers pass it (C's NULL as None)."""
        return None if self.polygon_data is _NULL else self.polygon_data

    def error(self, code: int) -> None:
        f = self._pick(TESS_ERROR, TESS_ERROR_DATA)
        if f is not None:
            f(int(code))

    def _vertex_callback(self):
        f = self.callbacks.get(TESS_VERTEX_DATA)
        if f is not None:
            # PyOpenGL's vertex wrapper leaves a NULL polygon data out (that of a polygon
            # libGLU began itself: gluBeginPolygon, or a missing gluTessBeginPolygon)
            if self.polygon_data is _NULL:
                return f
            return lambda v: f(v, self.polygon_data)
        return self.callbacks.get(TESS_VERTEX)

    def _combine(self, coords, data, weights, needed: bool) -> tuple[bool, Any]:
        """Call the combine callback: (True, its result), or (False, None) without one."""
        f = self.callbacks.get(TESS_COMBINE_DATA)
        args: tuple = ()
        if f is not None:
            args = (self._data(),)
        else:
            f = self.callbacks.get(TESS_COMBINE)
        if f is None:
            return False, None
        return True, f(np.array(coords, dtype=np.float64), list(data),
                       np.array(weights, dtype=np.float32), *args)

    # -- the state machine (libGLU's GotoState) -----------------------------------------
    def require(self, state: int) -> None:
        while self.state != state:
            if self.state < state:
                if self.state == _DORMANT:
                    self.error(MISSING_BEGIN_POLYGON)
                    self.begin_polygon(_NULL)
                else:
                    self.error(MISSING_BEGIN_CONTOUR)
                    self.begin_contour()
            elif self.state == _IN_CONTOUR:
                self.error(MISSING_END_CONTOUR)
                self.end_contour()
            else:
                self.error(MISSING_END_POLYGON)
                self._reset()
                self.state = _DORMANT

    def begin_polygon(self, data) -> None:
        self.require(_DORMANT)
        self.state = _IN_POLYGON
        self.polygon_data = data
        self._reset()

    def begin_contour(self) -> None:
        self.require(_IN_POLYGON)
        self.state = _IN_CONTOUR
        self.contours.append([])

    def vertex(self, location, data) -> None:
        self.require(_IN_CONTOUR)
        c = [float(x) for x in location]
        if any(abs(x) > MAX_COORD for x in c):
            c = [min(max(x, -MAX_COORD), MAX_COORD) for x in c]
            self.error(COORD_TOO_LARGE)
        self.contours[-1].append(len(self.coords))
        self.coords.append((c[0], c[1], c[2]))
        self.data.append(data)

    def end_contour(self) -> None:
        self.require(_IN_CONTOUR)
        self.state = _IN_POLYGON

    def end_polygon(self) -> None:
        self.require(_IN_POLYGON)
        self.state = _DORMANT
        try:
            contours = [c for c in self.contours if c]
            edge_flags = TESS_EDGE_FLAG in self.callbacks or TESS_EDGE_FLAG_DATA in self.callbacks
            if (len(contours) <= 1 and not edge_flags
                    and (not contours or len(contours[0]) <= _MAX_CACHE)):
                if self._render_fan(contours[0] if contours else []):
                    return
            self._render_mesh(contours)
        finally:
            self._reset()
            self.polygon_data = _NULL

    # -- output ---------------------------------------------------------------------------
    def _renders(self) -> bool:
        return any(k in self.callbacks for k in (
            TESS_BEGIN, TESS_BEGIN_DATA, TESS_VERTEX, TESS_VERTEX_DATA, TESS_END,
            TESS_END_DATA, TESS_EDGE_FLAG, TESS_EDGE_FLAG_DATA))

    def _emit(self, mode: int, vertices, flags=None) -> None:
        begin = self._pick(TESS_BEGIN, TESS_BEGIN_DATA)
        vertex = self._vertex_callback()
        end = self._pick(TESS_END, TESS_END_DATA)
        edge = self._pick(TESS_EDGE_FLAG, TESS_EDGE_FLAG_DATA)
        if begin is not None:
            begin(mode)
        state = None
        for k, v in enumerate(vertices):
            if flags is not None and edge is not None and flags[k] != state:
                state = flags[k]
                edge(1 if state else 0)
            if vertex is not None:
                vertex(self.data[v])
        if end is not None:
            end()

    def _render_fan(self, contour: list[int]) -> bool:
        """libGLU's fast path for one small contour: emitted as a fan from its first vertex
        when every fan triangle turns the same way about the normal (the given one, or the
        sum of the fan triangles' normals with the backward ones reversed).  False when the
        triangles disagree: the general path then takes the contour."""
        if len(contour) < 3:
            return True
        P = np.asarray([self.coords[v] for v in contour], dtype=np.float64)
        d = P[1:] - P[0]
        n = np.cross(d[:-1], d[1:])
        norm = np.asarray(self.normal, dtype=np.float64)
        if not norm.any():
            norm = np.zeros(3)
            for t in n:
                norm = norm + t if float(np.dot(t, norm)) >= 0 else norm - t
        dots = n @ norm
        if (dots > 0).any() and (dots < 0).any():
            return False
        sign = 1 if (dots > 0).any() else (-1 if (dots < 0).any() else 0)
        if sign == 0:
            return True
        rule = self.winding_rule
        if (rule == TR.WINDING_ABS_GEQ_TWO or (rule == TR.WINDING_POSITIVE and sign < 0)
                or (rule == TR.WINDING_NEGATIVE and sign > 0)):
            return True
        order = contour if sign > 0 else [contour[0], *reversed(contour[1:])]
        mode = (GL_LINE_LOOP if self.boundary_only
                else GL_TRIANGLE_FAN if len(contour) > 3 else GL_TRIANGLES)
        self._emit(mode, order)
        return True

    def _project(self, contours: list[list[int]]) -> list[tuple[float, float]]:
        """The sweep-plane coordinates (s, t) of every vertex (libGLU's __gl_projectPolygon)."""
        C = np.asarray(self.coords, dtype=np.float64).reshape(-1, 3)
        norm = np.asarray(self.normal, dtype=np.float64)
        computed = not norm.any()
        if computed:
            # in libGLU's mesh order: each contour from its second vertex, its first last
            # (the order decides ties, and the sign where the contours' area is 0)
            norm = _computed_normal(C[[v for c in contours for v in c[1:] + c[:1]]])
        i = int(np.argmax(np.abs(norm)))  # ties go to the lower axis, as LongAxis's
        s = C[:, (i + 1) % 3]
        t = C[:, (i + 2) % 3] * (1.0 if norm[i] > 0 else -1.0)
        if computed:
            area = 0.0
            for c in contours:
                cs, ct = s[c], t[c]
                area += float(((cs - np.roll(cs, -1)) * (ct + np.roll(ct, -1))).sum())
            if area < 0:
                t = -t
        return list(zip(s.tolist(), t.tolist()))

    def _render_mesh(self, contours: list[list[int]]) -> None:
        if not contours:
            return
        points = self._project(contours)
        failed = []

        def merge(keep: int, other: int) -> None:
            called, result = self._combine(self.coords[keep], (
                self.data[keep], self.data[other], None, None), (0.5, 0.5, 0.0, 0.0), False)
            if called:
                self.data[keep] = result

        def new_vertex(v, st, sources, weights) -> None:
            # libGLU's weights are GLfloats, and the coordinates their weighted sum
            weights = np.asarray(weights, dtype=np.float32)
            C = np.asarray([self.coords[k] for k in sources], dtype=np.float64)
            xyz = tuple((weights.astype(np.float64) @ C).tolist())
            self.coords.append(xyz)
            called, result = self._combine(xyz, [self.data[k] for k in sources], weights,
                                           True)
            if not called and not failed:
                self.error(NEED_COMBINE_CALLBACK)
                failed.append(True)
            self.data.append(result)

        arrangement = TR.Arrangement(points, contours, merge, new_vertex)
        if failed:
            return
        boundary = TR.region(arrangement.points, arrangement.edges, self.winding_rule)
        if not self._renders():
            return
        if self.boundary_only:
            for loop in TT.boundary_loops(arrangement.points, boundary):
                self._emit(GL_LINE_LOOP, loop)
            return
        triangles = TT.triangulate(arrangement.points, boundary)
        if not triangles:
            return
        vertices = [v for tri in triangles for v in tri]
        flags = None
        if TESS_EDGE_FLAG in self.callbacks or TESS_EDGE_FLAG_DATA in self.callbacks:
            # before each vertex: whether its edge to the triangle's next vertex is boundary
            on_boundary = set(boundary)
            flags = [(tri[k], tri[(k + 1) % 3]) in on_boundary
                     for tri in triangles for k in range(3)]
        self._emit(GL_TRIANGLES, vertices, flags)


def _computed_normal(C: np.ndarray) -> np.ndarray:
    """libGLU's polygon normal (normal.c ComputeNormal): along the axis of largest extent
    take the extreme vertices v1, v2; the normal is (v1 - v2) x (v - v2) for the vertex v
    making it longest.  All vertices equal: +z; all on a line: the axis least along it."""
    if not len(C):
        return np.array([0.0, 0.0, 1.0])
    lo_i, hi_i = np.argmin(C, axis=0), np.argmax(C, axis=0)
    extent = C.max(axis=0) - C.min(axis=0)
    i = 0
    if extent[1] > extent[0]:
        i = 1
    if extent[2] > extent[i]:
        i = 2
    if extent[i] <= 0:
        return np.array([0.0, 0.0, 1.0])
    v1, v2 = C[lo_i[i]], C[hi_i[i]]
    d1 = v1 - v2
    n = np.cross(d1[None, :], C - v2)
    len2 = (n * n).sum(axis=1)
    k = int(np.argmax(len2))
    if len2[k] <= 0:
        norm = np.zeros(3)
        a = np.abs(d1)
        j = 0
        if a[1] < a[0]:
            j = 1
        if a[2] < a[j]:
            j = 2
        norm[j] = 1.0
        return norm
    return n[k]


GLUtesselatorObj = GLUtriangulatorObj = GLUtesselator


def _live(tess) -> GLUtesselator:
    return live(tess, GLUtesselator, "tessellator", "gluNewTess", "gluDeleteTess")


def gluNewTess() -> GLUtesselator:
    """GLU 1.3, section 5.1: a new tessellator object."""
    return GLUtesselator()


def gluDeleteTess(tess) -> None:
    """GLU 1.3, section 5.1: delete ``tess`` (a polygon still open is abandoned, with the
    missing-end errors libGLU reports); using it afterwards raises GLUError."""
    t = _live(tess)
    t.require(_DORMANT)
    t.deleted = True


def gluTessBeginPolygon(tess, data=None) -> None:
    """GLU 1.3, section 5.2: begin a polygon; ``data`` is passed to the _DATA callbacks."""
    _live(tess).begin_polygon(data)


def gluTessBeginContour(tess) -> None:
    """GLU 1.3, section 5.2: begin a contour of the current polygon."""
    _live(tess).begin_contour()


def gluTessVertex(tess, location, data=None) -> None:
    """GLU 1.3, section 5.2: a vertex at ``location`` (3 doubles); ``data`` is what the
    vertex callback receives for it."""
    t = _live(tess)
    loc = np.asarray(location, dtype=np.float64).ravel()
    if loc.size != 3:
        raise ValueError(f"Require 3 doubles for array location, got: {location}")
    t.vertex(loc.tolist(), data)


def gluTessEndContour(tess) -> None:
    """GLU 1.3, section 5.2: end the current contour."""
    _live(tess).end_contour()


def gluTessEndPolygon(tess) -> None:
    """GLU 1.3, section 5.2: end the polygon: tessellate it and call the callbacks."""
    _live(tess).end_polygon()


def gluTessCallback(tess, which, function):
    """GLU 1.3, section 5.3: set (or with None, remove) a callback.  A ``which`` that is not
    a tessellator callback raises ValueError, as PyOpenGL does before libGLU sees it."""
    t = _live(tess)
    w = int(which)
    if w not in _CALLBACKS:
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    if function is None:
        t.callbacks.pop(w, None)
        return None
    if not callable(function):
        raise TypeError(f"Require a callable callback, got:  {function}")
    t.callbacks[w] = function
    return function


def gluTessProperty(tess, which, value) -> None:
    """GLU 1.3, section 5.4: GLU_TESS_WINDING_RULE, GLU_TESS_BOUNDARY_ONLY or
    GLU_TESS_TOLERANCE (libGLU's validation, fall-through included: see the module)."""
    t = _live(tess)
    w, value = int(which), float(value)
    if w == TOLERANCE:
        if 0.0 <= value <= 1.0:
            t.tolerance = value
            return
        t.error(INVALID_VALUE)
        return
    if w == WINDING_RULE:
        rule = int(value) & 0xFFFFFFFF
        if rule != value:
            t.error(INVALID_VALUE)
            return
        if rule in _RULES:
            t.winding_rule = rule
            return
        w = BOUNDARY_ONLY  # libGLU's fall-through into the next case
    if w == BOUNDARY_ONLY:
        t.boundary_only = value != 0.0
        return
    t.error(INVALID_ENUM)


def gluGetTessProperty(tess, which, data=None) -> float:
    """GLU 1.3, section 5.4: a property's value (a float, as PyOpenGL returns it); another
    name gives 0.0 and GLU_INVALID_ENUM."""
    t = _live(tess)
    w = int(which)
    if w == TOLERANCE:
        value = t.tolerance
    elif w == WINDING_RULE:
        value = float(t.winding_rule)
    elif w == BOUNDARY_ONLY:
        value = 1.0 if t.boundary_only else 0.0
    else:
        value = 0.0
        t.error(INVALID_ENUM)
    if data is not None:
        np.asarray(data).reshape(-1)[0] = value
    return value


def gluTessNormal(tess, valueX, valueY, valueZ) -> None:
    """GLU 1.3, section 5.4: the polygon's normal; (0, 0, 0), the default, computes it."""
    _live(tess).normal = (float(valueX), float(valueY), float(valueZ))


def gluBeginPolygon(tess) -> None:
    """GLU 1.0 (GLU 1.3, section 5.7): gluTessBeginPolygon(tess, None) and
    gluTessBeginContour."""
    t = _live(tess)
    t.begin_polygon(_NULL)
    t.begin_contour()


def gluNextContour(tess, type) -> None:  # noqa: A002 - PyOpenGL's argument name
    """GLU 1.0 (GLU 1.3, section 5.7): end the contour and begin another (``type`` is
    ignored, as in libGLU)."""
    t = _live(tess)
    t.end_contour()
    t.begin_contour()


def gluEndPolygon(tess) -> None:
    """GLU 1.0 (GLU 1.3, section 5.7): gluTessEndContour and gluTessEndPolygon."""
    t = _live(tess)
    t.end_contour()
    t.end_polygon()
