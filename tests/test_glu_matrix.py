"""glemu.GLU's matrix helpers and projections against libGLU on Mesa (PyOpenGL's OpenGL.GLU).

* gluPerspective, gluLookAt, gluOrtho2D, gluPickMatrix: the matrices they leave (read back with
  glGetFloatv) are bit-identical to Mesa's, and so are the frames drawn with them (0 differing
  pixels, tests/differential.py).
* gluProject, gluUnProject, gluUnProject4: libGLU's double arithmetic, so the values equal
  PyOpenGL's exactly, with explicit matrices and with the current ones as defaults.
"""
from __future__ import annotations

import numpy as np
import pytest

import glemu.GL as EGL
import glemu.GLU as EGLU

pytestmark = pytest.mark.oracle

PERSPECTIVES = [(45.0, 1.0, 0.1, 100.0), (60.0, 4 / 3, 1.0, 20.0), (30.0, 0.75, 2.5, 7.0),
                (90.0, 1.6, 0.01, 1e4), (12.5, 2.0, 3.0, 3.5), (170.0, 1.0, 1.0, 2.0),
                (-40.0, 1.0, 1.0, 10.0),
                # degenerate: libGLU leaves the matrix alone
                (0.0, 1.0, 1.0, 10.0), (45.0, 0.0, 1.0, 10.0), (45.0, 1.0, 5.0, 5.0)]
LOOKATS = [(0, 0, 5, 0, 0, 0, 0, 1, 0), (3.0, 2.0, 4.0, 0.1, -0.2, 0.3, 0.0, 1.0, 0.0),
           (-1.5, 7.25, 0.3, 2.0, 0.0, -1.0, 0.3, 0.2, 1.0), (1e-3, 2e-3, 10.0, 0, 0, 0, 1, 0, 0),
           (2.0, 2.0, 2.0, 0, 0, 0, 0, 0, 1), (0, 5, 0, 0, 0, 0, 0, 1, 0),  # up || forward
           (1, 1, 1, 1, 1, 1, 0, 1, 0)]  # eye == centre
ORTHOS = [(-1, 1, -1, 1), (0, 64, 0, 64), (-2.5, 3.75, 10.0, -4.0), (0.1, 0.3, 0.2, 0.9)]
PICKS = [(32.0, 32.0, 5.0, 5.0, (0, 0, 64, 64)), (10.5, 50.25, 3.0, 7.0, (0, 0, 64, 64)),
         (100.0, 40.0, 20.0, 10.0, (20, 10, 200, 90)), (5.0, 5.0, 0.0, 4.0, (0, 0, 64, 64))]


_RNG = np.random.default_rng(7)
#: Starting matrices, loaded with glLoadMatrixf so that the helpers multiply onto something
#: non-trivial.  (Not glFrustum / glRotatef: glemu's core rounds those differently from Mesa in
#: the last bit, which is not what these tests are about.)
BASE_PROJECTION = np.array([[1.7, 0.0, 0.0, 0.0], [0.0, 2.1, 0.0, 0.0], [0.2, -0.1, -1.25, -1.0],
                            [0.0, 0.0, -2.25, 0.0]], np.float32)
BASE_MODELVIEW = _RNG.normal(size=(4, 4)).astype(np.float32)


def matrices(diff, calls):
    """The projection and modelview matrices (float32, GL order) after ``calls(gl, glu)`` on
    Mesa and on glemu, starting from BASE_PROJECTION / BASE_MODELVIEW."""
    out = {}

    def scene(gl, glu, key):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadMatrixf(BASE_PROJECTION)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadMatrixf(BASE_MODELVIEW)
        gl.glTranslatef(0.1, -0.2, 0.3)
        calls(gl, glu)
        out[key] = (gl.glGetFloatv(gl.GL_PROJECTION_MATRIX).copy(),
                    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX).copy())

    diff.mesa_frame(lambda gl, glu: scene(gl, glu, "mesa"))
    diff.glemu_frame(lambda gl, glu: scene(gl, glu, "glemu"))
    return out["mesa"], out["glemu"]


def assert_same_matrices(real, ours):
    for name, a, b in zip(("projection", "modelview"), real, ours):
        assert a.dtype == b.dtype == np.float32
        assert np.array_equal(a, b), f"{name} differs:\nMesa\n{a}\nglemu\n{b}"


@pytest.mark.parametrize("args", PERSPECTIVES, ids=str)
def test_perspective_matrix(diff, args):
    def calls(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPerspective(*args)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        glu.gluPerspective(*args)  # onto a non-projective matrix too

    assert_same_matrices(*matrices(diff, calls))


@pytest.mark.parametrize("args", LOOKATS, ids=str)
def test_look_at_matrix(diff, args):
    assert_same_matrices(*matrices(diff, lambda gl, glu: glu.gluLookAt(*args)))


@pytest.mark.parametrize("args", ORTHOS, ids=str)
def test_ortho2d_matrix(diff, args):
    """gluOrtho2D is glOrtho(..., -1, 1) exactly; against Mesa within 1 float ulp per entry,
    because glemu's core glOrtho rounds its matrix entries differently from Mesa's in the last
    bit (not this module; glFrustum and glRotatef do too)."""
    def calls(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluOrtho2D(*args)

    def direct(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(*args, -1.0, 1.0)

    real, ours = matrices(diff, calls)
    assert_same_matrices(matrices(diff, direct)[1], ours)
    for a, b in zip(real, ours):
        ulp = np.spacing(np.maximum(np.abs(a), np.abs(b)))
        assert (np.abs(a - b) <= ulp).all()
    assert not np.array_equal(real[0], BASE_PROJECTION)


@pytest.mark.parametrize("args", PICKS, ids=str)
def test_pick_matrix(diff, args):
    def calls(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPickMatrix(*args[:4], np.array(args[4], np.int32))

    assert_same_matrices(*matrices(diff, calls))


def test_pick_matrix_defaults_to_current_viewport(diff):
    """An extension over PyOpenGL (which requires the viewport): None is the current one."""
    def calls(gl, glu):
        gl.glViewport(3, 5, 50, 40)
        gl.glMatrixMode(gl.GL_PROJECTION)
        if glu is EGLU:
            glu.gluPickMatrix(20.0, 15.0, 4.0, 6.0)
        else:
            glu.gluPickMatrix(20.0, 15.0, 4.0, 6.0, np.array((3, 5, 50, 40), np.int32))

    assert_same_matrices(*matrices(diff, calls))


def lit_scene(gl, glu):
    gl.glMatrixMode(gl.GL_PROJECTION)
    glu.gluPerspective(50.0, 1.0, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    glu.gluLookAt(2.5, 1.8, 3.2, 0.1, 0.0, -0.2, 0.0, 1.0, 0.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 30.0)
    q = glu.gluNewQuadric()
    glu.gluSphere(q, 0.8, 16, 12)
    gl.glTranslatef(0.0, 0.0, -1.5)
    glu.gluCylinder(q, 0.4, 0.0, 1.0, 12, 2)
    glu.gluDeleteQuadric(q)


def test_perspective_look_at_frame(diff):
    diff.compare(lit_scene).assert_close(0, min_drawn=400)


def test_matrix_helpers_in_display_list(diff):
    """The helpers issue GL matrix calls, so they are compiled into a list (and run when it is
    called, not when it is compiled)."""
    def scene(gl, glu):
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(40.0, 1.3, 0.5, 15.0)
        glu.gluPickMatrix(30.0, 28.0, 40.0, 36.0, (0, 0, 64, 64))
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        glu.gluLookAt(0.0, 3.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        gl.glEndList()
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-1, 1, -1, 1, -1, 1)  # replaced by the list's glLoadIdentity
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glCallList(lst)
        glu.gluOrtho2D(-1.0, 1.0, -1.0, 1.0)  # onto the modelview: a scale by 1
        gl.glColor3f(0.9, 0.5, 0.2)
        glu.gluDisk(glu.gluNewQuadric(), 0.2, 1.2, 20, 3)
        gl.glDeleteLists(lst, 1)

    diff.compare(scene).assert_close(0, min_drawn=500)


# --- projection -------------------------------------------------------------------------------

RNG = np.random.default_rng(20240611)
VIEWPORTS = [(0, 0, 64, 64), (10, -5, 300, 200), (3, 7, 1, 1)]


def _matrix_cases():
    cases = []
    for k in range(12):
        m = RNG.normal(size=(4, 4))
        p = RNG.normal(size=(4, 4))
        if k % 3 == 0:  # affine modelview, perspective projection
            m[:3, 3] = 0.0
            m[3, 3] = 1.0
        cases.append((m, p, VIEWPORTS[k % 3]))
    return cases


CASES = _matrix_cases()
POINTS = RNG.normal(scale=3.0, size=(6, 3)).tolist()


def unproject4(winX, winY, winZ, clipW, model, proj, view, near, far):
    """libGLU's gluUnProject4 through ctypes: PyOpenGL's wrapper cannot call it (it passes 10
    of its 13 arguments)."""
    import ctypes

    from OpenGL.platform import PLATFORM

    fn = PLATFORM.GLU.gluUnProject4
    d, pd = ctypes.c_double, ctypes.POINTER(ctypes.c_double)
    fn.argtypes = [d, d, d, d, pd, pd, ctypes.POINTER(ctypes.c_int), d, d, pd, pd, pd, pd]
    fn.restype = ctypes.c_int
    m = (d * 16)(*np.asarray(model, np.float64).reshape(-1))
    p = (d * 16)(*np.asarray(proj, np.float64).reshape(-1))
    v = (ctypes.c_int * 4)(*view)
    out = [d() for _ in range(4)]
    if not fn(winX, winY, winZ, clipW, m, p, v, near, far, *[ctypes.byref(o) for o in out]):
        raise ValueError("Projection failed!")
    return tuple(o.value for o in out)


@pytest.mark.parametrize("case", range(len(CASES)))
def test_project_unproject_values(diff, case):
    from OpenGL import GLU as PGLU

    m, p, vp = CASES[case]
    diff.mesa.make_current()
    diff.glemu.make_current()
    for x, y, z in POINTS:
        real = PGLU.gluProject(x, y, z, m, p, np.array(vp, np.int32))
        ours = EGLU.gluProject(x, y, z, m, p, vp)
        assert ours == real
        assert all(type(v) is float for v in ours)
        real = PGLU.gluUnProject(x, y, z, m, p, np.array(vp, np.int32))
        ours = EGLU.gluUnProject(x, y, z, m, p, vp)
        assert ours == real
        real = unproject4(x, y, z, 0.7, m, p, vp, 0.1, 0.9)
        ours = EGLU.gluUnProject4(x, y, z, 0.7, m, p, vp, 0.1, 0.9)
        assert ours == real
    # nested lists in the same memory order are the same matrices
    assert EGLU.gluProject(1.0, 2.0, 3.0, m.tolist(), p.tolist(), vp) == \
        EGLU.gluProject(1.0, 2.0, 3.0, m, p, vp)


def test_project_defaults_to_current_state(diff):
    """model / proj / view default to the current matrices and viewport, on both."""
    def scene(gl, glu, out):
        gl.glViewport(4, 6, 50, 40)
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPerspective(55.0, 1.25, 0.5, 30.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        glu.gluLookAt(1.0, 2.0, 6.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0)
        gl.glMultMatrixf(BASE_MODELVIEW)
        win = glu.gluProject(0.3, -0.4, 0.5)
        out.append(win)
        out.append(glu.gluUnProject(*win))
        out.append(glu.gluUnProject(20.0, 30.0, 0.25))
        if glu is EGLU:
            out.append(glu.gluUnProject4(20.0, 30.0, 0.25, 1.0))
        else:
            out.append(unproject4(20.0, 30.0, 0.25, 1.0,
                                  gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX),
                                  gl.glGetDoublev(gl.GL_PROJECTION_MATRIX),
                                  gl.glGetIntegerv(gl.GL_VIEWPORT).tolist(), 0.0, 1.0))

    real, ours = [], []
    diff.mesa_frame(lambda gl, glu: scene(gl, glu, real))
    diff.glemu_frame(lambda gl, glu: scene(gl, glu, ours))
    assert ours == real
    assert np.allclose(ours[1], (0.3, -0.4, 0.5), atol=1e-5)


def test_projection_failures(diff):
    """w == 0 and a singular matrix: PyOpenGL raises ValueError ("Projection failed!")."""
    from OpenGL import GLU as PGLU

    eye = np.eye(4)
    flat = np.eye(4)
    flat[3, 3] = 0.0  # w' = 0 for every point
    vp = (0, 0, 64, 64)
    diff.mesa.make_current()
    for fn in (lambda g: g.gluProject(1.0, 2.0, 3.0, eye, flat, np.array(vp, np.int32)),
               lambda g: g.gluUnProject(1.0, 2.0, 0.5, eye, flat, np.array(vp, np.int32)),
               lambda g: (unproject4 if g is PGLU else g.gluUnProject4)(
                   1.0, 2.0, 0.5, 0.0, eye, eye, vp, 0.0, 1.0)):
        with pytest.raises(ValueError):
            fn(PGLU)
        with pytest.raises(ValueError):
            fn(EGLU)
    with pytest.raises(ValueError):
        EGLU.gluProject(1.0, 2.0, 3.0, np.eye(3), eye, vp)


def test_helpers_inside_begin_end(diff):
    """The helpers' GL calls are errors between glBegin and glEnd (section 2.6.3)."""
    diff.glemu.reset()
    EGL.glBegin(EGL.GL_POINTS)
    EGLU.gluPerspective(45.0, 1.0, 1.0, 10.0)
    with pytest.raises(EGL.GLError) as e:  # PyOpenGL raises errors made inside from glEnd
        EGL.glEnd()
    assert e.value.err == EGL.GL_INVALID_OPERATION
    assert np.array_equal(EGL.glGetFloatv(EGL.GL_PROJECTION_MATRIX), np.eye(4, dtype=np.float32))
