"""The fixed-function lighting model (GL 2.1 specification, sections 2.14.1 - 2.14.3, 2.14.6,
2.14.7 and 2.11.3), Gouraud and flat, against Mesa's fixed-function pipeline.

Every scene runs unchanged on Mesa (PyOpenGL) and on glemu; the frames must be pixel-identical:
a pixel differs when a channel is off by more than 1 (``Comparison``), and the allowed count is
0 for every scene here (measured: 0 differing pixels in each).  Scenes keep vertices off pixel
centres/boundaries so that no rasterization tie can differ.  Each scene also checks it drew
something (``min_drawn``), and where a feature could be a no-op, a second assertion shows that it
changes the frame, so a test cannot pass by ignoring the feature.
"""
from __future__ import annotations

import numpy as np
import pytest
from differential import Comparison
from lighting_common import (
    cylinder_prims,
    issue,
    lit,
    ortho,
    perspective,
    sphere_prims,
    torus_prims,
)


def _frames_differ(a: np.ndarray, b: np.ndarray, at_least: int = 50) -> None:
    n = int((np.abs(a.astype(int) - b.astype(int)).max(-1) > 1).sum())
    assert n >= at_least, f"the feature changed only {n} pixels: the comparison would be vacuous"


def _sphere_scene(view, setup, prims=None):
    """A lit sphere: ``view(gl)``, then ``setup(gl)`` sets lights / material / model."""

    def scene(gl):
        view(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        setup(gl)
        issue(gl, prims if prims is not None else sphere_prims())

    return scene


def _check(diff, scene, min_drawn=300):
    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=min_drawn)
    return c


# --- light types, attenuation, spotlights -------------------------------------------------------
def _directional(gl):
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.7, 1.0, 0.0))
    lit(gl)


def _point(gl):
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.8, 0.9, 1.0, 1.0))
    lit(gl)


def _homogeneous_point(gl):
    # w != 1: the position is dehomogenized (0.4, 0.45, 0.5) * 2 / 2
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.6, 1.8, 2.0, 2.0))
    lit(gl)


def _spot(gl):
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 2.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.1, 0.1, -1.0))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 20.0)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 10.0)
    lit(gl)


def _directional_spot(direction, cutoff, exponent):
    """Section 2.14.1 applies the spot factor to directional lights too (P_pli V is then the
    reversed light direction); Mesa does the same.  The factor is constant over the scene."""

    def setup(gl):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.3, 1.0, 0.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, direction)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, cutoff)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, exponent)
        lit(gl)

    return setup


LIGHT_TYPES = {
    "directional": (ortho, _directional),
    "point": (perspective, _point),
    "point-w2": (perspective, _homogeneous_point),
    "spot": (perspective, _spot),
    # inside the cone, the exponent dims the whole scene uniformly
    "directional-spot-inside": (ortho, _directional_spot((0.1, -0.3, -1.0), 30.0, 40.0)),
    # outside the cone: only the global ambient term is left
    "directional-spot-outside": (ortho, _directional_spot((0.0, 0.0, 1.0), 30.0, 0.0)),
}


@pytest.mark.parametrize("name", list(LIGHT_TYPES))
def test_light_types(diff, name):
    view, setup = LIGHT_TYPES[name]
    _check(diff, _sphere_scene(view, setup))


def _attenuated(k0, k1, k2):
    def setup(gl):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.8, 0.9, 1.0, 1.0))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, k0)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, k1)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, k2)
        lit(gl)

    return setup


@pytest.mark.parametrize("k", [(0.4, 0.0, 0.0), (1.0, 0.5, 0.0), (1.0, 0.0, 0.3),
                               (0.2, 0.3, 0.25), (0.0, 0.7, 0.0)],
                         ids=["constant", "linear", "quadratic", "all", "linear-only"])
def test_attenuation(diff, k):
    c = _check(diff, _sphere_scene(perspective, _attenuated(*k)))
    plain = diff.mesa_frame(_sphere_scene(perspective, _point))
    _frames_differ(c.expected, plain)


def test_attenuation_ignored_for_directional_lights(diff):
    """att_i = 1 for a light whose w is 0 (section 2.14.1)."""

    def setup(gl):
        _directional(gl)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, 3.0)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, 2.0)

    c = _check(diff, _sphere_scene(ortho, setup))
    plain = diff.glemu_frame(_sphere_scene(ortho, _directional))
    assert np.array_equal(c.actual, plain)


@pytest.mark.parametrize("cutoff,exponent", [(5.0, 0.0), (25.0, 0.0), (25.0, 12.0),
                                             (60.0, 128.0), (90.0, 3.0), (0.0, 0.0)])
def test_spot_cutoff_and_exponent(diff, cutoff, exponent):
    def setup(gl):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.2, 1.5, 1.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (-0.2, -0.1, -1.0))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, cutoff)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, exponent)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.3, 0.3, 0.3, 1.0))
        lit(gl)

    _check(diff, _sphere_scene(perspective, setup))


# --- light model -------------------------------------------------------------------------------
@pytest.mark.parametrize("local", [False, True], ids=["distant-viewer", "local-viewer"])
@pytest.mark.parametrize("light", ["directional", "point"])
def test_local_and_distant_viewer(diff, local, light):
    def setup(gl):
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE if local else gl.GL_FALSE)
        (_directional if light == "directional" else _point)(gl)
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 6.0)

    c = _check(diff, _sphere_scene(perspective, setup))
    if local:
        def other(gl):
            setup(gl)
            gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_FALSE)

        _frames_differ(c.actual, diff.glemu_frame(_sphere_scene(perspective, other)), 20)


def test_light_model_ambient_and_emission(diff):
    def setup(gl):
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.3, 0.1, 0.5, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.2, 0.3, 0.0, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.9, 0.6, 0.4, 1.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.1, 0.2, 0.1, 1.0))
        _directional(gl)

    c = _check(diff, _sphere_scene(ortho, setup))
    _frames_differ(c.expected, diff.mesa_frame(_sphere_scene(ortho, _directional)))


def test_emission_only(diff):
    """With no light enabled the colour is e_cm + a_cm * a_cs, flat over the object."""

    def setup(gl):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.6, 0.1, 0.3, 1.0))

    c = _check(diff, _sphere_scene(ortho, setup))
    # 255 * ((0.6, 0.1, 0.3) + 0.2 * 0.2) = (163.2, 35.7, 86.7)
    assert tuple(int(v) for v in c.actual[32, 32]) == (163, 36, 87, 255)


@pytest.mark.parametrize("shininess", [0.0, 1.0, 128.0])
def test_shininess_extremes(diff, shininess):
    def setup(gl):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.7, 1.0, 1.0))
        lit(gl, shininess=shininess)

    _check(diff, _sphere_scene(perspective, setup, sphere_prims(0.8, 40, 30)))


def test_separate_specular_color(diff):
    """GL_SEPARATE_SPECULAR_COLOR moves the specular sum to the secondary colour (section
    2.14.1), added after texturing (3.9).  Untextured, the colour sum clamps the same way, so
    the frame equals GL_SINGLE_COLOR's; the textured case is below."""

    def setup(gl):
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        _directional(gl)

    _check(diff, _sphere_scene(ortho, setup))


def test_separate_specular_color_textured(diff):
    from glemu.error import NotEmulatedError

    def scene(gl):
        ortho(gl)
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        texels = np.array([[40, 200, 90, 255], [200, 60, 30, 255]] * 2, np.uint8)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, texels.tobytes())
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        _directional(gl)
        gl.glBegin(gl.GL_QUADS)
        gl.glNormal3f(0.0, 0.0, 1.0)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord2f(s, t)
            gl.glVertex3f(1.62 * s - 0.81, 1.62 * t - 0.81, 0.0)
        gl.glEnd()

    try:
        diff.glemu_frame(scene)
    except NotEmulatedError as e:
        pytest.skip(f"texturing is not emulated yet ({e})")
    _check(diff, scene)


# --- two-sided lighting --------------------------------------------------------------------------
def _two_sided(front_face_cw: bool, two_side: bool = True):
    def scene(gl):
        perspective(gl, 3.2)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE if two_side else gl.GL_FALSE)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.7, 1.0, 0.0))
        lit(gl)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (0.3, 0.6, 0.9, 1.0))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.9, 0.3, 0.1, 1.0))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_SPECULAR, (0.2, 0.9, 0.2, 1.0))
        gl.glMaterialf(gl.GL_BACK, gl.GL_SHININESS, 5.0)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, (0.0, 0.0, 0.2, 1.0))
        if front_face_cw:
            gl.glFrontFace(gl.GL_CW)
        # an open cylinder tilted towards the viewer: its inside shows back faces
        gl.glRotatef(-55.0, 1.0, 0.0, 0.0)
        gl.glTranslatef(0.0, 0.0, -0.6)
        issue(gl, cylinder_prims())
        # a quad issued clockwise (a back face under GL_CCW, a front face under GL_CW)
        gl.glBegin(gl.GL_QUADS)
        gl.glNormal3f(0.0, 0.3, 1.0)
        for x, y in ((0.61, -0.52), (0.61, 0.41), (1.09, 0.41), (1.09, -0.52)):
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()

    return scene


@pytest.mark.parametrize("cw", [False, True], ids=["ccw", "cw"])
def test_two_sided_lighting_back_material(diff, cw):
    c = _check(diff, _two_sided(cw), min_drawn=800)
    one_sided = diff.mesa_frame(_two_sided(cw, two_side=False))
    _frames_differ(c.expected, one_sided, 200)


def test_one_sided_lighting_back_faces(diff):
    """Without GL_LIGHT_MODEL_TWO_SIDE back faces are lit with the front material and the
    front normal (section 2.14.1)."""
    _check(diff, _two_sided(False, two_side=False), min_drawn=800)


# --- colour material ---------------------------------------------------------------------------
_CM_FACES = ["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"]
_CM_MODES = ["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE"]
# Two quads, each issued as two GL_TRIANGLES: a front face and, wound clockwise, a back face.
# (Not GL_QUADS: llvmpipe splits an unclipped smooth quad along v0-v2, glemu along v1-v3 - a
# primitive-assembly difference with per-vertex colours that is not a lighting matter.)
_CM_QUADS = [((-0.61, -0.59), (-0.01, -0.59), (-0.01, 0.61), (-0.61, 0.61)),
             ((0.05, -0.59), (0.05, 0.61), (0.63, 0.61), (0.63, -0.59))]
_CM_COLOURS = [[(0.1, 0.6, 0.9), (0.8, 0.7, 0.1), (0.3, 0.9, 0.4), (0.9, 0.2, 0.6)],
               [(0.9, 0.3, 0.2), (0.2, 0.3, 0.9), (0.7, 0.8, 0.2), (0.4, 0.1, 0.5)]]


def _cm_scene(face, mode, per_vertex: bool, which=(0, 1), enabled: bool = True):
    """Two-sided lighting, GL_COLOR_MATERIAL tracking ``mode`` of ``face``; the colour changes
    per quad or (``per_vertex``) per vertex.  ``which``: the quads drawn (0 front, 1 back)."""

    def scene(gl):
        perspective(gl)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.4, 0.4, 0.4, 1.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.2, -0.3, 1.0, 0.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.4, 0.4, 0.4, 1.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
        lit(gl, shininess=4.0)
        gl.glColorMaterial(getattr(gl, face), getattr(gl, mode))
        if enabled:
            gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glRotatef(20.0, 1.0, 0.0, 0.0)
        for k in which:
            if not per_vertex:
                gl.glColor3f(*_CM_COLOURS[k][k + 1])
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glNormal3f(0.0, 0.0, 1.0 if k == 0 else -1.0)  # the side its winding shows
            for i in (0, 1, 2, 0, 2, 3):
                if per_vertex:
                    gl.glColor3f(*_CM_COLOURS[k][i])
                gl.glVertex3f(*_CM_QUADS[k][i], 0.0)
            gl.glEnd()

    return scene


@pytest.mark.parametrize("per_vertex", [False, True], ids=["per-primitive", "per-vertex"])
@pytest.mark.parametrize("mode", _CM_MODES)
@pytest.mark.parametrize("face", _CM_FACES)
def test_color_material(diff, face, mode, per_vertex):
    """Each glColorMaterial face and mode (section 2.14.3), the colour set between primitives
    or per vertex.

    GL_BACK: Mesa 22.3 (llvmpipe) mis-lights a back material that comes from per-vertex data
    (the colour in an immediate-mode buffer, or glMaterial(GL_BACK) between glBegin/glEnd): it
    uses a material whose green and blue are garbage (ambient (0.9, 0.5, 0.25) renders as
    (0.9, 1, 1)), while the same values for GL_FRONT_AND_BACK are right and glGetMaterialfv
    reports the right values.  So for GL_BACK the front quad is compared with Mesa's GL_BACK
    frame, and the back quad with Mesa's GL_FRONT_AND_BACK frame: by the spec the front
    material never reaches a back face under two-sided lighting, so that is the same scene."""
    if face == "GL_BACK":
        front = _check(diff, _cm_scene(face, mode, per_vertex, which=(0,)))
        ours = diff.glemu_frame(_cm_scene("GL_BACK", mode, per_vertex, which=(1,)))
        mesa = diff.mesa_frame(_cm_scene("GL_FRONT_AND_BACK", mode, per_vertex, which=(1,)))
        Comparison(mesa, ours).assert_close(max_pixels=0, min_drawn=300)
        off = diff.glemu_frame(_cm_scene(face, mode, per_vertex, which=(1,), enabled=False))
        _frames_differ(ours, off)
        # the front quad's material is not tracked
        assert np.array_equal(front.actual, diff.glemu_frame(
            _cm_scene(face, mode, per_vertex, which=(0,), enabled=False)))
        return
    c = _check(diff, _cm_scene(face, mode, per_vertex))
    # the tracked parameter really follows the colour: the frame differs from CM disabled
    _frames_differ(c.expected, diff.mesa_frame(_cm_scene(face, mode, per_vertex, enabled=False)))


# --- normals -----------------------------------------------------------------------------------
@pytest.mark.parametrize("cap", [None, "GL_NORMALIZE", "GL_RESCALE_NORMAL"])
@pytest.mark.parametrize("scale", [(0.6, 0.6, 0.6), (1.3, 1.3, 1.3), (1.0, 0.5, 1.5)],
                         ids=["uniform-down", "uniform-up", "non-uniform"])
def test_normal_scaling(diff, cap, scale):
    """Section 2.11.3: without either cap the transformed normal keeps its length; GL_NORMALIZE
    normalizes it, GL_RESCALE_NORMAL divides by the scale the modelview applied to it (exact for
    uniform scaling, not for non-uniform)."""

    def setup(gl):
        if cap:
            gl.glEnable(getattr(gl, cap))
        _directional(gl)
        gl.glScalef(*scale)

    c = _check(diff, _sphere_scene(ortho, setup, sphere_prims(0.6)))
    if cap is None:
        def normalized(gl):
            setup(gl)
            gl.glEnable(gl.GL_NORMALIZE)

        _frames_differ(c.expected, diff.mesa_frame(_sphere_scene(ortho, normalized,
                                                                 sphere_prims(0.6))))


def test_unnormalized_normals(diff):
    def scene(gl):
        ortho(gl)
        _directional(gl)
        gl.glBegin(gl.GL_TRIANGLES)
        for n, v in (((0.0, 0.0, 2.5), (-0.91, -0.89, 0.0)), ((0.3, 0.0, 0.4), (0.89, -0.91, 0.0)),
                     ((0.0, 1.5, 1.5), (0.01, 0.89, 0.0))):
            gl.glNormal3f(*n)
            gl.glVertex3f(*v)
        gl.glEnd()

    _check(diff, scene, min_drawn=1000)


def test_lights_set_under_a_transformed_modelview(diff):
    """GL_POSITION is transformed by the modelview, GL_SPOT_DIRECTION by its upper 3x3, at the
    time of glLight (section 2.14.1); later matrix changes leave them alone."""

    def setup(gl):
        gl.glPushMatrix()
        gl.glRotatef(70.0, 0.0, 1.0, 0.0)
        gl.glTranslatef(0.3, 0.4, 1.5)
        gl.glScalef(1.0, 2.0, 1.0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 0.0, 1.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (-0.2, -0.2, -1.0))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 35.0)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 3.0)
        gl.glPopMatrix()
        gl.glPushMatrix()
        gl.glRotatef(-40.0, 1.0, 0.0, 0.0)
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (0.0, 1.0, 0.0, 0.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.3, 0.3, 0.8, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (0.3, 0.3, 0.8, 1.0))
        gl.glPopMatrix()
        lit(gl, lights=(0, 1))
        gl.glRotatef(25.0, 0.0, 0.0, 1.0)

    _check(diff, _sphere_scene(perspective, setup))


def test_eight_coloured_lights(diff):
    colours = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1), (0.5, 0.5, 1),
               (1, 0.5, 0.2)]

    def setup(gl):
        lit(gl, lights=range(8))
        for i, c in enumerate(colours):
            a = i * np.pi / 4.0
            light = gl.GL_LIGHT0 + i
            gl.glLightfv(light, gl.GL_DIFFUSE, (*[0.4 * x for x in c], 1.0))
            gl.glLightfv(light, gl.GL_SPECULAR, (*[0.5 * x for x in c], 1.0))
            gl.glLightfv(light, gl.GL_AMBIENT, (*[0.05 * x for x in c], 1.0))
            gl.glLightfv(light, gl.GL_POSITION,
                         (float(np.cos(a)), float(np.sin(a)), 0.8, 1.0 if i % 2 else 0.0))
            if i == 5:
                gl.glLightf(light, gl.GL_SPOT_CUTOFF, 40.0)
                gl.glLightfv(light, gl.GL_SPOT_DIRECTION, (-0.3, -0.6, -1.0))
            if i == 3:
                gl.glLightf(light, gl.GL_LINEAR_ATTENUATION, 0.5)

    _check(diff, _sphere_scene(perspective, setup))


def test_some_lights_disabled(diff):
    """The enabled lights are packed into the program's slots; a gap must not shift colours."""

    def setup(gl):
        lit(gl, lights=(2, 6))
        for i, c in ((1, (1, 1, 1)), (2, (0.9, 0.2, 0.1)), (6, (0.1, 0.3, 0.9))):
            gl.glLightfv(gl.GL_LIGHT0 + i, gl.GL_DIFFUSE, (*c, 1.0))
            gl.glLightfv(gl.GL_LIGHT0 + i, gl.GL_POSITION, (0.3 * i - 1.0, 0.5, 1.0, 0.0))

    _check(diff, _sphere_scene(ortho, setup))


# --- primitives --------------------------------------------------------------------------------
def _wavy(gl, k):
    a = 0.6 * k
    gl.glNormal3f(float(np.cos(a)), float(np.sin(a)), 0.5)


def test_lit_lines_and_points(diff):
    def scene(gl):
        ortho(gl)
        _directional(gl)
        gl.glPointSize(3.0)
        gl.glBegin(gl.GL_LINES)
        for k in range(10):
            _wavy(gl, k)
            gl.glVertex3f(-0.91, -0.9 + k * 0.18, 0.0)
            gl.glNormal3f(float(np.sin(0.6 * k)), 0.2, 1.0)
            gl.glVertex3f(0.01, -0.8 + k * 0.18, 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_POINTS)
        for k in range(10):
            _wavy(gl, k)
            gl.glVertex3f(0.51, -0.91 + k * 0.18, 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_LINE_STRIP)
        for k in range(8):
            _wavy(gl, k + 3)
            gl.glVertex3f(0.71 + 0.03 * (k % 2), -0.89 + k * 0.23, 0.0)
        gl.glEnd()

    _check(diff, scene, min_drawn=300)


_PRIMITIVES = ["GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
               "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]
_POINTS = {
    "default": [(-0.81, -0.79), (0.79, -0.81), (0.81, 0.39), (-0.79, 0.41), (-0.51, 0.83),
                (0.49, 0.81)],
    "strip": [(-0.81, -0.79), (-0.79, 0.41), (0.09, -0.81), (0.11, 0.79), (0.79, -0.81),
              (0.81, 0.39)],
    "fan": [(0.01, 0.01), (-0.81, -0.79), (0.79, -0.81), (0.81, 0.39), (-0.09, 0.81),
            (-0.79, 0.41)],
}


def _flat_scene(primitive, two_side=False):
    """Lit flat shading: each vertex has its own normal and (glMaterial inside glBegin) its own
    diffuse colour, so the colour shows which vertex was the provoking one (section 2.14.7)."""
    points = _POINTS["strip" if primitive in ("GL_TRIANGLE_STRIP", "GL_QUAD_STRIP") else
                     "fan" if primitive in ("GL_TRIANGLE_FAN", "GL_POLYGON") else "default"]

    def scene(gl):
        ortho(gl)
        gl.glShadeModel(gl.GL_FLAT)
        if two_side:
            gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
            gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.9, 0.9, 0.1, 1.0))
        _directional(gl)
        gl.glPointSize(4.0)
        gl.glBegin(getattr(gl, primitive))
        for k, (x, y) in enumerate(points):
            gl.glNormal3f(0.7 * float(np.cos(1.1 * k)), 0.7 * float(np.sin(1.1 * k)), 0.5)
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2 + 0.1 * k, 0.9 - 0.12 * k, 0.5, 1.0))
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()

    return scene


@pytest.mark.parametrize("primitive", _PRIMITIVES)
def test_flat_shading_lit(diff, primitive):
    _check(diff, _flat_scene(primitive), min_drawn=20)


@pytest.mark.parametrize("primitive", ["GL_TRIANGLE_STRIP", "GL_QUAD_STRIP"])
def test_flat_shading_two_sided(diff, primitive):
    """Strips alternate in winding: the back-facing triangles take the back material."""
    _check(diff, _flat_scene(primitive, two_side=True), min_drawn=1000)


# --- glMaterial between glBegin and glEnd ---------------------------------------------------------
_PV_PNAMES = ["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE",
              "GL_SHININESS"]


def _per_vertex_scene(pname, face="GL_FRONT", flip=False, torus=False):
    def scene(gl):
        perspective(gl)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.7, 1.0, 0.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.3, 0.3, 0.3, 1.0))
        lit(gl, shininess=10.0)
        if flip:
            gl.glRotatef(200.0, 1.0, 0.0, 0.0)
        gl.glBegin(gl.GL_TRIANGLES)
        for k, v in enumerate(((-0.81, -0.79, 0.0), (0.79, -0.81, 0.0), (0.01, 0.79, 0.0))):
            gl.glNormal3f(0.25 * k - 0.2, 0.1, 1.0)
            if pname == "GL_SHININESS":
                gl.glMaterialf(getattr(gl, face), gl.GL_SHININESS, 2.0 + 50.0 * k)
            else:
                gl.glMaterialfv(getattr(gl, face), getattr(gl, pname),
                                (0.3 * k + 0.1, 0.9 - 0.3 * k, 0.5, 1.0))
            gl.glVertex3f(*v)
        gl.glEnd()
        if torus:
            # the material left by the last glMaterial stays current after glEnd
            gl.glTranslatef(0.0, 0.0, -1.0)
            issue(gl, torus_prims())

    return scene


@pytest.mark.parametrize("pname", _PV_PNAMES)
@pytest.mark.parametrize("face", ["GL_FRONT", "GL_FRONT_AND_BACK"])
def test_material_between_begin_and_end(diff, face, pname):
    _check(diff, _per_vertex_scene(pname, face, torus=True), min_drawn=1000)


@pytest.mark.parametrize("pname", _PV_PNAMES)
def test_back_material_between_begin_and_end(diff, pname):
    """GL_BACK per-vertex materials on a back-facing triangle.  Mesa 22.3 mis-renders a
    back-only per-vertex material (see test_color_material_back_per_vertex); by the spec the
    front material does not reach a back face under two-sided lighting, so Mesa's frame for
    GL_FRONT_AND_BACK is the reference."""
    ours = diff.glemu_frame(_per_vertex_scene(pname, "GL_BACK", flip=True))
    mesa = diff.mesa_frame(_per_vertex_scene(pname, "GL_FRONT_AND_BACK", flip=True))
    Comparison(mesa, ours).assert_close(max_pixels=0, min_drawn=500)


# --- other ways of issuing lit geometry ------------------------------------------------------------
def test_lit_display_list_with_materials(diff):
    """A display list holding glMaterial calls inside and outside glBegin/glEnd, replayed under
    smooth and then flat shading."""

    def scene(gl):
        perspective(gl)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.7, 1.0, 0.0))
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.9, 0.2, 0.2, 1.0))
        gl.glBegin(gl.GL_TRIANGLES)
        for k, v in enumerate(((-0.81, -0.79, 0.0), (0.79, -0.81, 0.0), (0.01, 0.79, 0.0))):
            gl.glNormal3f(0.2 * k - 0.2, 0.1, 1.0)
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE,
                            (0.3 * k + 0.1, 0.9 - 0.3 * k, 0.5, 1.0))
            gl.glVertex3f(*v)
        gl.glEnd()
        gl.glEndList()
        lit(gl)
        gl.glCallList(lst)
        gl.glTranslatef(0.2, 0.2, -0.5)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glCallList(lst)
        gl.glDeleteLists(lst, 1)

    _check(diff, scene, min_drawn=1000)


def test_lit_vertex_arrays_with_colour_material(diff):
    def scene(gl):
        ortho(gl)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.7, 1.0, 0.0))
        lit(gl)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        pos = np.array([(-0.81, -0.79, 0), (0.79, -0.81, 0), (0.01, 0.79, 0)], np.float32)
        nrm = np.array([(-0.3, 0, 1), (0.3, 0.1, 1), (0, 0.5, 1)], np.float32)
        col = np.array([(1, 0, 0), (0, 1, 0), (0, 0, 1)], np.float32)
        for array in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_COLOR_ARRAY):
            gl.glEnableClientState(array)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
        gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, col)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        for array in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_COLOR_ARRAY):
            gl.glDisableClientState(array)

    _check(diff, scene, min_drawn=1000)


def test_two_sided_lighting_in_polygon_mode_line(diff):
    """Back faces outlined (glPolygonMode(GL_BACK, GL_LINE)) keep the back material."""

    def scene(gl):
        _two_sided(False)(gl)

    def outlined(gl):
        gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
        scene(gl)

    _check(diff, outlined, min_drawn=500)
