"""Lighting state: the values glGetLightfv / glGetMaterialfv / glGetFloatv ... return, and the
errors glLight / glMaterial / glLightModel / glColorMaterial / glShadeModel raise, against Mesa
(GL 2.1 specification sections 2.14.1 - 2.14.3, 2.14.7, 6.1 and the command descriptions).

Every probe runs the same function on Mesa (PyOpenGL) and on glemu and compares the results;
floats must agree to 1e-6 (both store single precision: the only rounding is float32's, e.g.
of a position transformed by the modelview).
"""
from __future__ import annotations

import numpy as np
import pytest

GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION = 0x500, 0x501, 0x502


def _both(diff, fn):
    """(Mesa's result, glemu's result) of ``fn(gl)``, each on a fresh context state."""
    out = {}
    diff.mesa_frame(lambda gl: out.__setitem__("mesa", fn(gl)))
    diff.glemu_frame(lambda gl: out.__setitem__("glemu", fn(gl)))
    return out["mesa"], out["glemu"]


def _same(mesa, ours) -> None:
    assert len(mesa) == len(ours)
    for (name_m, m), (name_o, o) in zip(mesa, ours):
        assert name_m == name_o
        m, o = np.atleast_1d(np.asarray(m, dtype=np.float64)), np.atleast_1d(
            np.asarray(o, dtype=np.float64))
        assert m.shape == o.shape, f"{name_m}: shape {m.shape} (Mesa) vs {o.shape}"
        assert np.allclose(m, o, rtol=1e-6, atol=1e-6), f"{name_m}: Mesa {m}, glemu {o}"


def _error(gl, fn) -> int:
    """The GL error ``fn()`` leaves: PyOpenGL and glemu both raise GLError (``.err``)."""
    try:
        fn()
    except Exception as e:  # OpenGL.error.GLError / glemu.error.GLError
        if not hasattr(e, "err"):
            raise
        return int(e.err)
    return int(gl.glGetError())


def _error_in_begin(gl, fn) -> int:
    code = 0
    gl.glBegin(gl.GL_POINTS)
    try:
        fn()
    except Exception as e:
        if not hasattr(e, "err"):
            raise
        code = int(e.err)
    try:
        gl.glEnd()
    except Exception as e:  # PyOpenGL reports the pending error at glEnd
        if not hasattr(e, "err"):
            raise
        code = code or int(e.err)
    return code or int(gl.glGetError())


# --- queries -------------------------------------------------------------------------------------
_LIGHT_PNAMES = ["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION", "GL_SPOT_DIRECTION",
                 "GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF", "GL_CONSTANT_ATTENUATION",
                 "GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION"]
_MATERIAL_PNAMES = ["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_SHININESS",
                    "GL_COLOR_INDEXES"]


def _all_lights(gl, getter=None):
    getter = getter or gl.glGetLightfv
    return [(f"LIGHT{i} {p}", getter(gl.GL_LIGHT0 + i, getattr(gl, p)))
            for i in range(8) for p in _LIGHT_PNAMES]


def _all_materials(gl, getter=None):
    getter = getter or gl.glGetMaterialfv
    return [(f"{f} {p}", getter(getattr(gl, f), getattr(gl, p)))
            for f in ("GL_FRONT", "GL_BACK") for p in _MATERIAL_PNAMES]


def test_initial_light_and_material_state(diff):
    """Tables 6.10 - 6.12: LIGHT0's diffuse/specular are white, the others black, ..."""
    _same(*_both(diff, lambda gl: _all_lights(gl) + _all_materials(gl)))


def test_light_parameters_in_eye_space(diff):
    """GL_POSITION is multiplied by the modelview, GL_SPOT_DIRECTION by its upper 3x3, when
    glLight is called; queries return the eye-space values (section 2.14.2, 6.1.3)."""

    def probe(gl):
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.5, -1.0, 2.0)
        gl.glRotatef(33.0, 0.3, 1.0, 0.2)
        gl.glScalef(1.0, 2.0, 0.5)
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
        gl.glLightfv(gl.GL_LIGHT2, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
        gl.glLightfv(gl.GL_LIGHT3, gl.GL_POSITION, (0.5, 0.25, -1.0, 2.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, (0.0, 1.0, -1.0))
        gl.glLoadIdentity()  # later matrix changes do not move the lights
        gl.glLightfv(gl.GL_LIGHT4, gl.GL_AMBIENT, (0.1, 0.2, 0.3, 0.4))
        gl.glLightfv(gl.GL_LIGHT4, gl.GL_DIFFUSE, (-0.5, 2.0, 0.3, 1.0))  # not clamped
        gl.glLightfv(gl.GL_LIGHT4, gl.GL_SPECULAR, (0.7, 0.6, 0.5, 0.0))
        gl.glLightf(gl.GL_LIGHT4, gl.GL_SPOT_EXPONENT, 17.5)
        gl.glLightf(gl.GL_LIGHT4, gl.GL_SPOT_CUTOFF, 42.0)
        gl.glLighti(gl.GL_LIGHT5, gl.GL_SPOT_CUTOFF, 90)
        gl.glLightf(gl.GL_LIGHT4, gl.GL_CONSTANT_ATTENUATION, 0.5)
        gl.glLightf(gl.GL_LIGHT4, gl.GL_LINEAR_ATTENUATION, 0.25)
        gl.glLightf(gl.GL_LIGHT4, gl.GL_QUADRATIC_ATTENUATION, 0.125)
        gl.glLightiv(gl.GL_LIGHT6, gl.GL_POSITION, (1, -2, 3, 1))
        gl.glLightiv(gl.GL_LIGHT6, gl.GL_DIFFUSE, (2147483647, 0, -2147483647, 1073741824))
        return _all_lights(gl)

    _same(*_both(diff, probe))


def test_integer_light_and_material_queries(diff):
    """glGetLightiv / glGetMaterialiv: colours map linearly to the integer range, other values
    round to the nearest integer (section 6.1.2)."""

    def probe(gl):
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.25, 0.5, 1.0, 0.75))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (1.4, -2.6, 3.5, 1.0))
        gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 33.7)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, (0.1, 0.2, 0.3, 0.4))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 12.6)
        return [(f"LIGHT1 {p}", gl.glGetLightiv(gl.GL_LIGHT1, getattr(gl, p)))
                for p in ("GL_DIFFUSE", "GL_POSITION", "GL_SPOT_CUTOFF")] + [
            (f"{f} {p}", gl.glGetMaterialiv(getattr(gl, f), getattr(gl, p)))
            for f in ("GL_FRONT", "GL_BACK") for p in ("GL_EMISSION", "GL_SHININESS")]

    mesa, ours = _both(diff, probe)
    # integers: exact, except the +-1 of the colour mapping's rounding
    for (n, m), (_, o) in zip(mesa, ours):
        assert np.abs(np.asarray(m, np.int64) - np.asarray(o, np.int64)).max() <= 1, n


def test_material_values(diff):
    def probe(gl):
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.1, 0.2, 0.3, 0.4))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.5, 0.6, 0.7, 0.8))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.9, 1.5, -0.2, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (0.3, 0.3, 0.9, 1.0))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, (0.05, 0.0, 0.1, 1.0))
        gl.glMaterialf(gl.GL_BACK, gl.GL_SHININESS, 128.0)
        gl.glMateriali(gl.GL_FRONT, gl.GL_SHININESS, 7)
        gl.glMaterialiv(gl.GL_BACK, gl.GL_AMBIENT, (1073741824, 0, 2147483647, 2147483647))
        return _all_materials(gl)

    _same(*_both(diff, probe))


def test_material_between_begin_and_end_stays_current(diff):
    """glMaterial inside glBegin/glEnd changes the current material (section 2.14.3): after
    glEnd the queries return the last value given."""

    def probe(gl):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glBegin(gl.GL_TRIANGLES)
        for k in range(3):
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.1 * k, 0.2, 0.3, 1.0))
            gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 10.0 * k)
            gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, (0.0, 0.1 * k, 0.0, 1.0))
            gl.glVertex3f(0.1 * k, 0.2, 0.0)
        gl.glEnd()
        return _all_materials(gl)

    _same(*_both(diff, probe))


def test_current_normal_and_colour_after_end(diff):
    """The lighting inputs a batch leaves current (section 2.7): the next draw and the queries
    see the last glNormal / glColor given between glBegin and glEnd."""

    def probe(gl):
        gl.glColor3f(0.2, 0.7, 0.3)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor4f(0.5, 0.5, 0.1, 0.5)
        gl.glNormal3f(0.0, 2.0, 0.0)
        gl.glVertex3f(0.0, 0.0, 0.0)
        gl.glColor3f(0.3, 0.6, 0.9)
        gl.glNormal3f(0.6, 0.0, -0.8)
        gl.glVertex3f(1.0, 0.0, 0.0)
        gl.glVertex3f(0.0, 1.0, 0.0)
        gl.glEnd()
        return [("colour", gl.glGetFloatv(gl.GL_CURRENT_COLOR)),
                ("normal", gl.glGetFloatv(gl.GL_CURRENT_NORMAL))]

    mesa, ours = _both(diff, probe)
    _same(mesa, ours)
    assert np.allclose(ours[1][1], (0.6, 0.0, -0.8))


def test_light_model_and_shading_queries(diff):
    def probe(gl):
        q = []

        def snap(tag):
            for p in ("GL_LIGHT_MODEL_AMBIENT", "GL_LIGHT_MODEL_LOCAL_VIEWER",
                      "GL_LIGHT_MODEL_TWO_SIDE", "GL_LIGHT_MODEL_COLOR_CONTROL", "GL_SHADE_MODEL",
                      "GL_COLOR_MATERIAL_FACE", "GL_COLOR_MATERIAL_PARAMETER", "GL_MAX_LIGHTS"):
                q.append((f"{tag} float {p}", gl.glGetFloatv(getattr(gl, p))))
                q.append((f"{tag} int {p}", gl.glGetIntegerv(getattr(gl, p))))
            for p in ("GL_LIGHT_MODEL_LOCAL_VIEWER", "GL_LIGHT_MODEL_TWO_SIDE"):
                q.append((f"{tag} bool {p}", gl.glGetBooleanv(getattr(gl, p))))
            for cap in ("GL_LIGHTING", "GL_LIGHT0", "GL_LIGHT3", "GL_LIGHT7", "GL_COLOR_MATERIAL",
                        "GL_NORMALIZE", "GL_RESCALE_NORMAL"):
                q.append((f"{tag} enabled {cap}", gl.glIsEnabled(getattr(gl, cap))))
                q.append((f"{tag} bool {cap}", gl.glGetBooleanv(getattr(gl, cap))))

        snap("initial")
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.3, 0.5, 0.7))
        gl.glLightModelf(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 2.0)  # any non-zero is true
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glColorMaterial(gl.GL_BACK, gl.GL_SPECULAR)
        for cap in ("GL_LIGHTING", "GL_LIGHT3", "GL_LIGHT7", "GL_COLOR_MATERIAL",
                    "GL_NORMALIZE", "GL_RESCALE_NORMAL"):
            gl.glEnable(getattr(gl, cap))
        gl.glDisable(gl.GL_LIGHT0)
        snap("set")
        gl.glLightModeliv(gl.GL_LIGHT_MODEL_AMBIENT, (2147483647, 0, 1073741824, 2147483647))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 0)
        snap("reset")
        return q

    _same(*_both(diff, probe))


@pytest.mark.parametrize("mode", ["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION",
                                  "GL_AMBIENT_AND_DIFFUSE"])
@pytest.mark.parametrize("face", ["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"])
def test_color_material_keeps_the_colour_after_disable(diff, face, mode):
    """Section 2.14.3: while GL_COLOR_MATERIAL is on, the tracked material parameters take the
    current colour (at glEnable, at glColor, at glColorMaterial, and per vertex); disabling it
    leaves the last colour in the material.  glMaterial of a tracked parameter while enabled
    is overridden by the next colour."""

    def probe(gl):
        q = []
        gl.glColor4f(0.9, 0.1, 0.4, 0.6)
        gl.glColorMaterial(getattr(gl, face), getattr(gl, mode))
        gl.glEnable(gl.GL_COLOR_MATERIAL)  # takes the current colour at once
        q += [("enable " + n, v) for n, v in _all_materials(gl)]
        gl.glColor3f(0.2, 0.7, 0.3)
        q += [("glColor " + n, v) for n, v in _all_materials(gl)]
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(0.5, 0.5, 0.1)
        gl.glVertex3f(0.0, 0.0, 0.0)
        gl.glColor3f(0.3, 0.6, 0.9)
        gl.glVertex3f(1.0, 0.0, 0.0)
        gl.glVertex3f(0.0, 1.0, 0.0)
        gl.glEnd()
        q += [("begin/end " + n, v) for n, v in _all_materials(gl)]
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(1.0, 1.0, 1.0)  # no longer tracked
        q += [("disabled " + n, v) for n, v in _all_materials(gl)]
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColorMaterial(gl.GL_FRONT, gl.GL_EMISSION)  # retargeting picks up the colour
        q += [("retarget " + n, v) for n, v in _all_materials(gl)]
        return q

    _same(*_both(diff, probe))


def test_color_material_disabled_frame(diff):
    """The colour a material kept from GL_COLOR_MATERIAL is what lights the next draw."""
    from lighting_common import issue, lit, ortho, sphere_prims

    def scene(gl):
        ortho(gl)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.7, 1.0, 0.0))
        lit(gl)
        gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(0.8, 0.3, 0.1)
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(0.0, 0.0, 1.0)  # ignored by lighting now
        issue(gl, sphere_prims())

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=1500)
    r, g, b = c.actual[32, 32, :3].astype(int)
    assert r > g > b  # the orange material, not the blue colour


def test_push_pop_lighting_bit(diff):
    """GL_LIGHTING_BIT (Table 6.11 - 6.13) saves lights, materials, the light model, the shade
    model and the light enables.  (Mesa 22.3 fails to restore a material changed *after* a
    glLight call inside the push - the material comes back as last set; the spec restores it,
    as glemu does.  The materials are therefore changed first here.)"""

    def probe(gl):
        gl.glLightfv(gl.GL_LIGHT2, gl.GL_DIFFUSE, (0.1, 0.2, 0.3, 1.0))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 5.0)
        gl.glPushAttrib(gl.GL_LIGHTING_BIT)
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 50.0)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.9, 0.1, 0.1, 1.0))
        gl.glLightfv(gl.GL_LIGHT2, gl.GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
        gl.glLightfv(gl.GL_LIGHT2, gl.GL_POSITION, (1.0, 1.0, 1.0, 1.0))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glEnable(gl.GL_LIGHT2)
        gl.glPopAttrib()
        return _all_lights(gl) + _all_materials(gl) + [
            ("two side", gl.glGetIntegerv(gl.GL_LIGHT_MODEL_TWO_SIDE)),
            ("shade", gl.glGetIntegerv(gl.GL_SHADE_MODEL)),
            ("light2", gl.glIsEnabled(gl.GL_LIGHT2))]

    mesa, ours = _both(diff, probe)
    _same(mesa, ours)
    assert dict(ours)["GL_FRONT GL_SHININESS"] == 5.0


def test_push_pop_restores_material_set_after_a_light(diff):
    """The case Mesa 22.3 gets wrong (see above): glemu restores the material, as the spec
    says; Mesa's value is checked too, so that a fixed Mesa shows up here."""

    def probe(gl):
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 5.0)
        gl.glPushAttrib(gl.GL_LIGHTING_BIT)
        gl.glLightfv(gl.GL_LIGHT2, gl.GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 50.0)
        gl.glPopAttrib()
        return float(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS))

    assert _both(diff, probe) == (50.0, 5.0)


# --- errors ----------------------------------------------------------------------------------------
_ERRORS = {
    # out-of-range values: GL_INVALID_VALUE (section 2.14.2 / the glLight, glMaterial pages)
    "spot cutoff 95": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 95.0),
    "spot cutoff 179": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 179.0),
    "spot cutoff -1": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, -1.0),
    "spot cutoff 180": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 180.0),
    "spot cutoff 90": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 90.0),
    "spot exponent 129": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 129.0),
    "spot exponent -1": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, -1.0),
    "spot exponent 128": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 128.0),
    "spot exponent iv 129": lambda gl: gl.glLightiv(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, (129,)),
    "shininess 200": lambda gl: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 200.0),
    "shininess 128.5": lambda gl: gl.glMaterialf(gl.GL_BACK, gl.GL_SHININESS, 128.5),
    "shininess -1": lambda gl: gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, -1.0),
    "shininess fv 200": lambda gl: gl.glMaterialfv(gl.GL_FRONT, gl.GL_SHININESS, (200.0,)),
    "constant attenuation -1": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION,
                                                      -1.0),
    "linear attenuation -0.5": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION,
                                                      -0.5),
    "quadratic attenuation -2": lambda gl: gl.glLightf(gl.GL_LIGHT3,
                                                       gl.GL_QUADRATIC_ATTENUATION, -2.0),
    "attenuation 0": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, 0.0),
    # bad enums
    "GL_LIGHT8": lambda gl: gl.glLightf(gl.GL_LIGHT0 + 8, gl.GL_SPOT_EXPONENT, 1.0),
    "light pname": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SHININESS, 1.0),
    "material face": lambda gl: gl.glMaterialf(gl.GL_LEFT, gl.GL_SHININESS, 1.0),
    "material pname": lambda gl: gl.glMaterialfv(gl.GL_FRONT, gl.GL_POSITION, (1, 1, 1, 1)),
    "get material FRONT_AND_BACK": lambda gl: gl.glGetMaterialfv(gl.GL_FRONT_AND_BACK,
                                                                 gl.GL_DIFFUSE),
    "get material pname": lambda gl: gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_POSITION),
    "get light pname": lambda gl: gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SHININESS),
    "get GL_LIGHT8": lambda gl: gl.glGetLightfv(gl.GL_LIGHT0 + 8, gl.GL_DIFFUSE),
    "light model pname": lambda gl: gl.glLightModeli(gl.GL_SHININESS, 1),
    "color control value": lambda gl: gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL,
                                                       gl.GL_FRONT),
    "color material face": lambda gl: gl.glColorMaterial(gl.GL_LEFT, gl.GL_DIFFUSE),
    "color material mode": lambda gl: gl.glColorMaterial(gl.GL_FRONT, gl.GL_SHININESS),
    "shade model": lambda gl: gl.glShadeModel(gl.GL_FRONT),
}


@pytest.mark.parametrize("name", list(_ERRORS))
def test_errors_match_mesa(diff, name):
    fn = _ERRORS[name]
    mesa, ours = _both(diff, lambda gl: _error(gl, lambda: fn(gl)))
    assert ours == mesa, f"{name}: Mesa 0x{mesa:X}, glemu 0x{ours:X}"


def test_rejected_values_leave_the_state_alone(diff):
    def probe(gl):
        gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 30.0)
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 9.0)
        for fn in (lambda: gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 95.0),
                   lambda: gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, 129.0),
                   lambda: gl.glLightf(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, -1.0),
                   lambda: gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 200.0)):
            assert _error(gl, fn) == GL_INVALID_VALUE
        return _all_lights(gl) + _all_materials(gl)

    _same(*_both(diff, probe))


_IN_BEGIN = {
    "glLightf": (lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 1.0), GL_INVALID_OPERATION),
    "glLightModeli": (lambda gl: gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1),
                      GL_INVALID_OPERATION),
    "glColorMaterial": (lambda gl: gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE),
                        GL_INVALID_OPERATION),
    "glShadeModel": (lambda gl: gl.glShadeModel(gl.GL_FLAT), GL_INVALID_OPERATION),
    "glGetLightfv": (lambda gl: gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE), GL_INVALID_OPERATION),
    "glGetMaterialfv": (lambda gl: gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE),
                        GL_INVALID_OPERATION),
    # glMaterial is legal between glBegin and glEnd, and still checks its arguments
    "glMaterialf ok": (lambda gl: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0), 0),
    "glMaterialf 300": (lambda gl: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 300.0),
                        GL_INVALID_VALUE),
    "glMaterialf pname": (lambda gl: gl.glMaterialf(gl.GL_FRONT, gl.GL_POSITION, 3.0),
                          GL_INVALID_ENUM),
}


@pytest.mark.parametrize("name", list(_IN_BEGIN))
def test_errors_between_begin_and_end(diff, name):
    fn, expected = _IN_BEGIN[name]
    mesa, ours = _both(diff, lambda gl: _error_in_begin(gl, lambda: fn(gl)))
    assert (mesa, ours) == (expected, expected)


# The scalar forms glLightf/i, glLightModelf/i and glMaterialf/i take only single-valued
# parameters: the GL 2.1 specification (section 2.14.2, and the reference pages' error lists:
# "GL_INVALID_ENUM is generated if ... pname is not an accepted value") makes a vector
# parameter GL_INVALID_ENUM.  Mesa accepts these calls without an error (it reads the one
# value it was given); glemu follows the specification.
_SCALAR_WITH_VECTOR = {
    "glLightf GL_POSITION": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_POSITION, 1.0),
    "glLightf GL_DIFFUSE": lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_DIFFUSE, 1.0),
    "glLighti GL_SPOT_DIRECTION": lambda gl: gl.glLighti(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, 1),
    "glLightModelf GL_LIGHT_MODEL_AMBIENT": lambda gl: gl.glLightModelf(
        gl.GL_LIGHT_MODEL_AMBIENT, 0.5),
    "glMaterialf GL_DIFFUSE": lambda gl: gl.glMaterialf(gl.GL_FRONT, gl.GL_DIFFUSE, 0.5),
    "glMateriali GL_AMBIENT": lambda gl: gl.glMateriali(gl.GL_FRONT, gl.GL_AMBIENT, 1),
}


@pytest.mark.parametrize("name", list(_SCALAR_WITH_VECTOR))
def test_scalar_form_with_vector_parameter_is_invalid_enum(diff, name):
    fn = _SCALAR_WITH_VECTOR[name]

    def probe(gl):
        before = _all_lights(gl) + _all_materials(gl)
        err = _error(gl, lambda: fn(gl))
        return err, before, _all_lights(gl) + _all_materials(gl)

    (mesa_err, _, _), (ours, before, after) = _both(diff, probe)
    assert mesa_err == 0  # Mesa's divergence from the spec, recorded so a change shows up
    assert ours == GL_INVALID_ENUM
    _same(before, after)  # and the erroneous call changed nothing
