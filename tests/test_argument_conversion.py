"""How arguments reach GL, as PyOpenGL passes them: integers out of a C type's range wrap as
ctypes wraps them, GL's single-precision initial values read back as Mesa's, and an argument
that is not a number never leaves the context unusable."""
from __future__ import annotations

import numpy as np
import pytest
from core_support import glemu_query, mesa_query


WRAPS = {
    "color3ub": lambda gl: gl.glColor3ub(300, -1, 255),
    "color4ub": lambda gl: gl.glColor4ub(256, 511, -128, 1000),
    "color3b": lambda gl: gl.glColor3b(200, -129, 127),
    "color3s": lambda gl: gl.glColor3s(40000, -40000, 32767),
    "color3us": lambda gl: gl.glColor3us(70000, -1, 65535),
    "color3i": lambda gl: gl.glColor3i(2 ** 31, -(2 ** 31) - 1, 7),
    "color3ui": lambda gl: gl.glColor3ui(2 ** 32 + 5, -1, 0),
    "color3ubv": lambda gl: gl.glColor3ubv([300, 20, 40]),
}


@pytest.mark.parametrize("name", sorted(WRAPS))
def test_integer_colours_wrap_like_ctypes(diff, name):
    def fn(gl):
        WRAPS[name](gl)
        return [round(float(v), 5) for v in gl.glGetFloatv(gl.GL_CURRENT_COLOR)]

    assert glemu_query(diff, fn) == mesa_query(diff, fn)


def test_integer_normals_wrap_like_ctypes(diff):
    def fn(gl):
        gl.glNormal3b(200, -129, 5)
        a = [round(float(v), 5) for v in gl.glGetFloatv(gl.GL_CURRENT_NORMAL)]
        gl.glNormal3s(40000, 3, -40000)
        return a + [round(float(v), 5) for v in gl.glGetFloatv(gl.GL_CURRENT_NORMAL)]

    assert glemu_query(diff, fn) == mesa_query(diff, fn)


def test_initial_values_are_single_precision(diff):
    """0.2 and 0.8 (the default ambient, diffuse and scene ambient) are held in single
    precision: their integer forms are Mesa's."""
    def fn(gl):
        return ([int(v) for v in gl.glGetMaterialiv(gl.GL_FRONT, gl.GL_DIFFUSE)]
                + [int(v) for v in gl.glGetMaterialiv(gl.GL_BACK, gl.GL_AMBIENT)]
                + [int(v) for v in gl.glGetIntegerv(gl.GL_LIGHT_MODEL_AMBIENT)])

    assert glemu_query(diff, fn) == mesa_query(diff, fn)


def _triangle(gl):
    gl.glColor3f(0.2, 0.7, 0.4)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-0.8, -0.7)
    gl.glVertex2f(0.9, -0.3)
    gl.glVertex2f(0.1, 0.8)
    gl.glEnd()


@pytest.mark.parametrize("bad", ["string", "none", "list"])
def test_a_vertex_that_is_not_a_number_drops_its_batch_only(diff, bad):
    """PyOpenGL refuses such an argument at the call (ctypes); glemu records immediate-mode
    calls unconverted, so it refuses it when the batch is drawn - the next call that needs the
    frame - with a TypeError, drops that batch, and the context draws on as before."""
    import glemu.GL as G

    value = {"string": "1", "none": None, "list": [1.0]}[bad]
    ctx = diff.glemu
    ctx.reset()
    G.glBegin(G.GL_TRIANGLES)
    G.glVertex3f(value, 0.0, 0.0)
    G.glVertex3f(1.0, 0.0, 0.0)
    G.glVertex3f(0.0, 1.0, 0.0)
    G.glEnd()
    with pytest.raises(TypeError, match="not a number"):
        ctx.read_pixels()
    assert G.glGetError() == 0
    diff.compare(_triangle).assert_close(max_pixels=0, min_drawn=500)


def test_attributes_outside_a_batch_convert_numpy_scalars(diff):
    def scene(gl):
        gl.glNormal3f(np.float32(0.0), np.int64(0), np.float64(1.0))
        gl.glColor4f(np.float32(0.25), np.uint8(1), 0, 1)
        gl.glTexCoord2f(np.int32(0), np.float16(0.5))
        _triangle(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=500)
    assert all(type(v) is float for v in diff.glemu.state.current.normal)


def test_colour_integer_queries_truncate_like_mesa(diff):
    """Section 6.1.2 maps colours and normals linearly to integers and leaves the rounding
    open; Mesa truncates the single-precision value times 2^31 - 1, and glemu does the same
    for every colour query (lights, materials, current colour and normal, clear, fog, scene
    ambient, texture environment)."""
    def fn(gl):
        c = [0.5, 0.2, 0.8, -0.3]
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, c)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, c)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, c)
        gl.glColor4f(*c)
        gl.glNormal3f(0.5, -0.2, 0.8)
        gl.glClearColor(0.5, 0.2, 0.8, 0.3)
        gl.glFogfv(gl.GL_FOG_COLOR, [0.5, 0.2, 0.8, 0.3])
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, [0.5, 0.2, 0.8, 0.3])
        got = [gl.glGetLightiv(gl.GL_LIGHT1, gl.GL_DIFFUSE),
               gl.glGetMaterialiv(gl.GL_FRONT, gl.GL_SPECULAR)]
        got += [gl.glGetIntegerv(p) for p in (gl.GL_LIGHT_MODEL_AMBIENT, gl.GL_CURRENT_COLOR,
                                              gl.GL_CURRENT_NORMAL, gl.GL_COLOR_CLEAR_VALUE,
                                              gl.GL_FOG_COLOR)]
        got.append(gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR))
        gl.glClearColor(0, 0, 0, 0)
        return [[int(v) for v in np.asarray(g).reshape(-1)] for g in got]

    assert glemu_query(diff, fn) == mesa_query(diff, fn)


def _rgb_rows(gl, width, height):
    """A tightly packed numpy RGB image (rows of 3 * width bytes) uploaded under the default
    GL_UNPACK_ALIGNMENT of 4, and read back."""
    img = (np.arange(width * height * 3) % 251).astype(np.uint8).reshape(height, width, 3)
    t = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, t)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, width, height, 0, gl.GL_RGB,
                    gl.GL_UNSIGNED_BYTE, img)
    out = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    gl.glDeleteTextures([t])
    return np.frombuffer(out, np.uint8) if isinstance(out, bytes) else np.asarray(out)


@pytest.mark.parametrize("width, height", [(5, 3), (7, 9), (30, 2)])
def test_unaligned_numpy_rows_shear_as_on_mesa(diff, width, height):
    """Rows of a tightly packed RGB array whose length is not a multiple of 4 are read at the
    aligned stride, as GL reads them (the classic sheared texture of a program that forgot
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)); the array is shorter than GL reads, and the bytes
    past its end - whatever memory follows it under Mesa - are zeros in glemu, so the
    comparison leaves out the last row's pixels that reach them."""
    ours = glemu_query(diff, lambda gl: _rgb_rows(gl, width, height))
    mesa = mesa_query(diff, lambda gl: _rgb_rows(gl, width, height))
    ours = np.asarray(ours).reshape(height, width, 3)
    mesa = np.asarray(mesa).reshape(height, width, 3)
    stride = -(-3 * width // 4) * 4
    size = width * height * 3
    inside = [max(0, min(width, (size - j * stride) // 3)) for j in range(height)]
    assert sum(inside) < width * height  # GL reads past the array's end
    for j, n in enumerate(inside):  # the pixels of each row wholly inside the array
        assert (ours[j, :n] == mesa[j, :n]).all(), j
    if height > 1 and stride != 3 * width:
        assert ours[1, 0, 0] == stride % 251  # the second row starts at the aligned stride


def test_glu_build_mipmaps_takes_an_unaligned_numpy_image(diff):
    """gluBuild2DMipmaps of a 5x3 RGB numpy image (rows of 15 bytes, read at 16): success (0)
    and the 4x4 level 0 libGLU scales it to, as on Mesa."""
    import glemu.GLU as EGLU
    from OpenGL import GLU as PGLU

    def fn(gl):
        glu = EGLU if gl.__name__.startswith("glemu") else PGLU
        t = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, t)
        img = np.zeros((3, 5, 3), np.uint8)
        img[..., 0] = 200
        r = glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 5, 3, gl.GL_RGB,
                                  gl.GL_UNSIGNED_BYTE, img)
        sizes = [int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, p))
                 for p in (gl.GL_TEXTURE_WIDTH, gl.GL_TEXTURE_HEIGHT)]
        gl.glDeleteTextures([t])
        return int(r), sizes

    assert glemu_query(diff, fn) == mesa_query(diff, fn) == (0, [4, 4])
