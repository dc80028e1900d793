"""Wide aliased lines against Mesa (GL 2.1 section 3.4.2) in every direction, not only along
the axes: rays of a star, a zig-zag strip, random segments and loops, widths 1.5 to 7 (0
differing pixels), and GLUT stroke text, whose glyphs are short diagonal strips under a
scaling modelview."""
from __future__ import annotations

import math

import numpy as np
import pytest

import glemu.GLUT as EGLUT
from glemu.GLUT import _text as TEXT

STAR = []
for _k in range(24):
    _a = 2 * math.pi * _k / 24 + 0.05
    STAR += [(32.3 + 4 * math.cos(_a), 31.7 + 4 * math.sin(_a)),
             (32.3 + 29 * math.cos(_a), 31.7 + 29 * math.sin(_a))]
ZIG = [(3 + 5.3 * i, 10 + (i % 2) * 37.1) for i in range(12)]
RANDOM = [tuple(v) for v in np.random.default_rng(1).uniform(2, 62, (40, 2))]
SHAPES = {"star": ("GL_LINES", STAR), "zig": ("GL_LINE_STRIP", ZIG),
          "random": ("GL_LINES", RANDOM), "loop": ("GL_LINE_LOOP", RANDOM[:10])}


@pytest.mark.parametrize("width", [1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 7.0])
@pytest.mark.parametrize("shape", list(SHAPES))
def test_wide_lines_any_direction(diff, shape, width):
    mode, verts = SHAPES[shape]

    def scene(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0, 64, 0, 64, -1, 1)
        gl.glLineWidth(width)
        gl.glBegin(getattr(gl, mode))
        for i, v in enumerate(verts):
            gl.glColor3f(1, (i % 3) / 2, 0.5)
            gl.glVertex2f(*v)
        gl.glEnd()

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=int(150 * width))


# glLineWidth 1 and 3: a few glyph-vertex pixels where a stroke vertex, scaled by the
# modelview, lands on a pixel boundary and Mesa's and glemu's float window coordinates round
# either way (measured: 1 and 3 pixels of 445 and 1078); width 2 and smooth lines: 0.
STROKE_ALLOWED = {1.0: 1, 2.0: 0, 3.0: 3}


@pytest.mark.parametrize("smooth", [False, True])
@pytest.mark.parametrize("width", [1.0, 2.0, 3.0])
def test_wide_stroke_text(diff96, width, smooth):
    def scene(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0, 96, 0, 96, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLineWidth(width)
        if smooth:
            gl.glEnable(gl.GL_LINE_SMOOTH)
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glTranslatef(2.25, 70.5, 0)
        gl.glScalef(0.085, 0.09, 1)
        gl.glColor3f(1, 1, 1)
        TEXT.stroke_string(gl, EGLUT.GLUT_STROKE_ROMAN, b"Stroke 42!\nRoman {x}\n~Az")
        gl.glLoadIdentity()
        gl.glTranslatef(10, 4, 0)
        gl.glScalef(0.1, 0.1, 1)
        TEXT.stroke_string(gl, EGLUT.GLUT_STROKE_ROMAN, b"WMxyz")

    c = diff96.compare(scene)
    c.assert_close(max_pixels=0 if smooth else STROKE_ALLOWED[width], min_drawn=int(350 * width))


@pytest.mark.parametrize("width", [2.0, 3.0, 5.0])
def test_wide_lines_across_the_viewport_edge(diff, width):
    """Lines are clipped in clip coordinates (section 2.12), not to the viewport: near the edge
    of a viewport smaller than the window a wide line covers pixels beyond it, as Mesa draws
    it (its draw module widens lines whole unless points need per-vertex sizes)."""
    def scene(gl):
        gl.glViewport(10, 10, 40, 40)
        gl.glLineWidth(width)
        gl.glBegin(gl.GL_LINES)
        for a, b in (((-1.2, 0.0), (1.3, 0.3)), ((0.99, -0.9), (0.99, 0.9)),
                     ((-0.5, 0.995), (0.5, 0.995)), ((-0.99, -0.5), (-0.98, 0.6))):
            gl.glVertex2f(*a)
            gl.glVertex2f(*b)
        gl.glEnd()

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=150)
    assert c.actual[:, 50:, 0].astype(bool).sum() > 0  # beyond the viewport's right edge
