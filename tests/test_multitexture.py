"""Multitexture (GL 1.3; GL 2.1 specification sections 2.7, 2.8, 2.10.2, 2.11, 3.8.13, 3.8.16,
6.1.2 and state tables 6.5 - 6.23) against Mesa: the texture environments of several units
chained in unit order, per-unit targets, texgen and texture matrices, the coordinate sets in
immediate mode (every glMultiTexCoord form), client arrays per unit, display lists, GLU and
GLUT shapes, glPushAttrib / glPopAttrib of each group, the queries and the errors.  Frames: 0
differing pixels (a pixel differs when a channel differs by more than 1), as in every
differential test."""
from __future__ import annotations

import numpy as np
import pytest
from OpenGL import GL as PGL
from OpenGL.error import GLError as PGLError
from OpenGL.raw.GL.VERSION import GL_1_3 as R13

import glemu.GL as EG
from glemu.error import GLError, NotEmulatedError
from core_support import glemu_query, mesa_query
from test_glut_shapes import glut  # noqa: F401 (freeglut on Mesa, a module fixture)
from test_select_feedback import _assert_feedback, _records

MODES = ["GL_MODULATE", "GL_DECAL", "GL_BLEND", "GL_REPLACE", "GL_ADD"]
FORMATS = ["GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_RGB", "GL_RGBA"]
_CHECKER = (np.indices((8, 8)).sum(0) % 2).astype(np.float64)
_RAMP = np.linspace(0.0, 1.0, 8)


def _image(fmt: str, seed: int) -> np.ndarray:
    """An 8x8 image of ``fmt``'s components (uint8), different per ``seed``."""
    comps = {"GL_ALPHA": 1, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2, "GL_INTENSITY": 1,
             "GL_RGB": 3, "GL_RGBA": 4}[fmt]
    layers = [0.15 + 0.7 * _CHECKER, _RAMP[None, :] * np.ones((8, 1)),
              _RAMP[:, None] * np.ones((1, 8)), 0.3 + 0.6 * (1.0 - _CHECKER)]
    layers = layers[seed % 4:] + layers[:seed % 4]
    return np.rint(np.stack(layers[:comps], -1) * 255).astype(np.uint8)


def _ortho(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)


def _texture(gl, unit: int, fmt: str = "GL_RGB", seed: int = 0, mode: str = "GL_MODULATE",
             env_color=(0.2, 0.9, 0.4, 0.5), target: str = "GL_TEXTURE_2D",
             filt: str = "GL_LINEAR", img=None):
    """A texture object of ``fmt`` on ``unit`` (``img``, or an 8x8 _image), enabled there,
    with the unit's environment."""
    gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
    tex = gl.glGenTextures(1)
    tgt = getattr(gl, target)
    gl.glBindTexture(tgt, tex)
    img = _image(fmt, seed) if img is None else img
    f = getattr(gl, fmt)
    pf = gl.GL_LUMINANCE if fmt == "GL_INTENSITY" else f  # (no GL_INTENSITY pixel format)
    h, w = img.shape[:2]
    if target == "GL_TEXTURE_1D":
        gl.glTexImage1D(tgt, 0, f, w, 0, pf, gl.GL_UNSIGNED_BYTE, img[3])
    else:
        gl.glTexImage2D(tgt, 0, f, w, h, 0, pf, gl.GL_UNSIGNED_BYTE, img)
    gl.glTexParameteri(tgt, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, filt))
    gl.glTexParameteri(tgt, gl.GL_TEXTURE_MAG_FILTER,
                       gl.GL_NEAREST if filt == "GL_NEAREST" else gl.GL_LINEAR)
    gl.glEnable(tgt)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, mode))
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, env_color)
    return tex


#: a quad's corners: (s, t) of set 0, window x, y
_CORNERS = ((0.0, 0.0, -0.9, -0.9), (1.0, 0.0, 0.9, -0.85), (1.0, 1.0, 0.85, 0.9),
            (0.0, 1.0, -0.9, 0.9))


def _set_coords(s: float, t: float):
    """Each unit's coordinates at a corner: different per unit (rotated, scaled)."""
    return [(s, t), (t * 0.8 + 0.1, s * 1.3), (1.0 - s, t * 2.0), (s * 0.5, 1.0 - t)] * 2


def _quad(gl, units: int, colors: bool = True):
    gl.glBegin(gl.GL_QUADS)
    for s, t, x, y in _CORNERS:
        for u, (a, b) in enumerate(_set_coords(s, t)[:units]):
            gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + u, a, b)
        if colors:
            gl.glColor4f(0.9, 0.6 + 0.3 * s, 0.3 + 0.5 * t, 0.4 + 0.5 * s)
        gl.glVertex2f(x, y)
    gl.glEnd()


def _two_units(gl, mode0, mode1, fmt0, fmt1):
    _ortho(gl)
    _texture(gl, 0, fmt0, 0, mode0, (0.8, 0.1, 0.3, 0.7))
    _texture(gl, 1, fmt1, 1, mode1, (0.2, 0.9, 0.4, 0.5))
    _quad(gl, 2)


@pytest.mark.parametrize("fmt1", FORMATS)
@pytest.mark.parametrize("mode1", MODES)
@pytest.mark.parametrize("mode0", MODES)
def test_two_units_each_mode_pair_and_format(diff, mode0, mode1, fmt1):
    """Unit 1's function applied to unit 0's result (section 3.8.13), for every pair of
    modes, unit 1 of each base format (unit 0 RGBA, whose alpha every mode treats apart)."""
    diff.compare(lambda gl: _two_units(gl, mode0, mode1, "GL_RGBA", fmt1)).assert_close(
        max_pixels=0, min_drawn=2500)


@pytest.mark.parametrize("fmt0", FORMATS)
@pytest.mark.parametrize("mode0", MODES)
def test_unit0_formats_under_a_blending_unit1(diff, mode0, fmt0):
    """Each format on unit 0, under unit 1's GL_BLEND (which reads the previous colour in
    every channel)."""
    diff.compare(lambda gl: _two_units(gl, mode0, "GL_BLEND", fmt0, "GL_RGB")).assert_close(
        max_pixels=0, min_drawn=2500)


@pytest.mark.parametrize("units", [3, 4, 8])
def test_more_units_chained_in_order(diff, units):
    """Three, four and all eight units, each its own mode, format and environment colour:
    each unit's result is the next one's previous colour."""
    def scene(gl):
        _ortho(gl)
        for u in range(units):
            _texture(gl, u, FORMATS[(u * 5 + 1) % 6], u, MODES[(u * 3 + 1) % 5],
                     (0.1 * u, 0.9 - 0.1 * u, 0.5, 0.3 + 0.05 * u))
        _quad(gl, units)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


def test_order_matters(diff):
    """REPLACE on unit 0, ADD on unit 1 differs from the reverse: the chain's order shows in
    the frame (a variant chaining the units in another order fails the tests above)."""
    a = diff.glemu_frame(lambda gl: _two_units(gl, "GL_REPLACE", "GL_ADD", "GL_RGB", "GL_RGB"))
    b = diff.glemu_frame(lambda gl: _two_units(gl, "GL_ADD", "GL_REPLACE", "GL_RGB", "GL_RGB"))
    assert np.abs(a.astype(int) - b.astype(int)).max() > 50


def test_disabled_unit_between_enabled_ones(diff):
    """Units 0 and 2 texturing, unit 1 (with a texture bound) disabled: it passes the colour
    on unchanged."""
    def scene(gl):
        _ortho(gl)
        _texture(gl, 0, "GL_RGB", 0)
        _texture(gl, 1, "GL_RGB", 1, "GL_REPLACE")
        gl.glDisable(gl.GL_TEXTURE_2D)
        _texture(gl, 2, "GL_LUMINANCE", 2, "GL_ADD")
        _quad(gl, 3)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


def test_incomplete_texture_disables_its_unit(diff):
    """Section 3.8.10: unit 1's mipmapping filter with only level 0 makes it incomplete; the
    unit behaves as disabled."""
    def scene(gl):
        _ortho(gl)
        _texture(gl, 0, "GL_RGB", 0)
        _texture(gl, 1, "GL_RGB", 1, "GL_REPLACE")
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
        _quad(gl, 2)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


def test_lightmap(diff96):
    """The classic lightmap: a lit, repeating base texture (unit 0) times a luminance light
    texture (unit 1) stretched once over the quad; different coordinates per set."""
    def scene(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -2.5)
        gl.glRotatef(-55.0, 1.0, 0.0, 0.0)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 0.0))
        base = _texture(gl, 0, "GL_RGB", 0, filt="GL_LINEAR_MIPMAP_LINEAR")
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                        _image("GL_RGB", 0))
        assert base
        light = np.zeros((16, 16), np.uint8)
        yy, xx = np.mgrid[0:16, 0:16]
        light[...] = np.clip(255 - 18 * np.hypot(xx - 6, yy - 9), 40, 255).astype(np.uint8)
        _texture(gl, 1, "GL_LUMINANCE", img=light)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glBegin(gl.GL_QUADS)
        for s, t, x, y in _CORNERS:
            gl.glMultiTexCoord2f(gl.GL_TEXTURE0, 4.0 * s, 4.0 * t)
            gl.glMultiTexCoord2f(gl.GL_TEXTURE1, s, t)
            gl.glVertex2f(x, y)
        gl.glEnd()

    diff96.compare(scene).assert_close(max_pixels=0, min_drawn=2000)


# -- texgen and texture matrices per unit ----------------------------------------------------------
@pytest.mark.parametrize("mode", ["GL_SPHERE_MAP", "GL_OBJECT_LINEAR", "GL_EYE_LINEAR",
                                  "GL_REFLECTION_MAP", "GL_NORMAL_MAP"])
def test_unit1_texgen_and_its_texture_matrix(diff, mode):
    """Unit 1 generates its coordinates and has a texture matrix of its own; unit 0 reads its
    own coordinates through another matrix (neither unit's texgen or matrix leaks into the
    other's)."""
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPerspective(50.0, 1.0, 0.5, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -3.0)
        gl.glRotatef(25.0, 1.0, 0.4, 0.0)
        _texture(gl, 0, "GL_RGB", 0)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glScalef(2.0, 3.0, 1.0)
        _texture(gl, 1, "GL_RGBA", 1, "GL_DECAL")
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glRotatef(30.0, 0.0, 0.0, 1.0)
        gl.glTranslatef(0.2, 0.1, 0.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        m = getattr(gl, mode)
        for coord, gen in (("S", "GL_TEXTURE_GEN_S"), ("T", "GL_TEXTURE_GEN_T")):
            c = getattr(gl, "GL_" + coord)
            gl.glTexGeni(c, gl.GL_TEXTURE_GEN_MODE, m)
            gl.glTexGenfv(c, gl.GL_OBJECT_PLANE, (0.7, 0.2, 0.1, 0.5) if coord == "S"
                          else (0.1, 0.8, -0.3, 0.2))
            gl.glTexGenfv(c, gl.GL_EYE_PLANE, (0.4, -0.2, 0.3, 0.6) if coord == "S"
                          else (-0.2, 0.6, 0.1, 0.3))
            gl.glEnable(getattr(gl, gen))
        q = glu.gluNewQuadric()
        glu.gluQuadricTexture(q, gl.GL_TRUE)
        gl.glColor3f(0.9, 0.8, 0.7)
        glu.gluSphere(q, 1.0, 24, 12)
        glu.gluDeleteQuadric(q)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1500)


def test_1d_on_one_unit_2d_on_another_and_precedence_per_unit(diff):
    """Unit 0 has GL_TEXTURE_1D, unit 1 both targets enabled (its 2D texture takes precedence,
    section 3.8.16), unit 2 only 1D while unit 0's 2D binding is unused."""
    def scene(gl):
        _ortho(gl)
        _texture(gl, 0, "GL_RGB", 0, target="GL_TEXTURE_1D")
        _texture(gl, 1, "GL_LUMINANCE", 3, "GL_MODULATE", target="GL_TEXTURE_1D")
        _texture(gl, 1, "GL_RGBA", 1, "GL_DECAL")
        _texture(gl, 2, "GL_RGB", 2, "GL_ADD", target="GL_TEXTURE_1D")
        _quad(gl, 3)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


def test_one_object_on_two_units(diff):
    """Texture objects are shared: one object bound on units 0 and 1, read with different
    coordinates; a parameter change through unit 1 shows on unit 0 too."""
    def scene(gl):
        _ortho(gl)
        tex = _texture(gl, 0, "GL_RGB", 0)
        gl.glActiveTexture(gl.GL_TEXTURE1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_ADD)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        _quad(gl, 2)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


# -- immediate mode: every glMultiTexCoord form ---------------------------------------------------
@pytest.mark.parametrize("vector", [False, True])
@pytest.mark.parametrize("type_", ["s", "i", "f", "d"])
@pytest.mark.parametrize("size", [1, 2, 3, 4])
def test_multitexcoord_forms(diff, size, type_, vector):
    """glMultiTexCoord{1234}{sifd}[v] on unit 1: integer coordinates (scaled by unit 1's
    texture matrix), r and q given or defaulted (q divides s and t)."""
    def scene(gl):
        _ortho(gl)
        _texture(gl, 0, "GL_RGB", 0)
        _texture(gl, 1, "GL_RGB", 1, "GL_BLEND")
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glScalef(0.25, 0.25, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        fn = getattr(gl, f"glMultiTexCoord{size}{type_}{'v' if vector else ''}")
        gl.glBegin(gl.GL_QUADS)
        for k, (s, t, x, y) in enumerate(_CORNERS):
            values = [int(4 * s) + k, int(3 * t) + 1, 2, 1 + (k % 2)][:size]
            gl.glMultiTexCoord2f(gl.GL_TEXTURE0, s, t)
            if vector:
                fn(gl.GL_TEXTURE1, values)
            else:
                fn(gl.GL_TEXTURE1, *values)
            gl.glVertex2f(x, y)
        gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


def test_current_coordinates_outside_begin_end_and_between_blocks(diff):
    """Unit 1's coordinates set before glBegin (constant over the first quad), then changed
    between two blocks of one batch and inside the second."""
    def scene(gl):
        _ortho(gl)
        _texture(gl, 0, "GL_RGB", 0)
        _texture(gl, 1, "GL_RGB", 1, "GL_ADD")
        gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.3, 0.6)
        for k, (x0, x1) in enumerate(((-0.9, -0.1), (0.1, 0.9))):
            gl.glBegin(gl.GL_QUADS)
            for s, t, _x, y in _CORNERS:
                gl.glTexCoord2f(s, t)
                if k == 1 and s > 0.5:
                    gl.glMultiTexCoord2f(gl.GL_TEXTURE1, s * 0.9, t * 0.2)
                gl.glVertex2f(x0 if s < 0.5 else x1, y)
            gl.glEnd()
            gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.8, 0.1)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2000)


# -- client arrays per unit -------------------------------------------------------------------------
_POS = np.array([(x, y) for _s, _t, x, y in _CORNERS], np.float32)
_TC0 = np.array([(s, t) for s, t, _x, _y in _CORNERS], np.float32)
_TC1 = np.array([_set_coords(s, t)[1] for s, t, _x, _y in _CORNERS], np.float32)


def _array_units(gl):
    _ortho(gl)
    _texture(gl, 0, "GL_RGB", 0)
    _texture(gl, 1, "GL_RGBA", 1, "GL_DECAL")
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, _POS)
    gl.glClientActiveTexture(gl.GL_TEXTURE1)
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, _TC1)
    gl.glClientActiveTexture(gl.GL_TEXTURE0)
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, _TC0)


@pytest.mark.parametrize("draw", ["arrays", "elements", "range", "array_element"])
def test_client_arrays_per_unit(diff, draw):
    def scene(gl):
        _array_units(gl)
        idx = np.array([0, 1, 2, 0, 2, 3], np.uint16)
        if draw == "arrays":
            gl.glDrawArrays(gl.GL_QUADS, 0, 4)
        elif draw == "elements":
            gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_SHORT, idx)
        elif draw == "range":
            gl.glDrawRangeElements(gl.GL_TRIANGLES, 0, 3, 6, gl.GL_UNSIGNED_SHORT, idx)
        else:
            gl.glBegin(gl.GL_TRIANGLES)
            for i in idx:
                gl.glArrayElement(int(i))
            gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


def test_client_array_on_unit1_only_with_current_set0(diff):
    """Unit 1 from an array, unit 0 from its current coordinates (disabled array), and the
    array of unit 1 drawn again after its data changed in place."""
    def scene(gl):
        _array_units(gl)
        gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)  # set 0's (client-active)
        gl.glMultiTexCoord2f(gl.GL_TEXTURE0, 0.4, 0.7)
        data = _TC1.copy()
        gl.glClientActiveTexture(gl.GL_TEXTURE1)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, data)
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 4)
        data[:, 0] += 0.5
        gl.glTranslatef(0.05, 0.0, 0.0)
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 4)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


def test_set1_current_value_with_arrays_of_set0(diff):
    """Only set 0 has an array; unit 1 reads its current coordinates (constant)."""
    def scene(gl):
        _array_units(gl)
        gl.glClientActiveTexture(gl.GL_TEXTURE1)
        gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.6, 0.3)
        gl.glDrawArrays(gl.GL_QUADS, 0, 4)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


def test_interleaved_arrays_set_the_client_active_unit(diff):
    """glInterleavedArrays(GL_T2F_V3F) with unit 1 client-active: the coordinates go to set
    1; set 0 keeps its own array."""
    def scene(gl):
        _array_units(gl)
        block = np.hstack((_TC1[::-1].copy(), _POS, np.zeros((4, 1), np.float32)))
        gl.glClientActiveTexture(gl.GL_TEXTURE1)
        gl.glInterleavedArrays(gl.GL_T2F_V3F, 0, np.ascontiguousarray(block, np.float32))
        gl.glClientActiveTexture(gl.GL_TEXTURE0)
        gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glDrawArrays(gl.GL_QUADS, 0, 4)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


# -- display lists -------------------------------------------------------------------------------------
def test_display_list_with_active_texture_inside(diff):
    """A list that switches units (glActiveTexture is compiled), binds and configures unit 1,
    and draws with glMultiTexCoord; called twice under different modelviews."""
    def scene(gl):
        _ortho(gl)
        _texture(gl, 0, "GL_RGB", 0)
        tex1 = _texture(gl, 1, "GL_RGBA", 1, "GL_REPLACE")
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glActiveTexture(gl.GL_TEXTURE1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex1)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glTranslatef(0.25, 0.0, 0.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glScalef(0.5, 0.5, 1.0)
        _quad(gl, 2)
        gl.glEndList()
        assert gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE) == gl.GL_TEXTURE0
        gl.glPushMatrix()
        gl.glTranslatef(-0.45, -0.45, 0.0)
        gl.glCallList(lst)
        gl.glPopMatrix()
        gl.glTranslatef(0.45, 0.45, 0.0)
        gl.glCallList(lst)
        gl.glDeleteLists(lst, 1)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1500)


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
def test_display_list_inherits_unit1_coordinates(diff, mode):
    """A list whose first vertices set no unit-1 coordinates (inherited from the current ones
    at execution), then some that do (the last stays current after the call); and a list of
    set-0 coordinates only, called under two different current unit-1 coordinates."""
    def scene(gl):
        _ortho(gl)
        _texture(gl, 0, "GL_RGB", 0)
        _texture(gl, 1, "GL_RGB", 1, "GL_ADD")
        a = gl.glGenLists(2)
        b = a + 1
        gl.glNewList(a, getattr(gl, mode))
        gl.glBegin(gl.GL_TRIANGLES)
        for k, (s, t, x, y) in enumerate(_CORNERS[:3]):
            gl.glTexCoord2f(s, t)
            if k == 2:
                gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.9, 0.2)
            gl.glVertex2f(x * 0.45 - 0.5, y * 0.45 - 0.5)
        gl.glEnd()
        gl.glEndList()
        gl.glNewList(b, gl.GL_COMPILE)
        gl.glBegin(gl.GL_QUADS)
        for s, t, x, y in _CORNERS:
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(x * 0.45 + 0.5, y * 0.45 - 0.5)
        gl.glEnd()
        gl.glEndList()
        gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.1, 0.7)
        gl.glCallList(a)
        gl.glCallList(b)  # unit 1 at (0.9, 0.2), left current by list a
        gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.5, 0.5)
        gl.glTranslatef(0.0, 0.95, 0.0)
        gl.glCallList(a)
        gl.glCallList(b)
        gl.glDeleteLists(a, 2)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1500)


def test_client_active_texture_is_not_compiled(diff):
    """glClientActiveTexture inside glNewList runs at once and is not in the list (client
    state, section 5.4); glActiveTexture is compiled and runs when the list is called."""
    def fn(gl):
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glClientActiveTexture(gl.GL_TEXTURE1)
        gl.glActiveTexture(gl.GL_TEXTURE2)
        gl.glEndList()
        out = [int(gl.glGetIntegerv(gl.GL_CLIENT_ACTIVE_TEXTURE)),
               int(gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE))]
        gl.glClientActiveTexture(gl.GL_TEXTURE0)
        gl.glCallList(lst)
        out += [int(gl.glGetIntegerv(gl.GL_CLIENT_ACTIVE_TEXTURE)),
                int(gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE))]
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glDeleteLists(lst, 1)
        return out

    t0 = int(PGL.GL_TEXTURE0)
    assert glemu_query(diff, fn) == _on_mesa(diff, fn) == [t0 + 1, t0, t0, t0 + 2]


def test_display_list_of_arrays_per_unit(diff):
    """glDrawArrays compiled into a list: each set's array dereferenced at compile time."""
    def scene(gl):
        _array_units(gl)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 4)
        gl.glEndList()
        gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glCallList(lst)
        gl.glDeleteLists(lst, 1)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)


# -- GLU quadrics, GLUT shapes, raster positions -------------------------------------------------------
def _shape_scene(gl, glu, draw):
    """GLU quadrics and GLUT shapes generate coordinates of set 0 only: unit 1 reads its
    current coordinates (constant), unit 2's generated ones vary over the shape."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    glu.gluPerspective(50.0, 1.0, 0.5, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.0, 0.0, -3.0)
    gl.glRotatef(30.0, 1.0, 0.5, 0.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _texture(gl, 0, "GL_RGB", 0)
    _texture(gl, 1, "GL_LUMINANCE", 2, "GL_ADD")
    gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.3, 0.8)
    _texture(gl, 2, "GL_RGB", 3, "GL_MODULATE")
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    draw()


@pytest.mark.parametrize("shape", ["sphere", "cylinder", "disk"])
def test_quadrics_with_several_units(diff, shape):
    def scene(gl, glu):
        def draw():
            q = glu.gluNewQuadric()
            glu.gluQuadricTexture(q, gl.GL_TRUE)
            if shape == "sphere":
                glu.gluSphere(q, 1.0, 20, 10)
            elif shape == "cylinder":
                glu.gluCylinder(q, 0.8, 0.4, 1.2, 16, 4)
            else:
                glu.gluDisk(q, 0.2, 1.0, 16, 3)
            glu.gluDeleteQuadric(q)
        _shape_scene(gl, glu, draw)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=500)


@pytest.mark.oracle
@pytest.mark.window
@pytest.mark.parametrize("shape", ["glutSolidTeapot", "glutSolidCube", "glutSolidSphere"])
def test_glut_shapes_with_several_units(diff, glut, shape):
    """Against freeglut on Mesa (tests/test_glut_shapes.py's fixture)."""
    from glemu import GLUT as EGLUT

    args = {"glutSolidSphere": (0.9, 16, 8)}.get(shape, (1.0,))

    def scene(gl, glu):
        shapes = EGLUT if gl is EG else glut
        _shape_scene(gl, glu, lambda: getattr(shapes, shape)(*args))

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=500)


def test_raster_position_coordinates_per_unit(diff):
    """glRasterPos: each unit's coordinates generated and transformed by its own matrix
    (section 2.13); GL_CURRENT_RASTER_TEXTURE_COORDS is the active unit's.  (Not drawn: a
    textured glBitmap differs from Mesa's with one unit already, whose bitmap fragments read
    texel (0, 0) rather than the raster coordinates.)"""
    def fn(gl):
        _texture(gl, 0, "GL_RGB", 0)
        _texture(gl, 1, "GL_RGB", 1, "GL_ADD")
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glScalef(0.5, 2.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glTexGenfv(gl.GL_T, gl.GL_OBJECT_PLANE, (0.5, 0.25, 0.0, 0.125))
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        gl.glMultiTexCoord4f(gl.GL_TEXTURE1, 0.3, 0.4, 0.5, 1.0)
        gl.glMultiTexCoord4f(gl.GL_TEXTURE0, 0.6, 0.2, 0.0, 1.0)
        gl.glMultiTexCoord4f(gl.GL_TEXTURE2, 0.7, 0.1, 0.2, 2.0)
        gl.glRasterPos2f(-0.5, 0.25)
        out = []
        for unit in (1, 0, 2):
            gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
            out.append(np.ravel(gl.glGetFloatv(gl.GL_CURRENT_RASTER_TEXTURE_COORDS)).tolist())
        gl.glWindowPos2i(3, 4)  # glWindowPos: the current coordinates, untransformed
        out.append(np.ravel(gl.glGetFloatv(gl.GL_CURRENT_RASTER_TEXTURE_COORDS)).tolist())
        gl.glActiveTexture(gl.GL_TEXTURE1)
        out.append(np.ravel(gl.glGetFloatv(gl.GL_CURRENT_RASTER_TEXTURE_COORDS)).tolist())
        return out

    mesa, ours = _on_mesa(diff, fn), glemu_query(diff, fn)
    np.testing.assert_allclose(np.array(ours), np.array(mesa), rtol=0, atol=1e-6)
    np.testing.assert_allclose(ours[0], (0.15, 2 * (0.5 * -0.5 + 0.25 * 0.25 + 0.125), 0.5, 1),
                               atol=1e-6)


def _on_mesa(diff, fn):
    """``fn(OpenGL.GL)`` on Mesa for queries (core_support.mesa_query), then every unit's
    texture matrix and current coordinates back to the initial ones (no attribute group holds
    them)."""
    def run(gl):
        try:
            return fn(gl)
        finally:
            for unit in range(8):
                gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
                gl.glMatrixMode(gl.GL_TEXTURE)
                while gl.glGetIntegerv(gl.GL_TEXTURE_STACK_DEPTH) > 1:
                    gl.glPopMatrix()
                gl.glLoadIdentity()
                gl.glMultiTexCoord4f(gl.GL_TEXTURE0 + unit, 0.0, 0.0, 0.0, 1.0)
            gl.glActiveTexture(gl.GL_TEXTURE0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
    return mesa_query(diff, run)


def test_feedback_reports_unit0_coordinates(diff):
    """GL_FEEDBACK (section 5.3) reports set 0's coordinates (through unit 0's matrix), whatever
    the other units hold."""
    def fn(gl):
        _texture(gl, 0, "GL_RGB", 0)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glScalef(2.0, 0.5, 1.0)
        _texture(gl, 1, "GL_RGB", 1)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glTranslatef(5.0, 5.0, 0.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glFeedbackBuffer(4096, gl.GL_4D_COLOR_TEXTURE)
        gl.glRenderMode(gl.GL_FEEDBACK)
        _quad(gl, 2)
        return _records(gl.glRenderMode(gl.GL_RENDER))

    e = _on_mesa(diff, fn)
    a = glemu_query(diff, fn)
    _assert_feedback(a, e, "GL_4D_COLOR_TEXTURE")
    assert len(e) == 2


# -- push / pop -----------------------------------------------------------------------------------------
def _state_after(gl, setup_push, bits):
    """The frame-independent per-unit state after glPushAttrib(bits), changes, glPopAttrib."""
    out = []
    for u in range(3):
        gl.glActiveTexture(gl.GL_TEXTURE0 + u)
        out += [int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)) != 0,
                bool(gl.glIsEnabled(gl.GL_TEXTURE_2D)), bool(gl.glIsEnabled(gl.GL_TEXTURE_GEN_S)),
                int(gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE)),
                tuple(np.round(np.ravel(gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV,
                                                          gl.GL_TEXTURE_ENV_COLOR)), 4)),
                int(gl.glGetTexGeniv(gl.GL_S, gl.GL_TEXTURE_GEN_MODE)),
                tuple(np.round(np.ravel(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)), 4)),
                tuple(np.round(np.ravel(gl.glGetFloatv(gl.GL_TEXTURE_MATRIX)), 4))]
    gl.glActiveTexture(gl.GL_TEXTURE0)
    return out


@pytest.mark.parametrize("bit", ["GL_TEXTURE_BIT", "GL_ENABLE_BIT", "GL_TRANSFORM_BIT",
                                 "GL_CURRENT_BIT"])
def test_push_pop_restores_every_unit(diff, bit):
    """Each group saves every unit's part (Tables 6.5, 6.19 - 6.22): unit 2's changes made while
    unit 1 was active are undone as unit 1's are; the active unit comes back with
    GL_TEXTURE_BIT; what the group does not hold (texture matrices) stays changed."""
    results = {}

    def scene(gl):
        _ortho(gl)
        _texture(gl, 0, "GL_RGB", 0)
        _texture(gl, 1, "GL_RGB", 1, "GL_BLEND")
        tex2 = _texture(gl, 2, "GL_LUMINANCE", 2, "GL_ADD")
        gl.glActiveTexture(gl.GL_TEXTURE1)
        gl.glPushAttrib(getattr(gl, bit))
        for u in (1, 2):
            gl.glActiveTexture(gl.GL_TEXTURE0 + u)
            gl.glDisable(gl.GL_TEXTURE_2D) if u == 1 else gl.glBindTexture(gl.GL_TEXTURE_2D, 0)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
            gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (1.0, 0.0, 1.0, 1.0))
            gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
            gl.glEnable(gl.GL_TEXTURE_GEN_S)
            gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + u, 0.25 * u, 0.5)
            gl.glMatrixMode(gl.GL_TEXTURE)
            gl.glRotatef(10.0 * u, 0.0, 0.0, 1.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glPopAttrib()
        active = int(gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE))
        results[gl is EG] = [active] + _state_after(gl, None, bit)
        assert tex2
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glDisable(gl.GL_TEXTURE_GEN_S)
        for u in (1, 2):
            gl.glActiveTexture(gl.GL_TEXTURE0 + u)
            gl.glDisable(gl.GL_TEXTURE_GEN_S)
        _quad(gl, 3, colors=False)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)
    ours, mesa = results[True], results[False]
    if bit == "GL_CURRENT_BIT":
        # Mesa 22.3's glPopAttrib(GL_CURRENT_BIT) leaves sets 1 and 2 as changed (README,
        # deliberate differences); glemu restores every set (Table 6.5).
        for u in range(3):
            k = 1 + 8 * u + 6
            assert ours[k] == (0.0, 0.0, 0.0, 1.0)
            assert mesa[k] == ((0.25 * u, 0.5, 0.0, 1.0) if u else (0.0, 0.0, 0.0, 1.0))
            ours[k] = mesa[k] = None
    assert ours == mesa


def test_push_pop_client_vertex_array_bit(diff):
    """GL_CLIENT_VERTEX_ARRAY_BIT saves every set's array and the client-active unit."""
    results = {}

    def scene(gl):
        _array_units(gl)
        gl.glClientActiveTexture(gl.GL_TEXTURE1)
        gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
        gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glClientActiveTexture(gl.GL_TEXTURE0)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, _TC1)
        gl.glPopClientAttrib()
        results[gl is EG] = (int(gl.glGetIntegerv(gl.GL_CLIENT_ACTIVE_TEXTURE)),
                             bool(gl.glIsEnabled(gl.GL_TEXTURE_COORD_ARRAY)))
        gl.glDrawArrays(gl.GL_QUADS, 0, 4)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2500)
    assert results[True] == results[False] == (int(PGL.GL_TEXTURE1), True)


# -- queries --------------------------------------------------------------------------------------------
def _queries(gl):
    """What glGet reports per unit after configuring three units, on either implementation."""
    _texture(gl, 0, "GL_RGB", 0)
    _texture(gl, 1, "GL_RGB", 1, "GL_DECAL", (0.1, 0.2, 0.3, 0.4))
    _texture(gl, 2, "GL_RGB", 2, "GL_ADD", target="GL_TEXTURE_1D")
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glTexGenfv(gl.GL_T, gl.GL_OBJECT_PLANE, (1.0, 2.0, 3.0, 4.0))
    gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(1.0, 2.0, 3.0)
    gl.glPushMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glMultiTexCoord3f(gl.GL_TEXTURE1, 0.1, 0.2, 0.3)
    gl.glMultiTexCoord1i(gl.GL_TEXTURE2, 7)
    for u in (0, 1, 3):  # (Mesa's glPopClientAttrib leaves set 0's array size as an earlier
        # test made it)
        gl.glClientActiveTexture(gl.GL_TEXTURE0 + u)
        gl.glTexCoordPointer(4 - u // 3, gl.GL_FLOAT, 0, np.zeros(16, np.float32))
    gl.glClientActiveTexture(gl.GL_TEXTURE2)
    gl.glTexCoordPointer(3, gl.GL_SHORT, 12, np.zeros(30, np.int16))
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    out = [int(gl.glGetIntegerv(n)) for n in (gl.GL_ACTIVE_TEXTURE, gl.GL_CLIENT_ACTIVE_TEXTURE,
                                              gl.GL_MAX_TEXTURE_UNITS, gl.GL_MAX_TEXTURE_COORDS,
                                              gl.GL_MAX_TEXTURE_STACK_DEPTH)]
    for u in range(4):
        gl.glActiveTexture(gl.GL_TEXTURE0 + u)
        gl.glClientActiveTexture(gl.GL_TEXTURE0 + u)
        out.append([int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)) > 0,
                    int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_1D)) > 0,
                    bool(gl.glIsEnabled(gl.GL_TEXTURE_2D)), bool(gl.glIsEnabled(gl.GL_TEXTURE_1D)),
                    bool(gl.glGetBooleanv(gl.GL_TEXTURE_GEN_T)),
                    int(gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE)),
                    np.round(np.ravel(gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV,
                                                       gl.GL_TEXTURE_ENV_COLOR)), 5).tolist(),
                    np.ravel(gl.glGetTexGenfv(gl.GL_T, gl.GL_OBJECT_PLANE)).tolist(),
                    int(gl.glGetTexGeniv(gl.GL_T, gl.GL_TEXTURE_GEN_MODE)),
                    np.round(np.ravel(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)), 5).tolist(),
                    np.ravel(gl.glGetDoublev(gl.GL_TEXTURE_MATRIX)).tolist(),
                    np.ravel(gl.glGetFloatv(gl.GL_TRANSPOSE_TEXTURE_MATRIX)).tolist(),
                    int(gl.glGetIntegerv(gl.GL_TEXTURE_STACK_DEPTH)),
                    bool(gl.glIsEnabled(gl.GL_TEXTURE_COORD_ARRAY)),
                    int(gl.glGetIntegerv(gl.GL_TEXTURE_COORD_ARRAY_SIZE)),
                    int(gl.glGetIntegerv(gl.GL_TEXTURE_COORD_ARRAY_TYPE)),
                    int(gl.glGetIntegerv(gl.GL_TEXTURE_COORD_ARRAY_STRIDE))])
    return out


def test_queries_per_unit(diff):
    results = {}

    def scene(gl):
        results[gl is EG] = _queries(gl)

    _on_mesa(diff, scene)
    glemu_query(diff, scene)
    mesa, ours = results[False], results[True]
    # Mesa's GL_TRANSPOSE_TEXTURE_MATRIX is unit 0's whatever the active unit (README,
    # deliberate differences): glemu's is the active unit's, as GL_TEXTURE_MATRIX is.
    for u in range(4):
        assert mesa[5 + u][11] == mesa[5][10][0:16:4] + mesa[5][10][1:16:4] + \
            mesa[5][10][2:16:4] + mesa[5][10][3:16:4]
        tm = ours[5 + u][10]
        assert ours[5 + u][11] == tm[0:16:4] + tm[1:16:4] + tm[2:16:4] + tm[3:16:4]
        mesa[5 + u][11] = ours[5 + u][11] = None
    assert ours == mesa
    assert ours[:5] == [int(PGL.GL_TEXTURE1), int(PGL.GL_TEXTURE2), 8, 8, 10]
    assert ours[6][10][12:15] == [1.0, 2.0, 3.0] and ours[6][12] == 2


def test_extension_string_and_entry_points():
    assert b"GL_ARB_multitexture" in EG.glGetString(EG.GL_EXTENSIONS).split()
    for name in ("glActiveTexture", "glClientActiveTexture", "glMultiTexCoord2fv"):
        assert getattr(EG, name).__module__ == "glemu.GL._multitexture"
    # PyOpenGL's OpenGL.GL has no ARB-suffixed aliases, so neither has glemu.GL
    assert not hasattr(PGL, "glActiveTextureARB") and not hasattr(EG, "glActiveTextureARB")


def test_texture_stack_depth_per_unit(diff):
    """Each unit's texture stack is GL_MAX_TEXTURE_STACK_DEPTH deep on its own."""
    depth = int(PGL.GL_MAX_TEXTURE_STACK_DEPTH and 10)
    diff.glemu.reset()
    EG.glMatrixMode(EG.GL_TEXTURE)
    EG.glActiveTexture(EG.GL_TEXTURE1)
    for _ in range(depth - 1):
        EG.glPushMatrix()
    with pytest.raises(GLError) as e:
        EG.glPushMatrix()
    assert int(e.value.err) == int(EG.GL_STACK_OVERFLOW)
    EG.glActiveTexture(EG.GL_TEXTURE0)
    EG.glPushMatrix()  # unit 0's own stack has room
    assert int(EG.glGetIntegerv(EG.GL_TEXTURE_STACK_DEPTH)) == 2
    diff.glemu.reset()


# -- errors ---------------------------------------------------------------------------------------------
def _error(fn, gl, errors, check):
    """The error ``fn(gl)`` records: raised as ``errors`` or left for glGetError (``check``)."""
    try:
        fn(gl)
    except errors as e:
        return int(e.err)
    return int(check.glGetError())


def _glemu_error(fn):
    return _error(fn, EG, GLError, EG)


def _mesa_error(fn):
    """On Mesa through PyOpenGL's raw GL 1.3 entry points (glBegin / glEnd the checked ones)."""
    return _error(fn, R13, PGLError, PGL)


def _in_begin(call):
    def run(gl):
        (EG if gl is EG else PGL).glBegin(PGL.GL_POINTS)
        try:
            call(gl)
        finally:
            (EG if gl is EG else PGL).glEnd()
    return run


ERROR_CASES = {
    "active_0x1234": lambda gl: gl.glActiveTexture(0x1234),
    "active_below_texture0": lambda gl: gl.glActiveTexture(PGL.GL_TEXTURE0 - 1),
    "client_active_8": lambda gl: gl.glClientActiveTexture(PGL.GL_TEXTURE0 + 8),
    "client_active_0x1234": lambda gl: gl.glClientActiveTexture(0x1234),
    "active_in_begin": _in_begin(lambda gl: gl.glActiveTexture(PGL.GL_TEXTURE1)),
    "multitexcoord_in_begin_is_legal": _in_begin(
        lambda gl: gl.glMultiTexCoord2f(PGL.GL_TEXTURE1, 0.5, 0.5)),
    "active_7_is_legal": lambda gl: gl.glActiveTexture(PGL.GL_TEXTURE0 + 7),
    "client_active_in_begin": _in_begin(lambda gl: gl.glClientActiveTexture(PGL.GL_TEXTURE1)),
}


@pytest.mark.parametrize("case", sorted(ERROR_CASES))
def test_errors_as_mesa(diff, case):
    fn = ERROR_CASES[case]
    diff.mesa.make_current()
    while PGL.glGetError():
        pass
    mesa = _mesa_error(fn)
    R13.glActiveTexture(PGL.GL_TEXTURE0)
    R13.glMultiTexCoord4f(PGL.GL_TEXTURE1, 0.0, 0.0, 0.0, 1.0)
    R13.glClientActiveTexture(PGL.GL_TEXTURE0)
    diff.glemu.reset()
    ours = _glemu_error(fn)
    diff.glemu.reset()
    assert ours == mesa


def test_units_past_the_maximum(diff):
    """glActiveTexture(GL_TEXTURE8): INVALID_ENUM (glemu has 8 units and, emulating no
    shaders, 8 image units: the spec's bound); Mesa accepts it up to its 192 combined shader
    image units.  glMultiTexCoord of set 8: the spec leaves it undefined, Mesa applies it to set
    0, glemu reports INVALID_ENUM (README, deliberate differences)."""
    diff.mesa.make_current()
    while PGL.glGetError():
        pass
    assert _mesa_error(lambda gl: gl.glActiveTexture(PGL.GL_TEXTURE0 + 8)) == 0
    R13.glActiveTexture(PGL.GL_TEXTURE0)
    R13.glMultiTexCoord2f(PGL.GL_TEXTURE0 + 8, 0.5, 0.25)
    assert PGL.glGetError() == 0
    assert np.ravel(PGL.glGetFloatv(PGL.GL_CURRENT_TEXTURE_COORDS))[:2].tolist() == [0.5, 0.25]
    R13.glMultiTexCoord4f(PGL.GL_TEXTURE0, 0.0, 0.0, 0.0, 1.0)
    diff.glemu.reset()
    for fn in (lambda gl: gl.glActiveTexture(EG.GL_TEXTURE0 + 8),
               lambda gl: gl.glMultiTexCoord2f(EG.GL_TEXTURE0 + 8, 0.5, 0.25),
               _in_begin(lambda gl: gl.glMultiTexCoord2f(EG.GL_TEXTURE0 + 9, 0.5, 0.25))):
        assert _glemu_error(fn) == int(EG.GL_INVALID_ENUM)
    assert EG.glGetIntegerv(EG.GL_ACTIVE_TEXTURE) == EG.GL_TEXTURE0
    assert np.ravel(EG.glGetFloatv(EG.GL_CURRENT_TEXTURE_COORDS)).tolist() == [0, 0, 0, 1]
    diff.glemu.reset()


def test_single_unit_programs_keep_the_narrow_layout(diff):
    """Untextured and unit-0-only draws build the programs they always did: no coordinate
    sets beyond 0, 15-float vertices (the fast paths are unchanged)."""
    from glemu.geometry.vertices import STRIDE

    diff.glemu.reset()
    r = diff.glemu.renderer
    _ortho(EG)
    _texture(EG, 0, "GL_RGB", 0)
    _quad(EG, 1)
    EG.glFinish()
    key, _tex = r.make_key(False)
    assert len(key.texture) == 1 and "in_multi_texcoord" not in r.programs.get(key)
    assert r.stream.width == STRIDE
    _texture(EG, 1, "GL_RGB", 1)
    _quad(EG, 2)
    EG.glFinish()
    assert r.stream.width > STRIDE
    diff.glemu.reset()


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_polygon_modes_with_two_units(diff, mode):
    """glPolygonMode's outline and point passes carry every set's coordinates (the wide
    vertices go through the polygon-mode program)."""
    def scene(gl):
        _ortho(gl)
        _texture(gl, 0, "GL_RGB", 0, filt="GL_NEAREST")
        _texture(gl, 1, "GL_RGB", 1, "GL_ADD", filt="GL_NEAREST")
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        gl.glPointSize(3.0)
        _quad(gl, 2)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=30)


def test_per_vertex_materials_with_two_units(diff):
    """glMaterial between glBegin and glEnd (per-vertex materials, 10 attributes) with two
    units fits the 16 vertex attributes; with all eight it does not and says so."""
    def lit(gl, units):
        _ortho(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        for u in range(units):
            _texture(gl, u, "GL_RGB", u)
        gl.glBegin(gl.GL_TRIANGLES)
        for k, (s, t, x, y) in enumerate(_CORNERS[:3]):
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.3 * k + 0.2, 0.8, 0.5, 1.0))
            for u in range(units):
                gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + u, *_set_coords(s, t)[u])
            gl.glVertex2f(x, y)
        gl.glEnd()

    diff.compare(lambda gl: lit(gl, 2)).assert_close(max_pixels=0, min_drawn=1000)
    diff.glemu.reset()
    with pytest.raises(NotEmulatedError):
        lit(EG, 8)
        EG.glFinish()
    diff.glemu.reset()


def test_polygon_smooth_with_two_units(diff):
    """GL_POLYGON_SMOOTH's widened triangles carry every set's coordinates
    (shaders/blend_varyings.glsl).  Compared where the polygon covers whole pixels: at its
    rim, textured antialiased polygons differ from Mesa's with one unit already (about 210
    pixels here, as on main), which is not multitexture's doing."""
    def scene(gl):
        _ortho(gl)
        _texture(gl, 0, "GL_RGB", 0)
        _texture(gl, 1, "GL_RGB", 1, "GL_ADD")
        gl.glEnable(gl.GL_POLYGON_SMOOTH)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glRotatef(17.0, 0.0, 0.0, 1.0)
        gl.glScalef(0.8, 0.8, 1.0)
        _quad(gl, 2, colors=False)

    c = diff.compare(scene)
    inside = (c.expected[..., 3] == 255) & (c.actual[..., 3] == 255)
    assert inside.sum() > 1500
    differ = (np.abs(c.expected.astype(int) - c.actual.astype(int)) > 1).any(axis=2)
    assert not (differ & inside).any()
