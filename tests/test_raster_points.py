"""Aliased points against Mesa (GL 2.1 section 3.4): the square of a point of rounded size s is
centred on (floor(xw) + 1/2, floor(yw) + 1/2) for odd s and on (floor(xw + 1/2),
floor(yw + 1/2)) for even s, after Mesa snaps the window position to its 1/256 pixel grid.

Points are drawn on an 8-pixel grid with many sub-pixel offsets (exact pixel boundaries and
centres, just either side of them, and a 1/256 grid tie), in glOrtho pixel units, under a
perspective projection, with an offset viewport and through glPolygonMode(GL_POINT).  Every
test asks for 0 differing pixels: the rule leaves no pixel to round either way.
"""
from __future__ import annotations

import pytest

from glemu.render.uniforms import aliased_point_size

# Sub-pixel offsets: boundaries (0), centres (0.5), either side of both, the 1/256 snapping
# grid (0.999 snaps up to the next pixel), arbitrary values.
OFFSETS = [0.0, 0.5, 0.25, 0.75, 0.999, 0.001, 0.4999, 0.5001, 0.1, 0.62, 0.87]


def _grid(gl, size, step=8.0, offsets=OFFSETS, ox=2.0, oy=3.0):
    gl.glPointSize(size)
    gl.glBegin(gl.GL_POINTS)
    n = len(offsets)
    for j in range(7):
        for i in range(7):
            gl.glColor3f(1.0, (i + 1) / 8.0, (j + 1) / 8.0)
            gl.glVertex2f(ox + step * i + offsets[(i + 2 * j) % n],
                          oy + step * j + offsets[(3 * i + j + 1) % n])
    gl.glEnd()


def _pixel_ortho(gl, w=64, h=64):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, w, 0, h, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


@pytest.mark.parametrize("size", [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 1.4, 2.6, 3.5])
def test_point_centres(diff, size):
    def scene(gl):
        _pixel_ortho(gl)
        _grid(gl, size)

    c = diff.compare(scene)
    s = aliased_point_size(size)
    c.assert_close(max_pixels=0, min_drawn=40 * s * s)


@pytest.mark.parametrize("size", [1.0, 2.0, 3.0, 4.0])
def test_point_centres_shifted(diff, size):
    """Other offsets per row and column (each point sees a different x and y fraction)."""
    def scene(gl):
        _pixel_ortho(gl)
        _grid(gl, size, offsets=[0.3, 0.0, 0.999, 0.5, 0.72, 0.4999, 0.05], ox=4.5, oy=1.0)

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=40 * size * size)


@pytest.mark.parametrize("size", [1.0, 2.0, 5.0])
def test_points_viewport_offset(diff, size):
    """The window position comes from the viewport transform: an odd-origin viewport."""
    def scene(gl):
        gl.glViewport(3, 5, 53, 47)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(-1.1, 1.05, -0.97, 1.2, -1, 1)
        gl.glBegin(gl.GL_POINTS)
        for i in range(60):
            gl.glColor3f(1, (i % 7) / 7.0, (i % 5) / 5.0)
            gl.glVertex2f(-0.95 + 0.031 * i, -0.75 + 0.028 * ((i * 7) % 60))
        gl.glEnd()

    def sized(gl):
        gl.glPointSize(size)
        scene(gl)

    c = diff.compare(sized)
    c.assert_close(max_pixels=0, min_drawn=20 * size * size)


@pytest.mark.parametrize("size", [1.0, 2.0, 3.0, 4.0])
def test_points_perspective(diff, size):
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(50.0, 1.0, 0.5, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0.1, -0.05, -3.0)
        gl.glRotatef(30, 1, 1, 0)
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for i in range(8):
            for j in range(8):
                gl.glColor3f(1, i / 8.0, j / 8.0)
                gl.glVertex3f(-1.0 + 0.27 * i, -1.0 + 0.27 * j, 0.13 * (i - j))
        gl.glEnd()

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=30 * size * size)


@pytest.mark.parametrize("size", [1.0, 2.0, 3.0])
def test_polygon_mode_point(diff, size):
    """glPolygonMode(GL_POINT) (section 3.5.4) rasterizes the vertices as points too."""
    def scene(gl):
        _pixel_ortho(gl)
        gl.glPointSize(size)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
        gl.glBegin(gl.GL_TRIANGLES)
        for k in range(6):
            x, y = 4.0 + 10 * k + OFFSETS[k], 6.0 + 9 * k + OFFSETS[k + 3]
            gl.glColor3f(1, 0.2 * k, 0.5)
            gl.glVertex2f(x, y)
            gl.glVertex2f(x + 5.999, y + 0.5)
            gl.glVertex2f(x + 2.5, y + 4.0)
        gl.glEnd()

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=15 * size * size)


@pytest.mark.parametrize("smooth", [False, True], ids=["aliased", "smooth"])
def test_wide_points_across_the_viewport_edge(diff, smooth):
    """Section 3.4 clips a point by its vertex only: a wide point near the edge of a viewport
    smaller than the window also covers the pixels beyond the viewport, as Mesa draws it."""
    def scene(gl):
        gl.glViewport(10, 10, 40, 40)
        gl.glPointSize(5.0)
        if smooth:
            gl.glEnable(gl.GL_POINT_SMOOTH)
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glBegin(gl.GL_POINTS)
        for x, y in ((0.98, 0.0), (-0.97, 0.5), (0.3, 0.99), (-0.99, -0.98)):
            gl.glVertex2f(x, y)
        gl.glEnd()

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=60)
    outside = c.actual[:, :10, 0].astype(bool).sum()  # left of the viewport
    assert outside > 0
