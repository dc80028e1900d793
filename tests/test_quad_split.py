"""Smooth-shaded GL_QUADS are split as Mesa's llvmpipe splits them: along v0-v2 when no vertex
of the draw needs clipping, along v1-v3 when one does (also for the quads of the draw that lie
inside the view volume); flat shading keeps v3 as the provoking vertex either way.  With
colours that are not bilinear, the wrong diagonal changes ~1500 pixels of this 64x64 frame."""
import pytest

# red, black, blue, black: the two diagonals interpolate completely differently
_COLS = [(1, 0, 0), (0, 0, 0), (0, 0, 1), (0, 0, 0)]


def _quads(right_x: float, flat: bool = False, as_list: bool = False, clip_plane: bool = False):
    def scene(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-1, 1, -1, 1, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        if flat:
            gl.glShadeModel(gl.GL_FLAT)
        if clip_plane:
            gl.glClipPlane(gl.GL_CLIP_PLANE0, (-1.0, 0.0, 0.0, 0.7))
            gl.glEnable(gl.GL_CLIP_PLANE0)
        if as_list:
            n = gl.glGenLists(1)
            gl.glNewList(n, gl.GL_COMPILE)
        gl.glBegin(gl.GL_QUADS)
        for quad in (((-0.9, -0.9), (-0.1, -0.9), (-0.1, 0.9), (-0.9, 0.9)),
                     ((0.1, -0.9), (right_x, -0.9), (right_x, 0.9), (0.1, 0.9))):
            for c, v in zip(_COLS, quad):
                gl.glColor3f(*c)
                gl.glVertex2f(*v)
        gl.glEnd()
        if as_list:
            gl.glEndList()
            gl.glCallList(n)
    return scene


@pytest.mark.parametrize("right_x", [0.9, 1.5], ids=["inside", "one-quad-clipped"])
@pytest.mark.parametrize("flat", [False, True], ids=["smooth", "flat"])
@pytest.mark.parametrize("as_list", [False, True], ids=["immediate", "display-list"])
def test_quad_diagonal_matches_mesa(diff, right_x, flat, as_list):
    diff.compare(_quads(right_x, flat, as_list)).assert_close(max_pixels=0, min_drawn=2000)


def test_user_clip_plane_counts_as_clipping(diff):
    diff.compare(_quads(0.9, clip_plane=True)).assert_close(max_pixels=0, min_drawn=1500)
