"""Packed pixel types (GL 1.2, section 3.6.4, Tables 3.5 and 3.8 - 3.10) in image uploads
(and reads, section 4.3.2):
each pixel one unsigned byte / short / int whose bit fields are the components, first
component in the most significant bits (the _REV types: the least), each field c / (2^b - 1);
three-field types with GL_RGB only, four-field ones with GL_RGBA / GL_BGRA (else
GL_INVALID_OPERATION); GL_UNPACK_SWAP_BYTES swaps the whole element.  Texels read back and
frames compared with Mesa: exact to the 8-bit texel (one level), 0 differing pixels."""
from __future__ import annotations

import numpy as np
import pytest
from core_support import glemu_query, mesa_query

TYPES = ["GL_UNSIGNED_BYTE_3_3_2", "GL_UNSIGNED_BYTE_2_3_3_REV", "GL_UNSIGNED_SHORT_5_6_5",
         "GL_UNSIGNED_SHORT_5_6_5_REV", "GL_UNSIGNED_SHORT_4_4_4_4",
         "GL_UNSIGNED_SHORT_4_4_4_4_REV", "GL_UNSIGNED_SHORT_5_5_5_1",
         "GL_UNSIGNED_SHORT_1_5_5_5_REV", "GL_UNSIGNED_INT_8_8_8_8",
         "GL_UNSIGNED_INT_8_8_8_8_REV", "GL_UNSIGNED_INT_10_10_10_2",
         "GL_UNSIGNED_INT_2_10_10_10_REV"]
FORMATS = ["GL_RGB", "GL_BGR", "GL_RGBA", "GL_BGRA", "GL_LUMINANCE"]


def _data(gltype: str, n: int) -> bytes:
    size = {"BYTE": 1, "SHORT": 2, "INT": 4}[gltype.split("_")[2]]
    return np.random.default_rng(len(gltype)).integers(0, 256, n * size, np.uint8).tobytes()


def _upload(gl, gltype, fmt, swap):
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, swap)
    t = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, t)
    try:
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 3, 0, getattr(gl, fmt),
                        getattr(gl, gltype), _data(gltype, 12))
        err, texels = int(gl.glGetError()), None
    except Exception as e:  # GLError, PyOpenGL's or glemu's
        err, texels = int(e.err), None
    if err == 0:
        out = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        texels = (np.frombuffer(out, np.uint8) if isinstance(out, bytes)
                  else np.asarray(out, np.uint8)).reshape(-1).astype(int).tolist()
    gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, 0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
    gl.glDeleteTextures([t])
    return err, texels


@pytest.mark.parametrize("swap", [0, 1])
@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("gltype", TYPES)
def test_packed_texture_uploads_like_mesa(diff, gltype, fmt, swap):
    ours = glemu_query(diff, lambda gl: _upload(gl, gltype, fmt, swap))
    mesa = mesa_query(diff, lambda gl: _upload(gl, gltype, fmt, swap))
    assert ours[0] == mesa[0]
    if mesa[1] is not None:
        assert np.abs(np.array(ours[1]) - np.array(mesa[1])).max() <= 1


@pytest.mark.parametrize("gltype, fmt", [("GL_UNSIGNED_SHORT_5_6_5", "GL_RGB"),
                                         ("GL_UNSIGNED_SHORT_4_4_4_4_REV", "GL_BGRA"),
                                         ("GL_UNSIGNED_INT_8_8_8_8", "GL_RGBA")])
def test_packed_draw_pixels_and_textured_quad(diff, gltype, fmt):
    data = _data(gltype, 16 * 16)

    def scene(gl):
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glRasterPos2f(-0.9, -0.9)
        gl.glPixelZoom(2.0, 2.0)
        gl.glDrawPixels(16, 16, getattr(gl, fmt), getattr(gl, gltype), data)
        gl.glPixelZoom(1.0, 1.0)
        t = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, t)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, getattr(gl, fmt),
                        getattr(gl, gltype), data)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBegin(gl.GL_QUADS)
        for s, tt, x, y in ((0, 0, 0.1, 0.1), (1, 0, 0.95, 0.12), (1, 1, 0.93, 0.97),
                            (0, 1, 0.12, 0.95)):
            gl.glTexCoord2f(s, tt)
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glDeleteTextures([t])
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


_IMAGE = np.random.default_rng(3).integers(0, 256, (4, 4, 4)).astype(np.uint8)


def _read(gl, gltype, fmt, what):
    if what == "glReadPixels":
        gl.glRasterPos2f(-1, -1)
        gl.glDrawPixels(4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _IMAGE)
        r = gl.glReadPixels(0, 0, 3, 2, getattr(gl, fmt), getattr(gl, gltype))
    else:
        t = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, t)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, _IMAGE)
        r = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, getattr(gl, fmt), getattr(gl, gltype))
        gl.glDeleteTextures([t])
    return type(r).__name__, r.shape, str(r.dtype), np.asarray(r).reshape(-1).tolist()


@pytest.mark.parametrize("what", ["glReadPixels", "glGetTexImage"])
@pytest.mark.parametrize("fmt", ["GL_RGB", "GL_RGBA", "GL_BGRA"])
@pytest.mark.parametrize("gltype", TYPES)
def test_packed_reads_like_mesa(diff, gltype, fmt, what):
    """Reads into packed types: each 8-bit component rounded to a narrower field, or widened
    to a 10-bit one by repeating its bits (as Mesa does); PyOpenGL's array shapes and types.
    A format the type does not fit is GL_INVALID_OPERATION (Mesa's answer; PyOpenGL's wrapper
    raises ValueError before calling it)."""
    fits = (fmt == "GL_RGB") == ("3_3" in gltype or "5_6_5" in gltype)
    if not fits:
        import glemu.GL as EG
        from glemu.error import GLError

        diff.glemu.reset()
        with pytest.raises(GLError) as info:
            _read(EG, gltype, fmt, what)
        assert int(info.value.err) == EG.GL_INVALID_OPERATION
        return
    assert glemu_query(diff, lambda gl: _read(gl, gltype, fmt, what)) == mesa_query(
        diff, lambda gl: _read(gl, gltype, fmt, what))
