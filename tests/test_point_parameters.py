"""Point parameters (GL 1.4; GL 2.1 specification, section 3.4): GL_POINT_SIZE_MIN / _MAX,
GL_POINT_DISTANCE_ATTENUATION, GL_POINT_FADE_THRESHOLD_SIZE.  Frames against Mesa at 0
differing pixels where Mesa follows the specification; where it does not (it takes |z_eye| for
the eye distance), glemu's point widths are checked against the specification's formula."""
from __future__ import annotations

import math

import numpy as np
import pytest
from OpenGL import GL as PGL

import glemu.GL as EG
from OpenGL.error import GLError as PGLError
from OpenGL.raw.GL.VERSION import GL_1_4 as R14
from test_texture_errors import _glemu_error


def _perspective(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 100.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _point(gl, x, y, z, colour=(1.0, 0.8, 0.3)):
    gl.glColor3f(*colour)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(x, y, z)
    gl.glEnd()


@pytest.mark.parametrize("smooth", [False, True], ids=["aliased", "smooth"])
@pytest.mark.parametrize("size, attenuation, z", [
    (16.0, (0.0, 0.0, 1.0), -2.0),     # size / d: 8
    (16.0, (0.0, 0.0, 1.0), -2.5),     # 6.4 -> 6
    (9.0, (1.0, 0.5, 0.0), -3.0),      # 9 / sqrt(2.5)
    (7.5, (0.25, 0.0, 0.0), -5.0),     # 15
    (20.0, (0.0, 0.3, 0.05), -7.0),
])
def test_attenuated_points_on_the_axis(diff, smooth, size, attenuation, z):
    """On the view axis the eye distance is |z| for the specification and for Mesa alike."""
    def scene(gl):
        _perspective(gl)
        gl.glPointSize(size)
        gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, attenuation)
        if smooth:
            gl.glEnable(gl.GL_POINT_SMOOTH)
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        _point(gl, 0.0, 0.0, z)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=4)


def test_size_clamped_to_min_and_max(diff):
    """GL_POINT_SIZE_MIN / _MAX clamp the size with or without attenuation.  (With min > max
    the range is empty and the result undefined: Mesa itself answers differently with and
    without attenuation, so no case here has it.)"""
    def scene(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-1, 1, -1, 1, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        cases = [(10.0, 0.0, 5.0), (2.0, 6.0, 255.0), (5.0, 4.5, 4.5), (4.0, 0.0, 255.0)]
        for i, (size, lo, hi) in enumerate(cases):
            gl.glPointSize(size)
            gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, lo)
            gl.glPointParameterf(gl.GL_POINT_SIZE_MAX, hi)
            _point(gl, -0.7 + 0.45 * i, 0.3, 0.0)
            gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (1.0, 0.0, 0.01))
            _point(gl, -0.7 + 0.45 * i, -0.3, 0.0, (0.3, 0.9, 1.0))
            gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (1.0, 0.0, 0.0))

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=100)


def _width(img) -> int:
    cols = np.nonzero((img[..., :3] > 0).any(axis=2).any(axis=0))[0]
    return int(cols.max() - cols.min() + 1) if len(cols) else 0


@pytest.mark.parametrize("x, y, z", [(0.8, 0.0, -2.0), (0.0, 0.9, -2.0), (-0.9, 0.3, -2.4)])
def test_off_axis_distance_is_euclidean(diff, x, y, z):
    """Section 3.4: d is the eye-coordinate distance from the eye to the vertex.  Mesa's
    fixed-function program takes |z_eye| instead (a documented difference): glemu's width is
    the specification's, Mesa's the |z| one."""
    size, attenuation = 16.0, (0.0, 0.0, 1.0)

    def scene(gl):
        _perspective(gl)
        gl.glPointSize(size)
        gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, attenuation)
        _point(gl, x, y, z)

    comparison = diff.compare(scene)
    spec = size / math.sqrt(x * x + y * y + z * z)
    assert _width(comparison.actual) == max(math.ceil(spec - 0.5), 1)
    assert _width(comparison.expected) == max(math.ceil(size / abs(z) - 0.5), 1)
    assert _width(comparison.actual) != _width(comparison.expected)


def test_attenuation_under_changing_matrices_and_in_a_list(diff):
    """The eye distance comes from the modelview each point was specified under: points
    batched across glTranslate (the matrix palette) and points from a display list."""
    def scene(gl):
        _perspective(gl)
        gl.glPointSize(24.0)
        gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.0, 1.0))
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        _point(gl, 0.0, 0.0, 0.0, (0.4, 1.0, 0.4))
        gl.glEndList()
        for k, z in enumerate((-2.0, -3.0, -4.5, -6.0)):
            gl.glPushMatrix()
            gl.glTranslatef(0.0, 0.0, z)
            if k % 2:
                gl.glCallList(lst)
            else:
                _point(gl, 0.0, 0.0, 0.0)
            gl.glPopMatrix()
        gl.glDeleteLists(lst, 1)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=20)


def test_queries_and_attrib_stack(diff):
    def ask(gl):
        gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 2.5)
        gl.glPointParameterf(gl.GL_POINT_SIZE_MAX, 40.0)
        gl.glPointParameterf(gl.GL_POINT_FADE_THRESHOLD_SIZE, 3.0)
        gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.5, 0.25, 0.125))
        out = [gl.glGetFloatv(getattr(gl, n)).tolist() for n in (
            "GL_POINT_SIZE_MIN", "GL_POINT_SIZE_MAX", "GL_POINT_FADE_THRESHOLD_SIZE",
            "GL_POINT_DISTANCE_ATTENUATION")]
        gl.glPushAttrib(gl.GL_POINT_BIT)
        gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 7.0)
        gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (1.0, 0.0, 0.0))
        gl.glPopAttrib()
        out.append(gl.glGetFloatv(gl.GL_POINT_SIZE_MIN).tolist())
        out.append(gl.glGetFloatv(gl.GL_POINT_DISTANCE_ATTENUATION).tolist())
        gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 0.0)
        gl.glPointParameterf(gl.GL_POINT_SIZE_MAX, 255.0)
        gl.glPointParameterf(gl.GL_POINT_FADE_THRESHOLD_SIZE, 1.0)
        gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (1.0, 0.0, 0.0))
        return out

    diff.mesa.make_current()
    expected = ask(PGL)
    diff.glemu.reset()
    assert ask(EG) == expected


G = PGL
CASES = [
    ("glPointParameterf", (G.GL_POINT_SIZE_MIN, -1.0)),
    ("glPointParameterf", (G.GL_POINT_SIZE_MAX, -0.5)),
    ("glPointParameterf", (G.GL_POINT_FADE_THRESHOLD_SIZE, -2.0)),
    ("glPointParameterf", (0x1234, 1.0)),
    ("glPointParameterf", (G.GL_POINT_SIZE_MAX, 300.0)),
]


def _mesa_error(name, args):
    try:
        getattr(R14, name)(*args)
    except PGLError as e:
        return int(e.err)
    return int(PGL.glGetError())


@pytest.mark.parametrize("name,args", CASES, ids=[f"{n}-{i}" for i, (n, _a) in
                                                  enumerate(CASES)])
def test_errors_match_mesa(diff, name, args):
    diff.mesa.make_current()
    while PGL.glGetError():
        pass
    expected = _mesa_error(name, args)
    diff.glemu.reset()
    assert _glemu_error(name, args) == expected


def test_scalar_attenuation_is_invalid_enum(diff):
    """GL_POINT_DISTANCE_ATTENUATION is a vector: the specification makes glPointParameterf
    with it GL_INVALID_ENUM; Mesa accepts it (a documented difference)."""
    diff.mesa.make_current()
    while PGL.glGetError():
        pass
    assert _mesa_error("glPointParameterf", (G.GL_POINT_DISTANCE_ATTENUATION, 1.0)) == 0
    diff.glemu.reset()
    assert _glemu_error("glPointParameterf", (EG.GL_POINT_DISTANCE_ATTENUATION, 1.0)) == \
        EG.GL_INVALID_ENUM


def test_attenuated_points_after_other_draws(diff):
    """Constant-size points, then triangles, then attenuated points: each draw gets its own
    way of sizing points (the rasterizer's size, or the vertex stage's with
    GL_PROGRAM_POINT_SIZE), whatever the draw before it used."""
    def scene(gl):
        _perspective(gl)
        gl.glPointSize(12.0)
        _point(gl, 0.5, 0.5, -2.0)
        gl.glFlush()
        gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.0, 1.0))
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((-0.3, -0.9), (0.3, -0.9), (0.0, -0.5)):
            gl.glVertex3f(x, y, -2.0)
        gl.glEnd()
        _point(gl, 0.0, 0.0, -3.0)  # 12 / 3 = 4 pixels wide, not 12

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=100)
