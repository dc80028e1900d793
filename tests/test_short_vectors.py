"""Vector parameters given shorter than the command reads (a light position as [x, y, z], a
colour without alpha): PyOpenGL passes them without a size check and Mesa reads zeros past their
end; glemu pads them with zeros the same way (glemu.commands.params).  States and frames are
compared with Mesa's; glClipPlane, whose size PyOpenGL checks, raises ValueError as it does."""
from __future__ import annotations

import numpy as np
import pytest
from core_support import glemu_query, mesa_query

SHORT_CALLS = {
    "light_position": (lambda gl: gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.0, 2.0, 3.0]),
                       lambda gl: gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION)),
    "light_diffuse": (lambda gl: gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.5, 0.25, 0.75)),
                      lambda gl: gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE)),
    "spot_direction": (lambda gl: gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, [0.5, 1.0]),
                       lambda gl: gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION)),
    "material": (lambda gl: gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [0.1745, 0.01175, 0.5]),
                 lambda gl: gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT)),
    "model_ambient": (lambda gl: gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.3, 0.2, 0.1]),
                      lambda gl: gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT)),
    "fog_color": (lambda gl: gl.glFogfv(gl.GL_FOG_COLOR, [0.5, 0.5, 0.5]),
                  lambda gl: gl.glGetFloatv(gl.GL_FOG_COLOR)),
    "env_color": (lambda gl: gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR,
                                           [0.5, 0.25, 1.0]),
                  lambda gl: gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR)),
    "texgen_plane": (lambda gl: gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, [0.5, 0.5]),
                     lambda gl: gl.glGetTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE)),
    "numpy": (lambda gl: gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION,
                                      np.array([1.0, 2.0, 3.0], np.float32)),
              lambda gl: gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION)),
}


@pytest.mark.parametrize("name", sorted(SHORT_CALLS))
def test_short_vector_reads_back_like_mesa(diff, name):
    set_, get = SHORT_CALLS[name]

    def fn(gl):
        set_(gl)
        return [round(float(v), 6) for v in np.asarray(get(gl)).reshape(-1)]

    assert glemu_query(diff, fn) == mesa_query(diff, fn)


def test_three_component_materials_and_light_draw_like_mesa(diff):
    """The Red Book's fog.c as some Python ports write it: materials of three components, and
    a light position of three (so w = 0: a directional light) - lit spheres in fog."""
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-2.5, 2.5, -2.5, 2.5, -10.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.5, 0.5, 3.0])
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [0.1745, 0.01175, 0.01175])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.61424, 0.04136, 0.04136])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.727811, 0.626959, 0.626959])
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 0.6 * 128.0)
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP)
        gl.glFogfv(gl.GL_FOG_COLOR, [0.5, 0.5, 0.5])
        gl.glFogf(gl.GL_FOG_DENSITY, 0.35)
        q = glu.gluNewQuadric()
        for i in range(5):
            gl.glPushMatrix()
            gl.glTranslatef(-2.0 + i, -0.5, -1.0 - i)
            glu.gluSphere(q, 0.4, 16, 16)
            gl.glPopMatrix()
        glu.gluDeleteQuadric(q)

    diff.compare(scene, clear=(0.5, 0.5, 0.5, 1.0)).assert_close(max_pixels=0, min_drawn=300)


def test_clip_plane_size_is_checked_like_pyopengl(diff):
    def fn(gl):
        try:
            gl.glClipPlane(gl.GL_CLIP_PLANE0, [1.0, 2.0, 3.0])
        except ValueError as e:
            return str(e.args[0])
        return "accepted"

    assert glemu_query(diff, fn) == mesa_query(diff, fn) == "Expected 32 byte array, got 24 byte array"
