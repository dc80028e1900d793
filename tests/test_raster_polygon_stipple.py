"""Polygon stipple against Mesa (GL 2.1 section 3.5.5): a 32x32 pattern aligned with the window
origin masks the fragments of filled polygons (not lines, points, or polygons in GL_LINE /
GL_POINT mode); glGetPolygonStipple packs it back (section 6.1.6)."""
from __future__ import annotations

import numpy as np
import pytest

import mesa_reference  # noqa: F401  (before OpenGL)
from OpenGL.raw.GL.VERSION import GL_1_0 as RAW


def _pattern() -> bytes:
    """Asymmetric in x and y, so that a flipped or shifted pattern cannot match."""
    rows = []
    for y in range(32):
        v = 0
        for x in range(32):
            if (x * 3 + y * 5) % 7 < 3 or (x == y) or (y == 0 and x < 20):
                v |= 1 << (31 - x)  # MSB first: the first bit of the row is x = 0
        rows.append(v.to_bytes(4, "big"))
    return b"".join(rows)


PATTERN = _pattern()


def _ortho(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _shapes(gl):
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(-0.95, -0.9)
    gl.glColor3f(0, 1, 0)
    gl.glVertex2f(0.3, -0.8)
    gl.glColor3f(0, 0, 1)
    gl.glVertex2f(-0.4, 0.6)
    gl.glEnd()
    gl.glColor3f(1, 1, 0)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0.1, 0.1), (0.95, 0.15), (0.9, 0.95), (0.05, 0.9)):
        gl.glVertex2f(x, y)
    gl.glEnd()


def test_polygon_stipple(diff):
    def scene(gl):
        _ortho(gl)
        gl.glPolygonStipple(PATTERN)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        _shapes(gl)

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=600)
    # the pattern really masked something: Mesa's frame has holes inside the quad
    assert (c.expected[5:25, 40:60, 0] == 0).sum() > 100


def test_polygon_stipple_window_aligned(diff):
    """The pattern follows window coordinates, not the viewport's origin."""
    def scene(gl):
        gl.glViewport(7, 3, 50, 55)
        _ortho(gl)
        gl.glPolygonStipple(PATTERN)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glRectf(-0.9, -0.95, 0.93, 0.9)

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=600)


def test_polygon_stipple_only_filled(diff):
    """Lines and points are not stippled; GL_FILL back faces are."""
    def scene(gl):
        _ortho(gl)
        gl.glPolygonStipple(PATTERN)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glColor3f(0, 1, 1)
        gl.glRectf(0.9, -0.9, 0.1, -0.1)  # clockwise: a back face, filled and stippled
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(-0.9, 0.8)
        gl.glVertex2f(0.0, 0.95)
        gl.glEnd()
        gl.glPointSize(3)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(-0.7, 0.3)
        gl.glEnd()

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=300)


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_polygon_stipple_not_on_line_mode(diff, mode):
    """glPolygonMode(GL_LINE / GL_POINT): "polygon rasterization attributes other than
    GL_POLYGON_MODE have no effect" (the glPolygonMode page): outlines and vertices are not
    stippled."""
    def scene(gl):
        _ortho(gl)
        gl.glPolygonStipple(PATTERN)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        gl.glPointSize(2)
        _shapes(gl)

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=28)


def _mixed(stipple):
    def draw(gl):
        _ortho(gl)
        gl.glPolygonStipple(PATTERN)
        if stipple:
            gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(1, 1, 0)
        for x, y in ((-0.9, 0.1), (-0.1, 0.1), (-0.1, 0.9), (-0.9, 0.9)):  # front: outline
            gl.glVertex2f(x, y)
        gl.glColor3f(0, 1, 1)
        for x, y in ((0.1, -0.9), (0.1, -0.1), (0.9, -0.1), (0.9, -0.9)):  # back: filled
            gl.glVertex2f(x, y)
        gl.glEnd()
    return draw


def test_polygon_stipple_mixed_modes(diff):
    """Filled back faces and outlined front faces in one glBegin/glEnd: glemu stipples only the
    filled faces, as the spec says.  Mesa (llvmpipe) then stipples the outlines of that draw
    too (its polygon-stipple fragment shader covers the whole draw; 56 of the 100 outline
    pixels here): outside the filled face,
    glemu's frame is Mesa's unstippled one; inside it, Mesa's stippled one."""
    on = diff.glemu_frame(_mixed(True))
    mesa_on = diff.mesa_frame(_mixed(True))
    mesa_off = diff.mesa_frame(_mixed(False))
    inside = np.zeros(on.shape[:2], dtype=bool)
    inside[35:62, 35:61] = True  # the filled face (rows top first: y -0.1 .. -0.9)
    assert np.array_equal(on[inside], mesa_on[inside])
    assert np.array_equal(on[~inside], mesa_off[~inside])
    assert (mesa_on[inside] != mesa_off[inside]).any()  # the fill really was stippled
    assert (on[~inside] != 0).any(axis=1).sum() > 80  # the whole outline


def test_polygon_stipple_lists_and_attrib(diff):
    """glPolygonStipple is compiled into display lists; GL_POLYGON_STIPPLE_BIT saves it."""
    other = bytes((b ^ 0x5A) for b in PATTERN)

    def scene(gl):
        _ortho(gl)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glPolygonStipple(PATTERN)
        gl.glEndList()
        gl.glPolygonStipple(other)
        gl.glPushAttrib(gl.GL_POLYGON_STIPPLE_BIT)
        gl.glCallList(lst)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glColor3f(1, 0, 1)
        gl.glRectf(-0.9, -0.9, 0.0, 0.0)
        gl.glPopAttrib()  # back to `other`
        gl.glColor3f(0, 1, 0)
        gl.glRectf(0.05, 0.05, 0.9, 0.9)
        gl.glDeleteLists(lst, 1)

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=500)


def _mesa_get_stipple(lsb_first: bool, alignment: int) -> bytes:
    RAW.glPixelStorei(0x0D01, 1 if lsb_first else 0)  # GL_PACK_LSB_FIRST
    RAW.glPixelStorei(0x0D05, alignment)  # GL_PACK_ALIGNMENT
    buf = (RAW.GLubyte * 512)()
    RAW.glGetPolygonStipple(buf)  # PyOpenGL's wrapper cannot call it (a sizing bug)
    RAW.glPixelStorei(0x0D01, 0)
    RAW.glPixelStorei(0x0D05, 4)
    return bytes(buf)


@pytest.mark.parametrize("lsb_first,alignment", [(False, 4), (True, 4), (False, 8)])
def test_get_polygon_stipple(diff, lsb_first, alignment):
    """The pattern unpacked (GL_UNPACK_LSB_FIRST too) and packed back (GL_PACK_ALIGNMENT;
    glemu's pixel store does not emulate GL_PACK_LSB_FIRST)."""
    import glemu.GL as G

    def unpack_mode(lsb):
        RAW.glPixelStorei(0x0CF1, 1 if lsb else 0)  # GL_UNPACK_LSB_FIRST

    expected = []
    diff.mesa.render(lambda: (unpack_mode(lsb_first), RAW.glPolygonStipple(PATTERN),
                              unpack_mode(False),
                              expected.append(_mesa_get_stipple(False, alignment))))
    diff.glemu.reset()
    assert bytes(G.glGetPolygonStipple()) == b"\xff" * 128  # the initial pattern
    G.glPixelStorei(G.GL_UNPACK_LSB_FIRST, 1 if lsb_first else 0)
    G.glPolygonStipple(PATTERN)
    G.glPixelStorei(G.GL_UNPACK_LSB_FIRST, 0)
    G.glPixelStorei(G.GL_PACK_ALIGNMENT, alignment)
    got = bytes(G.glGetPolygonStipple())
    assert len(got) == (128 if alignment == 4 else 31 * 8 + 4)
    assert got == expected[0][:len(got)]
    assert (got[:128] == PATTERN) == (not lsb_first and alignment == 4)
