"""Small compiled geometry - display lists, GLU quadrics - joins the pending immediate-mode batch
(glemu.context.Context.join_geometry): many objects each drawn by glCallList / gluSphere under
their own matrix become a few draws.  Every scene is compared with Mesa's frame (0 differing
pixels, a pixel differing when a channel differs by more than 1), and the draw count shows the
joining happened, so a test fails whether the joined path draws wrongly or is not taken."""
from __future__ import annotations

import numpy as np
import pytest


def _draws(diff, scene) -> int:
    r = diff.glemu.renderer
    diff.glemu.reset()
    before = r.draw_calls
    scene(diff.egl, diff.eglu)
    diff.glemu.flush()
    return r.draw_calls - before


def _view(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -3.0)
    gl.glEnable(gl.GL_DEPTH_TEST)


def _light(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.4, 0.6, 1.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)


_FACES = (((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
          ((0, 0, -1), [(-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)]),
          ((1, 0, 0), [(1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)]),
          ((-1, 0, 0), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
          ((0, 1, 0), [(-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)]),
          ((0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)]))


def _cube_list(gl, colours=False, texcoords=False):
    """A cube as GL_QUADS in a display list; optionally a colour per face, texture coordinates."""
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(gl.GL_QUADS)
    for f, (n, quad) in enumerate(_FACES):
        if colours:
            gl.glColor3f(0.2 + 0.15 * f, 0.9 - 0.1 * f, 0.3 + 0.1 * (f % 3))
        gl.glNormal3f(*n)
        for k, v in enumerate(quad):
            if texcoords:
                gl.glTexCoord2f(float(k in (1, 2)), float(k >= 2))
            gl.glVertex3f(*v)
    gl.glEnd()
    gl.glEndList()
    return lst


def _grid(gl, draw, n=6):
    for i in range(n * n):
        gl.glPushMatrix()
        gl.glTranslatef(-1.0 + 2.0 * (i % n) / (n - 1), -1.0 + 2.0 * (i // n) / (n - 1), 0.0)
        gl.glRotatef(13.0 * i, 1.0, 1.0, 0.0)
        gl.glScalef(0.12, 0.12, 0.12)
        draw(i)
        gl.glPopMatrix()


@pytest.mark.parametrize("variant", ["lit", "coloured", "flat", "inherited-colour"])
def test_call_lists_under_their_own_matrices(diff96, variant):
    def scene(gl, glu):
        _view(gl)
        if variant != "inherited-colour":
            _light(gl)
        if variant == "flat":
            gl.glShadeModel(gl.GL_FLAT)
        lst = _cube_list(gl, colours=variant in ("coloured", "flat"))
        if variant == "coloured":
            gl.glEnable(gl.GL_COLOR_MATERIAL)

        def draw(i):
            if variant == "inherited-colour":
                gl.glColor3f(0.1 + 0.02 * i, 0.8, 1.0 - 0.02 * i)  # what the cube inherits
            gl.glCallList(lst)
        _grid(gl, draw)
        gl.glDeleteLists(lst, 1)

    diff96.compare(scene).assert_close(max_pixels=0, min_drawn=1000)
    assert _draws(diff96, scene) <= 2


def test_textured_lists_and_glu_quadrics(diff96):
    def scene(gl, glu):
        _view(gl)
        _light(gl)
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        checker = (np.indices((8, 8)).sum(axis=0) % 2 * 200 + 55).astype(np.uint8)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                        np.repeat(checker[:, :, None], 3, axis=2))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
        lst = _cube_list(gl, texcoords=True)
        q = glu.gluNewQuadric()
        glu.gluQuadricTexture(q, gl.GL_TRUE)

        def draw(i):
            if i % 2:
                gl.glCallList(lst)
            else:
                glu.gluSphere(q, 1.2, 7, 5)  # s, t off the 8x8 texel edges
        _grid(gl, draw)
        glu.gluDeleteQuadric(q)
        gl.glDeleteLists(lst, 1)
        gl.glDeleteTextures([tex])

    diff96.compare(scene).assert_close(max_pixels=0, min_drawn=1000)
    assert _draws(diff96, scene) <= 3


def test_lists_between_immediate_blocks_keep_current_values(diff96):
    """Lists that set the current colour and normal, and a list of glMaterial calls, executed
    while an immediate-mode batch is pending: the vertices before them keep the old values, the
    ones after take the new ones, as in Mesa."""
    def scene(gl, glu):
        _view(gl)
        _light(gl)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT)
        set_colour = gl.glGenLists(3)
        gl.glNewList(set_colour, gl.GL_COMPILE)
        gl.glColor3f(0.9, 0.1, 0.1)
        gl.glNormal3f(0.0, 0.6, 0.8)
        gl.glEndList()
        red_material = set_colour + 1
        gl.glNewList(red_material, gl.GL_COMPILE)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.2, 0.1, 1.0))
        gl.glEndList()
        cube = set_colour + 2
        gl.glNewList(cube, gl.GL_COMPILE)
        gl.glBegin(gl.GL_TRIANGLES)  # inherits colour and normal
        gl.glVertex3f(-0.3, -0.3, 0.0)
        gl.glVertex3f(0.3, -0.3, 0.0)
        gl.glVertex3f(0.0, 0.3, 0.0)
        gl.glEnd()
        gl.glEndList()

        def tri(x, y):
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glVertex3f(x - 0.3, y - 0.3, 0.0)
            gl.glVertex3f(x + 0.3, y - 0.3, 0.0)
            gl.glVertex3f(x, y + 0.3, 0.0)
            gl.glEnd()

        gl.glColor3f(0.1, 0.8, 0.2)
        tri(-0.8, 0.6)
        gl.glCallList(set_colour)
        tri(0.0, 0.6)
        gl.glCallList(cube)
        gl.glCallList(red_material)
        tri(0.8, 0.6)
        gl.glPushMatrix()
        gl.glTranslatef(-0.6, -0.7, 0.0)
        gl.glCallList(cube)
        gl.glPopMatrix()
        tri(0.6, -0.6)
        gl.glDeleteLists(set_colour, 3)

    diff96.compare(scene).assert_close(max_pixels=0, min_drawn=800)


def test_list_quads_next_to_clipped_immediate_quads(diff96):
    """Mesa draws a called list apart from the immediate-mode vertices around it, and decides
    the split of those quads by their own draw: a list between two immediate GL_QUADS blocks
    under one matrix must not make glemu split them as one (ImmediateRecorder.take)."""
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-1, 1, -1, 1, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        _light(gl)
        lst = _cube_list(gl)

        def quad(x0, x1):  # smooth normals: the split shows
            gl.glBegin(gl.GL_QUADS)
            for k, (x, y) in enumerate(((x0, -0.9), (x1, -0.9), (x1, 0.9), (x0, 0.9))):
                n = np.array([0.8 * (k % 2) - 0.4, 0.7 * (k // 2) - 0.35, 1.0])
                gl.glNormal3f(*(n / np.linalg.norm(n)).tolist())
                gl.glVertex2f(x, y)
            gl.glEnd()

        quad(-1.3, -0.5)  # sticks out of the view: clipped
        gl.glPushMatrix()
        gl.glScalef(0.2, 0.2, 0.2)
        gl.glCallList(lst)
        gl.glPopMatrix()
        quad(0.2, 0.9)  # inside: Mesa splits it along v0-v2
        gl.glDeleteLists(lst, 1)

    diff96.compare(scene).assert_close(max_pixels=0, min_drawn=1500)


def test_large_or_material_lists_are_drawn_alone(diff):
    """A list with glMaterial inside glBegin/glEnd (per-vertex materials) or with more than
    JOIN_MAX_VERTICES vertices is drawn as it was compiled, as its own draw."""
    from glemu.geometry import display_lists as DL

    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-1, 1, -1, 1, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        _light(gl)
        lst = gl.glGenLists(2)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glBegin(gl.GL_TRIANGLES)
        for k in range(3):
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.3 * k, 0.5, 0.9 - 0.3 * k, 1.0))
            gl.glVertex2f(-0.9 + 0.8 * (k == 1), -0.9 + 0.8 * (k == 2))
        gl.glEnd()
        gl.glEndList()
        gl.glNewList(lst + 1, gl.GL_COMPILE)
        gl.glBegin(gl.GL_POINTS)
        for k in range(DL.JOIN_MAX_VERTICES + 1):
            gl.glVertex2f(0.1 + 0.8 * (k % 32) / 32, 0.1 + 0.8 * (k // 32) / 33)
        gl.glEnd()
        gl.glEndList()
        for k in range(3):
            gl.glPushMatrix()
            gl.glTranslatef(0.05 * k, 0.0, 0.0)
            gl.glCallList(lst)
            gl.glCallList(lst + 1)
            gl.glPopMatrix()
        gl.glDeleteLists(lst, 2)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=300)
    assert _draws(diff, scene) == 6
