"""Modelview changes between the glBegin/glEnd blocks of one immediate-mode batch (issue 5's
per-draw matrix case): the blocks stay one draw, each vertex transformed by the modelview current
when it was specified, through a palette of matrices (glemu.context.Context.matrix_joins_batch).

Every scene is compared with Mesa's frame (0 differing pixels; a pixel differs when a channel
differs by more than 1, as in all differential tests), and the draw count shows the batching
happened - so a test fails if the palette path draws wrongly *or* is not taken."""
from __future__ import annotations

import math

import numpy as np
import pytest

from glemu.render.uniforms import PALETTE_SIZE


def _draws(diff, scene) -> int:
    r = diff.glemu.renderer
    diff.glemu.reset()
    before = r.draw_calls
    scene(diff.egl)
    diff.glemu.flush()
    return r.draw_calls - before


def _view(gl, perspective=False):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if perspective:
        gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
    else:
        gl.glOrtho(-1, 1, -1, 1, -2, 2)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    if perspective:
        gl.glTranslatef(0.0, 0.0, -3.0)


def _light(gl, position=(0.3, 0.4, 1.0, 0.0)):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, position)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.8, 0.6, 0.4, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 24.0)


def _tile(gl, mode=None, size=0.22):
    """A small lit object in its own coordinates: a triangle (or a quad) with tilted
    per-vertex normals."""
    gl.glBegin(mode if mode is not None else gl.GL_TRIANGLES)
    corners = [(0.0, 0.0), (size, 0.0), (size, size), (0.0, size)]
    if mode is None:
        corners = corners[:3]
    for k, (x, y) in enumerate(corners):
        n = np.array([0.35 * (k - 1), 0.25 * (k % 2), 1.0])
        gl.glNormal3f(*(n / np.linalg.norm(n)).tolist())
        gl.glVertex3f(x, y, 0.1 * k)
    gl.glEnd()


def _grid(gl, body, n=5, span=1.7):
    """``body(i)`` under its own glPushMatrix / glTranslatef / glPopMatrix, on an n x n grid."""
    for i in range(n * n):
        gl.glPushMatrix()
        gl.glTranslatef(-0.9 + span / n * (i % n), -0.9 + span / n * (i // n), 0.0)
        body(i)
        gl.glPopMatrix()


def test_push_translate_pop_between_blocks(diff96):
    def scene(gl):
        _view(gl)
        _light(gl)
        _grid(gl, lambda i: (gl.glRotatef(17.0 * i, 0.2, 0.3, 1.0), _tile(gl)))

    diff96.compare(scene).assert_close(max_pixels=0, min_drawn=500)
    assert _draws(diff96, scene) == 1


def test_perspective_depth_and_point_light(diff96):
    def scene(gl):
        _view(gl, perspective=True)
        gl.glEnable(gl.GL_DEPTH_TEST)
        _light(gl, (0.5, 0.5, 1.0, 1.0))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.3)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.7, 0.9, 1.0))

        def body(i):
            gl.glRotatef(40.0 * i, 1.0, 0.5 * (i % 3), 0.0)  # some tiles show their backs
            gl.glTranslatef(0.0, 0.0, 0.3 * (i % 4) - 0.5)
            _tile(gl, size=0.35)
        _grid(gl, body, n=4)

    diff96.compare(scene).assert_close(max_pixels=0, min_drawn=500)
    assert _draws(diff96, scene) == 1


@pytest.mark.parametrize("mode", ["normalize", "rescale", "none"])
def test_scaled_normals(diff96, mode):
    """Normals under per-object scales: GL_NORMALIZE under non-uniform scales, and
    GL_RESCALE_NORMAL's factor per object (it differs with each object's uniform scale)."""
    def scene(gl):
        _view(gl)
        _light(gl)
        if mode == "normalize":
            gl.glEnable(gl.GL_NORMALIZE)
        elif mode == "rescale":
            gl.glEnable(gl.GL_RESCALE_NORMAL)

        def body(i):
            s = 0.6 + 0.15 * (i % 5)
            if mode == "normalize":
                gl.glScalef(s, 1.7 - s, 1.0 + 0.3 * (i % 3))
            else:
                gl.glScalef(s, s, s)
            _tile(gl, size=0.3)
        _grid(gl, body)

    diff96.compare(scene).assert_close(max_pixels=0, min_drawn=500)
    assert _draws(diff96, scene) == 1


def test_quads_split_per_matrix_part(diff96):
    """Smooth GL_QUADS: Mesa splits a quad along v0-v2 unless a vertex of its draw needs
    clipping.  With a matrix change between blocks Mesa draws each block alone, so a clipped
    object must not change the split of the others in the same glemu batch."""
    def scene(gl):
        _view(gl)
        _light(gl)

        def body(i):
            gl.glRotatef(9.0 * i, 0.0, 0.0, 1.0)
            # the last row sticks out of the view volume: those blocks are clipped
            _tile(gl, gl.GL_QUADS, size=0.3 if i < 20 else 0.9)
        _grid(gl, body)

    diff96.compare(scene).assert_close(max_pixels=0, min_drawn=500)
    assert _draws(diff96, scene) == 1


def test_fog_clip_plane_and_points(diff96):
    def scene(gl):
        _view(gl, perspective=True)
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
        gl.glFogf(gl.GL_FOG_START, 2.0)
        gl.glFogf(gl.GL_FOG_END, 4.5)
        gl.glFogfv(gl.GL_FOG_COLOR, (0.2, 0.3, 0.5, 1.0))
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.3, 0.0, 0.35))  # eye space, set once
        gl.glEnable(gl.GL_CLIP_PLANE0)
        gl.glPointSize(3.0)

        def body(i):
            gl.glTranslatef(0.0, 0.0, -0.25 * (i % 6))
            gl.glColor3f(0.3 + 0.1 * (i % 7), 0.9, 0.4)
            _tile(gl, gl.GL_QUADS, size=0.3)
            gl.glBegin(gl.GL_POINTS)
            gl.glVertex3f(0.32, 0.32, 0.0)
            gl.glEnd()
        _grid(gl, body)

    diff96.compare(scene).assert_close(max_pixels=0, min_drawn=500)
    # triangles, then points, then triangles ...: one draw per run of one primitive kind
    assert _draws(diff96, scene) <= 2 * 25


def test_materials_and_matrices_in_one_batch(diff96):
    """glMaterial between blocks joins the batch too: per-vertex materials and per-vertex
    matrices together (the classic material chart)."""
    def scene(gl):
        _view(gl)
        _light(gl)

        def body(i):
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE,
                            (0.2 + 0.03 * i, 0.9 - 0.03 * i, 0.5, 1.0))
            gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 4.0 * (i % 8) + 1.0)
            gl.glRotatef(11.0 * i, 0.0, 0.0, 1.0)
            _tile(gl)
        _grid(gl, body)

    diff96.compare(scene).assert_close(max_pixels=0, min_drawn=500)
    assert _draws(diff96, scene) == 1


def test_load_and_mult_matrix_and_glu(diff96):
    def scene(gl, glu):
        _view(gl, perspective=True)
        _light(gl)
        for i in range(16):
            gl.glLoadIdentity()
            glu.gluLookAt(0.4 * math.sin(i), 0.3, 3.0, 0, 0, 0, 0, 1, 0)
            m = np.eye(4)
            m[3, :3] = (-0.75 + 0.5 * (i % 4), -0.75 + 0.5 * (i // 4), 0.0)  # column-major
            gl.glMultMatrixf(m)
            _tile(gl, gl.GL_QUADS, size=0.3)
            gl.glLoadMatrixf(np.eye(4))
        gl.glBegin(gl.GL_LINES)  # under the identity of the last glLoadMatrixf
        gl.glVertex3f(-0.2, -0.1, -2.0)
        gl.glVertex3f(0.2, 0.1, -2.0)
        gl.glEnd()

    diff96.compare(scene).assert_close(max_pixels=0, min_drawn=500)
    assert _draws(diff96, lambda gl: scene(gl, diff96.eglu)) <= 2


def test_more_objects_than_the_palette_holds(diff96):
    n = PALETTE_SIZE + 40

    def scene(gl):
        _view(gl)
        _light(gl)
        for i in range(n):
            gl.glPushMatrix()
            a = 2.0 * math.pi * i / n
            gl.glTranslatef(0.8 * math.cos(a) * (0.4 + 0.6 * i / n),
                            0.8 * math.sin(a) * (0.4 + 0.6 * i / n), 0.0)
            gl.glRotatef(7.0 * i, 0.0, 0.0, 1.0)
            _tile(gl, size=0.12)
            gl.glPopMatrix()

    diff96.compare(scene).assert_close(max_pixels=0, min_drawn=400)
    assert 2 <= _draws(diff96, scene) <= 3


def test_stack_errors_between_blocks(diff):
    """A glPushMatrix beyond the stack's depth between blocks is GL_STACK_OVERFLOW (section
    2.11.2), raised as PyOpenGL raises it, and changes nothing."""
    import glemu.GL as gl
    from glemu.error import GLError

    diff.glemu.reset()
    _view(gl)
    _tile(gl)
    depth = gl.glGetIntegerv(gl.GL_MAX_MODELVIEW_STACK_DEPTH)
    for _ in range(depth - 1):
        gl.glPushMatrix()
    gl.glTranslatef(0.5, 0.0, 0.0)
    _tile(gl)
    with pytest.raises(GLError) as err:
        gl.glPushMatrix()
    assert err.value.err == gl.GL_STACK_OVERFLOW
    assert gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH) == depth
    for _ in range(depth - 1):
        gl.glPopMatrix()
    with pytest.raises(GLError) as err:
        gl.glPopMatrix()
    assert err.value.err == gl.GL_STACK_UNDERFLOW
    assert diff.glemu.take_error() == 0


def test_phong_and_texgen_match_the_unbatched_frame(diff96):
    """GL_PHONG_WIN (a glemu extension, no Mesa frame) and sphere-map texgen: the batched frame
    equals the frame drawn with each block flushed on its own (glFlush between blocks)."""
    import glemu.GL as gl

    def scene(flush):
        diff96.glemu.reset()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        _view(gl)
        _light(gl)
        gl.glShadeModel(0x80EA)  # GL_PHONG_WIN
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        checker = (np.indices((8, 8)).sum(axis=0) % 2 * 255).astype(np.uint8)
        rgb = np.repeat(checker[:, :, None], 3, axis=2)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB,
                        gl.GL_UNSIGNED_BYTE, rgb)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
        gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)

        def body(i):
            gl.glRotatef(23.0 * i, 0.3, 0.2, 1.0)
            _tile(gl, gl.GL_QUADS, size=0.3)
            if flush:
                gl.glFlush()
        _grid(gl, body)
        return diff96.glemu.read_pixels()

    r = diff96.glemu.renderer
    before = r.draw_calls
    batched = scene(False)
    assert r.draw_calls - before == 1
    unbatched = scene(True)
    assert (batched != unbatched).any(axis=2).sum() == 0
    assert (batched[..., :3] > 0).any(axis=2).sum() > 1500
