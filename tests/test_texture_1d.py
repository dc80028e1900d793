"""GL_TEXTURE_1D (GL 2.1 specification, sections 3.8.1 - 3.8.16) against Mesa: images, levels,
filters, wrap modes, texture coordinate generation, the 2D-over-1D precedence, sub-images and
copies, gluBuild1DMipmaps, queries and errors.  Frames: 0 differing pixels (a pixel differs when
a channel differs by more than 1), as in every differential test."""
from __future__ import annotations

import numpy as np
import pytest
from OpenGL import GL as PGL

import glemu.GL as EG
from test_texture_errors import _glemu_error, _mesa_error, texture_pair

STRIPES = np.array([[230, 30, 30], [30, 200, 40], [40, 60, 220], [240, 220, 40]] * 4, np.uint8)


def _ortho(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)


def _stripes(gl, image=STRIPES, min_filter="GL_LINEAR", mag_filter="GL_LINEAR",
             wrap="GL_REPEAT"):
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_1D, tex)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, len(image), 0, gl.GL_RGB,
                    gl.GL_UNSIGNED_BYTE, image)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_filter))
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MAG_FILTER, getattr(gl, mag_filter))
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_WRAP_S, getattr(gl, wrap))
    gl.glEnable(gl.GL_TEXTURE_1D)
    return tex


def _quad(gl, s0=-0.3, s1=1.4, t0=0.0, t1=1.0):
    gl.glBegin(gl.GL_QUADS)
    for s, t, x, y in ((s0, t0, -0.9, -0.9), (s1, t0, 0.9, -0.85), (s1, t1, 0.85, 0.9),
                       (s0, t1, -0.9, 0.9)):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()


@pytest.mark.parametrize("wrap", ["GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE"])
@pytest.mark.parametrize("filt", ["GL_NEAREST", "GL_LINEAR"])
def test_filters_and_wrap_modes(diff, wrap, filt):
    def scene(gl):
        _ortho(gl)
        _stripes(gl, min_filter=filt, mag_filter=filt, wrap=wrap)
        gl.glTexParameterfv(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_BORDER_COLOR, (0.9, 0.9, 0.9, 1.0))
        _quad(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


def test_lit_modulate_and_the_t_coordinate_ignored(diff):
    """MODULATE on a lit quad; t varies over the quad and changes nothing (a 1D texture reads
    s only), also with a texture matrix that moves t."""
    def scene(gl):
        _ortho(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.4, 1.0, 0.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
        _stripes(gl)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glTranslatef(0.0, 3.7, 0.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glNormal3f(0.2, 0.1, 1.0)
        _quad(gl, t0=-5.0, t1=9.0)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


def test_mipmapped_levels_in_perspective(diff):
    """Explicit levels (each its own colour) with GL_LINEAR_MIPMAP_LINEAR on a floor receding in
    perspective: the level of detail follows s alone (t varies wildly and must not count)."""
    def scene(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_1D, tex)
        colours = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (0, 255, 255),
                   (255, 0, 255)]
        for level in range(6):
            width = 32 >> level
            row = np.zeros((width, 3), np.uint8)
            row[:] = colours[level]
            row[::2] //= 2  # stripes inside each level
            gl.glTexImage1D(gl.GL_TEXTURE_1D, level, gl.GL_RGB, width, 0, gl.GL_RGB,
                            gl.GL_UNSIGNED_BYTE, row)
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER,
                           gl.GL_LINEAR_MIPMAP_LINEAR)
        gl.glEnable(gl.GL_TEXTURE_1D)
        gl.glBegin(gl.GL_QUADS)
        for s, t, x, z in ((0.0, 0.0, -1.0, -1.2), (8.0, 0.0, -1.0, -15.0),
                           (8.0, 90.0, 1.0, -15.0), (0.0, 90.0, 1.0, -1.2)):
            gl.glTexCoord2f(s, t)
            gl.glVertex3f(x, -0.5, z)
        gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


@pytest.mark.parametrize("mode", ["GL_OBJECT_LINEAR", "GL_EYE_LINEAR"])
def test_texgen_contour_stripes(diff, mode):
    """The Red Book's texgen.c: a 1D stripe texture with generated s draws contour lines on a
    lit teapot-like surface (here a GLU sphere)."""
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -3.0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        stripe = np.zeros((32, 3), np.uint8)
        stripe[:] = (255, 255, 255)
        stripe[:5] = (255, 0, 0)
        _stripes(gl, image=stripe, min_filter="GL_LINEAR", mag_filter="GL_LINEAR")
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, getattr(gl, mode))
        plane = (1.5, 1.5, 1.5, 0.0)
        gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE if mode == "GL_OBJECT_LINEAR"
                      else gl.GL_EYE_PLANE, plane)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glRotatef(30.0, 1.0, 1.0, 0.0)
        q = glu.gluNewQuadric()
        glu.gluSphere(q, 1.0, 24, 16)
        glu.gluDeleteQuadric(q)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1200)


def test_2d_takes_precedence_and_default_objects(diff):
    """Section 3.8.16: with both enabled the 2D texture is used; each target has its own object
    0 (images loaded into both with nothing bound)."""
    def scene(gl):
        _ortho(gl)
        gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 16, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                        STRIPES)
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        checker = (np.indices((4, 4)).sum(axis=0) % 2 * 255).astype(np.uint8)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE, 4, 4, 0, gl.GL_LUMINANCE,
                        gl.GL_UNSIGNED_BYTE, checker)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_1D)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glPushMatrix()
        gl.glTranslatef(-0.45, 0.0, 0.0)
        gl.glScalef(0.5, 1.0, 1.0)
        _quad(gl)  # the 2D checker
        gl.glPopMatrix()
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glTranslatef(0.45, 0.0, 0.0)
        gl.glScalef(0.5, 1.0, 1.0)
        _quad(gl)  # the 1D stripes

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


def test_sub_image_copy_and_display_list(diff):
    def scene(gl):
        _ortho(gl)
        gl.glClearColor(0.2, 0.4, 0.6, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColor3f(0.9, 0.5, 0.1)
        gl.glRectf(-1.0, -1.0, -0.5, 1.0)  # something to copy from the framebuffer
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        _stripes(gl, min_filter="GL_NEAREST", mag_filter="GL_NEAREST")
        gl.glTexSubImage1D(gl.GL_TEXTURE_1D, 0, 3, 4, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                           np.full((4, 3), 255, np.uint8))
        gl.glCopyTexSubImage1D(gl.GL_TEXTURE_1D, 0, 10, 0, 32, 4)  # x 0..3 of row 32: orange
        gl.glEndList()
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glCallList(lst)
        gl.glTranslatef(0.3, 0.0, 0.0)
        gl.glScalef(0.6, 0.5, 1.0)
        _quad(gl, s0=0.0, s1=1.0)
        copied = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_1D, copied)
        gl.glCopyTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 16, 40, 32, 0)  # across the edge
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTranslatef(0.0, -1.4, 0.0)
        _quad(gl, s0=0.0, s1=1.0)
        gl.glDeleteLists(lst, 1)

    diff.compare(scene, clear=(0.2, 0.4, 0.6, 1.0)).assert_close(max_pixels=0, min_drawn=1500)


def test_generate_mipmap_and_glu_build_1d_mipmaps(diff):
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        ramp = np.stack([np.linspace(0, 255, 13), np.linspace(255, 0, 13),
                         (np.arange(13) % 3) * 100], -1).astype(np.uint8)
        for k, build in enumerate(("generate", "glu")):
            tex = gl.glGenTextures(1)
            gl.glBindTexture(gl.GL_TEXTURE_1D, tex)
            if build == "generate":
                gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
                gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 16, 0, gl.GL_RGB,
                                gl.GL_UNSIGNED_BYTE, STRIPES)
            else:  # 13 texels: gluBuild1DMipmaps scales to 16 first
                glu.gluBuild1DMipmaps(gl.GL_TEXTURE_1D, gl.GL_RGB, 13, gl.GL_RGB,
                                      gl.GL_UNSIGNED_BYTE, ramp)
            gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER,
                               gl.GL_NEAREST_MIPMAP_LINEAR)
            gl.glEnable(gl.GL_TEXTURE_1D)
            gl.glBegin(gl.GL_QUADS)
            x0 = -1.0 + k
            for s, x, z in ((0.0, x0, -1.2), (6.0, x0, -15.0), (6.0, x0 + 0.95, -15.0),
                            (0.0, x0 + 0.95, -1.2)):
                gl.glTexCoord2f(s, 0.0)
                gl.glVertex3f(x, -0.5, z)
            gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=800)


def test_attrib_stack_restores_the_1d_enable_and_binding(diff):
    def scene(gl):
        _ortho(gl)
        tex = _stripes(gl, min_filter="GL_NEAREST", mag_filter="GL_NEAREST")
        gl.glPushAttrib(gl.GL_TEXTURE_BIT | gl.GL_ENABLE_BIT)
        gl.glDisable(gl.GL_TEXTURE_1D)
        gl.glBindTexture(gl.GL_TEXTURE_1D, 0)
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
        gl.glPopAttrib()
        assert gl.glIsEnabled(gl.GL_TEXTURE_1D)
        assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_1D) == tex
        _quad(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


def test_queries_match_mesa(diff):
    def setup_and_ask(gl):
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_1D, tex)
        gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_LUMINANCE_ALPHA, 8, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, np.zeros(32, np.uint8))
        gl.glTexImage1D(gl.GL_TEXTURE_1D, 1, gl.GL_RGB, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                        np.zeros(12, np.uint8))
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP)
        gl.glEnable(gl.GL_TEXTURE_1D)
        out = [int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_1D)) == int(tex),
               bool(gl.glIsEnabled(gl.GL_TEXTURE_1D)),
               int(gl.glGetTexParameteriv(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_WRAP_S)),
               int(gl.glGetTexParameteriv(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER))]
        for level in (0, 1, 2):
            for p in ("WIDTH", "HEIGHT", "INTERNAL_FORMAT", "LUMINANCE_SIZE", "RED_SIZE"):
                out.append(int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_1D, level,
                                                           getattr(gl, f"GL_TEXTURE_{p}"))))
        gl.glDisable(gl.GL_TEXTURE_1D)
        gl.glBindTexture(gl.GL_TEXTURE_1D, 0)
        gl.glDeleteTextures([tex])
        return out

    diff.mesa.make_current()
    expected = setup_and_ask(PGL)
    diff.glemu.reset()
    actual = setup_and_ask(EG)
    # GL_TEXTURE_INTERNAL_FORMAT of a level without an image: 1, the GL 2.1 spec's initial
    # value (Table 6.18); Mesa answers GL_RGBA (as for 2D, test_texture_errors.py)
    missing = 4 + 2 * 5 + 2
    assert actual[missing] == 1 and expected[missing] == PGL.GL_RGBA
    actual[missing] = expected[missing]
    assert actual == expected


G = PGL
T1 = 0x0DE0
ROW = np.zeros((4, 4), np.uint8)
CASES = [
    ("glTexImage1D", (G.GL_TEXTURE_2D, 0, G.GL_RGBA, 4, 0, G.GL_RGBA, G.GL_UNSIGNED_BYTE, ROW)),
    ("glTexImage1D", (T1, 0, G.GL_RGBA, -1, 0, G.GL_RGBA, G.GL_UNSIGNED_BYTE, ROW)),
    ("glTexImage1D", (T1, -1, G.GL_RGBA, 4, 0, G.GL_RGBA, G.GL_UNSIGNED_BYTE, ROW)),
    ("glTexImage1D", (T1, 0, 0x1234, 4, 0, G.GL_RGBA, G.GL_UNSIGNED_BYTE, ROW)),
    ("glTexImage1D", (T1, 0, G.GL_RGBA, 4, 2, G.GL_RGBA, G.GL_UNSIGNED_BYTE, ROW)),
    ("glTexImage1D", (T1, 0, G.GL_RGBA, 4, 0, 0x1234, G.GL_UNSIGNED_BYTE, ROW)),
    ("glTexSubImage1D", (T1, 0, 2, 4, G.GL_RGBA, G.GL_UNSIGNED_BYTE, ROW)),
    ("glTexSubImage1D", (T1, 3, 0, 1, G.GL_RGBA, G.GL_UNSIGNED_BYTE, ROW)),
    ("glTexSubImage1D", (G.GL_TEXTURE_2D, 0, 0, 1, G.GL_RGBA, G.GL_UNSIGNED_BYTE, ROW)),
    ("glCopyTexImage1D", (T1, 0, G.GL_RGB, 0, 0, 4, 0)),
    ("glCopyTexImage1D", (G.GL_TEXTURE_2D, 0, G.GL_RGB, 0, 0, 4, 0)),
    ("glCopyTexSubImage1D", (T1, 0, 3, 0, 0, 2)),
    ("glTexParameteri", (T1, G.GL_TEXTURE_WRAP_S, G.GL_LINEAR)),
]


@pytest.fixture()
def both_1d(diff):
    """A bound 1D texture object with a 4-texel RGBA level 0 on both sides."""
    yield from texture_pair(diff, T1, lambda gl: gl.glTexImage1D(
        T1, 0, gl.GL_RGBA, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, ROW))


@pytest.mark.parametrize("name,args", CASES, ids=[f"{n}-{i}" for i, (n, _a) in
                                                  enumerate(CASES)])
def test_errors_match_mesa(both_1d, name, args):
    both_1d.mesa.make_current()
    expected = _mesa_error(name, args)
    both_1d.glemu.make_current()
    assert _glemu_error(name, args) == expected
