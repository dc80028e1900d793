"""Pixel maps and the pixel transfer operations (GL 2.1 sections 3.6.3, 3.6.5, 4.3.2, 3.8.1,
6.1.3) against Mesa: glPixelMap / glGetPixelMap, the glPixelTransfer modes, and the lookups
glDrawPixels, glCopyPixels, glReadPixels and the texture image commands make.

Tolerance: 0 differing pixels (a channel off by more than 1) and exact query values.  Mesa's
glDrawPixels / glCopyPixels make the RGBA to RGBA lookup on the GPU through a 256-texel table
(entry floor(floor(256 c) * size / 256)), its glReadPixels and glTexImage on the CPU as the
specification says (entry round(c * (size - 1))): the two agree for maps of 1, 2 and 256
entries, so the drawing tests use those sizes and the read / texture tests any size.  Where
Mesa departs from the specification (README, deliberate differences) a test pins glemu's
behaviour.  Pixel maps belong to no attribute group, so every scene restores them.
"""
from __future__ import annotations

import numpy as np
import pytest
from OpenGL import GL as PGL
from OpenGL.error import GLError as PGLError

from test_pixels import _errors

import glemu.GL as EG
from glemu.commands import pixel_transfer as PT
from glemu.error import GLError

RNG = np.random.default_rng(23)
IMG = RNG.integers(0, 256, (12, 16, 4), dtype=np.uint8)
MAPS = ("I_TO_I", "S_TO_S", "I_TO_R", "I_TO_G", "I_TO_B", "I_TO_A",
        "R_TO_R", "G_TO_G", "B_TO_B", "A_TO_A")
RGBA_MAPS = ("R_TO_R", "G_TO_G", "B_TO_B", "A_TO_A")


def _map(gl, name):
    return getattr(gl, "GL_PIXEL_MAP_" + name)


def restore(gl):
    """The initial pixel maps and transfer modes (maps are not in glPushAttrib's groups)."""
    for name in MAPS:
        gl.glPixelMapfv(_map(gl, name), 1, [0.0])
    for p in ("MAP_COLOR", "MAP_STENCIL", "INDEX_SHIFT", "INDEX_OFFSET", "DEPTH_BIAS",
              "RED_BIAS", "GREEN_BIAS", "BLUE_BIAS", "ALPHA_BIAS"):
        gl.glPixelTransferf(getattr(gl, "GL_" + p), 0.0)
    for p in ("DEPTH_SCALE", "RED_SCALE", "GREEN_SCALE", "BLUE_SCALE", "ALPHA_SCALE"):
        gl.glPixelTransferf(getattr(gl, "GL_" + p), 1.0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
    gl.glPixelZoom(1, 1)
    gl.glClearStencil(0)
    gl.glClearDepth(1.0)


def ortho(gl, w=64, h=64):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, w, 0, h, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)


def on_mesa(diff, fn):
    """``fn(PGL)`` on the Mesa reference, its framebuffer bound, inside the reference's
    glPushAttrib / matrix isolation (raster position, matrices ... do not leak)."""
    diff.mesa.make_current()
    PGL.glBindFramebuffer(PGL.GL_FRAMEBUFFER, diff.mesa._fbo)
    PGL.glViewport(0, 0, diff.width, diff.height)
    out = {}

    def run():
        try:
            out["value"] = fn(PGL)
        finally:
            restore(PGL)

    diff.mesa._isolated(run)
    return out["value"]


def on_glemu(diff, fn):
    diff.glemu.reset()
    return fn(EG)


def both(diff, fn):
    return on_mesa(diff, fn), on_glemu(diff, fn)


def compare(diff, scene, **kw):
    def wrapped(gl):
        try:
            scene(gl)
        finally:
            restore(gl)

    return diff.compare(wrapped, **kw)


def random_map(size, seed):
    return np.random.default_rng(seed).uniform(0, 1, size).astype(np.float32)


# -- queries ----------------------------------------------------------------------------------
def _all_queries(gl):
    out = []
    for name in MAPS:
        out.append(("fv " + name, np.atleast_1d(gl.glGetPixelMapfv(_map(gl, name)))))
        out.append(("usv " + name, np.atleast_1d(gl.glGetPixelMapusv(_map(gl, name)))))
        if name not in ("I_TO_I", "S_TO_S"):  # Mesa departs (test_index_map_uiv_queries)
            out.append(("uiv " + name, np.atleast_1d(gl.glGetPixelMapuiv(_map(gl, name)))))
        out.append(("size " + name, gl.glGetIntegerv(getattr(gl, f"GL_PIXEL_MAP_{name}_SIZE"))))
    for p in ("MAP_COLOR", "MAP_STENCIL", "INDEX_SHIFT", "INDEX_OFFSET", "DEPTH_SCALE",
              "DEPTH_BIAS", "RED_SCALE", "ALPHA_BIAS", "MAX_PIXEL_MAP_TABLE"):
        out.append((p, gl.glGetFloatv(getattr(gl, "GL_" + p))))
        out.append((p + " i", gl.glGetIntegerv(getattr(gl, "GL_" + p))))
        out.append((p + " b", gl.glGetBooleanv(getattr(gl, "GL_" + p))))
    return out


def _assert_same(expected, actual):
    assert [n for n, _ in expected] == [n for n, _ in actual]
    for (name, e), (_, a) in zip(expected, actual):
        e, a = np.asarray(e), np.asarray(a)
        assert a.dtype == e.dtype and a.shape == e.shape, (name, e, a)
        np.testing.assert_array_equal(a, e, err_msg=name)


def test_initial_maps_and_modes(diff):
    """Table 6.18: every map one entry, 0; the modes at their initial values."""
    e, a = both(diff, _all_queries)
    _assert_same(e, a)


@pytest.mark.parametrize("kind", ["fv", "uiv", "usv"])
def test_map_conversions_and_queries(diff, kind):
    """Each map set in each type and read back in every type: colour maps given as floats
    are clamped to [0, 1], unsigned integers map their maximum to 1.0; index maps keep their
    values (S_TO_S rounded); sizes 1, 2, 4, 8, 256 and, for colour lookups, 3 and 5."""
    rng = np.random.default_rng(5)
    sizes = dict(zip(MAPS, (8, 4, 2, 256, 1, 4, 3, 5, 256, 2)))

    def run(gl):
        for name in MAPS:
            n = sizes[name]
            if kind == "fv":
                vals = rng.uniform(-0.3, 1.3, n) if name not in ("I_TO_I", "S_TO_S") else \
                    rng.uniform(0, 300, n)
                gl.glPixelMapfv(_map(gl, name), n, vals.astype(np.float32))
            elif kind == "uiv":
                vals = rng.integers(0, 2 ** 32, n, dtype=np.uint64).astype(np.uint32)
                if name in ("I_TO_I", "S_TO_S"):
                    vals = vals % 1000
                gl.glPixelMapuiv(_map(gl, name), n, vals)
            else:
                gl.glPixelMapusv(_map(gl, name), n, list(rng.integers(0, 65536, n)))
        return _all_queries(gl)

    rng = np.random.default_rng(5)
    e = on_mesa(diff, run)
    rng = np.random.default_rng(5)
    a = on_glemu(diff, run)
    _assert_same(e, a)


def test_pyopengl_argument_forms(diff):
    """Tuples, lists, numpy arrays longer than mapsize (only mapsize entries read), a number
    for a one-entry map; getters return arrays, a scalar for one entry."""
    def run(gl):
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 2, (0.2, 0.4))
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_G_TO_G, 2, np.array([0.3, 0.5, 0.7]))
        gl.glPixelMapuiv(gl.GL_PIXEL_MAP_B_TO_B, 1, np.array([4294967295], np.uint32))
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_A_TO_A, 1, 0.5)
        gl.glPixelMapusv(gl.GL_PIXEL_MAP_I_TO_R, 2, [65535, 32768])
        return [(n, gl.glGetPixelMapfv(_map(gl, n))) for n in ("R_TO_R", "G_TO_G", "B_TO_B",
                                                               "A_TO_A", "I_TO_R")]

    e, a = both(diff, run)
    _assert_same(e, a)
    assert isinstance(a[3][1], np.float32)


def test_pixel_transfer_modes_and_push_pop(diff):
    """glPushAttrib(GL_PIXEL_MODE_BIT) saves and restores the transfer modes (Table 6.17) but
    not the maps (Table 6.18: no attribute group)."""
    def run(gl):
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 2, [0.3, 0.6])
        gl.glPixelTransferi(gl.GL_INDEX_SHIFT, -3)
        gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 7)
        gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 2.5)
        gl.glPushAttrib(gl.GL_PIXEL_MODE_BIT)
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 4, [0.1, 0.2, 0.3, 0.4])
        gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
        gl.glPixelTransferi(gl.GL_MAP_STENCIL, 1)
        gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 40)
        gl.glPixelTransferf(gl.GL_DEPTH_BIAS, -0.5)
        gl.glPixelTransferf(gl.GL_RED_SCALE, 3)
        inner = _all_queries(gl)
        gl.glPopAttrib()
        return inner + _all_queries(gl)

    e, a = both(diff, run)
    _assert_same(e, a)


def test_index_map_uiv_queries(diff):
    """Deliberate difference: glGetPixelMapuiv of the index maps returns their indices as
    integers (as glGetPixelMapusv does on Mesa); Mesa scales I_TO_I like a colour (2 ->
    4294967294) and returns S_TO_S's float bits."""
    def run(gl):
        gl.glPixelMapuiv(gl.GL_PIXEL_MAP_I_TO_I, 4, [1, 2, 3, 200])
        gl.glPixelMapuiv(gl.GL_PIXEL_MAP_S_TO_S, 2, [3, 9])
        return [gl.glGetPixelMapuiv(gl.GL_PIXEL_MAP_I_TO_I), gl.glGetPixelMapuiv(
            gl.GL_PIXEL_MAP_S_TO_S), gl.glGetPixelMapusv(gl.GL_PIXEL_MAP_I_TO_I)]

    e, a = both(diff, run)
    np.testing.assert_array_equal(a[0], [1, 2, 3, 200])
    np.testing.assert_array_equal(a[1], [3, 9])
    np.testing.assert_array_equal(e[2], a[0])  # Mesa's usv agrees
    assert a[0].dtype == np.uint32
    assert list(e[0][:2]) == [4294967295, 4294967294] and e[1][0] == 0x40400000


def test_index_transfer_modes_round(diff):
    """Deliberate difference: glPixelTransferf of GL_INDEX_SHIFT / GL_INDEX_OFFSET rounds to
    the nearest integer (section 3.6.3: the glPixelStore rules); Mesa truncates."""
    def run(gl):
        gl.glPixelTransferf(gl.GL_INDEX_OFFSET, 2.6)
        gl.glPixelTransferf(gl.GL_INDEX_SHIFT, -2.6)
        return [int(gl.glGetIntegerv(gl.GL_INDEX_OFFSET)),
                int(gl.glGetIntegerv(gl.GL_INDEX_SHIFT))]

    e, a = both(diff, run)
    assert a == [3, -3] and e == [2, -2]


# -- errors -----------------------------------------------------------------------------------

ERROR_CALLS = [
    ("glPixelMapfv", (PGL.GL_PIXEL_MAP_R_TO_R, 0, [0.0])),
    ("glPixelMapfv", (PGL.GL_PIXEL_MAP_R_TO_R, 257, [0.0] * 257)),
    ("glPixelMapfv", (PGL.GL_PIXEL_MAP_R_TO_R, -1, [0.0])),
    ("glPixelMapfv", (PGL.GL_PIXEL_MAP_R_TO_R, 3, [0.0] * 3)),
    ("glPixelMapuiv", (PGL.GL_PIXEL_MAP_I_TO_R, 3, [0] * 3)),
    ("glPixelMapusv", (PGL.GL_PIXEL_MAP_S_TO_S, 6, [0] * 6)),
    ("glPixelMapfv", (PGL.GL_PIXEL_MAP_I_TO_A, 512, [0.0] * 512)),
    ("glPixelMapfv", (PGL.GL_PIXEL_MAP_I_TO_G, 256, [0.0] * 256)),
    ("glPixelMapfv", (0x1234, 1, [0.0])),
    ("glPixelMapfv", (PGL.GL_PIXEL_MAP_I_TO_I_SIZE, 1, [0.0])),
    ("glPixelTransferi", (0x1234, 1)),
    ("glPixelTransferi", (PGL.GL_PIXEL_MAP_R_TO_R, 1)),
    ("glReadPixels", (0, 0, 1, 1, PGL.GL_COLOR_INDEX, PGL.GL_UNSIGNED_BYTE)),
    ("glDrawPixels", (1, 1, PGL.GL_RGBA, PGL.GL_BITMAP, np.zeros(4, np.uint8))),
]


def test_errors_match_mesa(diff):
    e = on_mesa(diff, lambda gl: _errors(gl, PGLError, ERROR_CALLS))
    a = on_glemu(diff, lambda gl: _errors(EG, GLError, ERROR_CALLS))
    assert a == e
    assert e[:3] == [0x501, 0x501, 0x501] and e[3] == 0 and e[4:7] == [0x501] * 3
    assert e[8:13] == [0x500, 0x500, 0x500, 0x500, 0x502]


def test_index_to_index_size_must_be_power_of_two(diff):
    """Deliberate difference: GL_PIXEL_MAP_I_TO_I is indexed by a colour index, so its size
    must be a power of two (section 3.6.3); Mesa's check starts one map later."""
    calls = [("glPixelMapfv", (PGL.GL_PIXEL_MAP_I_TO_I, 3, [0.0] * 3))]
    e = on_mesa(diff, lambda gl: _errors(gl, PGLError, calls))
    a = on_glemu(diff, lambda gl: _errors(EG, GLError, calls))
    assert e == [0] and a == [0x501]
    assert EG.glGetIntegerv(EG.GL_PIXEL_MAP_I_TO_I_SIZE) == 1


def test_get_pixel_map_bad_enum():
    """PyOpenGL raises KeyError for an unknown map before calling GL; glemu records
    GL_INVALID_ENUM, as GL does, and raises it as GLError."""
    import glemu

    with pytest.raises(KeyError):
        PGL.glGetPixelMapfv(0x1234)
    ctx = glemu.Context(8, 8)
    try:
        with pytest.raises(GLError) as exc:
            EG.glGetPixelMapfv(0x1234)
        assert exc.value.err == 0x500
    finally:
        ctx.release()


def test_inside_begin_end(diff):
    """glPixelMap, glGetPixelMap and glPixelTransfer between glBegin and glEnd: the error is
    recorded, nothing changes, and glEnd raises it (PyOpenGL's per-call error check)."""
    def run(gl, err):
        gl.glBegin(gl.GL_POINTS)
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 2, [0.5, 0.5])
        gl.glGetPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R)
        gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
        try:
            gl.glEnd()
            code = int(gl.glGetError())
        except err as e:
            code = int(e.err)
        return code, int(gl.glGetIntegerv(gl.GL_PIXEL_MAP_R_TO_R_SIZE)), \
            int(gl.glGetIntegerv(gl.GL_MAP_COLOR))

    e = on_mesa(diff, lambda gl: run(gl, PGLError))
    a = on_glemu(diff, lambda gl: run(gl, GLError))
    assert a == e == (0x502, 1, 0)


# -- glDrawPixels of RGBA data -------------------------------------------------------------------
def _set_rgba_map(gl, name, values):
    gl.glPixelMapfv(_map(gl, name), len(values), values)


def mesa_mapped(diff, setup, data, w, h, fmt="GL_RGBA", gltype="GL_UNSIGNED_BYTE"):
    """The image as Mesa's CPU pixel transfer (its glTexImage2D path, which follows section
    3.6.5) turns it into RGBA bytes under the transfer state ``setup`` makes."""
    def run(gl):
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        setup(gl)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, w, h, 0, getattr(gl, fmt),
                        getattr(gl, gltype), data)
        out = _tex_image(gl, w, h).copy()
        gl.glDeleteTextures([tex])
        gl.glBindTexture(gl.GL_TEXTURE_2D, 0)
        return out

    return on_mesa(diff, run)


def compare_with_cpu_lookup(diff, setup, draws):
    """glemu's glDrawPixels under ``setup`` against Mesa drawing the images its CPU transfer
    made: ``draws`` is a list of (raster x, raster y, zoom, data, w, h, format, type)."""
    mapped = [mesa_mapped(diff, setup, d, w, h, f, t) for _x, _y, _z, d, w, h, f, t in draws]

    def mesa_scene(gl):
        ortho(gl)
        for (x, y, zoom, *_rest), img in zip(draws, mapped):
            gl.glPixelZoom(*zoom)
            gl.glRasterPos2i(x, y)
            gl.glDrawPixels(img.shape[1], img.shape[0], gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
        restore(gl)

    def glemu_scene(gl):
        ortho(gl)
        setup(gl)
        for x, y, zoom, data, w, h, f, t in draws:
            gl.glPixelZoom(*zoom)
            gl.glRasterPos2i(x, y)
            gl.glDrawPixels(w, h, getattr(gl, f), getattr(gl, t), data)

    expected = diff.mesa_frame(mesa_scene)
    actual = diff.glemu_frame(glemu_scene)
    from differential import Comparison

    return Comparison(expected, actual, 1)


@pytest.mark.parametrize("name", RGBA_MAPS)
@pytest.mark.parametrize("size", [1, 2, 3, 256])
def test_draw_pixels_each_map(diff, name, size):
    """One RGBA to RGBA map at a time (the others ramps), entry round(c * (size - 1))."""
    maps = {n: np.linspace(0, 1, 256) for n in RGBA_MAPS}
    maps[name] = random_map(size, size * 7 + RGBA_MAPS.index(name))
    _assert_draws_as_cpu_lookup(diff, maps, {})


FIMG = RNG.uniform(-0.2, 1.2, (6, 7, 4)).astype(np.float32)


def _assert_draws_as_cpu_lookup(diff, maps, transfer):
    """IMG (bytes) and FIMG (floats, zoomed) drawn under ``maps`` (GL_MAP_COLOR on) and the
    ``transfer`` modes, against Mesa."""
    def setup(gl):
        for n, v in maps.items():
            _set_rgba_map(gl, n, v)
        gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
        for p, v in transfer.items():
            gl.glPixelTransferf(getattr(gl, p), v)

    c = compare_with_cpu_lookup(diff, setup, [
        (3, 4, (1, 1), IMG, 16, 12, "GL_RGBA", "GL_UNSIGNED_BYTE"),
        (30, 30, (2, 3), FIMG, 7, 6, "GL_RGBA", "GL_FLOAT")])
    c.assert_close(max_pixels=0, min_drawn=300)


@pytest.mark.parametrize("size", [2, 5, 256])
def test_draw_pixels_maps_with_scale_bias(diff, size):
    """Scale and bias come before the lookup (the scaled value is clamped, then looked up);
    GL_UNSIGNED_BYTE data."""
    maps = {n: random_map(size, 31 + i) for i, n in enumerate(RGBA_MAPS)}
    _assert_draws_as_cpu_lookup(diff, maps, {
        "GL_RED_SCALE": 1.7, "GL_GREEN_BIAS": -0.3, "GL_BLUE_SCALE": 0.4, "GL_BLUE_BIAS": 0.2,
        "GL_ALPHA_SCALE": -1.0, "GL_ALPHA_BIAS": 1.0})


@pytest.mark.parametrize("size", [1, 2, 256])
def test_draw_pixels_red_green_lookup_as_mesa_draws(diff, size):
    """For maps of 1, 2 or 256 entries Mesa's own glDrawPixels (a 256-texel table on the GPU)
    looks red and green up as the specification does (its blue and alpha are wrong:
    test_draw_pixels_blue_alpha_lookup; masked here)."""
    maps = {n: random_map(size, 11 + i) for i, n in enumerate(RGBA_MAPS)}

    def scene(gl):
        ortho(gl)
        for n, v in maps.items():
            _set_rgba_map(gl, n, v)
        gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
        gl.glColorMask(1, 1, 0, 0)
        gl.glRasterPos2i(3, 4)
        gl.glDrawPixels(16, 12, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG)

    compare(diff, scene, clear=(0, 0, 0.5, 1)).assert_close(max_pixels=0, min_drawn=150)


def test_draw_pixels_blue_alpha_lookup(diff):
    """Deliberate difference: Mesa's glDrawPixels lookup gets blue and alpha wrong (not the
    maps' entries); glemu looks them up as red and green (its result is Mesa's CPU lookup,
    test_draw_pixels_each_map).  Here every entry is at least 0.2 (51)."""
    def scene(gl):
        ortho(gl)
        for n in RGBA_MAPS:
            _set_rgba_map(gl, n, np.linspace(0.2, 1, 256))
        gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
        gl.glRasterPos2i(0, 0)
        gl.glDrawPixels(16, 12, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG)

    c = compare(diff, scene)
    drawn_mesa, drawn_glemu = c.expected[-12:, :16], c.actual[-12:, :16]
    assert (drawn_glemu[..., 2:] >= 50).all()
    assert (drawn_mesa[..., 2:] < 50).sum() > 50
    np.testing.assert_array_less(np.abs(drawn_mesa[..., :2].astype(int)
                                        - drawn_glemu[..., :2].astype(int)), 2)


def test_draw_pixels_lookup_rule_is_the_specification(diff):
    """Deliberate difference: glDrawPixels looks a component c up at entry round(c * (size -
    1)) (section 3.6.5), as Mesa's own glReadPixels and glTexImage do; Mesa's glDrawPixels,
    through a 256-texel table, takes floor(256 c) * size / 256 - for a 3-entry map the ramp
    0..255 switches entries at 64 and 192 here, at 86 and 171 on Mesa."""
    ramp = np.zeros((1, 64, 4), np.uint8)
    ramp[0, :, 0] = np.arange(0, 256, 4)
    ramp[0, :, 3] = 255

    def scene(gl):
        ortho(gl)
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 3, [0.0, 0.5, 1.0])
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_A_TO_A, 1, [1.0])
        gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
        gl.glRasterPos2i(0, 0)
        gl.glDrawPixels(64, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, ramp)

    c = compare(diff, scene)
    red = c.actual[-1, :, 0].astype(int)
    spec = np.array([0, 128, 255])[np.rint(np.arange(0, 256, 4) / 255 * 2).astype(int)]
    np.testing.assert_array_equal(red, spec)
    mesa_red = c.expected[-1, :, 0].astype(int)
    assert list(np.nonzero(np.diff(mesa_red))[0] + 1) == [22, 43]  # 88 and 172 on the ramp


# -- colour index images -----------------------------------------------------------------------
def _index_maps(gl, sizes, seed=3):
    rng = np.random.default_rng(seed)
    for name, n in zip(("I_TO_R", "I_TO_G", "I_TO_B", "I_TO_A"), sizes):
        gl.glPixelMapfv(_map(gl, name), n, rng.uniform(0, 1, n).astype(np.float32))


CI_U8 = RNG.integers(0, 256, (10, 13), dtype=np.uint8)


@pytest.mark.parametrize("gltype,data", [
    ("GL_UNSIGNED_BYTE", CI_U8),
    ("GL_SHORT", RNG.integers(-600, 600, (10, 13)).astype(np.int16)),
    ("GL_UNSIGNED_INT", RNG.integers(0, 2 ** 32, (10, 13), dtype=np.uint64).astype(np.uint32)),
    ("GL_FLOAT", RNG.uniform(-20, 300, (10, 13)).astype(np.float32)),
    ("GL_BITMAP", RNG.integers(0, 256, (10, 2), dtype=np.uint8))])
@pytest.mark.parametrize("sizes", [(1, 2, 4, 256), (256, 1, 8, 2)])
def test_draw_pixels_color_index(diff, gltype, data, sizes):
    """GL_COLOR_INDEX images in RGBA mode: each index ANDed with size - 1 of the I_TO_R,
    I_TO_G, I_TO_B, I_TO_A maps (floats truncated, signed values wrapped as Mesa unpacks
    them); GL_BITMAP data are indices 0 and 1 (16 wide: Mesa's glDrawPixels packs bitmap
    rows of other widths without their byte padding); zoom and blending apply."""
    w = 16 if gltype == "GL_BITMAP" else 13

    def scene(gl):
        ortho(gl)
        _index_maps(gl, sizes)
        gl.glRasterPos2i(2, 3)
        gl.glDrawPixels(w, 10, gl.GL_COLOR_INDEX, getattr(gl, gltype), data)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glPixelZoom(1.5, -2)
        gl.glRasterPos2i(30, 60)
        gl.glDrawPixels(w, 10, gl.GL_COLOR_INDEX, getattr(gl, gltype), data)

    compare(diff, scene, clear=(0.2, 0.4, 0.6, 1.0)).assert_close(max_pixels=0, min_drawn=100)


def test_draw_pixels_bitmap_rows_are_byte_aligned(diff):
    """Deliberate difference: GL_BITMAP rows start on byte boundaries (then
    GL_UNPACK_ALIGNMENT, section 3.6.4, as glBitmap's); Mesa's glDrawPixels of GL_BITMAP
    colour indices runs the rows together when the width is not a multiple of 8.  glemu's
    13-wide bitmap equals Mesa's drawing of its bits unpacked as byte indices."""
    bits = RNG.integers(0, 256, (10, 2), dtype=np.uint8)
    as_bytes = np.unpackbits(bits, axis=1)[:, :13].copy()

    def scene(gl, data, gltype):
        ortho(gl)
        _index_maps(gl, (2, 2, 2, 1))
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_A, 1, [1.0])
        gl.glRasterPos2i(2, 3)
        gl.glDrawPixels(13, 10, gl.GL_COLOR_INDEX, getattr(gl, gltype), data)
        restore(gl)

    expected = diff.mesa_frame(lambda gl: scene(gl, as_bytes, "GL_UNSIGNED_BYTE"))
    actual = diff.glemu_frame(lambda gl: scene(gl, bits, "GL_BITMAP"))
    from differential import Comparison

    Comparison(expected, actual, 1).assert_close(max_pixels=0, min_drawn=100)
    mesa_bitmap = diff.mesa_frame(lambda gl: scene(gl, bits.copy(), "GL_BITMAP"))
    assert (mesa_bitmap != expected).any()


def test_draw_pixels_color_index_in_display_list(diff):
    """The indices are captured at compile time, the maps read each time the list runs.
    Mesa's glDrawPixels caches the texture it made for the same client pointer and misses
    the map change (a Mesa bug), so Mesa's frame draws the second image directly."""
    def scene(gl, in_list):
        ortho(gl)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_A, 1, [1.0])
        gl.glRasterPos2i(2, 3)
        gl.glDrawPixels(13, 10, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE, CI_U8)
        gl.glEndList()
        _index_maps(gl, (4, 4, 4, 1))
        gl.glCallList(lst)
        _index_maps(gl, (2, 256, 1, 1), seed=9)
        gl.glTranslatef(30, 30, 0)
        if in_list:
            gl.glCallList(lst)
        else:
            gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_A, 1, [1.0])
            gl.glRasterPos2i(2, 3)
            gl.glDrawPixels(13, 10, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE, CI_U8.copy())
        gl.glDeleteLists(lst, 1)
        restore(gl)

    expected = diff.mesa_frame(lambda gl: scene(gl, False))
    actual = diff.glemu_frame(lambda gl: scene(gl, True))
    from differential import Comparison

    Comparison(expected, actual, 1).assert_close(max_pixels=0, min_drawn=200)
    assert (diff.mesa_frame(lambda gl: scene(gl, True)) != expected).any()  # Mesa's cache


def test_draw_pixels_color_index_shift_offset(diff):
    """Deliberate difference: glDrawPixels of colour indices applies GL_INDEX_SHIFT and
    GL_INDEX_OFFSET (section 3.6.5), which Mesa's glDrawPixels ignores (its glTexImage applies
    them): glemu's image equals Mesa's drawing of the indices shifted beforehand."""
    shifted = {(2, 5): (CI_U8.astype(np.uint32) << 2) + 5,
               (-3, -1): ((CI_U8.astype(np.int64) >> 3) - 1).astype(np.uint32)}

    def mesa_scene(gl):
        ortho(gl)
        _index_maps(gl, (8, 4, 256, 1))
        for i, (key, data) in enumerate(shifted.items()):
            gl.glRasterPos2i(2 + 30 * i, 3)
            gl.glDrawPixels(13, 10, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_INT, data)
        restore(gl)

    def glemu_scene(gl):
        ortho(gl)
        _index_maps(gl, (8, 4, 256, 1))
        for i, (key, _data) in enumerate(shifted.items()):
            gl.glPixelTransferi(gl.GL_INDEX_SHIFT, key[0])
            gl.glPixelTransferi(gl.GL_INDEX_OFFSET, key[1])
            gl.glRasterPos2i(2 + 30 * i, 3)
            gl.glDrawPixels(13, 10, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE, CI_U8)

    expected = diff.mesa_frame(mesa_scene)
    actual = diff.glemu_frame(glemu_scene)
    assert (expected != 0).any()
    np.testing.assert_array_less(np.abs(expected.astype(int) - actual.astype(int)), 2)
    unshifted = diff.mesa_frame(glemu_scene)
    restore(PGL)
    assert (unshifted != expected).any()  # Mesa's glDrawPixels ignores the shift


def test_draw_pixels_color_index_ignores_rgba_operations(diff):
    """The RGBA scale, bias and GL_MAP_COLOR do not apply to colour index groups (section
    3.6.5): glemu draws as Mesa does without them."""
    data = CI_U8 ^ 0x5A  # not an image Mesa's glDrawPixels cache holds from other tests

    def plain(gl):
        ortho(gl)
        _index_maps(gl, (4, 8, 2, 1))
        gl.glRasterPos2i(2, 3)
        gl.glDrawPixels(13, 10, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE, data)
        restore(gl)

    def with_rgba_ops(gl):
        gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
        gl.glPixelTransferf(gl.GL_BLUE_BIAS, 0.3)
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_G_TO_G, 2, [1.0, 0.0])
        gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
        plain(gl)

    expected = diff.mesa_frame(plain)
    actual = diff.glemu_frame(with_rgba_ops)
    assert (expected != 0).any()
    np.testing.assert_array_less(np.abs(expected.astype(int) - actual.astype(int)), 2)


# -- textures --------------------------------------------------------------------------------
def _textured_quad(gl):
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBegin(gl.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(s * 64, t * 64)
    gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_2D)


def _assert_same_texture_and_frame(diff, scene, got):
    """The texels (``got``, filled by ``scene`` per GL module) and the textured frame."""
    c = compare(diff, scene)
    np.testing.assert_array_equal(got[EG], got[PGL])
    c.assert_close(max_pixels=0, min_drawn=2000)


def _tex_image(gl, w, h):
    data = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(h, w, 4)


@pytest.mark.parametrize("size", [3, 5, 256])
def test_tex_image_through_maps(diff, size):
    """glTexImage2D and glTexSubImage2D apply scale, bias and the RGBA lookup (section
    3.8.1), with any map size (Mesa's texture path rounds as the specification)."""
    maps = {n: random_map(size, 50 + i) for i, n in enumerate(RGBA_MAPS)}
    sub = RNG.integers(0, 256, (4, 5, 3), dtype=np.uint8)
    got = {}

    def scene(gl):
        ortho(gl)
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        for n, v in maps.items():
            _set_rgba_map(gl, n, v)
        gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
        gl.glPixelTransferf(gl.GL_GREEN_SCALE, 1.5)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(
                            np.concatenate([IMG, IMG[:4]], axis=0)))
        gl.glPixelTransferf(gl.GL_GREEN_SCALE, 1.0)
        gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 3, 5, 5, 4, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, sub)
        got[gl] = _tex_image(gl, 16, 16)
        _textured_quad(gl)
        gl.glDeleteTextures([tex])

    _assert_same_texture_and_frame(diff, scene, got)


@pytest.mark.parametrize("size", [3, 256])
def test_tex_image_1d_through_maps(diff, size):
    """glTexImage1D and glTexSubImage1D of RGBA and colour-index rows (also GL_BITMAP ones)
    through the maps."""
    maps = {n: random_map(size, 60 + i) for i, n in enumerate(RGBA_MAPS)}
    row = np.ascontiguousarray(IMG[0])
    indices = np.ascontiguousarray(IMG[1, :, 0])

    def run(gl):
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_1D, tex)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        for n, v in maps.items():
            _set_rgba_map(gl, n, v)
        _index_maps(gl, (4, 256, 2, 8))
        gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
        gl.glPixelTransferf(gl.GL_RED_BIAS, 0.1)
        gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 16, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, row)
        gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 3)
        gl.glTexSubImage1D(gl.GL_TEXTURE_1D, 0, 4, 9, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE,
                           indices[:9].copy())
        gl.glTexSubImage1D(gl.GL_TEXTURE_1D, 0, 10, 6, gl.GL_COLOR_INDEX, gl.GL_BITMAP,
                           np.array([0b10110100], np.uint8))
        data = gl.glGetTexImage(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        gl.glDeleteTextures([tex])
        return np.frombuffer(data, np.uint8).copy()

    e, a = both(diff, run)
    np.testing.assert_array_equal(a, e)


@pytest.mark.parametrize("sizes", [(1, 2, 4, 256), (8, 256, 2, 1)])
def test_tex_image_color_index_with_shift_offset(diff, sizes):
    """GL_COLOR_INDEX texture images: shift and offset, then I_TO_R ... I_TO_A; the RGBA
    scale and bias do not apply; GL_LUMINANCE internal formats take the looked-up red."""
    got = {}
    fsub = RNG.uniform(0, 500, (5, 13)).astype(np.float32)

    def scene(gl):
        ortho(gl)
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        _index_maps(gl, sizes)
        gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 1)
        gl.glPixelTransferi(gl.GL_INDEX_OFFSET, -3)
        gl.glPixelTransferf(gl.GL_RED_SCALE, 0.25)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 8, 0, gl.GL_COLOR_INDEX,
                        gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(IMG[:8, :, 0]))
        gl.glPixelTransferi(gl.GL_INDEX_SHIFT, -2)
        gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 2, 1, 13, 5, gl.GL_COLOR_INDEX, gl.GL_FLOAT,
                           fsub)
        got[gl] = _tex_image(gl, 16, 8)
        _textured_quad(gl)
        gl.glDeleteTextures([tex])

    _assert_same_texture_and_frame(diff, scene, got)


@pytest.mark.parametrize("size", [2, 256])
def test_copy_pixels_and_copy_tex_image_through_maps(diff, size):
    """glCopyPixels and glCopyTexImage2D / glCopyTexSubImage2D read the framebuffer through
    scale, bias and the RGBA lookup."""
    maps = {n: random_map(size, 70 + i) for i, n in enumerate(RGBA_MAPS)}

    def scene(gl):
        ortho(gl)
        gl.glRasterPos2i(0, 0)
        gl.glDrawPixels(16, 12, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG)
        for n, v in maps.items():
            _set_rgba_map(gl, n, v)
        gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
        gl.glPixelTransferf(gl.GL_BLUE_BIAS, 0.25)
        gl.glRasterPos2i(20, 0)
        gl.glColorMask(1, 1, 0, 0)  # Mesa's glCopyPixels gets blue and alpha wrong
        gl.glCopyPixels(0, 0, 16, 12, gl.GL_COLOR)
        gl.glColorMask(1, 1, 1, 1)
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 0, 0, 16, 16, 0)
        gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 8, 8, 2, 2, 8, 8)
        gl.glPixelTransferi(gl.GL_MAP_COLOR, 0)
        gl.glPixelTransferf(gl.GL_BLUE_BIAS, 0.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(8, 24, 0)
        gl.glScalef(0.5, 0.5, 1)
        _textured_quad(gl)
        gl.glDeleteTextures([tex])

    compare(diff, scene).assert_close(max_pixels=0, min_drawn=500)


# -- glReadPixels --------------------------------------------------------------------------------
@pytest.mark.parametrize("size", [1, 3, 4, 256])
@pytest.mark.parametrize("gltype", ["GL_UNSIGNED_BYTE", "GL_FLOAT"])
def test_read_pixels_through_maps(diff, size, gltype):
    """glReadPixels of colours with GL_MAP_COLOR (and a scale): GL_RGBA, GL_RGB, GL_BGRA,
    GL_LUMINANCE (the sum of the mapped components), exact values."""
    maps = {n: random_map(size, 90 + i) for i, n in enumerate(RGBA_MAPS)}

    def run(gl):
        ortho(gl)
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glRasterPos2i(0, 0)
        gl.glDrawPixels(16, 12, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG)
        for n, v in maps.items():
            _set_rgba_map(gl, n, v)
        gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
        gl.glPixelTransferf(gl.GL_RED_SCALE, 0.8)
        out = []
        for fmt in ("GL_RGBA", "GL_RGB", "GL_BGRA", "GL_LUMINANCE"):
            data = gl.glReadPixels(0, 0, 16, 12, getattr(gl, fmt), getattr(gl, gltype))
            out.append(np.frombuffer(data, np.uint8) if isinstance(data, bytes)
                       else np.asarray(data).reshape(-1))
        return out

    e, a = on_mesa(diff, run), on_glemu(diff, run)
    for x, y in zip(e, a):
        assert x.dtype == y.dtype
        np.testing.assert_array_equal(y, x)


def test_read_stencil_and_depth_through_transfer(diff):
    """Stencil reads: shift, offset and the S_TO_S lookup (GL_MAP_STENCIL); depth reads:
    GL_DEPTH_SCALE and GL_DEPTH_BIAS, clamped; each in several types."""
    def run(gl):
        gl.glClearStencil(5)
        gl.glClearDepth(0.5)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        out = []

        def read(fmt, types):
            for t in types:
                v = gl.glReadPixels(0, 0, 2, 1, getattr(gl, fmt), getattr(gl, t))
                out.append(np.frombuffer(v, np.uint8) if isinstance(v, bytes)
                           else np.asarray(v).reshape(-1))

        st_types = ("GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT", "GL_FLOAT")
        gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 1)
        gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 3)
        read("GL_STENCIL_INDEX", st_types)
        gl.glPixelMapuiv(gl.GL_PIXEL_MAP_S_TO_S, 16, list(range(100, 116)))
        gl.glPixelTransferi(gl.GL_MAP_STENCIL, 1)
        read("GL_STENCIL_INDEX", st_types)
        gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 0)
        gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 0)
        gl.glPixelMapuiv(gl.GL_PIXEL_MAP_S_TO_S, 2, [300, 7])
        read("GL_STENCIL_INDEX", st_types)
        gl.glPixelTransferi(gl.GL_MAP_STENCIL, 0)
        d_types = ("GL_FLOAT", "GL_UNSIGNED_INT", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_BYTE")
        for scale, bias in ((3.0, -0.25), (0.5, 0.1), (-1.0, 0.7)):
            gl.glPixelTransferf(gl.GL_DEPTH_SCALE, scale)
            gl.glPixelTransferf(gl.GL_DEPTH_BIAS, bias)
            read("GL_DEPTH_COMPONENT", d_types)
        return out

    e, a = on_mesa(diff, run), on_glemu(diff, run)
    for i, (x, y) in enumerate(zip(e, a)):
        assert x.dtype == y.dtype, i
        np.testing.assert_array_equal(y, x, err_msg=str(i))


# -- a broken lookup fails ---------------------------------------------------------------------
def test_off_by_one_lookup_is_detected(diff, monkeypatch):
    """The map tests can fail: an RGBA lookup one entry off, or an index lookup one entry off,
    changes the frames they compare."""
    real_rgba = PT._lookup_components
    real_index = PT.index_to_rgba

    def rgba_off_by_one(ctx, c):
        maps = ctx.state.pixel_maps.maps
        saved = {n: maps[n] for n in RGBA_MAPS}
        try:
            for n in RGBA_MAPS:
                maps[n] = np.roll(saved[n], -1)
            return real_rgba(ctx, c)
        finally:
            maps.update(saved)

    def setup(gl):
        for n in RGBA_MAPS:
            _set_rgba_map(gl, n, random_map(256, 1))
        gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)

    draws = [(3, 4, (1, 1), IMG, 16, 12, "GL_RGBA", "GL_UNSIGNED_BYTE")]
    compare_with_cpu_lookup(diff, setup, draws).assert_close(max_pixels=0, min_drawn=150)
    monkeypatch.setattr(PT, "_lookup_components", rgba_off_by_one)
    assert compare_with_cpu_lookup(diff, setup, draws).differing > 100

    def index_off_by_one(ctx, image):
        return real_index(ctx, np.asarray(image).astype(np.int64) + 1)

    monkeypatch.setattr(PT, "_lookup_components", real_rgba)
    monkeypatch.setattr(PT, "index_to_rgba", index_off_by_one)

    def ci_scene(gl):
        ortho(gl)
        _index_maps(gl, (256, 256, 256, 1))
        gl.glRasterPos2i(2, 3)
        gl.glDrawPixels(13, 10, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE, CI_U8)

    assert compare(diff, ci_scene).differing > 100


# -- stencil indices ----------------------------------------------------------------------------
ST = RNG.integers(0, 256, (10, 13), dtype=np.uint8)


def _stencil_frame(gl, got):
    """The stencil buffer read back into ``got[gl]``, and made visible: a rectangle drawn
    where stencil < 100."""
    v = gl.glReadPixels(0, 0, 64, 64, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)
    got[gl] = np.frombuffer(v, np.uint8).reshape(64, 64).copy()
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_LESS, 100, 0xFF)
    gl.glColor3f(1, 0.5, 0.2)
    gl.glRecti(0, 0, 64, 64)
    gl.glDisable(gl.GL_STENCIL_TEST)


def _stencil_draws(gl, data, gltype="GL_UNSIGNED_BYTE", w=13):
    gl.glRasterPos2i(2, 3)
    gl.glDrawPixels(w, 10, gl.GL_STENCIL_INDEX, getattr(gl, gltype), data)
    gl.glStencilMask(0x3C)
    gl.glPixelZoom(1.5, -2)
    gl.glRasterPos2i(30, 60)
    gl.glDrawPixels(w, 10, gl.GL_STENCIL_INDEX, getattr(gl, gltype), data)
    gl.glStencilMask(0xFF)
    gl.glPixelZoom(1, 1)


def test_draw_and_copy_stencil(diff):
    """glDrawPixels of GL_STENCIL_INDEX (also zoomed, under a stencil write mask) and
    glCopyPixels(GL_STENCIL) under a scissor: the stencil buffer equals Mesa's, exactly."""
    got = {}

    def scene(gl):
        ortho(gl)
        gl.glClearStencil(7)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        _stencil_draws(gl, ST)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(0, 0, 50, 20)
        gl.glRasterPos2i(40, 0)
        gl.glCopyPixels(0, 0, 20, 20, gl.GL_STENCIL)
        gl.glDisable(gl.GL_SCISSOR_TEST)
        _stencil_frame(gl, got)

    compare(diff, scene).assert_close(max_pixels=0, min_drawn=100)
    np.testing.assert_array_equal(got[EG], got[PGL])
    assert (got[PGL] != 7).sum() > 300


@pytest.mark.parametrize("gltype,data", [
    ("GL_UNSIGNED_SHORT", RNG.integers(0, 1000, (10, 13)).astype(np.uint16)),
    ("GL_FLOAT", RNG.uniform(0, 300, (10, 13)).astype(np.float32)),
    ("GL_INT", RNG.integers(-300, 300, (10, 13)).astype(np.int32))])
def test_draw_stencil_types(diff, gltype, data):
    """Other index types: floats truncated, values masked to the buffer's 8 bits."""
    got = {}

    def scene(gl):
        ortho(gl)
        _stencil_draws(gl, data, gltype)
        _stencil_frame(gl, got)

    compare(diff, scene).assert_close(max_pixels=0, min_drawn=30)
    np.testing.assert_array_equal(got[EG], got[PGL])


def _transferred_stencil(values, shift, offset, table):
    """Section 3.6.5 for stencil indices, in numpy: shift, offset, then the S_TO_S table."""
    v = values.astype(np.int64)
    v = (v << shift) if shift >= 0 else (v >> -shift)
    v = (v + offset) & 0xFFFFFFFF
    if table is not None:
        v = np.asarray(table)[v & (len(table) - 1)]
    return (v & 0xFF).astype(np.uint8)


@pytest.mark.parametrize("shift,offset,table", [
    (1, 3, None), (-2, -1, None), (0, 0, list(range(100, 116))), (2, 1, [10, 20, 30, 300])])
def test_draw_stencil_through_index_transfer(diff, shift, offset, table):
    """Deliberate difference: GL_INDEX_SHIFT, GL_INDEX_OFFSET and GL_MAP_STENCIL's S_TO_S map
    apply to stencil images (section 3.6.5), which Mesa's glDrawPixels ignores (its
    glReadPixels applies them): glemu's stencil buffer equals Mesa's after drawing the
    transferred indices, and glDrawPixels and glCopyPixels agree."""
    got = {}
    pre = _transferred_stencil(ST, shift, offset, table)

    def transfer(gl):
        gl.glPixelTransferi(gl.GL_INDEX_SHIFT, shift)
        gl.glPixelTransferi(gl.GL_INDEX_OFFSET, offset)
        if table is not None:
            gl.glPixelMapuiv(gl.GL_PIXEL_MAP_S_TO_S, len(table), table)
            gl.glPixelTransferi(gl.GL_MAP_STENCIL, 1)

    def glemu_scene(gl):
        ortho(gl)
        transfer(gl)
        _stencil_draws(gl, ST)
        restore(gl)  # (glReadPixels of stencil would apply the transfer too)
        _stencil_frame(gl, got)

    def mesa_scene(gl):
        ortho(gl)
        _stencil_draws(gl, pre)
        _stencil_frame(gl, got)
        restore(gl)

    expected = diff.mesa_frame(mesa_scene)
    actual = diff.glemu_frame(glemu_scene)
    np.testing.assert_array_equal(got[EG], got[PGL])
    assert (np.abs(expected.astype(int) - actual.astype(int)) <= 1).all()
    ignored = {}

    def mesa_ignoring(gl):
        ortho(gl)
        transfer(gl)
        _stencil_draws(gl, ST.copy())
        restore(gl)
        _stencil_frame(gl, ignored)

    diff.mesa_frame(mesa_ignoring)
    assert (ignored[PGL] != got[PGL]).any()


def test_draw_stencil_bitmap_and_display_list():
    """GL_BITMAP stencil images write indices 0 and 1 (Mesa reports the format / type pair
    unsupported, endlessly: not compared); a display list keeps the indices and applies the
    transfer modes of its execution.  Checked against the specification's values."""
    import glemu

    bits = RNG.integers(0, 256, (10, 2), dtype=np.uint8)
    ctx = glemu.Context(64, 64)
    try:
        ortho(EG)
        EG.glPixelStorei(EG.GL_UNPACK_ALIGNMENT, 1)
        EG.glRasterPos2i(2, 3)
        EG.glDrawPixels(13, 10, EG.GL_STENCIL_INDEX, EG.GL_BITMAP, bits)
        lst = EG.glGenLists(1)
        EG.glNewList(lst, EG.GL_COMPILE)
        EG.glRasterPos2i(30, 3)
        EG.glDrawPixels(13, 10, EG.GL_STENCIL_INDEX, EG.GL_UNSIGNED_BYTE, ST)
        EG.glEndList()
        EG.glPixelTransferi(EG.GL_INDEX_OFFSET, 5)
        EG.glCallList(lst)
        EG.glPixelTransferi(EG.GL_INDEX_OFFSET, 0)
        v = np.asarray(EG.glReadPixels(0, 0, 64, 64, EG.GL_STENCIL_INDEX, EG.GL_UNSIGNED_INT))
        v = v.reshape(64, 64)  # PyOpenGL's (width, height) shape of the bottom-up rows
        np.testing.assert_array_equal(v[3:13, 2:15], np.unpackbits(bits, axis=1)[:, :13])
        np.testing.assert_array_equal(v[3:13, 30:43], (ST.astype(np.int64) + 5) & 0xFF)
    finally:
        ctx.release()


def test_draw_stencil_errors():
    """No stencil buffer: GL_INVALID_OPERATION (as glReadPixels of stencil)."""
    import glemu

    ctx = glemu.Context(16, 16, stencil=False)
    try:
        EG.glRasterPos2i(0, 0)
        with pytest.raises(GLError) as exc:
            EG.glDrawPixels(2, 2, EG.GL_STENCIL_INDEX, EG.GL_UNSIGNED_BYTE, bytes(8))
        assert exc.value.err == 0x502
    finally:
        ctx.release()


# -- depth components --------------------------------------------------------------------------
DEP = np.linspace(0.1, 0.9, 8 * 6).astype(np.float32).reshape(6, 8)
DEP_US = (np.linspace(0.05, 0.95, 8 * 6) * 65535).astype(np.uint16).reshape(6, 8)


def _depth_probe(gl, got):
    """The depth buffer read back into ``got[gl]``; then a quad at window depth 0.425, drawn
    where it is nearer, shows the depths in the frame."""
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.0)
    got[gl] = np.asarray(gl.glReadPixels(0, 0, 64, 64, gl.GL_DEPTH_COMPONENT,
                                         gl.GL_FLOAT)).reshape(64, 64)
    gl.glColor3f(1, 0, 0)
    gl.glRecti(0, 0, 64, 64)  # z 0: window depth 0.5
    gl.glColor3f(0, 0, 1)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (64, 0), (64, 64), (0, 64)):
        gl.glVertex3f(x, y, 0.15)
    gl.glEnd()


def test_draw_and_copy_depth(diff):
    """glDrawPixels of GL_DEPTH_COMPONENT (float data, scaled and biased, clamped; zoomed;
    unsigned short data): fragments with the image's depths and the raster colour, through the
    depth test; glCopyPixels(GL_DEPTH) without a transfer.  Depths as Mesa's within 2.5e-7
    (four steps of the 24-bit depth buffer: copied depths pass through float conversions in a
    different order; the frame's depth tests agree exactly)."""
    got = {}

    def scene(gl):
        ortho(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glColor3f(0.2, 0.8, 0.4)
        gl.glRasterPos2i(2, 3)
        gl.glDrawPixels(8, 6, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, DEP)
        gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 1.5)
        gl.glPixelTransferf(gl.GL_DEPTH_BIAS, -0.2)
        gl.glColor3f(0.9, 0.1, 0.7)
        gl.glRasterPos2i(20, 3)
        gl.glPixelZoom(1.5, 2)
        # (a copy: Mesa's glDrawPixels cache would reuse the image of the first draw)
        gl.glDrawPixels(8, 6, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, DEP.copy())
        gl.glPixelZoom(1, 1)
        gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 1.0)
        gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.0)
        gl.glRasterPos2i(40, 40)
        gl.glPixelZoom(2, 1.5)
        gl.glDrawPixels(8, 6, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_SHORT, DEP_US)
        gl.glPixelZoom(1, 1)
        gl.glRasterPos2i(2, 30)
        gl.glCopyPixels(0, 0, 30, 20, gl.GL_DEPTH)
        _depth_probe(gl, got)

    compare(diff, scene).assert_close(max_pixels=0, min_drawn=100)
    np.testing.assert_allclose(got[EG], got[PGL], rtol=0, atol=2.5e-7)
    assert (got[PGL] < 1).sum() > 200


def test_copy_depth_through_scale_bias(diff):
    """Deliberate difference: glCopyPixels(GL_DEPTH) applies GL_DEPTH_SCALE and GL_DEPTH_BIAS
    (section 4.3.3: as glDrawPixels would), which Mesa's glCopyPixels ignores: glemu's copy
    equals Mesa's glDrawPixels of the transferred depths."""
    copy = True
    got = {}
    transferred = np.clip(DEP * np.float32(1.2) + np.float32(-0.1), 0, 1).astype(np.float32)

    def glemu_scene(gl):
        ortho(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glRasterPos2i(2, 3)
        gl.glDrawPixels(8, 6, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, DEP)
        gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 1.2)
        gl.glPixelTransferf(gl.GL_DEPTH_BIAS, -0.1)
        gl.glRasterPos2i(20, 30)
        if copy:
            gl.glCopyPixels(2, 3, 8, 6, gl.GL_DEPTH)
        else:
            gl.glPixelZoom(2, 1.5)
            gl.glDrawPixels(8, 6, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, DEP.copy())
        _depth_probe(gl, got)
        restore(gl)

    def mesa_scene(gl):
        ortho(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glRasterPos2i(2, 3)
        gl.glDrawPixels(8, 6, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, DEP)
        gl.glRasterPos2i(20, 30)
        if not copy:
            gl.glPixelZoom(2, 1.5)
        gl.glDrawPixels(8, 6, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, transferred)
        _depth_probe(gl, got)
        restore(gl)

    expected = diff.mesa_frame(mesa_scene)
    actual = diff.glemu_frame(glemu_scene)
    assert (np.abs(expected.astype(int) - actual.astype(int)) <= 1).all()
    np.testing.assert_allclose(got[EG], got[PGL], rtol=0, atol=1e-6)
    plain = {}
    diff.mesa_frame(lambda gl: (glemu_scene(gl), plain.update(got)))
    assert np.abs(plain[PGL][30:36, 20:28] - got[EG][30:36, 20:28]).max() > 0.01
