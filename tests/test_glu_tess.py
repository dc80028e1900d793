"""glemu.GLU's polygon tessellator (GLU 1.3, chapter 5) against libGLU, reached through
PyOpenGL's OpenGL.GLU on the Mesa reference context.

Frames: each scene is drawn by Mesa with libGLU and by glemu with its tessellator, the same
calls (``scene(gl, glu)``), the vertex callbacks being the GL module's own glVertex3dv etc.
Tolerance 0 differing pixels (a channel off by more than 1; tests/differential.py): glemu's
triangles are not libGLU's, but they cover exactly the same region, so a flat colour - or a
colour affine in position, which any triangulation interpolates alike - gives the same pixels.

Callbacks: glemu's sequences are compared with libGLU's where they are libGLU's by rule (the
single-contour fan, errors, boundary loops as sets of directed edges, the flagged edges);
elsewhere by structure (only input or combined vertices, the same area, the same number of
combine calls).
"""
from __future__ import annotations

import numpy as np
import pytest

import glemu.GLU as EGLU
from glemu.error import GLUError

pytestmark = pytest.mark.oracle

RULES = ("GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO", "GLU_TESS_WINDING_POSITIVE",
         "GLU_TESS_WINDING_NEGATIVE", "GLU_TESS_WINDING_ABS_GEQ_TWO")

# The Red Book's tess.c: a rectangle with a triangular hole, and a self-intersecting star.
RECT = [(50, 50), (200, 50), (200, 200), (50, 200)]
HOLE = [(75, 75), (125, 175), (175, 75)]
STAR = [(250, 50), (325, 200), (400, 50), (250, 150), (400, 150)]

# The Red Book's tesswind.c contour sets.
RECTS = [[(50, 50), (300, 50), (300, 300), (50, 300)],
         [(100, 100), (250, 100), (250, 250), (100, 250)],
         [(150, 150), (200, 150), (200, 200), (150, 200)]]
RECTS_REVERSED = [RECTS[0], RECTS[1][::-1], RECTS[2][::-1]]
SPIRAL = [[(400, 250), (400, 50), (50, 50), (50, 400), (350, 400), (350, 100), (100, 100),
           (100, 350), (300, 350), (300, 150), (150, 150), (150, 300), (250, 300), (250, 200),
           (200, 200), (200, 250)]]
QUADS_TRI = [[(50, 150), (350, 150), (350, 200), (50, 200)],
             [(100, 100), (300, 100), (300, 350), (100, 350)],
             [(200, 50), (250, 300), (150, 300)]]
CONTOUR_SETS = {"rects": RECTS, "rects_reversed": RECTS_REVERSED, "spiral": SPIRAL,
                "quads_tri": QUADS_TRI, "star": [STAR], "rect_hole": [RECT, HOLE]}


def ortho(gl, size=450.0):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, size, 0.0, size, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)


def combine_xyz(coords, data, weights):
    """Red Book style combine: the new vertex at ``coords``, its colour (if the vertices
    have one) the weighted sum."""
    xyz = (float(coords[0]), float(coords[1]), float(coords[2]))
    if all(d is None or len(d) == 3 for d in data):
        return xyz
    rgb = [0.0, 0.0, 0.0]
    for d, w in zip(data, weights):
        if d is not None:
            for k in range(3):
                rgb[k] += float(w) * d[3 + k]
    return (*xyz, *rgb)


def affine_colour(x, y):
    """A colour affine in position: every triangulation interpolates it alike."""
    return (0.1 + x / 600.0, 0.9 - y / 600.0, 0.2 + (x + y) / 1200.0)


def tessellate(gl, glu, contours, rule="GLU_TESS_WINDING_ODD", boundary=False,
               coloured=False, edge_flags=False, normal=None, z=0.0):
    """Tessellate ``contours`` with the GL module's own functions as callbacks."""
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, gl.glBegin)
    glu.gluTessCallback(tess, glu.GLU_TESS_END, gl.glEnd)
    if coloured:
        def vertex(d):
            gl.glColor3d(d[3], d[4], d[5])
            gl.glVertex3d(d[0], d[1], d[2])
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, vertex)
    else:
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, gl.glVertex3dv)
    glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE, combine_xyz)
    if edge_flags:
        glu.gluTessCallback(tess, glu.GLU_TESS_EDGE_FLAG, gl.glEdgeFlag)

    def vertex_data(p):
        v = (float(p[0]), float(p[1]), float(p[2]) if len(p) > 2 else z)
        return v + affine_colour(v[0], v[1]) if coloured else v

    feed(glu, tess, contours, rule, boundary, normal, None, vertex_data)


def feed(glu, tess, contours, rule, boundary, normal, polygon_data, vertex_data):
    """Set the properties, give the contours (``vertex_data(point)`` the data of each
    vertex, its first three values the location), tessellate, delete the tessellator."""
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, getattr(glu, rule))
    glu.gluTessProperty(tess, glu.GLU_TESS_BOUNDARY_ONLY, 1 if boundary else 0)
    if normal is not None:
        glu.gluTessNormal(tess, *normal)
    glu.gluTessBeginPolygon(tess, polygon_data)
    for contour in contours:
        glu.gluTessBeginContour(tess)
        for p in contour:
            v = vertex_data(p)
            glu.gluTessVertex(tess, v[:3], v)
        glu.gluTessEndContour(tess)
    glu.gluTessEndPolygon(tess)
    glu.gluDeleteTess(tess)


# -- frames --------------------------------------------------------------------------------
def test_redbook_tess(diff96):
    """tess.c: the rectangle with its triangular hole (flat colour) and the star, whose
    crossings the combine callback makes, smooth-shaded in colours affine in position."""

    def scene(gl, glu):
        ortho(gl)
        gl.glColor3f(0.9, 0.6, 0.2)
        tessellate(gl, glu, [RECT, HOLE])
        gl.glShadeModel(gl.GL_SMOOTH)
        tessellate(gl, glu, [STAR], rule="GLU_TESS_WINDING_POSITIVE", coloured=True)

    diff96.compare(scene).assert_close(0, min_drawn=1000)


@pytest.mark.parametrize("rule", RULES)
@pytest.mark.parametrize("name", sorted(CONTOUR_SETS))
def test_winding_rule_frames(diff, name, rule):
    """tesswind.c's contour sets (and tess.c's) filled by each winding rule."""

    def scene(gl, glu):
        ortho(gl)
        gl.glColor3f(0.3, 0.8, 0.5)
        tessellate(gl, glu, CONTOUR_SETS[name], rule=rule)

    cmp = diff.compare(scene)
    cmp.assert_close(0, min_drawn=0)


def random_polygon(seed):
    """1 to 3 random contours of 3 to 9 vertices: on a coarse grid (vertices on edges,
    collinear overlaps, shared vertices) or anywhere; a winding rule; filled or boundary."""
    rng = np.random.default_rng(seed)
    grid = seed % 2 == 0
    contours = []
    for _ in range(int(rng.integers(1, 4))):
        n = int(rng.integers(3, 10))
        pts = rng.integers(1, 9, (n, 2)) * 50.0 if grid else rng.uniform(20.0, 430.0, (n, 2))
        contours.append([tuple(p) for p in pts.tolist()])
    return contours, RULES[seed % 5], seed % 3 == 0


@pytest.mark.parametrize("seed", range(40))
def test_random_polygon_frames(diff, seed):
    """Random self-intersecting contours, degenerate ones included, by every rule."""
    contours, rule, boundary = random_polygon(seed)

    def scene(gl, glu):
        ortho(gl)
        gl.glColor3f(0.3, 0.8, 0.5)
        tessellate(gl, glu, contours, rule=rule, boundary=boundary)

    diff.compare(scene).assert_close(0, min_drawn=0)


@pytest.mark.parametrize("rule", ["GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO",
                                  "GLU_TESS_WINDING_ABS_GEQ_TWO"])
@pytest.mark.parametrize("name", ["spiral", "quads_tri", "rects_reversed", "star"])
def test_boundary_only_frames(diff, name, rule):
    """GLU_TESS_BOUNDARY_ONLY: the region's outlines as GL_LINE_LOOPs, in the spec's
    orientation (the inside on the left), so the same directed segments are drawn."""

    def scene(gl, glu):
        ortho(gl)
        gl.glColor3f(1.0, 1.0, 0.4)
        tessellate(gl, glu, CONTOUR_SETS[name], rule=rule, boundary=True)

    diff.compare(scene).assert_close(0, min_drawn=0)


@pytest.mark.parametrize("name", ["rect_hole", "star", "quads_tri"])
def test_edge_flag_outlines(diff96, name):
    """With an edge-flag callback, glPolygonMode(GL_LINE) draws only the region's boundary
    (interior edges are flagged GL_FALSE)."""

    def scene(gl, glu):
        ortho(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glColor3f(0.8, 0.8, 1.0)
        tessellate(gl, glu, CONTOUR_SETS[name], rule="GLU_TESS_WINDING_NONZERO",
                   edge_flags=True)

    diff96.compare(scene).assert_close(0, min_drawn=100)


def test_smooth_convex_fan(diff):
    """A single convex contour is libGLU's fan from its first vertex: even colours that are
    not affine interpolate the same."""
    colours = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 1.0, 0.0),
               (0.0, 1.0, 1.0), (1.0, 0.0, 1.0)]
    pts = [(225 + 180 * np.cos(a), 225 + 180 * np.sin(a)) for a in np.linspace(0, 5.5, 6)]

    def scene(gl, glu):
        ortho(gl)
        tess = glu.gluNewTess()
        glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, gl.glBegin)
        glu.gluTessCallback(tess, glu.GLU_TESS_END, gl.glEnd)

        def vertex(d):
            gl.glColor3d(*d[3:])
            gl.glVertex3d(*d[:3])
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, vertex)
        glu.gluTessBeginPolygon(tess, None)
        glu.gluTessBeginContour(tess)
        for (x, y), c in zip(pts[::-1], colours):
            glu.gluTessVertex(tess, (x, y, 0.0), (x, y, 0.0, *c))
        glu.gluTessEndContour(tess)
        glu.gluTessEndPolygon(tess)
        glu.gluDeleteTess(tess)

    diff.compare(scene).assert_close(0, min_drawn=1500)


@pytest.mark.parametrize("normal", [None, (0.0, 0.0, 1.0), (0.0, 0.0, -1.0), (1.0, 1.0, 0.2),
                                    (0.0, 0.0, 0.0)])
def test_normal_and_orientation(diff, normal):
    """The projection: a given normal (its sign flips the windings, so GLU_POSITIVE keeps or
    drops the contours, and the triangles' facing, seen here through back-face culling) or a
    computed one; the polygon lies in a tilted plane."""

    def tilt(contour):
        return [(x, y, 0.25 * x - 0.1 * y) for x, y in contour]

    def scene(gl, glu):
        ortho(gl)
        gl.glScalef(1.0, 1.0, 0.001)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glColor3f(0.7, 0.5, 0.9)
        tessellate(gl, glu, [tilt(c) for c in QUADS_TRI], rule="GLU_TESS_WINDING_POSITIVE",
                   normal=normal)
        gl.glColor3f(0.9, 0.9, 0.3)
        tessellate(gl, glu, [tilt(c[::-1]) for c in RECTS_REVERSED],
                   rule="GLU_TESS_WINDING_NONZERO", normal=normal)

    diff.compare(scene).assert_close(0, min_drawn=0)


def test_display_list_and_glu10(diff):
    """gluTess calls between glNewList and glEndList compile glemu's own callbacks' drawing
    into the list; the GLU 1.0 gluBeginPolygon / gluNextContour / gluEndPolygon too."""

    def scene(gl, glu):
        ortho(gl)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        tessellate(gl, glu, [RECT, HOLE])
        tess = glu.gluNewTess()
        glu.gluTessCallback(tess, glu.GLU_BEGIN, gl.glBegin)
        glu.gluTessCallback(tess, glu.GLU_VERTEX, gl.glVertex3dv)
        glu.gluTessCallback(tess, glu.GLU_END, gl.glEnd)
        glu.gluBeginPolygon(tess)
        for p in QUADS_TRI[1]:
            glu.gluTessVertex(tess, (p[0] + 100.0, p[1], 0.0), (p[0] + 100.0, p[1], 0.0))
        glu.gluNextContour(tess, glu.GLU_INTERIOR)
        for p in QUADS_TRI[2]:
            glu.gluTessVertex(tess, (p[0] + 100.0, p[1], 0.0), (p[0] + 100.0, p[1], 0.0))
        glu.gluEndPolygon(tess)
        glu.gluDeleteTess(tess)
        gl.glEndList()
        gl.glColor3f(0.2, 0.6, 1.0)
        gl.glCallList(lst)
        gl.glTranslatef(15.0, 230.0, 0.0)
        gl.glColor3f(1.0, 0.4, 0.4)
        gl.glCallList(lst)
        gl.glDeleteLists(lst, 1)

    diff.compare(scene).assert_close(0, min_drawn=600)


# -- callback sequences --------------------------------------------------------------------
def run_log(glu, contours, rule="GLU_TESS_WINDING_ODD", boundary=False, edge_flags=False,
            combine=True, normal=None, polygon_data=None, data_callbacks=False):
    """Tessellate with recording callbacks; returns the log.  Vertices are logged as their
    data: input vertices are (x, y, z) tuples, combined ones ("X", x, y, z)."""
    log = []
    tess = glu.gluNewTess()
    if data_callbacks:
        glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN_DATA,
                            lambda m, d: log.append(("begin", int(m), d)))
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX_DATA,
                            lambda v, d="left out": log.append(("v", tuple(v), d)))
        glu.gluTessCallback(tess, glu.GLU_TESS_END_DATA, lambda d: log.append(("end", d)))
        glu.gluTessCallback(tess, glu.GLU_TESS_ERROR_DATA,
                            lambda e, d: log.append(("error", int(e), d)))
    else:
        glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, lambda m: log.append(("begin", int(m))))
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, lambda v: log.append(("v", tuple(v))))
        glu.gluTessCallback(tess, glu.GLU_TESS_END, lambda: log.append(("end",)))
        glu.gluTessCallback(tess, glu.GLU_TESS_ERROR, lambda e: log.append(("error", int(e))))
    if edge_flags and data_callbacks:
        glu.gluTessCallback(tess, glu.GLU_TESS_EDGE_FLAG_DATA,
                            lambda f, d: log.append(("edge", int(f), d)))
    elif edge_flags:
        glu.gluTessCallback(tess, glu.GLU_TESS_EDGE_FLAG,
                            lambda f: log.append(("edge", int(f))))
    if combine:
        def comb(coords, data, weights, *extra):
            log.append(("combine", tuple(float(c) for c in coords), tuple(data),
                        tuple(float(w) for w in weights), *extra))
            return ("X", *(float(c) for c in coords))
        glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE_DATA if data_callbacks
                            else glu.GLU_TESS_COMBINE, comb)
    feed(glu, tess, contours, rule, boundary, normal, polygon_data,
         lambda p: (float(p[0]), float(p[1]), 0.0))
    return log


def primitives(log):
    """[(mode, [vertex data])] from a log."""
    out = []
    for entry in log:
        if entry[0] == "begin":
            out.append((entry[1], []))
        elif entry[0] == "v":
            out[-1][1].append(entry[1])
    return out


def triangles(log):
    """The triangles of the fans, strips and triangle lists of a log, as (x, y) triples."""
    tris = []
    for mode, vs in primitives(log):
        pts = [tuple(v[-3:-1]) for v in vs]
        if mode == 0x0004:
            tris += [pts[k:k + 3] for k in range(0, len(pts) - 2, 3)]
        elif mode == 0x0006:
            tris += [[pts[0], pts[k], pts[k + 1]] for k in range(1, len(pts) - 1)]
        elif mode == 0x0005:
            tris += [[pts[k], pts[k + 1], pts[k + 2]] if k % 2 == 0
                     else [pts[k + 1], pts[k], pts[k + 2]] for k in range(len(pts) - 2)]
        else:
            raise AssertionError(f"unexpected primitive 0x{mode:X}")
    return tris


def signed_area(tri):
    (ax, ay), (bx, by), (cx, cy) = tri
    return 0.5 * ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax))


def pyopengl_glu():
    from OpenGL import GLU as PGLU

    return PGLU


@pytest.mark.parametrize("rule", RULES)
@pytest.mark.parametrize("name", sorted(CONTOUR_SETS))
def test_region_area_and_structure(diff, name, rule):
    """Same area as libGLU's triangles, every triangle counter-clockwise with positive area,
    only input or combined vertices, as many combine calls as libGLU (one per crossing)."""
    diff.mesa.make_current()
    real = run_log(pyopengl_glu(), CONTOUR_SETS[name], rule)
    ours = run_log(EGLU, CONTOUR_SETS[name], rule)
    real_area = sum(signed_area(t) for t in triangles(real))
    our_tris = triangles(ours)
    # libGLU's crossings are weighted sums with GLfloat weights: off by ~1e-5 here
    assert sum(signed_area(t) for t in our_tris) == pytest.approx(real_area, abs=1e-3)
    # counter-clockwise about the normal, which with a computed normal points where the
    # contours' signed area is positive (the spiral and the star are clockwise in xy)
    facing = np.sign(real_area)
    assert all(signed_area(t) * facing > 0 for t in our_tris)
    assert all(signed_area(t) * facing > -1e-3 for t in triangles(real))
    inputs = {(float(x), float(y), 0.0) for c in CONTOUR_SETS[name] for x, y in c}
    combined = {e[1] for e in ours if e[0] == "combine"}
    for mode, vs in primitives(ours):
        assert mode in (0x0004, 0x0005, 0x0006)
        for v in vs:
            assert v in inputs or (v[0] == "X" and v[1:] in combined)
    assert (sum(e[0] == "combine" for e in ours) == sum(e[0] == "combine" for e in real))
    assert not [e for e in ours if e[0] == "error"]


@pytest.mark.parametrize("contours", [
    [[(0, 0), (2, 2), (2, 0), (0, 2)]], [[(0, 0), (2, 2), (0, 2), (2, 0)]],
    [[(0, 2), (2, 0), (2, 2), (0, 0)]],
    [[(10, 60), (10, 40), (50, 40), (10, 30), (20, 50), (40, 50), (60, 40)]],
    [[(0, 0), (4, 4), (4, 0)], [(0, 4), (4, 4), (0, 0), (2, 0)]]])
def test_computed_normal_of_zero_area_contours(diff, contours):
    """Where the contours' signed area is 0 the computed normal's sign is libGLU's rule
    alone (extreme vertices and largest triangle, ties to the first in libGLU's vertex order:
    each contour from its second vertex): GLU_TESS_WINDING_POSITIVE picks the same lobes."""
    diff.mesa.make_current()
    real = run_log(pyopengl_glu(), contours, "GLU_TESS_WINDING_POSITIVE")
    ours = run_log(EGLU, contours, "GLU_TESS_WINDING_POSITIVE")
    real_area = sum(signed_area(t) for t in triangles(real))
    assert real_area != 0
    assert sum(signed_area(t) for t in triangles(ours)) == pytest.approx(real_area, abs=1e-6)


def test_combine_arguments(diff):
    """Each crossing of the star: coordinates, four vertex data and weights (summing to 1)
    that reproduce the point from the data's positions; the returned data is the vertex."""
    diff.mesa.make_current()
    real = run_log(pyopengl_glu(), [STAR], "GLU_TESS_WINDING_NONZERO")
    ours = run_log(EGLU, [STAR], "GLU_TESS_WINDING_NONZERO")
    real_points = sorted(tuple(np.round(e[1], 4)) for e in real if e[0] == "combine")
    our = [e for e in ours if e[0] == "combine"]
    assert sorted(tuple(np.round(e[1], 4)) for e in our) == real_points and len(our) == 5
    for _, coords, data, weights in our:
        assert sum(weights) == pytest.approx(1.0, abs=1e-6)
        pos = [d[-3:] for d in data]
        assert np.allclose(np.asarray(weights) @ np.asarray(pos), coords, atol=1e-4)
    assert {("X", *e[1]) for e in our} <= {v for _, vs in primitives(ours) for v in vs}


def test_single_contour_fan_is_libglus(diff):
    """The fast path: one convex contour gives libGLU's very calls (GL_TRIANGLE_FAN from
    the first vertex, reversed for a clockwise contour; GL_TRIANGLES for a triangle;
    GL_LINE_LOOP in boundary-only mode), or nothing for a rule that excludes it."""
    diff.mesa.make_current()
    PGLU = pyopengl_glu()
    square = RECT
    cases = [([square], {}), ([square[::-1]], {}), ([HOLE], {}),
             ([square], {"boundary": True}), ([square[::-1]], {"boundary": True}),
             ([square], {"rule": "GLU_TESS_WINDING_NEGATIVE"}),
             ([square[::-1]], {"rule": "GLU_TESS_WINDING_NEGATIVE", "normal": (0, 0, 1)}),
             ([square], {"rule": "GLU_TESS_WINDING_ABS_GEQ_TWO"}),
             ([[(0, 0), (1, 1), (2, 2)]], {}), ([[(0, 0), (1, 1)]], {}), ([], {}),
             ([[(0, 0), (4, 0), (4, 0), (4, 4), (0, 4)]], {}),
             ([[(0, 0), (1, 1), (2, 2)], [(0, 0), (1, 0), (2, 0)]], {})]
    for contours, kw in cases:
        assert run_log(EGLU, contours, **kw) == run_log(PGLU, contours, **kw), (contours, kw)


def test_polygon_data_callbacks(diff):
    """The _DATA callbacks get gluTessBeginPolygon's data (PyOpenGL passes the object
    itself, None included; its vertex wrapper leaves out the NULL of a polygon libGLU begins
    itself, by gluBeginPolygon or for a missing gluTessBeginPolygon)."""
    diff.mesa.make_current()
    PGLU = pyopengl_glu()
    token = ("poly", 7)
    for data in (token, None):
        for contours, flags in (([RECT], False), ([STAR], False), ([RECT, HOLE], True)):
            real = run_log(PGLU, contours, polygon_data=data, data_callbacks=True,
                           edge_flags=flags)
            ours = run_log(EGLU, contours, polygon_data=data, data_callbacks=True,
                           edge_flags=flags)
            assert [e for e in ours if e[0] in ("begin", "end", "error")] == \
                   [e for e in real if e[0] in ("begin", "end", "error")]
            assert {e[-1] for e in ours if e[0] in ("begin", "end", "combine", "edge")} == \
                   {e[-1] for e in real if e[0] in ("begin", "end", "combine", "edge")} == {data}
            assert {e[-1] for e in ours if e[0] == "v"} == {e[-1] for e in real if e[0] == "v"}

    def implicit(glu, glu10):
        log = []
        tess = glu.gluNewTess()
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX_DATA,
                            lambda v, d="left out": log.append((v, d)))
        glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN_DATA, lambda m, d: log.append((m, d)))
        glu.gluTessCallback(tess, glu.GLU_TESS_ERROR_DATA, lambda e, d: log.append((e, d)))
        if glu10:
            glu.gluBeginPolygon(tess)
        for v in V:
            glu.gluTessVertex(tess, v, v)
        if glu10:
            glu.gluEndPolygon(tess)
        else:
            glu.gluTessEndPolygon(tess)
        glu.gluDeleteTess(tess)
        return log

    for glu10 in (True, False):
        assert implicit(EGLU, glu10) == implicit(PGLU, glu10)
    assert implicit(EGLU, True)[-1] == ((0.0, 1.0, 0.0), "left out")


def test_need_combine_callback(diff):
    """Crossing edges without a combine callback: GLU_TESS_NEED_COMBINE_CALLBACK, nothing
    drawn."""
    diff.mesa.make_current()
    real = run_log(pyopengl_glu(), [STAR], combine=False)
    ours = run_log(EGLU, [STAR], combine=False)
    assert ours == real == [("error", EGLU.GLU_TESS_NEED_COMBINE_CALLBACK)]
    # coincident vertices need no combine callback
    touching = [[(0, 0), (2, 0), (2, 2)], [(2, 2), (4, 2), (4, 4)]]
    real = run_log(pyopengl_glu(), touching, combine=False)
    ours = run_log(EGLU, touching, combine=False)
    assert not [e for e in real + ours if e[0] == "error"]
    assert sum(signed_area(t) for t in triangles(ours)) == pytest.approx(4.0)


def directed_segments(log, flagged_only=False):
    """The directed segments of boundary loops, or of the triangles' edges flagged TRUE
    (rounded to 1e-3: libGLU's crossings are off by ~1e-5, see above)."""
    segs = []
    if not flagged_only:
        for mode, vs in primitives(log):
            assert mode == 0x0002
            pts = [tuple(np.round(v[-3:-1], 3).tolist()) for v in vs]
            segs += [(pts[k], pts[(k + 1) % len(pts)]) for k in range(len(pts))]
        return sorted(segs)
    flag, tri = None, []
    for entry in log:
        if entry[0] == "edge":
            flag = entry[1]
        elif entry[0] == "v":
            tri.append((tuple(np.round(entry[1][-3:-1], 3).tolist()), flag))
            if len(tri) == 3:
                segs += [(tri[k][0], tri[(k + 1) % 3][0]) for k in range(3) if tri[k][1]]
                tri = []
    return sorted(segs)


@pytest.mark.parametrize("rule", RULES)
@pytest.mark.parametrize("name", sorted(CONTOUR_SETS))
def test_boundary_and_edge_flags(diff, name, rule):
    """Boundary-only loops are libGLU's directed segments (the inside on their left); with an
    edge-flag callback only GL_TRIANGLES come, and the edges flagged TRUE are exactly those
    segments."""
    diff.mesa.make_current()
    PGLU = pyopengl_glu()
    contours = CONTOUR_SETS[name]
    real = directed_segments(run_log(PGLU, contours, rule, boundary=True))
    assert directed_segments(run_log(EGLU, contours, rule, boundary=True)) == real
    log = run_log(EGLU, contours, rule, edge_flags=True)
    assert {m for m, _ in primitives(log)} <= {0x0004}
    assert directed_segments(log, flagged_only=True) == real
    assert directed_segments(run_log(PGLU, contours, rule, edge_flags=True), True) == real


# -- errors ----------------------------------------------------------------------------
def error_log(glu, steps):
    log = []
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_ERROR, lambda e: log.append(int(e)))
    glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, lambda m: log.append(("begin", int(m))))
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, lambda v: log.append(v))
    for step in steps:
        name, *args = step
        if name == "vertex":
            glu.gluTessVertex(tess, args[0], args[0])
        elif name == "get":
            log.append(("get", glu.gluGetTessProperty(tess, *args)))
        else:
            getattr(glu, name)(tess, *args)
    glu.gluDeleteTess(tess)
    return log


V = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]
ERROR_CASES = {
    "vertex_first": [("vertex", V[0]), ("vertex", V[1]), ("vertex", V[2]),
                     ("gluTessEndPolygon",)],
    "end_contour_first": [("gluTessEndContour",), ("gluTessEndPolygon",)],
    "end_polygon_first": [("gluTessEndPolygon",)],
    "contour_in_contour": [("gluTessBeginPolygon", None), ("gluTessBeginContour",),
                           ("vertex", V[0]), ("gluTessBeginContour",), ("vertex", V[1]),
                           ("vertex", V[2]), ("gluTessEndPolygon",)],
    "polygon_in_polygon": [("gluTessBeginPolygon", None), ("gluTessBeginContour",),
                           ("vertex", V[0]), ("gluTessBeginPolygon", None),
                           ("gluTessBeginContour",), ("vertex", V[1]), ("vertex", V[2]),
                           ("vertex", V[0]), ("gluTessEndContour",), ("gluTessEndPolygon",)],
    "vertex_after_contour": [("gluTessBeginPolygon", None), ("gluTessBeginContour",),
                             ("vertex", V[0]), ("gluTessEndContour",), ("vertex", V[1]),
                             ("vertex", V[2]), ("gluTessEndPolygon",)],
    "delete_open": [("gluTessBeginPolygon", None), ("gluTessBeginContour",),
                    ("vertex", V[0])],
    "properties": [("gluTessProperty", 100140, 100134.0), ("get", 100140),
                   ("gluTessProperty", 100140, 100130.5), ("get", 100140),
                   ("gluTessProperty", 100140, 7.0), ("get", 100141), ("get", 100140),
                   ("gluTessProperty", 100141, 0.0), ("get", 100141),
                   ("gluTessProperty", 100142, 1.5), ("gluTessProperty", 100142, -0.5),
                   ("gluTessProperty", 100142, 0.25), ("get", 100142),
                   ("gluTessProperty", 12345, 1.0), ("get", 12345),
                   ("gluTessProperty", 100141, 2.0), ("get", 100141)],
    "too_large": [("gluTessBeginPolygon", None), ("gluTessBeginContour",),
                  ("vertex", (2e150, 0.0, 0.0)), ("vertex", V[1]), ("vertex", V[2]),
                  ("gluTessEndContour",), ("gluTessEndPolygon",)],
    "glu10": [("gluBeginPolygon",), ("vertex", V[0]), ("vertex", V[1]),
              ("gluNextContour", 100124), ("vertex", V[2]), ("gluEndPolygon",),
              ("gluEndPolygon",)],
}


@pytest.mark.parametrize("case", sorted(ERROR_CASES))
def test_errors_match_libglu(diff, case):
    """libGLU's state machine: the missing-call errors, and the calls it then makes itself;
    property errors (GLU_INVALID_ENUM, GLU_INVALID_VALUE, the winding rule's fall-through
    into GLU_TESS_BOUNDARY_ONLY), GLU_TESS_COORD_TOO_LARGE."""
    diff.mesa.make_current()
    real = error_log(pyopengl_glu(), ERROR_CASES[case])
    ours = error_log(EGLU, ERROR_CASES[case])
    assert ours == real
    if case != "glu10":
        assert any(isinstance(e, int) for e in real)


def test_error_strings_and_python_errors(diff):
    """gluErrorString knows the tessellator codes; PyOpenGL's own argument checks
    (ValueError for an unknown callback or a location of other than 3 values); a deleted
    tessellator raises GLUError."""
    diff.mesa.make_current()
    PGLU = pyopengl_glu()
    for code in range(100151, 100157):
        assert EGLU.gluErrorString(code) == PGLU.gluErrorString(code)
    for glu in (EGLU, PGLU):
        tess = glu.gluNewTess()
        with pytest.raises(ValueError):
            glu.gluTessCallback(tess, glu.GLU_TESS_WINDING_RULE, lambda *a: None)
        glu.gluTessBeginPolygon(tess, None)
        glu.gluTessBeginContour(tess)
        with pytest.raises(ValueError):
            glu.gluTessVertex(tess, (1.0, 2.0), None)
        glu.gluTessEndContour(tess)
        glu.gluTessEndPolygon(tess)
        assert glu.gluGetTessProperty(tess, glu.GLU_TESS_WINDING_RULE) == 100130.0
        glu.gluDeleteTess(tess)
    tess = EGLU.gluNewTess()
    EGLU.gluDeleteTess(tess)
    with pytest.raises(GLUError):
        EGLU.gluTessBeginPolygon(tess, None)
    with pytest.raises(TypeError):
        EGLU.gluTessBeginPolygon(None, None)
    assert "deleted" in repr(tess)


def test_removing_a_callback(diff):
    """gluTessCallback(tess, which, None) removes the callback (libGLU's NULL)."""
    tess = EGLU.gluNewTess()
    seen = []
    EGLU.gluTessCallback(tess, EGLU.GLU_TESS_VERTEX, seen.append)
    EGLU.gluTessCallback(tess, EGLU.GLU_TESS_VERTEX, None)
    EGLU.gluTessBeginPolygon(tess, None)
    EGLU.gluTessBeginContour(tess)
    for v in V:
        EGLU.gluTessVertex(tess, v, v)
    EGLU.gluTessEndContour(tess)
    EGLU.gluTessEndPolygon(tess)
    assert seen == []


# -- the geometry alone ----------------------------------------------------------------------
def test_winding_rules_table():
    """GLU 1.3, section 5.4: which winding numbers each rule calls inside."""
    from glemu.GLU import _tess_region as TR

    w = np.arange(-3, 4)
    table = {TR.WINDING_ODD: [1, 0, 1, 0, 1, 0, 1], TR.WINDING_NONZERO: [1, 1, 1, 0, 1, 1, 1],
             TR.WINDING_POSITIVE: [0, 0, 0, 0, 1, 1, 1], TR.WINDING_NEGATIVE: [1, 1, 1, 0, 0, 0, 0],
             TR.WINDING_ABS_GEQ_TWO: [1, 1, 0, 0, 0, 1, 1]}
    for rule, want in table.items():
        assert TR.inside(w, rule).astype(int).tolist() == want


def test_non_monotone_face_falls_back_to_ear_clipping():
    """A face that is not monotone in the sweep order (which the sweep never leaves, but
    degenerate rounding might) is refused by the stack walk and ear-clipped instead."""
    from glemu.GLU import _tess_triangulate as TT

    comb = [(0.0, 0.0), (4.0, 0.0), (4.0, 3.0), (3.0, 1.0), (2.0, 3.0), (1.0, 1.0), (0.0, 3.0)]
    P = [(t, -s) for s, t in comb]  # turned: the teeth point along s
    out = []
    assert not TT._triangulate_monotone(P, list(range(len(P))), out)
    TT._ear_clip(P, list(range(len(P))), out)
    area = sum(0.5 * TT._orient(P[a], P[b], P[c]) for a, b, c in out)
    assert len(out) == len(P) - 2 and all(TT._orient(P[a], P[b], P[c]) > 0 for a, b, c in out)
    assert area == pytest.approx(8.0)
