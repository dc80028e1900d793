"""Seeded random frames against Mesa: sequences of small glBegin/glEnd blocks of every primitive
type, with matrix commands, glMaterial, glColor, glNormal and small display lists or GLU shapes
between them - everything the batching (material events, the matrix palette, joined compiled
geometry) folds into one draw.  Each frame must be Mesa's (0 differing pixels, a pixel
differing when a channel differs by more than 1), whatever the sequence."""
from __future__ import annotations

import random

import numpy as np
import pytest

_MODES = ["GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
          "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]


def _sequence(seed: int) -> list[tuple]:
    """A deterministic list of steps: ("block", mode, vertices) / ("push",) / ("pop",) /
    ("translate", v) / ("rotate", a, axis) / ("scale", v) / ("material", rgba) /
    ("color", rgb) / ("list",) / ("sphere",)."""
    rng = random.Random(seed)
    steps, depth = [], 0
    for _ in range(40):
        r = rng.random()
        if r < 0.35:
            mode = rng.choice(_MODES)
            n = {"GL_POINTS": 3, "GL_LINES": 4, "GL_TRIANGLES": 6, "GL_QUADS": 8,
                 "GL_QUAD_STRIP": 6}.get(mode, rng.randint(3, 6))
            cx, cy = rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8)
            rad = rng.uniform(0.1, 0.3)
            verts = []
            for k in range(n):
                # GL leaves non-convex quads and polygons undefined: points in angular order
                # on one circle make convex ones; a quad strip is a ladder of convex quads
                if mode == "GL_QUAD_STRIP":
                    x, y = cx - rad + rad * (k // 2), cy + rad * (0.6 if k % 2 else -0.6)
                else:
                    a = 2.0 * np.pi * k / n + rng.uniform(-0.2, 0.2)
                    x, y = cx + rad * np.cos(a), cy + rad * np.sin(a)
                z = rng.uniform(-0.3, 0.3) if mode in ("GL_POINTS", "GL_LINES", "GL_LINE_STRIP",
                                                       "GL_LINE_LOOP", "GL_TRIANGLES") else 0.0
                verts.append((x, y, z, rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)))
            steps.append(("block", mode, verts))
        elif r < 0.45 and depth < 6:
            steps.append(("push",))
            depth += 1
        elif r < 0.55 and depth > 0:
            steps.append(("pop",))
            depth -= 1
        elif r < 0.63:
            steps.append(("translate", (rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), 0.0)))
        elif r < 0.70:
            steps.append(("rotate", rng.uniform(-40, 40), (rng.random(), rng.random(), 1.0)))
        elif r < 0.75:
            steps.append(("scale", (rng.uniform(0.7, 1.3), rng.uniform(0.7, 1.3), 1.0)))
        elif r < 0.83:
            steps.append(("material", (rng.random(), rng.random(), rng.random(), 1.0)))
        elif r < 0.90:
            steps.append(("color", (rng.random(), rng.random(), rng.random())))
        elif r < 0.96:
            steps.append(("list",))
        else:
            steps.append(("sphere",))
    steps += [("pop",)] * depth
    return steps


def _play(gl, glu, steps, lit: bool, flat: bool) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-1, 1, -1, 1, -2, 2)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPointSize(3.0)
    if flat:
        gl.glShadeModel(gl.GL_FLAT)
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 0.0))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for x, y in ((-0.1, -0.1), (0.1, -0.1), (0.0, 0.12)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glEndList()
    q = glu.gluNewQuadric()
    for step in steps:
        kind = step[0]
        if kind == "block":
            gl.glBegin(getattr(gl, step[1]))
            for x, y, z, nx, ny in step[2]:
                gl.glNormal3f(nx, ny, 1.0)
                gl.glVertex3f(x, y, z)
            gl.glEnd()
        elif kind == "push":
            gl.glPushMatrix()
        elif kind == "pop":
            gl.glPopMatrix()
        elif kind == "translate":
            gl.glTranslatef(*step[1])
        elif kind == "rotate":
            gl.glRotatef(step[1], *step[2])
        elif kind == "scale":
            gl.glScalef(*step[1])
        elif kind == "material":
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, step[1])
        elif kind == "color":
            gl.glColor3f(*step[1])
        elif kind == "list":
            gl.glCallList(lst)
        elif kind == "sphere":
            glu.gluSphere(q, 0.12, 8, 5)
    glu.gluDeleteQuadric(q)
    gl.glDeleteLists(lst, 1)


@pytest.mark.parametrize("lit, flat", [(True, False), (False, False), (True, True)],
                         ids=["lit", "unlit", "lit-flat"])
@pytest.mark.parametrize("seed", range(8))
def test_random_sequences_match_mesa(diff96, seed, lit, flat):
    steps = _sequence(seed)
    comparison = diff96.compare(lambda gl, glu: _play(gl, glu, steps, lit, flat))
    comparison.assert_close(max_pixels=0, min_drawn=200)


def test_the_sequences_are_batched(diff96):
    """The same sequences really go through the batching: far fewer draws than objects (each
    strip, fan, loop and polygon stays a draw of its own; the other blocks, the lists and the
    spheres join across the matrix and material changes between them)."""
    ctx = diff96.glemu
    objects = draws = 0
    for seed in range(8):
        steps = _sequence(seed)
        ctx.reset()
        before = ctx.renderer.draw_calls
        _play(diff96.egl, diff96.eglu, steps, True, False)
        ctx.flush()
        draws += ctx.renderer.draw_calls - before
        objects += sum(1 for s in steps if s[0] in ("block", "list", "sphere"))
    assert draws < 0.6 * objects
