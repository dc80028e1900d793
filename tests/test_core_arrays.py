"""Client vertex arrays and buffer objects against Mesa (GL 2.1 sections 2.8, 2.9): pointers
from numpy arrays and lists, strides, interleaved data, PyOpenGL's typed forms, glDrawArrays
for every mode, glDrawElements with each index type, glArrayElement, buffer offsets."""
from __future__ import annotations

import ctypes

import numpy as np
import pytest
from core_support import glemu_query, mesa_query, ortho

# A fan-friendly ring of 8 vertices around a centre, and a colour per vertex.
_ANG = np.linspace(0.0, 2.0 * np.pi, 8, endpoint=False) + 0.3
POS = np.concatenate([[[0.03, 0.02]], np.stack([0.85 * np.cos(_ANG), 0.8 * np.sin(_ANG)], 1)])
POS3 = np.concatenate([POS, np.linspace(-0.5, 0.5, len(POS))[:, None]], axis=1)
COL = np.array([[1, 1, 1], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0, 1, 1], [1, 0, 1],
                [0.5, 0.2, 0.9], [0.9, 0.6, 0.1]], dtype=np.float64)
MODES = ["GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
         "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]


def _arrays_on(gl, color=True):
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    if color:
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)


def _arrays_off(gl):
    for cap in ("GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY",
                "GL_TEXTURE_COORD_ARRAY", "GL_EDGE_FLAG_ARRAY"):
        gl.glDisableClientState(getattr(gl, cap))


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("mode", MODES)
def test_draw_arrays_every_mode(diff, mode, shade):
    def scene(gl):
        ortho(gl)
        gl.glShadeModel(getattr(gl, shade))
        gl.glPointSize(3.0)
        _arrays_on(gl)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, POS.astype(np.float32))
        gl.glColorPointer(3, gl.GL_FLOAT, 0, COL.astype(np.float32))
        gl.glDrawArrays(getattr(gl, mode), 0, len(POS))
        _arrays_off(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=40)


@pytest.mark.parametrize("first,count", [(1, 8), (2, 5), (3, 4), (0, 2)])
def test_draw_arrays_first_and_count(diff, first, count):
    def scene(gl):
        ortho(gl)
        _arrays_on(gl)
        gl.glVertexPointer(2, gl.GL_DOUBLE, 0, POS)
        gl.glColorPointer(3, gl.GL_DOUBLE, 0, COL)
        gl.glDrawArrays(gl.GL_POLYGON, first, count)
        gl.glDrawArrays(gl.GL_LINE_STRIP, first, count)
        _arrays_off(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=0 if count < 3 else 100)


POINTER_FORMS = {
    # name: (vertex size, vertex GL type, vertex data, colour size, colour GL type, colour data)
    "float32": (3, "GL_FLOAT", POS3.astype(np.float32), 3, "GL_FLOAT", COL.astype(np.float32)),
    "float64": (2, "GL_DOUBLE", POS, 4, "GL_DOUBLE",
                np.concatenate([COL, np.full((9, 1), 0.7)], 1)),
    "lists": (2, "GL_FLOAT", POS.tolist(), 3, "GL_FLOAT", COL.tolist()),
    "flat_list": (2, "GL_FLOAT", POS.reshape(-1).tolist(), 3, "GL_DOUBLE",
                  COL.reshape(-1).tolist()),
    "int_short": (2, "GL_SHORT", (POS * 100).astype(np.int16), 3, "GL_UNSIGNED_BYTE",
                  (COL * 255).astype(np.uint8)),
    "int32_colors": (2, "GL_INT", (POS * 100).astype(np.int32), 4, "GL_UNSIGNED_SHORT",
                     np.concatenate([(COL * 65535), np.full((9, 1), 40000)], 1)
                     .astype(np.uint16)),
    "signed_colors": (4, "GL_FLOAT", np.concatenate([POS, np.zeros((9, 1)), np.ones((9, 1))],
                                                    1).astype(np.float32),
                      3, "GL_BYTE", (COL * 127).astype(np.int8)),
    "uint_colors": (2, "GL_FLOAT", POS.astype(np.float32), 3, "GL_UNSIGNED_INT",
                    (COL * 4294967295.0).astype(np.uint32)),
}


@pytest.mark.parametrize("form", list(POINTER_FORMS))
def test_pointer_types_and_sources(diff, form):
    """Array types of Table 2.4; integer colours normalized (Table 2.9), integer positions
    not."""
    vs, vt, vd, cs, ct, cd = POINTER_FORMS[form]

    def scene(gl):
        ortho(gl)
        if vt in ("GL_SHORT", "GL_INT"):
            gl.glScalef(0.01, 0.01, 1.0)
        _arrays_on(gl)
        gl.glVertexPointer(vs, getattr(gl, vt), 0, vd)
        gl.glColorPointer(cs, getattr(gl, ct), 0, cd)
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 9)
        _arrays_off(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


def test_interleaved_with_strides(diff):
    """One float array holding x, y, z, r, g, b per vertex: the colour pointer starts three
    floats in, both with a 24-byte stride."""
    data = np.concatenate([POS3, COL], axis=1).astype(np.float32).reshape(-1)

    def scene(gl):
        ortho(gl)
        _arrays_on(gl)
        gl.glVertexPointer(3, gl.GL_FLOAT, 24, data)
        gl.glColorPointer(3, gl.GL_FLOAT, 24, data[3:])
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 9)
        _arrays_off(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


def test_padded_stride_struct(diff):
    """A stride larger than the element: 2 floats position, 1 float padding, 4 ubyte colour."""
    dt = np.dtype([("pos", np.float32, 2), ("pad", np.float32), ("rgba", np.uint8, 4)])
    rec = np.zeros(9, dtype=dt)
    rec["pos"] = POS
    rec["rgba"][:, :3] = (COL * 255).astype(np.uint8)
    rec["rgba"][:, 3] = 255
    raw = rec.view(np.uint8)

    def scene(gl):
        ortho(gl)
        _arrays_on(gl)
        gl.glVertexPointer(2, gl.GL_FLOAT, dt.itemsize, raw)
        gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, dt.itemsize, raw[12:])
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 9)
        _arrays_off(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


TYPED = {
    "glVertexPointerf": (lambda gl: gl.glVertexPointerf(POS3), None),
    "glVertexPointerd": (lambda gl: gl.glVertexPointerd(POS), None),
    "glVertexPointeri": (lambda gl: gl.glVertexPointeri((POS * 100).astype(np.int32)), 0.01),
    "glVertexPointers": (lambda gl: gl.glVertexPointers((POS * 100).astype(np.int16)), 0.01),
    "glColorPointerf": (lambda gl: (gl.glVertexPointerf(POS), gl.glColorPointerf(COL)), None),
    "glColorPointerd": (lambda gl: (gl.glVertexPointerd(POS),
                                    gl.glColorPointerd(np.concatenate(
                                        [COL, np.full((9, 1), 0.5)], 1))), None),
    "glColorPointerub": (lambda gl: (gl.glVertexPointerf(POS),
                                     gl.glColorPointerub((COL * 255).astype(np.uint8))), None),
}


@pytest.mark.parametrize("form", list(TYPED))
def test_pyopengl_typed_pointer_forms(diff, form):
    """PyOpenGL's glVertexPointerf(array) & co.: the size is the array's last dimension."""
    setup, scale = TYPED[form]

    def scene(gl):
        ortho(gl)
        if scale:
            gl.glScalef(scale, scale, 1.0)
        gl.glColor3f(0.3, 0.6, 0.9)  # the current colour where no colour array is set
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        if "Color" in form:
            gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        setup(gl)
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 9)
        _arrays_off(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


INDICES = np.array([0, 1, 2, 0, 3, 4, 0, 5, 6, 0, 7, 8, 2, 4, 6], dtype=np.int64)


@pytest.mark.parametrize("source", ["numpy", "list", "typed", "bytes"])
@pytest.mark.parametrize("itype", ["GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT"])
def test_draw_elements(diff, itype, source):
    dt = {"GL_UNSIGNED_BYTE": np.uint8, "GL_UNSIGNED_SHORT": np.uint16,
          "GL_UNSIGNED_INT": np.uint32}[itype]
    typed = {"GL_UNSIGNED_BYTE": "glDrawElementsub", "GL_UNSIGNED_SHORT": "glDrawElementsus",
             "GL_UNSIGNED_INT": "glDrawElementsui"}[itype]
    idx = INDICES.astype(dt)

    def scene(gl):
        ortho(gl)
        gl.glShadeModel(gl.GL_FLAT)
        _arrays_on(gl)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, POS.astype(np.float32))
        gl.glColorPointer(3, gl.GL_FLOAT, 0, COL.astype(np.float32))
        if source == "numpy":
            gl.glDrawElements(gl.GL_TRIANGLES, len(idx), getattr(gl, itype), idx)
        elif source == "list":
            gl.glDrawElements(gl.GL_TRIANGLES, len(idx), getattr(gl, itype), idx.tolist())
        elif source == "bytes":
            gl.glDrawElements(gl.GL_TRIANGLES, len(idx), getattr(gl, itype), idx.tobytes())
        else:
            getattr(gl, typed)(gl.GL_TRIANGLES, idx)
        gl.glDrawElements(gl.GL_LINE_LOOP, 5, getattr(gl, itype), idx[7:])  # a sub-range
        _arrays_off(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


@pytest.mark.parametrize("mode", MODES)
def test_draw_elements_every_mode(diff, mode):
    order = np.array([0, 2, 1, 3, 4, 6, 5, 7, 8], dtype=np.uint16)

    def scene(gl):
        ortho(gl)
        gl.glPointSize(2.0)
        _arrays_on(gl)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, POS.astype(np.float32))
        gl.glColorPointer(3, gl.GL_FLOAT, 0, COL.astype(np.float32))
        gl.glDrawElements(getattr(gl, mode), len(order), gl.GL_UNSIGNED_SHORT, order)
        _arrays_off(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=30)


def test_draw_range_elements(diff):
    def scene(gl):
        ortho(gl)
        _arrays_on(gl)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, POS.astype(np.float32))
        gl.glColorPointer(3, gl.GL_FLOAT, 0, COL.astype(np.float32))
        gl.glDrawRangeElements(gl.GL_TRIANGLES, 0, 8, 9, gl.GL_UNSIGNED_INT,
                               INDICES[:9].astype(np.uint32))
        _arrays_off(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=500)


def test_disabled_arrays_use_current_values(diff):
    def scene(gl):
        ortho(gl)
        gl.glColor3f(0.9, 0.4, 0.1)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, POS.astype(np.float32))
        gl.glColorPointer(3, gl.GL_FLOAT, 0, COL.astype(np.float32))  # set, not enabled
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 5)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 4, 5)
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glColor3f(0.1, 0.4, 0.9)
        gl.glDrawArrays(gl.GL_LINE_LOOP, 0, 9)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 9)  # no vertex array: draws nothing

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=800)


def test_array_data_changed_in_place_before_the_draw(diff):
    """The pointer refers to the caller's array: changes before the draw are drawn."""
    def scene(gl):
        pos = POS.astype(np.float32)
        ortho(gl)
        _arrays_on(gl, color=False)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
        pos *= 0.5
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 9)
        _arrays_off(gl)

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=300)
    assert c.drawn < 1200


def test_array_element(diff):
    """glArrayElement inside glBegin/glEnd: the same as the glColor/glVertex calls for that
    element (section 2.8), mixed with immediate calls."""
    def scene(gl):
        ortho(gl)
        _arrays_on(gl)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, POS.astype(np.float32))
        gl.glColorPointer(3, gl.GL_FLOAT, 0, COL.astype(np.float32))
        gl.glBegin(gl.GL_TRIANGLES)
        for i in (0, 1, 2, 0, 3, 4):
            gl.glArrayElement(i)
        gl.glColor3f(0.2, 0.2, 0.2)
        gl.glVertex2f(0.1, 0.05)
        gl.glArrayElement(5)
        gl.glArrayElement(6)
        gl.glEnd()
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glBegin(gl.GL_LINE_STRIP)  # colour array off: the current colour (element 6's)
        for i in (6, 7, 8):
            gl.glArrayElement(i)
        gl.glEnd()
        _arrays_off(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=500)


def test_array_element_sets_current_values(diff):
    """glArrayElement's colour, normal and texture coordinates become current."""
    nrm = np.array([[0.0, 0.6, 0.8]] * 9, dtype=np.float32)
    tex = np.stack([np.arange(9) * 0.1, np.arange(9) * 0.2], 1).astype(np.float32)

    def query(gl):
        for cap in ("GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY",
                    "GL_TEXTURE_COORD_ARRAY"):
            gl.glEnableClientState(getattr(gl, cap))
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, POS.astype(np.float32))
        gl.glColorPointer(3, gl.GL_FLOAT, 0, COL.astype(np.float32))
        gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, tex)
        gl.glBegin(gl.GL_POINTS)
        gl.glArrayElement(7)
        gl.glEnd()
        out = [np.array(gl.glGetFloatv(getattr(gl, p))) for p in (
            "GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS")]
        _arrays_off(gl)
        return out

    expected, actual = mesa_query(diff, query), glemu_query(diff, query)
    for e, a in zip(expected, actual):
        np.testing.assert_allclose(a, e, rtol=1e-6)
    np.testing.assert_allclose(actual[0][:3], COL[7], rtol=1e-6)


def test_normal_array_lit(diff):
    """Normals from an array reach the lighting (one default light; the lighting model itself
    is tested elsewhere)."""
    nrm = np.concatenate([np.full((9, 1), 0.2), POS * 0.9, np.ones((9, 1)) * 0.4], 1)
    nrm = (nrm / np.linalg.norm(nrm, axis=1, keepdims=True)).astype(np.float32)

    def scene(gl):
        ortho(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, POS.astype(np.float32))
        gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 9)
        gl.glNormalPointer(gl.GL_BYTE, 0, (nrm[::-1] * 127).astype(np.int8))  # normalized
        gl.glTranslatef(0.3, 0.3, 0.0)
        gl.glScalef(0.4, 0.4, 1.0)
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 9)
        _arrays_off(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


def test_edge_flag_array(diff):
    """Edge flags from an array (glDrawArrays is the glArrayElement sequence, section 2.8,
    which issues glEdgeFlag).  Compared with Mesa drawing the equivalent glEdgeFlag calls:
    Mesa 22.3's own edge-flag array path drops edges (even with every flag set it draws
    fewer than without the array), so glemu follows the specification here."""
    flags = np.array([1, 0, 1, 1, 0, 1, 1, 1, 0], dtype=np.uint8)
    pos, col = POS.astype(np.float32), COL.astype(np.float32)

    def setup(gl):
        ortho(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)

    def with_arrays(gl):
        setup(gl)
        _arrays_on(gl)
        gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, col)
        gl.glEdgeFlagPointer(0, flags)
        gl.glDrawArrays(gl.GL_POLYGON, 1, 8)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 9)
        _arrays_off(gl)

    def immediate(gl):
        setup(gl)
        for mode, first, count in ((gl.GL_POLYGON, 1, 8), (gl.GL_TRIANGLES, 0, 9)):
            gl.glBegin(mode)
            for i in range(first, first + count):
                gl.glEdgeFlag(bool(flags[i]))
                gl.glColor3f(*col[i])
                gl.glVertex2f(*pos[i])
            gl.glEnd()

    from differential import Comparison

    c = Comparison(diff.mesa_frame(immediate), diff.glemu_frame(with_arrays))
    c.assert_close(max_pixels=0, min_drawn=150)


# -- buffer objects ------------------------------------------------------------------------------
@pytest.mark.parametrize("offset_form", ["c_void_p", "None"])
def test_buffer_objects_with_offsets(diff, offset_form):
    """Arrays in a GL_ARRAY_BUFFER (interleaved, offsets into it) and indices in a
    GL_ELEMENT_ARRAY_BUFFER, as PyOpenGL programs pass them (an offset of 0 as None or as
    ctypes.c_void_p(0); PyOpenGL takes a plain int index argument for data, so it is not
    tested here)."""
    data = np.concatenate([POS3, COL], axis=1).astype(np.float32)
    idx = INDICES.astype(np.uint16)
    zero = ctypes.c_void_p(0) if offset_form == "c_void_p" else None

    def scene(gl):
        ortho(gl)
        vbo, ibo = gl.glGenBuffers(2)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, data.nbytes, data, gl.GL_STATIC_DRAW)
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, ibo)
        gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, gl.GL_STATIC_DRAW)
        _arrays_on(gl)
        gl.glVertexPointer(3, gl.GL_FLOAT, 24, zero)
        gl.glColorPointer(3, gl.GL_FLOAT, 24, ctypes.c_void_p(12))
        gl.glDrawElements(gl.GL_TRIANGLES, 9, gl.GL_UNSIGNED_SHORT, zero)
        gl.glDrawElements(gl.GL_LINE_LOOP, 4, gl.GL_UNSIGNED_SHORT, ctypes.c_void_p(18))
        gl.glDrawArrays(gl.GL_POINTS, 0, 9)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
        _arrays_off(gl)
        gl.glDeleteBuffers(2, [vbo, ibo])

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=500)


def test_buffer_sub_data_and_rebinding(diff):
    """glBufferSubData changes what is drawn; a pointer keeps the buffer bound at its call."""
    pos = POS.astype(np.float32)

    def scene(gl):
        ortho(gl)
        a, b = gl.glGenBuffers(2)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, a)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, pos, gl.GL_STATIC_DRAW)  # PyOpenGL's 3-arg form
        gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 8, (pos[1:3] * 0.5).astype(np.float32))
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, None)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, b)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, COL.nbytes // 2, COL.astype(np.float32),
                        gl.GL_STATIC_DRAW)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, None)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
        _arrays_on(gl)
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 9)
        _arrays_off(gl)
        gl.glDeleteBuffers(2, np.array([a, b], dtype=np.uint32))

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=800)


def test_client_array_queries(diff):
    def query(gl):
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 24, POS3.astype(np.float32))
        gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, np.zeros((9, 4), np.uint8))
        out = []
        for p in ("GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY",
                  "GL_TEXTURE_COORD_ARRAY"):
            out.append(gl.glIsEnabled(getattr(gl, p)))
        for p in ("GL_VERTEX_ARRAY_SIZE", "GL_VERTEX_ARRAY_TYPE", "GL_VERTEX_ARRAY_STRIDE",
                  "GL_COLOR_ARRAY_SIZE", "GL_COLOR_ARRAY_TYPE", "GL_COLOR_ARRAY_STRIDE",
                  "GL_NORMAL_ARRAY_TYPE", "GL_TEXTURE_COORD_ARRAY_SIZE",
                  "GL_ARRAY_BUFFER_BINDING", "GL_VERTEX_ARRAY"):
            out.append(gl.glGetIntegerv(getattr(gl, p)))
        buf = gl.glGenBuffers(1)
        out.append(bool(gl.glIsBuffer(buf)))  # a name only, until it is bound
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, buf)
        out.append(int(gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING)) == int(buf))
        out.append(bool(gl.glIsBuffer(buf)))
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
        gl.glDeleteBuffers(1, [buf])
        out.append(bool(gl.glIsBuffer(buf)))
        _arrays_off(gl)
        return out

    expected, actual = mesa_query(diff, query), glemu_query(diff, query)
    assert [int(v) for v in actual] == [int(v) for v in expected]
    assert [type(v) for v in actual[:14]] == [type(v) for v in expected[:14]]
    assert actual[-4:] == [False, True, True, False]
