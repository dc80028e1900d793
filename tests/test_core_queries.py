"""State queries and glReadPixels against Mesa through PyOpenGL: the same values, and the same
Python types, numpy dtypes and shapes as PyOpenGL returns (GL 2.1 chapter 6, section 4.3.2)."""
from __future__ import annotations

import numpy as np
import pytest
from core_support import glemu_query, mesa_query, ortho


def _setup(gl):
    """Some non-default state to read back."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-2.0, 1.5, -1.0, 3.0, -1.0, 5.0)
    gl.glPushMatrix()
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.25, 0.5, 0.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.1, -0.2, 0.3)
    gl.glRotatef(25.0, 0.3, 0.5, 0.8)
    gl.glScalef(1.5, 0.5, 2.0)
    gl.glPushMatrix()
    gl.glPushMatrix()
    gl.glViewport(3, 5, 40, 30)
    gl.glDepthRange(0.25, 0.75)
    gl.glColor4f(0.2, 0.4, 0.6, 0.8)
    gl.glNormal3f(0.0, 0.6, 0.8)
    gl.glTexCoord2f(0.5, 0.25)
    gl.glLineWidth(2.5)
    gl.glPointSize(3.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glCullFace(gl.GL_FRONT)
    gl.glFrontFace(gl.GL_CW)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
    gl.glDepthFunc(gl.GL_GEQUAL)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glClearColor(0.1, 0.2, 0.3, 0.4)
    gl.glClearDepth(0.6)
    gl.glColorMask(1, 0, 1, 0)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE)
    gl.glAlphaFunc(gl.GL_GREATER, 0.3)
    gl.glScissor(1, 2, 30, 40)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glStencilFunc(gl.GL_EQUAL, 3, 0x0F)
    gl.glListBase(7)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 8)  # (the reference context's own value varies)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)


def _cleanup(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPopMatrix()
    gl.glPopMatrix()


PNAMES = [
    "GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_TEXTURE_MATRIX",
    "GL_TRANSPOSE_MODELVIEW_MATRIX", "GL_TRANSPOSE_PROJECTION_MATRIX", "GL_VIEWPORT",
    "GL_DEPTH_RANGE", "GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS",
    "GL_MODELVIEW_STACK_DEPTH", "GL_PROJECTION_STACK_DEPTH", "GL_TEXTURE_STACK_DEPTH",
    "GL_MATRIX_MODE", "GL_MAX_MODELVIEW_STACK_DEPTH", "GL_MAX_PROJECTION_STACK_DEPTH",
    "GL_MAX_TEXTURE_STACK_DEPTH", "GL_MAX_ATTRIB_STACK_DEPTH", "GL_MAX_CLIENT_ATTRIB_STACK_DEPTH",
    "GL_MAX_LIGHTS", "GL_MAX_CLIP_PLANES", "GL_MAX_VIEWPORT_DIMS", "GL_MAX_LIST_NESTING",
    "GL_MAX_TEXTURE_SIZE", "GL_ALIASED_POINT_SIZE_RANGE", "GL_ALIASED_LINE_WIDTH_RANGE",
    "GL_SUBPIXEL_BITS", "GL_LINE_WIDTH", "GL_POINT_SIZE", "GL_DEPTH_TEST", "GL_CULL_FACE",
    "GL_CULL_FACE_MODE", "GL_FRONT_FACE", "GL_POLYGON_MODE", "GL_DEPTH_FUNC",
    "GL_DEPTH_WRITEMASK", "GL_COLOR_CLEAR_VALUE", "GL_DEPTH_CLEAR_VALUE", "GL_COLOR_WRITEMASK",
    "GL_BLEND_SRC", "GL_BLEND_DST", "GL_ALPHA_TEST_FUNC", "GL_ALPHA_TEST_REF",
    "GL_SCISSOR_BOX", "GL_SHADE_MODEL", "GL_STENCIL_FUNC", "GL_STENCIL_REF",
    "GL_STENCIL_VALUE_MASK", "GL_LIST_BASE", "GL_RED_BITS",
    "GL_DEPTH_BITS", "GL_STENCIL_BITS", "GL_RGBA_MODE", "GL_EDGE_FLAG",
    "GL_PACK_ALIGNMENT", "GL_UNPACK_ALIGNMENT", "GL_RENDER_MODE", "GL_LIGHTING",
]
#: Integer queries of matrices: section 6.1.2 rounds them to the nearest integer (they are not
#: colours); Mesa maps them to the integer range as it does colours, so glemu follows the spec.
SPEC_NOT_MESA = {("glGetIntegerv", p) for p in PNAMES if "MATRIX" in p}


def _read_all(gl, fn_name):
    fn = getattr(gl, fn_name)
    return {p: fn(getattr(gl, p)) for p in PNAMES}


@pytest.mark.parametrize("fn_name", ["glGetFloatv", "glGetDoublev", "glGetIntegerv",
                                     "glGetBooleanv"])
def test_get_values_types_and_shapes(diff, fn_name):
    def query(gl):
        _setup(gl)
        out = _read_all(gl, fn_name)
        _cleanup(gl)
        return out

    expected, actual = mesa_query(diff, query), glemu_query(diff, query)
    for p in PNAMES:
        e, a = expected[p], actual[p]
        assert type(a) is type(e), (p, type(a), type(e))
        assert np.shape(a) == np.shape(e), (p, np.shape(a), np.shape(e))
        assert np.asarray(a).dtype == np.asarray(e).dtype, p
        if (fn_name, p) in SPEC_NOT_MESA:
            m = np.asarray(actual[p])
            d = np.asarray(glemu_query(diff, lambda gl, p=p: (
                _setup(gl), gl.glGetDoublev(getattr(gl, p)), _cleanup(gl))[1]))
            ref = np.sign(d) * np.floor(np.abs(d) + 0.5)  # nearest, halves away from zero
            np.testing.assert_array_equal(m, ref.astype(np.int32), err_msg=p)
            continue
        if fn_name in ("glGetFloatv", "glGetDoublev"):
            np.testing.assert_allclose(a, e, rtol=2e-6, atol=2e-6, err_msg=p)
        elif fn_name == "glGetIntegerv" and p in ("GL_CURRENT_COLOR", "GL_CURRENT_NORMAL",
                                                   "GL_COLOR_CLEAR_VALUE",
                                                   "GL_DEPTH_CLEAR_VALUE", "GL_DEPTH_RANGE",
                                                   "GL_ALPHA_TEST_REF"):
            # colours map linearly to the integer range: one unit of float rounding apart
            np.testing.assert_allclose(np.asarray(a, np.float64), np.asarray(e, np.float64),
                                       atol=256, err_msg=p)
        else:
            np.testing.assert_array_equal(a, e, err_msg=p)


def test_is_enabled_and_get_boolean_of_capabilities(diff):
    caps = ["GL_DEPTH_TEST", "GL_CULL_FACE", "GL_BLEND", "GL_ALPHA_TEST", "GL_SCISSOR_TEST",
            "GL_STENCIL_TEST", "GL_LIGHTING", "GL_LIGHT0", "GL_LIGHT3", "GL_NORMALIZE",
            "GL_POLYGON_OFFSET_FILL", "GL_TEXTURE_2D", "GL_FOG", "GL_CLIP_PLANE2",
            "GL_COLOR_MATERIAL", "GL_DITHER", "GL_LINE_SMOOTH", "GL_POINT_SMOOTH",
            "GL_LINE_STIPPLE", "GL_COLOR_LOGIC_OP", "GL_VERTEX_ARRAY"]

    def query(gl):
        for c in ("GL_DEPTH_TEST", "GL_BLEND", "GL_LIGHT3", "GL_CLIP_PLANE2", "GL_FOG"):
            gl.glEnable(getattr(gl, c))
        gl.glDisable(gl.GL_DITHER)
        out = [(gl.glIsEnabled(getattr(gl, c)), gl.glGetBooleanv(getattr(gl, c))) for c in caps]
        for c in ("GL_DEPTH_TEST", "GL_BLEND", "GL_LIGHT3", "GL_CLIP_PLANE2", "GL_FOG"):
            gl.glDisable(getattr(gl, c))
        return out

    expected, actual = mesa_query(diff, query), glemu_query(diff, query)
    for c, (e, a) in zip(caps, zip(expected, actual)):
        assert a[0] == e[0] and type(a[0]) is type(e[0]), c
        assert a[1] == e[1] and type(a[1]) is type(e[1]), c


def test_current_values_after_immediate_mode(diff):
    """The last glColor / glNormal / glTexCoord inside glBegin/glEnd are current after."""
    def query(gl):
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(0.1, 0.2, 0.3)
        gl.glNormal3f(0.0, 1.0, 0.0)
        gl.glTexCoord2f(0.7, 0.9)
        gl.glVertex2f(0, 0)
        gl.glColor4ub(255, 128, 0, 64)
        gl.glVertex2f(1, 0)
        gl.glVertex2f(0, 1)
        gl.glEnd()
        return [np.array(gl.glGetFloatv(getattr(gl, p))) for p in (
            "GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS")]

    for e, a in zip(mesa_query(diff, query), glemu_query(diff, query)):
        np.testing.assert_allclose(a, e, rtol=1e-6)


def _picture(gl):
    ortho(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(1.0, 0.5, 0.25, 0.5)
    gl.glVertex3f(-0.9, -0.8, -0.5)
    gl.glColor4f(0.0, 1.0, 0.5, 1.0)
    gl.glVertex3f(0.8, -0.7, 0.3)
    gl.glColor4f(0.2, 0.3, 1.0, 0.75)
    gl.glVertex3f(0.1, 0.9, 0.9)
    gl.glEnd()


READS = [("GL_RGBA", "GL_UNSIGNED_BYTE"), ("GL_RGB", "GL_UNSIGNED_BYTE"),
         ("GL_RGBA", "GL_FLOAT"), ("GL_RGB", "GL_FLOAT"), ("GL_DEPTH_COMPONENT", "GL_FLOAT"),
         ("GL_DEPTH_COMPONENT", "GL_UNSIGNED_INT"), ("GL_RED", "GL_UNSIGNED_BYTE"),
         ("GL_ALPHA", "GL_FLOAT"), ("GL_BGRA", "GL_UNSIGNED_BYTE"),
         ("GL_RGBA", "GL_UNSIGNED_SHORT"), ("GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE"),
         ("GL_LUMINANCE", "GL_UNSIGNED_BYTE"), ("GL_LUMINANCE_ALPHA", "GL_FLOAT")]


@pytest.mark.parametrize("fmt,typ", READS)
def test_read_pixels(diff, fmt, typ):
    """glReadPixels returns what PyOpenGL returns: bytes for unsigned bytes, else an array
    shaped (width, height[, components]) - the rows bottom-up, the axes named the other way
    round, as PyOpenGL does."""
    def query(gl):
        gl.glClearStencil(5)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        _picture(gl)
        return gl.glReadPixels(7, 5, 41, 23, getattr(gl, fmt), getattr(gl, typ))

    e, a = mesa_query(diff, query), glemu_query(diff, query)
    assert type(a) is type(e)
    if isinstance(e, bytes):
        assert len(a) == len(e)
        e, a = np.frombuffer(e, np.uint8), np.frombuffer(a, np.uint8)
    assert a.shape == e.shape and a.dtype == e.dtype
    if typ == "GL_FLOAT":
        np.testing.assert_allclose(a, e, atol=1e-6)
    else:
        np.testing.assert_array_equal(a, e)
    assert len(np.unique(e)) > 1 or fmt == "GL_STENCIL_INDEX"


@pytest.mark.parametrize("form", ["glReadPixelsub", "glReadPixelsf"])
def test_typed_read_pixels(diff, form):
    def query(gl):
        _picture(gl)
        return getattr(gl, form)(0, 0, 64, 64, gl.GL_RGB)

    e, a = mesa_query(diff, query), glemu_query(diff, query)
    assert type(a) is type(e)
    if isinstance(e, bytes):
        assert a == e
    else:
        assert a.shape == e.shape and a.dtype == e.dtype
        np.testing.assert_allclose(a, e, atol=1e-6)


def test_read_pixels_sets_pack_alignment_like_pyopengl(diff):
    """PyOpenGL's glReadPixels sets GL_PACK_ALIGNMENT to 1 for its tightly packed result."""
    def query(gl):
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 4)
        before = int(gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT))
        data = gl.glReadPixels(0, 0, 5, 3, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
        return before, len(data), int(gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT))

    e, a = mesa_query(diff, query), glemu_query(diff, query)
    assert a == e == (4, 45, 1)
    assert glemu_query(diff, lambda gl: int(gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT))) == 4


def test_get_string(diff):
    def query(gl):
        return [gl.glGetString(getattr(gl, n)) for n in ("GL_VENDOR", "GL_RENDERER",
                                                         "GL_VERSION", "GL_EXTENSIONS")]

    e, a = mesa_query(diff, query), glemu_query(diff, query)
    assert [type(v) for v in a] == [type(v) for v in e] == [bytes] * 4
    major, minor = a[2].split(b" ")[0].split(b".")[:2]
    assert (int(major), int(minor)) >= (1, 1)
