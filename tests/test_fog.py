"""Fog (GL 2.1 section 3.10) against Mesa: GL_LINEAR, GL_EXP, GL_EXP2, the fog colour, with
lighting and with textures, over long triangles receding in depth (where a per-vertex fog
factor and a per-fragment one differ visibly).

Mesa's fixed-function programs write |eye z| as the fog coordinate per vertex and evaluate
the fog factor per fragment on llvmpipe; glemu does the same.  Tolerance: 0 pixels off by more
than 1 per channel.
"""
from __future__ import annotations

import numpy as np
import pytest

RNG = np.random.default_rng(5)
TEX = RNG.integers(0, 256, (8, 8, 4), dtype=np.uint8)


def receding(gl, lit=False, textured=False):
    """A strip of triangles from eye z -1 to -12 under a perspective projection."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 20)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glBegin(gl.GL_TRIANGLES)
    for c, n, tc, v in (((1, 0.3, 0.2, 1), (0, 1, 0.3), (0, 0), (-1.5, -0.6, -1.2)),
                        ((0.2, 1, 0.3, 1), (0.2, 1, 0), (3, 0), (1.5, -0.6, -1.2)),
                        ((0.3, 0.2, 1, 1), (0, 1, -0.2), (3, 3), (1.5, -0.6, -12)),
                        ((1, 0.3, 0.2, 1), (0, 1, 0.3), (0, 0), (-1.5, -0.6, -1.2)),
                        ((0.3, 0.2, 1, 1), (0, 1, -0.2), (3, 3), (1.5, -0.6, -12)),
                        ((1, 1, 0.2, 1), (-0.3, 1, 0), (0, 3), (-1.5, -0.6, -12)),
                        ((0.9, 0.9, 0.9, 1), (0, 0, 1), (0, 0), (-0.4, -0.3, -2)),
                        ((0.9, 0.5, 0.9, 1), (0, 0, 1), (1, 0), (0.6, 0.0, -9)),
                        ((0.5, 0.9, 0.9, 1), (0, 0, 1), (0, 1), (-0.2, 0.8, -5))):
        gl.glColor4f(*c)
        if lit:
            gl.glNormal3f(*n)
        if textured:
            gl.glTexCoord2f(*tc)
        gl.glVertex3f(*v)
    gl.glEnd()


def fog(gl, mode, colour=(0.6, 0.7, 0.8, 1.0), start=1.5, end=10.0, density=0.25):
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, getattr(gl, mode))
    gl.glFogfv(gl.GL_FOG_COLOR, colour)
    gl.glFogf(gl.GL_FOG_START, start)
    gl.glFogf(gl.GL_FOG_END, end)
    gl.glFogf(gl.GL_FOG_DENSITY, density)


MODES = ["GL_LINEAR", "GL_EXP", "GL_EXP2"]


def receding_prefogged(gl, mode, colour=(0.6, 0.7, 0.8, 1.0), density=0.25):
    """``receding`` without fog, its vertex colours mixed with the fog colour by the factor at
    each vertex (|z_eye| of the vertex): fog evaluated per vertex."""
    calls = []

    class Recorder:
        def __getattr__(self, name):
            if name.startswith("GL_"):
                return getattr(gl, name)
            return lambda *args: calls.append((name, args))

    receding(Recorder())
    colour_now = None
    for name, args in calls:
        if name == "glColor4f":
            colour_now = args
            continue
        if name == "glVertex3f":
            z = abs(args[2])
            f = np.exp(-density * z) if mode == "GL_EXP" else np.exp(-(density * z) ** 2)
            gl.glColor4f(*[f * a + (1 - f) * b for a, b in zip(colour_now[:3], colour[:3])],
                         colour_now[3])
        getattr(gl, name)(*args)


@pytest.mark.parametrize("mode", MODES)
def test_fog_modes(diff, mode):
    def scene(gl):
        fog(gl, mode)
        receding(gl)

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=1000)
    if mode != "GL_LINEAR":
        # The factor is evaluated per fragment: the same triangles with the fog factor applied
        # to the vertex colours (a per-vertex evaluation) come out visibly different on Mesa.
        per_vertex = diff.mesa_frame(lambda gl: receding_prefogged(gl, mode))
        assert (np.abs(per_vertex.astype(int) - c.expected).max(axis=2) > 3).sum() > 200


@pytest.mark.parametrize("mode", MODES)
def test_fog_with_lighting(diff, mode):
    """Fog applies to the lit colour (and to the added specular colour)."""
    def scene(gl):
        fog(gl, mode, colour=(0.1, 0.2, 0.9, 0.5), density=0.15)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 1, 1, 0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 16)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        receding(gl, lit=True)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


@pytest.mark.parametrize("mode", MODES)
def test_fog_with_texture(diff, mode):
    """Fog applies after texturing (section 3.10 follows 3.8 and 3.9)."""
    def scene(gl):
        fog(gl, mode, start=0.0, end=14.0, density=0.1)
        t = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, t)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, TEX)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        receding(gl, textured=True)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


def test_fog_coordinate_is_absolute_eye_z(diff):
    """Geometry behind the eye's xy plane origin and off-axis: the fog coordinate is |z_eye|,
    not the distance (x and y do not matter), and it is clamped factor-wise to [0, 1] (a start
    beyond the end, and points nearer than the start)."""
    def scene(gl):
        fog(gl, "GL_LINEAR", start=6.0, end=2.0)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-4, 4, -4, 4, -20, 20)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glBegin(gl.GL_TRIANGLES)
        for c, v in (((1, 0, 0), (-4, -4, 8)), ((0, 1, 0), (4, -4, -1)),
                     ((0, 0, 1), (0, 4, -9)), ((1, 1, 1), (-4, 4, 3)),
                     ((1, 1, 0), (4, 4, 1)), ((0, 1, 1), (0, -4, -4))):
            gl.glColor3f(*c)
            gl.glVertex3f(*v)
        gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


def test_fog_state_in_display_list_and_push_attrib(diff):
    """glFog compiled into a list; glPushAttrib(GL_FOG_BIT) restores mode and colour."""
    def scene(gl):
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        fog(gl, "GL_EXP2", colour=(1, 0.5, 0, 1), density=0.2)
        gl.glEndList()
        gl.glCallList(lst)
        gl.glPushAttrib(gl.GL_FOG_BIT)
        fog(gl, "GL_LINEAR", colour=(0, 0, 0, 1))
        gl.glPopAttrib()
        receding(gl)
        gl.glDeleteLists(lst, 1)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)
