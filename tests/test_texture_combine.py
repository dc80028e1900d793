"""GL_COMBINE texture environments (GL 1.3 texture_env_combine with GL 1.4's crossbar; GL 2.1
section 3.8.13, Tables 3.23 - 3.25) against Mesa: every RGB and alpha function under each
scale, every source and operand, every texture base format, combiners on several units
(previous results, crossbar sources, also naming a unit that does not texture), display
lists, the attribute stack, the queries and the errors.  0 differing pixels."""
from __future__ import annotations

import numpy as np
import pytest
from core_support import glemu_query, mesa_query

FUNCTIONS = ["GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE",
             "GL_SUBTRACT", "GL_DOT3_RGB", "GL_DOT3_RGBA"]
FORMATS = ["GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_RGB",
           "GL_RGBA"]


def _texture(gl, seed, fmt="GL_RGBA"):
    img = np.random.default_rng(seed).integers(0, 256, (8, 8, 4), dtype=np.uint8)
    t = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, t)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, fmt), 8, 8, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, img)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    return t


def _env(gl, **params):
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
    for name, value in params.items():
        pname = getattr(gl, f"GL_{name.upper()}")
        if name.endswith("scale"):
            gl.glTexEnvf(gl.GL_TEXTURE_ENV, pname, value)
        else:
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, pname, getattr(gl, value))


def _quad(gl, units=1):
    gl.glBegin(gl.GL_QUADS)
    for s, t, x, y in ((0, 0, -1, -1), (1, 0, 1, -1), (1, 1, 1, 1), (0, 1, -1, 1)):
        gl.glColor4f(0.2 + 0.3 * s, 0.9 - 0.5 * t, 0.5, 0.3 + 0.5 * s)
        for u in range(units):
            gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + u, (s, t, s * 0.5)[u % 3], (t, s, t)[u % 3])
        gl.glVertex2f(x, y)
    gl.glEnd()


def _cleanup(gl, textures, units=1):
    for u in reversed(range(units)):
        gl.glActiveTexture(gl.GL_TEXTURE0 + u)
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glDeleteTextures(textures)


ARGS = {"source0_rgb": "GL_TEXTURE", "source1_rgb": "GL_PRIMARY_COLOR",
        "source2_rgb": "GL_CONSTANT", "source0_alpha": "GL_TEXTURE",
        "source1_alpha": "GL_PREVIOUS", "source2_alpha": "GL_CONSTANT",
        "operand1_rgb": "GL_ONE_MINUS_SRC_COLOR", "operand2_rgb": "GL_SRC_ALPHA",
        "operand1_alpha": "GL_ONE_MINUS_SRC_ALPHA"}


@pytest.mark.parametrize("scale", [1.0, 2.0, 4.0])
@pytest.mark.parametrize("function", FUNCTIONS)
def test_functions_and_scales(diff, function, scale):
    alpha = function if "DOT3" not in function else "GL_INTERPOLATE"

    def scene(gl):
        t = _texture(gl, 1)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.3, 0.6, 0.9, 0.4))
        _env(gl, combine_rgb=function, combine_alpha=alpha, rgb_scale=scale,
             alpha_scale=4.0 / scale, **ARGS)
        _quad(gl)
        _cleanup(gl, [t])

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=0)
    assert diff.glemu.renderer.programs  # drew through a program (not a fallback)


@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("operand", ["GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA",
                                     "GL_ONE_MINUS_SRC_ALPHA"])
def test_formats_and_operands(diff, fmt, operand):
    alpha_operand = operand if "ALPHA" in operand else "GL_SRC_ALPHA"

    def scene(gl):
        t = _texture(gl, 2, fmt)
        _env(gl, combine_rgb="GL_INTERPOLATE", combine_alpha="GL_MODULATE",
             source0_rgb="GL_TEXTURE", operand0_rgb=operand, source1_rgb="GL_PREVIOUS",
             source2_rgb="GL_TEXTURE", operand2_rgb=alpha_operand,
             source0_alpha="GL_TEXTURE", operand0_alpha=alpha_operand,
             source1_alpha="GL_PRIMARY_COLOR")
        _quad(gl)
        _cleanup(gl, [t])

    diff.compare(scene).assert_close(max_pixels=0)


@pytest.mark.parametrize("crossbar", ["GL_TEXTURE0", "GL_TEXTURE2", "GL_TEXTURE2_off",
                                      "GL_TEXTURE5", "GL_CONSTANT"])
def test_units_chain_with_crossbar_sources(diff, crossbar):
    """Unit 0 modulates, unit 1 combines the previous result with a crossbar source (unit 0's
    texel, unit 2's - also when unit 2 does not texture -, a unit beyond the last), unit 2
    decals."""
    source = crossbar.replace("_off", "")

    def scene(gl):
        ts = []
        gl.glActiveTexture(gl.GL_TEXTURE0)
        ts.append(_texture(gl, 1))
        gl.glActiveTexture(gl.GL_TEXTURE1)
        ts.append(_texture(gl, 2, "GL_LUMINANCE"))
        _env(gl, combine_rgb="GL_INTERPOLATE", source0_rgb="GL_PREVIOUS",
             source1_rgb=source, source2_rgb="GL_TEXTURE", operand2_rgb="GL_SRC_COLOR",
             combine_alpha="GL_ADD", source0_alpha="GL_PRIMARY_COLOR", source1_alpha=source)
        gl.glActiveTexture(gl.GL_TEXTURE2)
        ts.append(_texture(gl, 3))
        if crossbar.endswith("_off"):
            gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
        _quad(gl, 3)
        _cleanup(gl, ts, 3)

    diff.compare(scene).assert_close(max_pixels=0)


def test_combiners_in_a_display_list_and_the_attribute_stack(diff):
    def scene(gl):
        t = _texture(gl, 4)
        n = gl.glGenLists(1)
        gl.glNewList(n, gl.GL_COMPILE)
        _env(gl, combine_rgb="GL_ADD_SIGNED", source1_rgb="GL_CONSTANT", rgb_scale=2.0)
        gl.glEndList()
        gl.glPushAttrib(gl.GL_TEXTURE_BIT)
        gl.glCallList(n)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.7, 0.2, 0.4, 1.0))
        gl.glPushMatrix()
        gl.glScalef(0.5, 0.5, 1.0)
        _quad(gl)
        gl.glPopMatrix()
        gl.glPopAttrib()  # back to GL_MODULATE
        gl.glTranslatef(0.5, 0.5, 0.0)
        gl.glScalef(0.5, 0.5, 1.0)
        _quad(gl)
        gl.glDeleteLists(n, 1)
        _cleanup(gl, [t])

    diff.compare(scene).assert_close(max_pixels=0)


QUERIES = ["GL_COMBINE_RGB", "GL_COMBINE_ALPHA", "GL_SOURCE0_RGB", "GL_SOURCE1_RGB",
           "GL_SOURCE2_RGB", "GL_SOURCE0_ALPHA", "GL_SOURCE1_ALPHA", "GL_SOURCE2_ALPHA",
           "GL_OPERAND0_RGB", "GL_OPERAND1_RGB", "GL_OPERAND2_RGB", "GL_OPERAND0_ALPHA",
           "GL_OPERAND1_ALPHA", "GL_OPERAND2_ALPHA", "GL_RGB_SCALE", "GL_ALPHA_SCALE"]


def test_queries_initial_set_and_per_unit(diff):
    def fn(gl):
        def ask():
            return [float(gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, getattr(gl, q))) for q in QUERIES]

        got = [ask()]
        gl.glActiveTexture(gl.GL_TEXTURE1)
        _env(gl, combine_rgb="GL_DOT3_RGBA", combine_alpha="GL_SUBTRACT",
             source2_rgb="GL_TEXTURE3", source1_alpha="GL_PRIMARY_COLOR",
             operand0_rgb="GL_ONE_MINUS_SRC_ALPHA", operand2_alpha="GL_ONE_MINUS_SRC_ALPHA",
             rgb_scale=4.0, alpha_scale=2.0)
        got.append(ask())
        got.append([int(gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE))])
        gl.glActiveTexture(gl.GL_TEXTURE0)
        got.append(ask())  # unit 0 untouched
        gl.glActiveTexture(gl.GL_TEXTURE1)
        gl.glPushAttrib(gl.GL_TEXTURE_BIT)
        _env(gl, combine_rgb="GL_REPLACE", rgb_scale=1.0)
        gl.glPopAttrib()
        got.append(ask())
        _env(gl, combine_rgb="GL_MODULATE", combine_alpha="GL_MODULATE",
             source2_rgb="GL_CONSTANT", source1_alpha="GL_PREVIOUS",
             operand0_rgb="GL_SRC_COLOR", operand2_alpha="GL_SRC_ALPHA",
             rgb_scale=1.0, alpha_scale=1.0)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        return got

    assert glemu_query(diff, fn) == mesa_query(diff, fn)


ERRORS = {
    "alpha_dot3": ("glTexEnvi", "GL_COMBINE_ALPHA", "GL_DOT3_RGB"),
    "rgb_bad_function": ("glTexEnvi", "GL_COMBINE_RGB", "GL_DECAL"),
    "bad_source": ("glTexEnvi", "GL_SOURCE0_RGB", "GL_SRC_COLOR"),
    "alpha_colour_operand": ("glTexEnvi", "GL_OPERAND0_ALPHA", "GL_SRC_COLOR"),
    "bad_operand": ("glTexEnvi", "GL_OPERAND1_RGB", "GL_TEXTURE"),
    "scale_3": ("glTexEnvf", "GL_RGB_SCALE", 3.0),
    "alpha_scale_half": ("glTexEnvf", "GL_ALPHA_SCALE", 0.5),
}


@pytest.mark.parametrize("name", sorted(ERRORS))
def test_errors_like_mesa(diff, name):
    func, pname, value = ERRORS[name]

    def fn(gl):
        v = getattr(gl, value) if isinstance(value, str) else value
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
        try:
            getattr(gl, func)(gl.GL_TEXTURE_ENV, getattr(gl, pname), v)
        except Exception as e:  # GLError, PyOpenGL's or glemu's
            code = int(e.err)
        else:
            code = int(gl.glGetError())
        state = float(gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, getattr(gl, pname)))  # unchanged
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        return code, state

    assert glemu_query(diff, fn) == mesa_query(diff, fn)
    assert glemu_query(diff, fn)[0] != 0
