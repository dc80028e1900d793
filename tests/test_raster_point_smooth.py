"""GL_POINT_SMOOTH against Mesa (GL 2.1 section 3.4.2).  Without multisampling Mesa's llvmpipe
draws an antialiased point as the pixels of its size x size square whose centres lie inside
the circle of that diameter (the size unrounded, at least 2), and multiplies the alpha by a
coverage term that is 1 on the rim and grows above 1 inside radius r - 1 (clamped when
written): an opaque point is opaque everywhere, a translucent one is more opaque near its
centre.  glemu computes the same; the frames, alpha channel included, match with 0 differing
pixels."""
from __future__ import annotations

import numpy as np
import pytest

_RNG = np.random.default_rng(3)
POINTS = [(6 + 13 * i + _RNG.uniform(0, 1), 6 + 13 * j + _RNG.uniform(0, 1))
          for i in range(4) for j in range(4)]
POINTS += [(58.0, 58.0), (58.5, 6.5), (6.5, 58.0), (32.5, 32.5)]


def _scene(size, blend=False, alpha=1.0):
    def scene(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0, 64, 0, 64, -1, 1)
        gl.glEnable(gl.GL_POINT_SMOOTH)
        if blend:
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for i, p in enumerate(POINTS):
            gl.glColor4f(1, (i % 4) / 3, 0.5, alpha)
            gl.glVertex2f(*p)
        gl.glEnd()
    return scene


@pytest.mark.parametrize("size", [1.0, 1.5, 2.0, 2.5, 3.0, 3.7, 4.0, 5.0, 6.0, 7.0, 8.0, 12.0])
def test_point_smooth(diff, size):
    c = diff.compare(_scene(size))
    c.assert_close(max_pixels=0, min_drawn=int(10 * max(size, 2.0) ** 2))


@pytest.mark.parametrize("alpha", [0.6, 0.3])
@pytest.mark.parametrize("size", [3.0, 6.0, 9.5])
def test_point_smooth_blended(diff, size, alpha):
    """With blending: the coverage term shows (the alpha grows towards the centre)."""
    c = diff.compare(_scene(size, blend=True, alpha=alpha), clear=(0.1, 0.2, 0.3, 1.0))
    c.assert_close(max_pixels=0, min_drawn=int(10 * size ** 2))
    drawn = c.expected[..., 2] != c.expected[0, 0, 2]
    assert len(np.unique(c.expected[drawn][:, 0])) > 1  # not one flat blend


def test_point_smooth_is_round(diff):
    """The round shape really differs from the aliased square (the test could fail)."""
    def square(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0, 64, 0, 64, -1, 1)
        gl.glPointSize(8)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(32.5, 32.5)
        gl.glEnd()

    def round_(gl):
        gl.glEnable(gl.GL_POINT_SMOOTH)
        square(gl)

    sq = (diff.glemu_frame(square) != 0).any(axis=2).sum()
    c = diff.compare(round_)
    c.assert_close(max_pixels=0, min_drawn=40)
    assert sq == 64 and c.drawn < sq


@pytest.mark.parametrize("size", [2.0, 5.0])
def test_point_smooth_polygon_mode(diff, size):
    """glPolygonMode(GL_POINT) vertices are smooth points too (the glPolygonMode page)."""
    def scene(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0, 64, 0, 64, -1, 1)
        gl.glEnable(gl.GL_POINT_SMOOTH)
        gl.glPointSize(size)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
        gl.glBegin(gl.GL_TRIANGLES)
        for k in range(4):
            x, y = 5.3 + 14 * k, 6.7 + 12 * k
            gl.glColor3f(1, 0.25 * k, 0.5)
            gl.glVertex2f(x, y)
            gl.glVertex2f(x + 9.4, y + 1.2)
            gl.glVertex2f(x + 3.1, y + 8.6)
        gl.glEnd()

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=int(6 * size ** 2))


def test_point_smooth_state(diff):
    """GL_POINT_SMOOTH is a GL_POINT_BIT / GL_ENABLE_BIT capability."""
    import glemu.GL as G

    diff.glemu.reset()
    assert not G.glIsEnabled(G.GL_POINT_SMOOTH)
    G.glPushAttrib(G.GL_POINT_BIT)
    G.glEnable(G.GL_POINT_SMOOTH)
    assert G.glIsEnabled(G.GL_POINT_SMOOTH)
    G.glPopAttrib()
    assert not G.glIsEnabled(G.GL_POINT_SMOOTH)
    G.glPushAttrib(G.GL_ENABLE_BIT)
    G.glEnable(G.GL_POINT_SMOOTH)
    G.glPopAttrib()
    assert not G.glIsEnabled(G.GL_POINT_SMOOTH)
