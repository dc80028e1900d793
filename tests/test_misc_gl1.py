"""More of GL 1.x, against Mesa: glInterleavedArrays (all 14 formats of table 2.5, strides,
buffer objects), glMultiDrawArrays and glMultiDrawElements (GL 2.1 section 2.8)."""
from __future__ import annotations

import ctypes

import numpy as np
import OpenGL.error
import pytest
from core_support import error_codes, glemu_query, mesa_query, ortho

import glemu.error

GL_ERRORS = (OpenGL.error.GLError, glemu.error.GLError)

# A quad as a fan, in a corner of the view, with a colour, normal and texcoord per vertex.
_XY = np.array([[-0.8, -0.75], [0.7, -0.6], [0.75, 0.8], [-0.65, 0.7]])
_RGBA = np.array([[1.0, 0.1, 0.2, 1.0], [0.1, 1.0, 0.3, 0.6], [0.2, 0.3, 1.0, 0.8],
                  [0.9, 0.8, 0.1, 0.4]])
_NRM = np.array([[0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, -0.6, 0.8], [-0.48, 0.36, 0.8]])
_ST = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])

FORMATS = ["GL_V2F", "GL_V3F", "GL_C4UB_V2F", "GL_C4UB_V3F", "GL_C3F_V3F", "GL_N3F_V3F",
           "GL_C4F_N3F_V3F", "GL_T2F_V3F", "GL_T4F_V4F", "GL_T2F_C4UB_V3F", "GL_T2F_C3F_V3F",
           "GL_T2F_N3F_V3F", "GL_T2F_C4F_N3F_V3F", "GL_T4F_C4F_N3F_V4F"]


def _ub(rgba) -> float:
    """Four unsigned bytes in one float32 slot, as C4UB formats store them."""
    return float(np.round(np.asarray(rgba) * 255).astype(np.uint8).view(np.float32)[0])


def interleaved(fmt: str, pad: int = 0) -> np.ndarray:
    """The quad's vertices in ``fmt``'s layout (float32, ``pad`` spare floats a vertex)."""
    parts = fmt[3:].split("_")
    rows = []
    for i in range(4):
        row = []
        for part in parts:
            kind, n = part[0], int(part[1])
            if kind == "T":
                row += list(_ST[i]) + [0.0, 1.0][:n - 2]
            elif kind == "C":
                row += [_ub(_RGBA[i])] if part.endswith("UB") else list(_RGBA[i][:n])
            elif kind == "N":
                row += list(_NRM[i])
            else:
                z = 0.25 * i - 0.3
                row += list(_XY[i]) + [z, 1.0][:n - 2]
        rows.append(row + [7.5] * pad)
    return np.array(rows, dtype=np.float32)


def _texture(gl):
    tex = np.zeros((4, 4, 4), np.uint8)
    tex[::2, ::2] = (255, 255, 255, 255)
    tex[1::2, 1::2] = (255, 200, 40, 255)
    tex[::2, 1::2] = tex[1::2, ::2] = (40, 60, 200, 255)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    tex)
    for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)


def _setup(gl, fmt):
    ortho(gl)
    if "T" in fmt[3:]:
        _texture(gl)
    if "N3F" in fmt:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.4, 1.0, 0.0))
    # Every array enabled first: glInterleavedArrays must disable what the format lacks.
    for cap in ("GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY",
                "GL_TEXTURE_COORD_ARRAY", "GL_EDGE_FLAG_ARRAY"):
        gl.glEnableClientState(getattr(gl, cap))


def _enabled(gl):
    return [bool(gl.glIsEnabled(getattr(gl, cap))) for cap in (
        "GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY", "GL_TEXTURE_COORD_ARRAY",
        "GL_EDGE_FLAG_ARRAY")]


@pytest.mark.parametrize("pad", [0, 2])
@pytest.mark.parametrize("fmt", FORMATS)
def test_interleaved_arrays_every_format(diff, fmt, pad):
    data = interleaved(fmt, pad)

    def scene(gl):
        _setup(gl, fmt)
        gl.glInterleavedArrays(getattr(gl, fmt), data.strides[0] if pad else 0, data)
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 4)
        for cap in ("GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY",
                    "GL_TEXTURE_COORD_ARRAY"):
            gl.glDisableClientState(getattr(gl, cap))

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1500)


@pytest.mark.parametrize("fmt", ["GL_T2F_C4UB_V3F", "GL_C4F_N3F_V3F", "GL_V2F"])
def test_interleaved_arrays_client_state(diff, fmt):
    """The arrays the format names are enabled, the others and the edge flags disabled;
    sizes, types and strides as table 2.5 says."""
    data = interleaved(fmt)

    def probe(gl):
        _setup(gl, fmt)
        gl.glInterleavedArrays(getattr(gl, fmt), 0, data)
        # The pointers of the format's arrays (the others keep earlier calls' values).
        names = ["GL_VERTEX_ARRAY_SIZE", "GL_VERTEX_ARRAY_STRIDE"]
        if "C" in fmt[3:]:
            names += ["GL_COLOR_ARRAY_SIZE", "GL_COLOR_ARRAY_TYPE", "GL_COLOR_ARRAY_STRIDE"]
        if "T" in fmt[3:]:
            names += ["GL_TEXTURE_COORD_ARRAY_SIZE", "GL_TEXTURE_COORD_ARRAY_STRIDE"]
        if "N3F" in fmt:
            names += ["GL_NORMAL_ARRAY_STRIDE"]
        out = _enabled(gl) + [int(gl.glGetIntegerv(getattr(gl, n))) for n in names]
        for cap in ("GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY",
                    "GL_TEXTURE_COORD_ARRAY"):
            gl.glDisableClientState(getattr(gl, cap))
        return out

    expected = mesa_query(diff, probe)
    assert glemu_query(diff, probe) == expected
    assert expected[0] and not expected[4]


def test_interleaved_arrays_in_a_buffer_object(diff):
    data = interleaved("GL_T2F_C4F_N3F_V3F", pad=1)

    def scene(gl):
        _setup(gl, "GL_T2F_C4F_N3F_V3F")
        buf = gl.glGenBuffers(1)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, buf)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, 16 + data.nbytes,
                        np.concatenate([np.zeros(4, np.float32), data.reshape(-1)]),
                        gl.GL_STATIC_DRAW)
        gl.glInterleavedArrays(gl.GL_T2F_C4F_N3F_V3F, data.strides[0], ctypes.c_void_p(16))
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 4)
        gl.glDeleteBuffers(1, [buf])
        for cap in ("GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY",
                    "GL_TEXTURE_COORD_ARRAY"):
            gl.glDisableClientState(getattr(gl, cap))

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1500)


def test_interleaved_arrays_errors(diff):
    data = interleaved("GL_V2F")
    for fn in (lambda gl: gl.glInterleavedArrays(gl.GL_RGBA, 0, data),
               lambda gl: gl.glInterleavedArrays(gl.GL_V2F, -4, data)):
        mesa, raising, recording = error_codes(diff, fn)
        assert mesa != 0 and raising == mesa and recording == mesa


# -- multi draws ---------------------------------------------------------------------------
_ANG = np.linspace(0.0, 2.0 * np.pi, 12, endpoint=False) + 0.2
_RING = np.stack([0.85 * np.cos(_ANG), 0.8 * np.sin(_ANG)], 1).astype(np.float32)
_RING_COL = np.abs(np.stack([np.cos(_ANG), np.sin(_ANG), np.cos(2 * _ANG)], 1)).astype(np.float32)


def _ring_arrays(gl):
    ortho(gl)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, _RING)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, _RING_COL)


def _ring_off(gl):
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)


@pytest.mark.parametrize("mode", ["GL_TRIANGLE_FAN", "GL_LINE_LOOP", "GL_QUADS"])
def test_multi_draw_arrays(diff, mode):
    first = np.array([0, 4, 7, 2], np.int32)
    count = np.array([4, 0, 5, 3], np.int32)  # an empty draw in between

    def scene(gl):
        _ring_arrays(gl)
        gl.glMultiDrawArrays(getattr(gl, mode), first, count, 4)
        _ring_off(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=40)


@pytest.mark.parametrize("buffer", [False, True])
def test_multi_draw_elements(diff, buffer):
    lists = [np.array([0, 2, 4, 6], np.uint16), np.array([1, 5, 9], np.uint16),
             np.array([11, 8, 3, 10, 7], np.uint16)]
    counts = np.array([len(a) for a in lists], np.int32)
    packed = np.concatenate(lists)

    def scene(gl):
        _ring_arrays(gl)
        if buffer:
            ebo = gl.glGenBuffers(1)
            gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, ebo)
            gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, packed.nbytes, packed, gl.GL_STATIC_DRAW)
            offsets = np.concatenate([[0], np.cumsum(counts[:-1])]) * 2
            pointers = (ctypes.c_void_p * 3)(*[int(o) for o in offsets])
        else:  # client indices, addressed as a C program (and PyOpenGL) passes them
            pointers = (ctypes.c_void_p * 3)(*[a.ctypes.data for a in lists])
        gl.glMultiDrawElements(gl.GL_POLYGON, counts, gl.GL_UNSIGNED_SHORT, pointers, 3)
        if buffer:
            gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
            gl.glDeleteBuffers(1, [ebo])
        _ring_off(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=200)


def test_multi_draw_errors(diff):
    first = np.array([0, 1], np.int32)
    count = np.array([3, 3], np.int32)
    for fn in (lambda gl: gl.glMultiDrawArrays(gl.GL_TRIANGLES, first, count, -1),
               lambda gl: gl.glMultiDrawArrays(0x20, first, count, 2),
               lambda gl: gl.glMultiDrawArrays(gl.GL_TRIANGLES, first,
                                               np.array([3, -1], np.int32), 2)):
        mesa, raising, recording = error_codes(diff, fn)
        assert mesa != 0 and raising == mesa and recording == mesa


def test_multi_draw_error_draws_nothing(diff):
    """A negative count anywhere: GL_INVALID_VALUE before any of the draws (Mesa's order)."""
    def scene(gl):
        _ring_arrays(gl)
        try:
            gl.glMultiDrawArrays(gl.GL_TRIANGLE_FAN, np.array([0, 4], np.int32),
                                 np.array([6, -2], np.int32), 2)
        except GL_ERRORS as e:
            assert e.err == gl.GL_INVALID_VALUE
        assert gl.glGetError() == 0
        gl.glColor3f(0.3, 0.6, 0.9)
        gl.glRectf(-0.2, -0.2, 0.2, 0.2)
        _ring_off(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=100)


# -- glCopyPixels (section 4.3.3) ------------------------------------------------------------
def _pattern(gl):
    """Smooth-coloured, translucent triangles in the lower left quarter-and-a-bit."""
    ortho(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(1.0, 0.2, 0.1, 1.0)
    gl.glVertex2f(-0.95, -0.95)
    gl.glColor4f(0.2, 1.0, 0.3, 0.5)
    gl.glVertex2f(0.05, -0.9)
    gl.glColor4f(0.1, 0.3, 1.0, 0.75)
    gl.glVertex2f(-0.9, 0.1)
    gl.glEnd()


@pytest.mark.parametrize("zoom", [(1.0, 1.0), (2.0, 1.5), (0.5, 0.75), (1.0, -1.0), (-1.5, 1.0)])
def test_copy_pixels_with_zoom(diff, zoom):
    def scene(gl):
        _pattern(gl)
        gl.glPixelZoom(*zoom)
        gl.glRasterPos2f(0.1 if zoom[0] > 0 else 0.95, 0.05 if zoom[1] > 0 else 0.95)
        gl.glCopyPixels(0, 0, 30, 30, gl.GL_COLOR)
        gl.glPixelZoom(1.0, 1.0)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=600)


def test_copy_pixels_overlapping_source_and_fragment_ops(diff):
    """An overlapping copy reads the source before writing; the copied fragments are blended,
    depth-tested at the raster depth and scissored as any fragment."""
    def scene(gl):
        _pattern(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glColor3f(0.9, 0.9, 0.2)
        gl.glRectf(-0.3, -0.3, 0.2, 0.2)  # at depth 0.5: nearer than the copy below
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(0, 0, 50, 44)
        gl.glRasterPos3f(-0.75, -0.8, 0.3)
        gl.glCopyPixels(2, 3, 34, 30, gl.GL_COLOR)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=600)


def test_copy_pixels_in_a_display_list_reads_at_execution(diff):
    def scene(gl):
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glRasterPos2f(0.1, 0.1)
        gl.glCopyPixels(0, 0, 28, 28, gl.GL_COLOR)
        gl.glEndList()
        _pattern(gl)  # drawn after compiling: the list copies it
        gl.glCallList(lst)
        gl.glDeleteLists(lst, 1)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=600)


def test_copy_pixels_errors(diff):
    for fn in (lambda gl: gl.glCopyPixels(0, 0, 4, 4, gl.GL_RGBA),
               lambda gl: gl.glCopyPixels(0, 0, -1, 4, gl.GL_COLOR)):
        mesa, raising, recording = error_codes(diff, fn)
        assert mesa != 0 and raising == mesa and recording == mesa


# -- colour-index calls in RGBA mode (sections 2.7, 4.2.2, 4.2.3) ---------------------------
def test_index_calls_keep_state_and_draw_nothing_different(diff):
    """glIndex, glClearIndex and glIndexMask change only the index state in RGBA mode: the
    frame is the one drawn without them, the queries read what Mesa reads."""
    def probe(gl):
        out = []

        def q():
            out.extend([float(gl.glGetFloatv(gl.GL_CURRENT_INDEX)),
                        int(gl.glGetIntegerv(gl.GL_CURRENT_INDEX)),
                        int(gl.glGetIntegerv(gl.GL_INDEX_WRITEMASK)),
                        float(gl.glGetFloatv(gl.GL_INDEX_CLEAR_VALUE))])
        q()
        gl.glIndexf(2.7)
        gl.glIndexMask(0x5A)
        gl.glClearIndex(3.25)
        q()
        gl.glIndexi(-4)
        gl.glClearIndex(-1.5)
        q()
        gl.glIndexub(200)
        gl.glIndexMask(0xFFFFFFFF)
        gl.glClearIndex(6.0)
        q()
        gl.glBegin(gl.GL_POINTS)
        gl.glIndexs(9)
        gl.glVertex2f(0.0, 0.0)
        gl.glEnd()
        q()
        gl.glPushAttrib(gl.GL_CURRENT_BIT | gl.GL_COLOR_BUFFER_BIT)
        gl.glIndexd(1.0)
        gl.glClearIndex(7.0)
        gl.glPopAttrib()
        q()
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glIndexiv([33])
        gl.glEndList()
        q()
        gl.glCallList(lst)
        gl.glDeleteLists(lst, 1)
        q()
        out.append(int(gl.glGetError()))
        return out

    expected = mesa_query(diff, probe)
    assert glemu_query(diff, probe) == expected
    assert expected[5] == 3 and expected[-5] == 33.0  # glIndexf(2.7) read as 3; the list ran

    def scene(gl, with_index):
        ortho(gl)
        if with_index:
            gl.glIndexMask(0)
            gl.glClearIndex(5.0)
            gl.glIndexi(3)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((-0.8, -0.7), (0.75, -0.5), (0.1, 0.8)):
            if with_index:
                gl.glIndexf(x * 10)
            gl.glColor3f(abs(x), abs(y), 0.5)
            gl.glVertex2f(x, y)
        gl.glEnd()

    plain = diff.compare(lambda gl: scene(gl, False))
    indexed = diff.compare(lambda gl: scene(gl, True))
    indexed.assert_close(max_pixels=0, min_drawn=500)
    assert np.array_equal(indexed.actual, plain.actual)


# -- glPixelTransfer colour scale and bias (section 3.6.4) ---------------------------------------
_TRANSFER = (("GL_RED_SCALE", 0.5), ("GL_GREEN_BIAS", 0.2), ("GL_BLUE_SCALE", 2.0),
             ("GL_ALPHA_SCALE", 0.5), ("GL_ALPHA_BIAS", 0.1), ("GL_RED_BIAS", -0.05))
_IMAGE = (np.indices((12, 16)).sum(axis=0)[..., None] * np.array([9, 5, 3, 7]) % 256
          ).astype(np.uint8)


def _transfer(gl, on=True):
    for name, value in _TRANSFER:
        gl.glPixelTransferf(getattr(gl, name), value if on else float(name.endswith("SCALE")))


@pytest.mark.parametrize("fmt", ["GL_RGBA", "GL_RGB", "GL_GREEN", "GL_LUMINANCE"])
def test_pixel_transfer_draw_and_copy_pixels(diff, fmt):
    """Scale and bias apply to every component after unpacking filled in the missing ones
    (alpha 1 of GL_RGB, as Mesa does), then clamp; glCopyPixels applies them again."""
    comps = {"GL_RGBA": [0, 1, 2, 3], "GL_RGB": [0, 1, 2], "GL_GREEN": [1], "GL_LUMINANCE": [0]}
    img = np.ascontiguousarray(_IMAGE[..., comps[fmt]])

    def scene(gl):
        _transfer(gl)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glRasterPos2f(-0.9, -0.9)
        gl.glDrawPixels(16, 12, getattr(gl, fmt), gl.GL_UNSIGNED_BYTE, img)
        gl.glPixelZoom(1.5, 2.0)
        gl.glRasterPos2f(0.0, -0.2)
        gl.glCopyPixels(3, 3, 16, 12, gl.GL_COLOR)
        gl.glPixelZoom(1.0, 1.0)
        _transfer(gl, on=False)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=400)


def test_pixel_transfer_tex_image(diff):
    def scene(gl):
        ortho(gl)
        _transfer(gl)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 12, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, _IMAGE)
        gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 2, 2, 4, 4, gl.GL_RGB, gl.GL_FLOAT,
                           np.full((4, 4, 3), 0.4, np.float32))
        _transfer(gl, on=False)
        for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(1.6 * s - 0.8, 1.6 * t - 0.8)
        gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1500)


@pytest.mark.parametrize("fmt, gltype", [("GL_RGBA", "GL_UNSIGNED_BYTE"), ("GL_BGR", "GL_FLOAT"),
                                          ("GL_ALPHA", "GL_UNSIGNED_BYTE"),
                                          ("GL_LUMINANCE_ALPHA", "GL_FLOAT")])
def test_pixel_transfer_read_pixels(diff, fmt, gltype):
    def probe(gl):
        ortho(gl)
        gl.glClearColor(0.0, 0.0, 0.0, 0.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glRasterPos2f(-1.0, -1.0)
        gl.glDrawPixels(16, 12, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _IMAGE)
        _transfer(gl)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        data = gl.glReadPixels(0, 0, 16, 12, getattr(gl, fmt), getattr(gl, gltype))
        values = [float(gl.glGetFloatv(getattr(gl, n))) for n, _v in _TRANSFER]
        _transfer(gl, on=False)
        arr = np.frombuffer(data, np.uint8) if isinstance(data, bytes) else np.asarray(data)
        return arr.astype(np.float64).reshape(-1).tolist(), values

    expected = mesa_query(diff, probe)
    actual = glemu_query(diff, probe)
    assert actual[1] == expected[1]
    np.testing.assert_array_equal(np.array(actual[0]), np.array(expected[0]))
    assert len(set(expected[0])) > 10


def test_pixel_transfer_other_parameters(diff):
    import glemu.GL as G

    def defaults(gl):
        for name, value in (("GL_MAP_COLOR", 0), ("GL_INDEX_SHIFT", 0), ("GL_DEPTH_SCALE", 1),
                            ("GL_DEPTH_BIAS", 0)):
            gl.glPixelTransferi(getattr(gl, name), value)
        return [float(gl.glGetFloatv(getattr(gl, n))) for n in (
            "GL_MAP_COLOR", "GL_INDEX_SHIFT", "GL_DEPTH_SCALE", "GL_RED_SCALE", "GL_BLUE_BIAS")]

    assert glemu_query(diff, defaults) == mesa_query(diff, defaults)
    mesa, raising, recording = error_codes(diff, lambda gl: gl.glPixelTransferf(gl.GL_RGBA, 1.0))
    assert mesa == raising == recording == 0x0500
    diff.glemu.reset()
    G.glPixelTransferf(G.GL_DEPTH_SCALE, 2.0)  # emulated since (tests/test_pixel_maps.py)
    assert G.glGetFloatv(G.GL_DEPTH_SCALE) == 2.0
