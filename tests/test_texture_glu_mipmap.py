"""gluScaleImage and gluBuild2DMipmaps against libGLU (on Mesa): the scaled images and every
mipmap level byte for byte, and a mipmapped scene pixel for pixel."""
from __future__ import annotations

import numpy as np
import pytest
from OpenGL import GL as PGL
from OpenGL import GLU as PGLU

import glemu.GL as EG
import glemu.GLU as EGLU

RNG = np.random.default_rng(3)


def _libglu_scale(diff, fmt, comps, img, wout, hout, align=4):
    diff.mesa.make_current()
    PGL.glPixelStorei(PGL.GL_UNPACK_ALIGNMENT, 1)
    PGL.glPixelStorei(PGL.GL_PACK_ALIGNMENT, align)
    stride = align * -(-wout * comps // align)
    out = np.zeros(stride * hout + 16, np.uint8)
    h, w = img.shape[:2]
    err = PGLU.gluScaleImage(fmt, w, h, PGL.GL_UNSIGNED_BYTE, img, wout, hout,
                             PGL.GL_UNSIGNED_BYTE, out)
    PGL.glPixelStorei(PGL.GL_UNPACK_ALIGNMENT, 4)
    PGL.glPixelStorei(PGL.GL_PACK_ALIGNMENT, 4)
    return err, out


@pytest.mark.parametrize("size,out_size,comps", [
    ((8, 8), (4, 4), 4), ((7, 5), (16, 8), 3), ((13, 9), (5, 4), 4), ((6, 10), (9, 3), 1),
    ((33, 17), (32, 32), 2), ((3, 3), (7, 11), 3)])
def test_scale_image_matches_libglu(diff, size, out_size, comps):
    fmt = {1: PGL.GL_LUMINANCE, 2: PGL.GL_LUMINANCE_ALPHA, 3: PGL.GL_RGB, 4: PGL.GL_RGBA}[comps]
    img = RNG.integers(0, 256, (size[1], size[0], comps), dtype=np.uint8)
    err, expected = _libglu_scale(diff, fmt, comps, img, *out_size)
    diff.glemu.reset()
    EG.glPixelStorei(EG.GL_UNPACK_ALIGNMENT, 1)
    actual = np.zeros_like(expected)
    assert EGLU.gluScaleImage(fmt, size[0], size[1], EG.GL_UNSIGNED_BYTE, img, *out_size,
                              EG.GL_UNSIGNED_BYTE, actual) == err == 0
    np.testing.assert_array_equal(actual, expected)


def test_scale_image_errors(diff):
    diff.glemu.reset()
    out = np.zeros(64, np.uint8)
    img = np.zeros(64, np.uint8)
    diff.mesa.make_current()
    cases = [(PGL.GL_RGB, -1, 2, 2, 2), (0x1234, 2, 2, 2, 2), (PGL.GL_RGB, 0, 2, 2, 2)]
    expected = [PGLU.gluScaleImage(f, a, b, PGL.GL_UNSIGNED_BYTE, img, c, d,
                                   PGL.GL_UNSIGNED_BYTE, out) for f, a, b, c, d in cases]
    diff.glemu.make_current()
    actual = [EGLU.gluScaleImage(f, a, b, EG.GL_UNSIGNED_BYTE, img, c, d,
                                 EG.GL_UNSIGNED_BYTE, out) for f, a, b, c, d in cases]
    assert actual == expected == [100901, 100900, 0]


def _mesa_levels(fmt):
    levels = []
    level = 0
    while True:
        w = PGL.glGetTexLevelParameteriv(PGL.GL_TEXTURE_2D, level, PGL.GL_TEXTURE_WIDTH)
        if not w:
            return levels
        h = PGL.glGetTexLevelParameteriv(PGL.GL_TEXTURE_2D, level, PGL.GL_TEXTURE_HEIGHT)
        PGL.glPixelStorei(PGL.GL_PACK_ALIGNMENT, 1)
        data = PGL.glGetTexImage(PGL.GL_TEXTURE_2D, level, PGL.GL_RGBA, PGL.GL_UNSIGNED_BYTE)
        levels.append(np.frombuffer(data, np.uint8).reshape(h, w, 4))
        level += 1


@pytest.mark.parametrize("size,comps", [((16, 8), 4), ((20, 12), 3), ((5, 7), 4),
                                        ((1, 6), 1), ((37, 3), 3)])
def test_build_2d_mipmaps_levels_match_libglu(diff, size, comps):
    """Every level gluBuild2DMipmaps uploads, compared as stored (RGBA8)."""
    fmt = {1: PGL.GL_LUMINANCE, 3: PGL.GL_RGB, 4: PGL.GL_RGBA}[comps]
    img = RNG.integers(0, 256, (size[1], size[0], comps), dtype=np.uint8)
    diff.mesa.make_current()
    t = PGL.glGenTextures(1)
    PGL.glBindTexture(PGL.GL_TEXTURE_2D, t)
    PGL.glPixelStorei(PGL.GL_UNPACK_ALIGNMENT, 1)
    assert PGLU.gluBuild2DMipmaps(PGL.GL_TEXTURE_2D, PGL.GL_RGBA, size[0], size[1], fmt,
                                  PGL.GL_UNSIGNED_BYTE, img) == 0
    expected = _mesa_levels(fmt)
    PGL.glPixelStorei(PGL.GL_UNPACK_ALIGNMENT, 4)
    PGL.glBindTexture(PGL.GL_TEXTURE_2D, 0)
    PGL.glDeleteTextures([t])
    diff.glemu.reset()
    e = EG.glGenTextures(1)
    EG.glBindTexture(EG.GL_TEXTURE_2D, e)
    EG.glPixelStorei(EG.GL_UNPACK_ALIGNMENT, 1)
    assert EGLU.gluBuild2DMipmaps(EG.GL_TEXTURE_2D, EG.GL_RGBA, size[0], size[1], fmt,
                                  EG.GL_UNSIGNED_BYTE, img) == 0
    assert EG.glGetIntegerv(EG.GL_UNPACK_ALIGNMENT) == 1  # restored after the uploads
    tex = diff.glemu.textures[int(e)]
    actual = [tex.levels[k].texels for k in range(len(tex.levels))]
    assert [a.shape for a in actual] == [x.shape for x in expected]
    for k, (a, x) in enumerate(zip(actual, expected)):
        np.testing.assert_array_equal(a, x, err_msg=f"level {k}")


def test_build_2d_mipmaps_scene(diff):
    """A non-power-of-two image mipmapped by gluBuild2DMipmaps, on a receding plane."""
    img = RNG.integers(0, 256, (10, 12, 3), dtype=np.uint8)

    def scene(gl, glu):
        t = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, t)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, 3, 12, 10, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER,
                           gl.GL_LINEAR_MIPMAP_LINEAR)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.1, 0.1, -0.1, 0.1, 0.1, 20)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glBegin(gl.GL_TRIANGLES)
        for tc, v in (((0, 0), (-1, -0.5, -0.2)), ((6, 0), (1, -0.5, -0.2)),
                      ((6, 6), (1, -0.5, -12)), ((0, 0), (-1, -0.5, -0.2)),
                      ((6, 6), (1, -0.5, -12)), ((0, 6), (-1, -0.5, -12))):
            gl.glTexCoord2f(*tc)
            gl.glVertex3f(*v)
        gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)
