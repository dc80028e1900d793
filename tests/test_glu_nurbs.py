"""glemu.GLU NURBS against Mesa running the real libGLU (PyOpenGL's OpenGL.GLU), frame for
frame and primitive for primitive.

libGLU draws a NURBS through the GL evaluators: per Bezier piece a glMap1f / glMap2f of each
map, then glMapGrid + glEvalMesh, and for surfaces triangle fans of glEvalCoord2f between the
grid and the patch edges.  glemu reproduces those calls (checked call for call against a trace
of libGLU's GL calls while developing; here through their results), so the tolerance is 0
differing pixels (a channel off by more than 1; tests/differential.py) and feedback mode gives
the same primitives.  The only numeric difference is in the Bezier control points libGLU
derives from the NURBS ones (float32 knot insertion, last bit), hence the feedback tolerance.
"""
from __future__ import annotations

import numpy as np
import OpenGL.GL as PGL
import OpenGL.GLU as PGLU
import pytest
from core_support import glemu_query, mesa_query

import glemu.GLU as EGLU
from glemu.error import GLUError, NotEmulatedError

pytestmark = pytest.mark.oracle


def _glu(gl):
    return PGLU if gl is PGL else EGLU


def redbook_points() -> np.ndarray:
    """The Red Book's surface.c control grid: 4 x 4, the middle four raised."""
    pts = np.zeros((4, 4, 3), np.float32)
    for u in range(4):
        for v in range(4):
            pts[u, v] = (2.0 * (u - 1.5), 2.0 * (v - 1.5),
                         3.0 if u in (1, 2) and v in (1, 2) else -3.0)
    return pts


def wavy_points(ns: int, nt: int, rational: bool) -> np.ndarray:
    pts = np.zeros((ns, nt, 4), np.float32)
    for u in range(ns):
        for v in range(nt):
            w = 1.0 + 0.5 * ((3 * u + v) % 3) if rational else 1.0
            pts[u, v] = np.array((3.0 * (u - (ns - 1) / 2), 2.0 * (v - (nt - 1) / 2),
                                  2.0 * np.sin(u + v), 1.0)) * w
    return pts if rational else pts[..., :3]


def knots(n: int, order: int, end: float = 3.0) -> np.ndarray:
    inner = n - order
    return np.array([0.0] * order + list(np.linspace(0, end, inner + 2)[1:-1]) + [end] * order,
                    np.float32)


def view(gl, glu, far: float, distance: float, rotations) -> None:
    """gluPerspective(45, 1, 3, far), the object ``distance`` away, rotated, scaled by 0.5."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    glu.gluPerspective(45.0, 1.0, 3.0, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.0, 0.0, -distance)
    for angle, axis in rotations:
        gl.glRotatef(angle, *axis)
    gl.glScalef(0.5, 0.5, 0.5)


def redbook_view(gl, glu) -> None:
    """surface.c's reshape and display transformations."""
    view(gl, glu, 8.0, 5.0, [(330.0, (1.0, 0.0, 0.0))])


def redbook_lighting(gl) -> None:
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.7, 0.7, 0.7, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 100.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glEnable(gl.GL_NORMALIZE)


def wavy_view(gl, glu) -> None:
    view(gl, glu, 12.0, 7.0, [(300.0, (1.0, 0.0, 0.0)), (20.0, (0.0, 0.0, 1.0))])


SAMPLING = {
    "path_length": [("GLU_SAMPLING_TOLERANCE", 25.0)],  # the Red Book's
    "path_length_default": [],
    "path_length_fine": [("GLU_SAMPLING_TOLERANCE", 6.0)],
    "parametric_error": [("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"),
                         ("GLU_PARAMETRIC_TOLERANCE", 0.2)],
    "domain_distance": [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 7.0),
                        ("GLU_V_STEP", 3.0)],
    "object_path_length": [("GLU_SAMPLING_METHOD", "GLU_OBJECT_PATH_LENGTH"),
                           ("GLU_SAMPLING_TOLERANCE", 0.6)],
    "object_parametric_error": [("GLU_SAMPLING_METHOD", "GLU_OBJECT_PARAMETRIC_ERROR"),
                                ("GLU_PARAMETRIC_TOLERANCE", 0.05)],
    # libGLU keeps its domain-distance shortcut for untrimmed surfaces once GLU_DOMAIN_DISTANCE
    # was chosen, whatever method follows
    "domain_then_path": [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"),
                         ("GLU_SAMPLING_METHOD", "GLU_PATH_LENGTH")],
}


def properties(glu, nurb, props) -> None:
    for name, value in props:
        glu.gluNurbsProperty(nurb, getattr(glu, name),
                             getattr(glu, value) if isinstance(value, str) else value)


@pytest.mark.parametrize("display", ["GLU_FILL", "GLU_OUTLINE_POLYGON", "GLU_OUTLINE_PATCH"])
@pytest.mark.parametrize("sampling", list(SAMPLING))
def test_redbook_surface(diff96, sampling, display):
    """surface.c: a lit bicubic patch with GL_AUTO_NORMAL."""
    def scene(gl, glu):
        redbook_view(gl, glu)
        redbook_lighting(gl)
        nurb = glu.gluNewNurbsRenderer()
        properties(glu, nurb, SAMPLING[sampling] + [("GLU_DISPLAY_MODE", display)])
        k = np.array([0, 0, 0, 0, 1, 1, 1, 1], np.float32)
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, k, k, redbook_points(), gl.GL_MAP2_VERTEX_3)
        glu.gluEndSurface(nurb)
        glu.gluDeleteNurbsRenderer(nurb)

    diff96.compare(scene).assert_close(0, min_drawn=100 if display == "GLU_OUTLINE_PATCH" else 300)


@pytest.mark.parametrize("n", [5, 12])
def test_outline_patch_grid(diff, n):
    """GLU_OUTLINE_PATCH over n x 3 patches: each patch's four edges as line strips, in the
    order libGLU's recursive splitting leaves them (the order shows where lines overlap: the
    colour map differs per patch)."""
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-0.5, n + 0.5, -0.5, n + 0.5, -1.0, 1.0)
        nurb = glu.gluNewNurbsRenderer()
        glu.gluNurbsProperty(nurb, glu.GLU_DISPLAY_MODE, glu.GLU_OUTLINE_PATCH)
        pts = np.zeros((4, n + 1, 3), np.float32)
        pts[..., 0] = np.linspace(0, n, 4)[:, None]
        pts[..., 1] = np.arange(n + 1)[None, :]
        col = np.random.default_rng(n).random((4, n + 1, 4)).astype(np.float32)
        sk = np.array([0, 0, 1, 2, 3, 3], np.float32)
        tk = np.array([0, 0] + list(range(1, n)) + [n, n], np.float32)
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, sk, tk, pts, gl.GL_MAP2_VERTEX_3)
        glu.gluNurbsSurface(nurb, sk, tk, col, gl.GL_MAP2_COLOR_4)
        glu.gluEndSurface(nurb)

    diff.compare(scene).assert_close(0, min_drawn=200)


@pytest.mark.parametrize("rational", [False, True], ids=["vertex3", "vertex4"])
@pytest.mark.parametrize("sampling", ["path_length_default", "path_length_fine",
                                      "parametric_error", "domain_distance", "object_path_length"])
def test_multi_patch_surface_with_maps(diff96, sampling, rational):
    """A 3 x 2 patch B-spline surface (orders 4 and 3), with normal and colour maps, lit with
    GL_COLOR_MATERIAL: every map is loaded per patch, the last one given first (libGLU's
    order)."""
    def scene(gl, glu):
        wavy_view(gl, glu)
        for cap in (gl.GL_DEPTH_TEST, gl.GL_LIGHTING, gl.GL_LIGHT0, gl.GL_COLOR_MATERIAL,
                    gl.GL_NORMALIZE):
            gl.glEnable(cap)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
        nurb = glu.gluNewNurbsRenderer()
        properties(glu, nurb, SAMPLING[sampling])
        ns, nt = 6, 4
        sk, tk = knots(ns, 4), knots(nt, 3)
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, sk, tk, wavy_points(ns, nt, rational),
                            gl.GL_MAP2_VERTEX_4 if rational else gl.GL_MAP2_VERTEX_3)
        col = np.zeros((ns, nt, 4), np.float32)
        col[..., 0] = np.linspace(0.2, 1.0, ns)[:, None]
        col[..., 1] = np.linspace(1.0, 0.2, nt)[None, :]
        col[..., 2] = 0.4
        col[..., 3] = 1.0
        glu.gluNurbsSurface(nurb, sk, tk, col, gl.GL_MAP2_COLOR_4)
        nrm = np.zeros((ns, nt, 3), np.float32)
        nrm[..., 2] = 1.0
        nrm[..., 0] = np.linspace(-0.6, 0.6, ns)[:, None]
        glu.gluNurbsSurface(nurb, sk, tk, nrm, gl.GL_MAP2_NORMAL)
        glu.gluEndSurface(nurb)

    diff96.compare(scene).assert_close(0, min_drawn=1000)


def checker_texture(gl) -> None:
    tex = np.array([[255, 40, 40, 255], [40, 40, 255, 255], [40, 255, 40, 255],
                    [255, 255, 40, 255]], np.uint8).reshape(2, 2, 4)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    tex)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)


@pytest.mark.parametrize("variant", ["linear_s", "linear_t", "thin", "thin_parametric",
                                     "order2x2"])
def test_textured_surface_shapes(diff96, variant):
    """Order-2 (linear) directions and a thin patch (no interior grid: the patch is filled from
    its edges alone; under GLU_PARAMETRIC_ERROR its t step is below the GLU_V_STEP minimum,
    which libGLU ignores - it only subdivides for s), with a GL_MAP2_TEXTURE_COORD_2 map,
    unlit."""
    ns, nt, so, to = {"linear_s": (3, 5, 2, 3), "linear_t": (5, 3, 4, 2), "thin": (4, 4, 4, 4),
                      "thin_parametric": (4, 4, 4, 4), "order2x2": (3, 3, 2, 2)}[variant]

    def scene(gl, glu):
        wavy_view(gl, glu)
        gl.glEnable(gl.GL_DEPTH_TEST)
        checker_texture(gl)
        nurb = glu.gluNewNurbsRenderer()
        sk, tk = knots(ns, so), knots(nt, to)
        if variant.startswith("thin"):
            sk = np.array([0, 0, 0, 0, 0.05, 0.05, 0.05, 0.05], np.float32)
        if variant == "thin_parametric":
            properties(glu, nurb, SAMPLING["parametric_error"])
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, sk, tk, wavy_points(ns, nt, False), gl.GL_MAP2_VERTEX_3)
        st = np.zeros((ns, nt, 2), np.float32)
        st[..., 0] = np.linspace(0, 2, ns)[:, None]
        st[..., 1] = np.linspace(0, 2, nt)[None, :]
        glu.gluNurbsSurface(nurb, sk, tk, st, gl.GL_MAP2_TEXTURE_COORD_2)
        glu.gluEndSurface(nurb)

    diff96.compare(scene).assert_close(0, min_drawn=400)


@pytest.mark.parametrize("where", ["partly", "outside"])
def test_culling(diff96, where):
    """GLU_CULLING: patches whose control points all lie beyond one clip plane are skipped
    (per patch), a surface wholly outside draws nothing; a quad keeps Mesa's frame non-empty.
    (What is culled is invisible either way; test_cull_check checks what is culled.)"""
    def scene(gl, glu):
        wavy_view(gl, glu)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-1.5, -1.5), (1.5, -1.5), (1.5, 1.5), (-1.5, 1.5)):
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()
        gl.glTranslatef(5.0 if where == "partly" else 40.0, 0.0, 0.0)
        nurb = glu.gluNewNurbsRenderer()
        glu.gluNurbsProperty(nurb, glu.GLU_CULLING, gl.GL_TRUE)
        ns = nt = 7
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, knots(ns, 4), knots(nt, 4), wavy_points(ns, nt, False),
                            gl.GL_MAP2_VERTEX_3)
        glu.gluEndSurface(nurb)

    diff96.compare(scene).assert_close(0, min_drawn=10)


def test_cull_check():
    """libGLU's cull test: rejected only when all control points are beyond one clip plane
    (in clip coordinates, w > 0 or w < 0 alike)."""
    from glemu.GLU import _nurbs_sampling as SM

    md = SM.Mapdesc(culling=True, cmat=np.eye(4, dtype=np.float32))
    inside = np.array([[0.0, 0.0, 0.0], [0.5, 0.5, 0.5]], np.float32)
    beyond_x = np.array([[1.5, 0.0, 0.0], [2.0, -3.0, 0.0]], np.float32)
    straddling = np.array([[1.5, 0.0, 0.0], [-1.5, 0.0, 0.0]], np.float32)
    assert not SM.culled(md, inside, False)
    assert SM.culled(md, beyond_x, False)
    assert not SM.culled(md, straddling, False)
    assert SM.culled(md, np.array([[-3.0, 0, 0, -1.0], [-4.0, 0, 0, -2.0]], np.float32), True)
    md.culling = False
    assert not SM.culled(md, beyond_x, False)


def test_load_sampling_matrices(diff96):
    """GLU_AUTO_LOAD_MATRIX false: the sampling density comes from gluLoadSamplingMatrices (a
    4x wider viewport: finer sampling than the current one would give)."""
    def scene(gl, glu):
        redbook_view(gl, glu)
        redbook_lighting(gl)
        nurb = glu.gluNewNurbsRenderer()
        glu.gluNurbsProperty(nurb, glu.GLU_AUTO_LOAD_MATRIX, gl.GL_FALSE)
        model = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
        proj = gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
        glu.gluLoadSamplingMatrices(nurb, model, proj, (0, 0, 384, 384))
        gl.glLoadIdentity()  # ignored for sampling now
        gl.glTranslatef(0.0, 0.0, -5.0)
        gl.glRotatef(330.0, 1.0, 0.0, 0.0)
        gl.glScalef(0.5, 0.5, 0.5)
        k = np.array([0, 0, 0, 0, 1, 1, 1, 1], np.float32)
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, k, k, redbook_points(), gl.GL_MAP2_VERTEX_3)
        glu.gluEndSurface(nurb)

    diff96.compare(scene).assert_close(0, min_drawn=300)


def test_surface_in_display_list(diff96):
    """Compiled into a display list, the surface is the evaluator calls libGLU made."""
    def scene(gl, glu):
        redbook_view(gl, glu)
        redbook_lighting(gl)
        nurb = glu.gluNewNurbsRenderer()
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        k = np.array([0, 0, 0, 0, 1, 1, 1, 1], np.float32)
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, k, k, redbook_points(), gl.GL_MAP2_VERTEX_3)
        glu.gluEndSurface(nurb)
        gl.glEndList()
        gl.glRotatef(20.0, 0.0, 0.0, 1.0)
        gl.glCallList(lst)
        gl.glDeleteLists(lst, 1)

    diff96.compare(scene).assert_close(0, min_drawn=300)


def domain(gl):
    v = np.zeros(4, np.float32)
    gl.glGetMapfv(gl.GL_MAP2_VERTEX_3, gl.GL_DOMAIN, v)
    return [float(x) for x in v]


def test_state_restored(diff):
    """libGLU brackets a surface with glPushAttrib(GL_EVAL_BIT) and puts the polygon modes
    back: afterwards the maps it loaded are disabled, the grid and the polygon mode are the
    caller's; the last patch's maps stay loaded (map contents are in no attribute group)."""
    def fn(gl):
        glu = _glu(gl)
        gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
        gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
        gl.glMapGrid2f(3, 0.0, 1.0, 5, 0.0, 1.0)
        nurb = glu.gluNewNurbsRenderer()
        glu.gluNurbsProperty(nurb, glu.GLU_DISPLAY_MODE, glu.GLU_OUTLINE_POLYGON)
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, knots(5, 4), knots(5, 4), wavy_points(5, 5, False),
                            gl.GL_MAP2_VERTEX_3)
        glu.gluEndSurface(nurb)
        out = (list(gl.glGetIntegerv(gl.GL_POLYGON_MODE)),
               bool(gl.glIsEnabled(gl.GL_MAP2_VERTEX_3)),
               list(gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)),
               domain(gl))
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
        return out

    assert glemu_query(diff, fn) == mesa_query(diff, fn)


def _feedback(gl, draw):
    gl.glFeedbackBuffer(1 << 17, gl.GL_3D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    draw(gl, _glu(gl))
    recs = gl.glRenderMode(gl.GL_RENDER)
    return [(int(r[0]), np.array([list(map(float, v.vertex)) for v in r[1:]])) for r in recs]


@pytest.mark.parametrize("sampling", ["path_length_default", "parametric_error",
                                      "domain_distance"])
def test_surface_feedback(diff, sampling):
    """The primitives themselves: the same polygons, vertex for vertex (window coordinates
    within 3e-5 pixel / depth unit: the last-bit differences of the Bezier control points;
    measured 7.6e-6)."""
    def draw(gl, glu):
        wavy_view(gl, glu)
        nurb = glu.gluNewNurbsRenderer()
        properties(glu, nurb, SAMPLING[sampling])
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, knots(6, 4), knots(4, 3), wavy_points(6, 4, True),
                            gl.GL_MAP2_VERTEX_4)
        glu.gluEndSurface(nurb)

    e = mesa_query(diff, lambda gl: _feedback(gl, draw))
    a = glemu_query(diff, lambda gl: _feedback(gl, draw))
    assert [t for t, _ in a] == [t for t, _ in e]
    assert len(e) > 40
    for (_, av), (_, ev) in zip(a, e):
        np.testing.assert_allclose(av, ev, atol=3e-5)


CURVE_SAMPLING = ["path_length_default", "path_length_fine", "parametric_error",
                  "domain_distance", "object_path_length"]


@pytest.mark.parametrize("rational", [False, True], ids=["vertex3", "vertex4"])
@pytest.mark.parametrize("sampling", CURVE_SAMPLING)
def test_curve(diff, sampling, rational):
    """gluNurbsCurve: a cubic B-spline of three segments with a colour map, each segment a
    glMap1f + glMapGrid1f + glEvalMesh1(GL_LINE)."""
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-5.0, 5.0, -5.0, 5.0, -5.0, 5.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glRotatef(25.0, 0.0, 1.0, 0.0)
        nurb = glu.gluNewNurbsRenderer()
        properties(glu, nurb, SAMPLING[sampling])
        ctl = np.array([[-4, -4, 0, 1], [-2, 4, 1, 1], [2, -4, -1, 2], [4, 4, 0, 1],
                        [4.5, -1, 2, 0.5], [1, -3, 0, 1]], np.float32)
        if rational:
            ctl[:, :3] *= ctl[:, 3:]
        col = np.array([[1, 0, 0, 1], [1, 1, 0, 1], [0, 1, 0, 1], [0, 1, 1, 1], [0, 0, 1, 1],
                        [1, 0, 1, 1]], np.float32)
        k = np.array([0, 0, 0, 0, 0.5, 1.5, 2, 2, 2, 2], np.float32)
        glu.gluBeginCurve(nurb)
        glu.gluNurbsCurve(nurb, k, col, gl.GL_MAP1_COLOR_4)
        glu.gluNurbsCurve(nurb, k, ctl if rational else ctl[:, :3],
                          gl.GL_MAP1_VERTEX_4 if rational else gl.GL_MAP1_VERTEX_3)
        glu.gluEndCurve(nurb)

    diff.compare(scene).assert_close(0, min_drawn=60)


# -- properties, callbacks, errors ---------------------------------------------------------------
PROPERTIES = ["GLU_AUTO_LOAD_MATRIX", "GLU_CULLING", "GLU_SAMPLING_METHOD",
              "GLU_SAMPLING_TOLERANCE", "GLU_PARAMETRIC_TOLERANCE", "GLU_U_STEP", "GLU_V_STEP",
              "GLU_DISPLAY_MODE", "GLU_NURBS_MODE"]


def _property_log(glu):
    """Defaults, then values set (valid and invalid), read back; errors through GLU_ERROR."""
    errors = []
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsCallback(nurb, glu.GLU_ERROR, lambda e: errors.append(int(e)))
    log = [glu.gluGetNurbsProperty(nurb, getattr(glu, p)) for p in PROPERTIES]
    for prop, value in [("GLU_SAMPLING_TOLERANCE", 12.5), ("GLU_PARAMETRIC_TOLERANCE", 0.25),
                        ("GLU_U_STEP", 7.0), ("GLU_V_STEP", -3.0), ("GLU_CULLING", 2.0),
                        ("GLU_DISPLAY_MODE", glu.GLU_OUTLINE_PATCH),
                        ("GLU_DISPLAY_MODE", 12345.0), ("GLU_SAMPLING_METHOD", 7.0),
                        ("GLU_SAMPLING_METHOD", glu.GLU_PARAMETRIC_ERROR),
                        ("GLU_NURBS_MODE", 3.0), ("GLU_NURBS_MODE", glu.GLU_NURBS_TESSELLATOR),
                        ("GLU_SAMPLING_METHOD", glu.GLU_OBJECT_PATH_LENGTH)]:
        glu.gluNurbsProperty(nurb, getattr(glu, prop), value)
    glu.gluNurbsProperty(nurb, 99999, 1.0)
    log += [glu.gluGetNurbsProperty(nurb, getattr(glu, p)) for p in PROPERTIES]
    log.append(glu.gluGetNurbsProperty(nurb, 99999) if glu is EGLU else 0.0)
    glu.gluDeleteNurbsRenderer(nurb)
    return log, errors


def test_properties_and_errors(diff):
    """gluGetNurbsProperty's defaults and values as libGLU reads them back (GLU_V_STEP -3
    reads 0, GLU_CULLING 2 reads 1, an object-space method turns GLU_AUTO_LOAD_MATRIX off),
    GLU_INVALID_VALUE for a bad display mode or sampling method, GLU_INVALID_ENUM for a bad
    GLU_NURBS_MODE or property."""
    e = mesa_query(diff, lambda gl: _property_log(PGLU))
    a = glemu_query(diff, lambda gl: _property_log(EGLU))
    # PyOpenGL's gluGetNurbsProperty of an unknown property leaves its 0.0 untouched
    assert a[0][:-1] == e[0][:-1] and a[0][-1] == 0.0
    assert a[1] == e[1] + [EGLU.GLU_INVALID_ENUM]
    assert e[1] == [EGLU.GLU_INVALID_VALUE, EGLU.GLU_INVALID_VALUE, EGLU.GLU_INVALID_ENUM,
                    EGLU.GLU_INVALID_ENUM]


def _knot_errors(glu, gl):
    """Knot vectors PyOpenGL passes on but libGLU rejects (GLU_NURBS_ERRORn through the
    GLU_ERROR callback; nothing drawn)."""
    errors = []
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsCallback(nurb, glu.GLU_ERROR, lambda e: errors.append(int(e)))
    pts = wavy_points(4, 4, False)
    for k in ([0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1],  # multiplicity 5 > order 4
              [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]):  # empty range
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, np.array(k, np.float32), knots(4, 4),
                            wavy_points(9, 4, False), gl.GL_MAP2_VERTEX_3)
        glu.gluEndSurface(nurb)
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, knots(4, 4), knots(4, 4), pts, 0x1234)  # unknown type: 35
    glu.gluEndSurface(nurb)
    glu.gluEndSurface(nurb)  # no gluBeginSurface: 13
    glu.gluEndCurve(nurb)  # no gluBeginCurve: 7
    glu.gluBeginSurface(nurb)
    glu.gluBeginSurface(nurb)  # 27, the surface goes on
    glu.gluEndSurface(nurb)
    glu.gluBeginCurve(nurb)
    glu.gluBeginCurve(nurb)  # 6, then 9 at its end; it is drawn
    glu.gluNurbsCurve(nurb, knots(4, 4), wavy_points(4, 1, False)[:, 0], gl.GL_MAP1_VERTEX_3)
    glu.gluEndCurve(nurb)
    glu.gluBeginCurve(nurb)  # bad knots: 5, then 9 at the end
    glu.gluNurbsCurve(nurb, np.array([0, 0, 0, 0, 0, 1, 1, 1, 1], np.float32),
                      wavy_points(5, 1, False)[:, 0], gl.GL_MAP1_VERTEX_3)
    glu.gluEndCurve(nurb)
    return errors


def test_knot_errors(diff):
    e = mesa_query(diff, lambda gl: _knot_errors(PGLU, gl))
    a = glemu_query(diff, lambda gl: _knot_errors(EGLU, gl))
    assert a == e
    assert [x - 100250 for x in e] == [5, 3, 35, 13, 7, 27, 6, 9, 5, 9]


@pytest.mark.parametrize("case", ["order_too_high", "too_few_knots", "below_first",
                                  "decreasing_later"])
def test_pyopengl_checks(case):
    """PyOpenGL raises GLUError for these before libGLU sees them, and so does glemu, with the
    same message; its decreasing-knot test only catches knots below the first one, a later
    decrease reaches libGLU (GLU_NURBS_ERROR3 or 4, test_knot_values)."""
    k, n = {"order_too_high": (np.zeros(20, np.float32), 11),
            "too_few_knots": (np.zeros(7, np.float32), 3),
            "below_first": (np.array([1, 1, 1, 1, 0, 0, 0, 0], np.float32), 4),
            "decreasing_later": (np.array([0, 0, 0, 0, 1, 1, 0.5, 1], np.float32), 4)}[case]
    messages = []
    for glu in (PGLU, EGLU):
        nurb = glu.gluNewNurbsRenderer()
        glu.gluNurbsCallback(nurb, glu.GLU_ERROR, lambda e: None)
        glu.gluBeginCurve(nurb)
        try:
            glu.gluNurbsCurve(nurb, k, np.zeros((n, 3), np.float32), 0xD97)
        except Exception as exc:  # PyOpenGL's own GLUError class
            assert type(exc).__name__ == "GLUError"
            messages.append(str(exc.args[0]) if exc.args else str(exc))
        glu.gluEndCurve(nurb)
    if case == "decreasing_later":
        assert messages == []
    else:
        assert len(messages) == 2 and messages[0] == messages[1]


KNOT_VALUES = {"range_negative": [0, 0, 0, 1, 0.5, 1, 1, 1],
               "decreasing": [0, 0, 0, 0, 1, 1, 0.5, 1],
               "decreasing_early": [0, 1, 0, 0, 1, 1, 1, 1],
               "range_empty": [0, 0, 0, 0, 0, 1, 1, 1],
               "multiplicity": [0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1],
               "range_within_tolerance": [0, 0, 0, 0, 1e-7, 1, 1, 1]}


def _knot_value_errors(glu, k):
    errors = []
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsCallback(nurb, glu.GLU_ERROR, lambda e: errors.append(int(e) - 100250))
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, np.array(k, np.float32), np.array([0, 0, 1, 1], np.float32),
                        np.zeros((len(k) - 4, 2, 3), np.float32), 0xDB7)
    glu.gluEndSurface(nurb)
    return errors


@pytest.mark.parametrize("case", list(KNOT_VALUES))
def test_knot_values(diff, case):
    """libGLU's knot checks in its order (the range before the order of the knots, knots
    within 1e-5 counted as one)."""
    k = KNOT_VALUES[case]
    e = mesa_query(diff, lambda gl: _knot_value_errors(PGLU, k))
    a = glemu_query(diff, lambda gl: _knot_value_errors(EGLU, k))
    assert a == e and len(e) == 1


def _callback_log(glu, gl, what: str, data: bool, sampling: str):
    """GLU_NURBS_TESSELLATOR mode: every callback with its values (texture coordinates read
    through the raw pointer PyOpenGL passes)."""
    log = []
    user = object()
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_NURBS_MODE, glu.GLU_NURBS_TESSELLATOR)
    properties(glu, nurb, SAMPLING[sampling])

    def rec(kind, size=None):
        def fn(*args):
            if data:
                assert args[-1] is user
                args = args[:-1]
            if kind == "tex":
                vals = [args[0][k] for k in range(size)]
            else:
                vals = [float(x) for x in np.ravel(args[0])] if args else []
            log.append((kind, vals))
        return fn

    names = {"begin": "GLU_NURBS_BEGIN", "vertex": "GLU_NURBS_VERTEX",
             "normal": "GLU_NURBS_NORMAL", "color": "GLU_NURBS_COLOR",
             "tex": "GLU_NURBS_TEXTURE_COORD", "end": "GLU_NURBS_END"}
    for kind, name in names.items():
        glu.gluNurbsCallback(nurb, getattr(glu, name + ("_DATA" if data else "")),
                             rec(kind, 2))
    if data:
        glu.gluNurbsCallbackData(nurb, user)
    if what == "curve":
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-5.0, 5.0, -5.0, 5.0, -5.0, 5.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        ctl = np.array([[-4, -4, 0, 1], [-2, 4, 1, 1], [2, -4, -1, 2], [4, 4, 0, 1],
                        [4.5, -1, 2, 0.5]], np.float32)
        k = np.array([0, 0, 0, 0, 0.5, 2, 2, 2, 2], np.float32)
        glu.gluBeginCurve(nurb)
        glu.gluNurbsCurve(nurb, k, ctl[:, :3] * 0.5 + 0.5, gl.GL_MAP1_TEXTURE_COORD_3)
        glu.gluNurbsCurve(nurb, k, ctl, gl.GL_MAP1_VERTEX_4)
        glu.gluEndCurve(nurb)
    else:
        wavy_view(gl, glu)
        ns, nt = 5, 4
        sk, tk = knots(ns, 4), knots(nt, 3)
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, sk, tk, wavy_points(ns, nt, True), gl.GL_MAP2_VERTEX_4)
        col = np.random.default_rng(3).random((ns, nt, 4)).astype(np.float32)
        glu.gluNurbsSurface(nurb, sk, tk, col, gl.GL_MAP2_COLOR_4)
        glu.gluNurbsSurface(nurb, sk, tk, col[..., :2], gl.GL_MAP2_TEXTURE_COORD_2)
        if what == "normal_map":
            glu.gluNurbsSurface(nurb, sk, tk, col[..., 1:], gl.GL_MAP2_NORMAL)
        glu.gluEndSurface(nurb)
    return log


@pytest.mark.parametrize("data", [False, True], ids=["plain", "data"])
@pytest.mark.parametrize("what,sampling", [("surface", "path_length_default"),
                                           ("surface", "parametric_error"),
                                           ("surface", "domain_distance"),
                                           ("normal_map", "path_length_fine"),
                                           ("curve", "path_length_default")])
def test_tessellator_callbacks(diff, what, sampling, data):
    """GLU_NURBS_TESSELLATOR: the same callbacks in the same order with the same values
    (within 5e-7 of the largest magnitude, i.e. 2 float32 ulps: glemu evaluates as Mesa's GL
    evaluators do, libGLU with its own evaluator; measured at most 2.4e-7).  Normals are the normal
    map's where there is one, else computed."""
    e = mesa_query(diff, lambda gl: _callback_log(PGLU, gl, what, data, sampling))
    a = glemu_query(diff, lambda gl: _callback_log(EGLU, gl, what, data, sampling))
    assert [(k, len(v)) for k, v in a] == [(k, len(v)) for k, v in e]
    assert len(e) > (15 if what == "curve" else 300)
    av = np.array([x for _, v in a for x in v])
    ev = np.array([x for _, v in e for x in v])
    np.testing.assert_allclose(av, ev, rtol=0, atol=5e-7 * max(1.0, float(np.abs(ev).max())))


def test_not_emulated():
    """Trimming and GLU_NURBS_TESSELLATOR mode with an outline display mode raise
    NotEmulatedError, never draw something else."""
    nurb = EGLU.gluNewNurbsRenderer()
    EGLU.gluBeginSurface(nurb)
    with pytest.raises(NotEmulatedError):
        EGLU.gluBeginTrim(nurb)
    with pytest.raises(NotEmulatedError):
        EGLU.gluPwlCurve(nurb, np.zeros((3, 2), np.float32), EGLU.GLU_MAP1_TRIM_2)
    EGLU.gluNurbsProperty(nurb, EGLU.GLU_NURBS_MODE, EGLU.GLU_NURBS_TESSELLATOR)
    EGLU.gluNurbsProperty(nurb, EGLU.GLU_DISPLAY_MODE, EGLU.GLU_OUTLINE_POLYGON)
    EGLU.gluNurbsSurface(nurb, knots(4, 4), knots(4, 4), wavy_points(4, 4, False), 0xDB7)
    with pytest.raises(NotEmulatedError):
        EGLU.gluEndSurface(nurb)
    EGLU.gluDeleteNurbsRenderer(nurb)
    with pytest.raises(GLUError):
        EGLU.gluBeginCurve(nurb)


def test_subdivision_not_emulated(diff):
    """A patch needing more samples in s than GLU_U_STEP allows is subdivided by libGLU
    (with degenerate triangles where its edges are split, in an order glemu does not
    reproduce): NotEmulatedError, not a different drawing."""
    def scene(gl, glu):
        wavy_view(gl, glu)
        nurb = glu.gluNewNurbsRenderer()
        properties(glu, nurb, [("GLU_SAMPLING_TOLERANCE", 1.0), ("GLU_U_STEP", 10.0)])
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, knots(4, 4), knots(4, 4), wavy_points(4, 4, False),
                            gl.GL_MAP2_VERTEX_3)
        glu.gluEndSurface(nurb)

    diff.mesa_frame(scene)  # libGLU draws it
    with pytest.raises(NotEmulatedError):
        diff.glemu_frame(scene)
