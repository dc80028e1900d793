"""Texture coordinate generation (GL 2.1 section 2.11.4) against Mesa: GL_OBJECT_LINEAR,
GL_EYE_LINEAR (the plane taken through the inverse modelview current at glTexGen),
GL_SPHERE_MAP, GL_REFLECTION_MAP and GL_NORMAL_MAP (their S and T sampling a 2D texture),
with the texture matrix, lighting, display lists and glPushAttrib; queries and errors.

A checker texture with GL_NEAREST filtering makes any texture coordinate difference visible.
Tolerance: 0 pixels off by more than 1 per channel unless a test says otherwise.
"""
from __future__ import annotations

import numpy as np
import pytest
from core_support import error_codes
from OpenGL import GL as PGL
from test_texture import make_texture

import glemu.GL as EG

CHECKER = np.array([[(250, 250, 250, 255) if (i // 2 + j // 2) % 2 else (30, 90, 200, 255)
                     for j in range(16)] for i in range(16)], dtype=np.uint8)


def checker(gl):
    tex = make_texture(gl, CHECKER)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    return tex


def view(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.0, 0.0, -3.0)


def quads(gl):
    gl.glPushMatrix()
    gl.glRotatef(35.0, 1.0, 0.4, 0.0)
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for x, y, z in ((-1.0, -1.0, 0.2), (1.0, -1.0, -0.3), (1.0, 1.0, 0.1), (-1.0, 1.0, 0.0)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glPopMatrix()


def planes(gl, pname, s=(1.3, 0.2, 0.0, 0.4), t=(0.0, 1.1, 0.5, -0.2)):
    gl.glTexGenfv(gl.GL_S, pname, s)
    gl.glTexGendv(gl.GL_T, pname, t)


def finish(gl, tex):
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glDeleteTextures([tex])


@pytest.mark.parametrize("mode", ["GL_OBJECT_LINEAR", "GL_EYE_LINEAR"])
def test_linear_modes(diff, mode):
    def scene(gl):
        view(gl)
        tex = checker(gl)
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, getattr(gl, mode))
        gl.glTexGenf(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, float(getattr(gl, mode)))
        gl.glPushMatrix()
        gl.glRotatef(20.0, 0.0, 0.0, 1.0)  # the eye plane goes through this modelview
        planes(gl, gl.GL_OBJECT_PLANE if mode == "GL_OBJECT_LINEAR" else gl.GL_EYE_PLANE)
        gl.glPopMatrix()
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        quads(gl)
        finish(gl, tex)
    diff.compare(scene).assert_close(min_drawn=600)


def test_only_s_generated_and_texture_matrix(diff):
    def scene(gl):
        view(gl)
        tex = checker(gl)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glScalef(2.0, 1.5, 1.0)
        gl.glRotatef(15.0, 0.0, 0.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.5, 0.5, 0.0, 0.25))
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glTexCoord2f(0.0, 0.3)  # T comes from the current texture coordinate
        quads(gl)
        finish(gl, tex)
    diff.compare(scene).assert_close(min_drawn=600)


def test_q_object_linear_projective(diff):
    def scene(gl):
        view(gl)
        tex = checker(gl)
        for c, p in ((gl.GL_S, (1.0, 0.0, 0.0, 0.0)), (gl.GL_T, (0.0, 1.0, 0.0, 0.0)),
                     (gl.GL_Q, (0.3, 0.2, 0.0, 1.0))):
            gl.glTexGeni(c, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
            gl.glTexGenfv(c, gl.GL_OBJECT_PLANE, p)
        for cap in (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_Q):
            gl.glEnable(cap)
        quads(gl)
        finish(gl, tex)
    diff.compare(scene).assert_close(min_drawn=600)


@pytest.mark.parametrize("mode", ["GL_SPHERE_MAP", "GL_REFLECTION_MAP", "GL_NORMAL_MAP"])
@pytest.mark.parametrize("lit", [False, True])
def test_normal_based_modes_on_a_sphere(diff, mode, lit):
    def scene(gl, glu):
        view(gl)
        tex = checker(gl)
        if lit:
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, getattr(gl, mode))
        gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, getattr(gl, mode))
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        gl.glRotatef(30.0, 1.0, 1.0, 0.0)
        q = glu.gluNewQuadric()
        glu.gluSphere(q, 1.0, 24, 16)
        glu.gluDeleteQuadric(q)
        finish(gl, tex)
    diff.compare(scene).assert_close(min_drawn=600)


def test_sphere_map_normalize_off_scaled(diff):
    """Without GL_NORMALIZE a scaled modelview leaves the eye normal unnormalized, in
    texture generation as in lighting."""
    def scene(gl, glu):
        view(gl)
        tex = checker(gl)
        gl.glScalef(0.8, 0.8, 0.8)
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
        gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        q = glu.gluNewQuadric()
        glu.gluSphere(q, 1.0, 20, 14)
        gl.glEnable(gl.GL_NORMALIZE)
        gl.glTranslatef(0.9, 0.0, 0.0)
        glu.gluSphere(q, 0.5, 20, 14)
        glu.gluDeleteQuadric(q)
        finish(gl, tex)
    diff.compare(scene).assert_close(min_drawn=600)


def test_display_list_and_push_attrib(diff):
    def scene(gl):
        view(gl)
        tex = checker(gl)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
        gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
        planes(gl, gl.GL_EYE_PLANE)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        gl.glEndList()
        gl.glPushAttrib(gl.GL_TEXTURE_BIT | gl.GL_ENABLE_BIT)
        gl.glRotatef(10.0, 0.0, 0.0, 1.0)
        gl.glCallList(lst)
        quads(gl)
        gl.glPopAttrib()
        gl.glTranslatef(0.0, 0.0, -1.0)
        gl.glTexCoord2f(0.2, 0.2)
        quads(gl)  # generation off again: the current coordinate
        gl.glDeleteLists(lst, 1)
        finish(gl, tex)
    diff.compare(scene).assert_close(min_drawn=600)


# -- queries and errors -----------------------------------------------------------------------------
def test_queries_match_mesa(diff):
    def run(gl):
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glRotatef(30.0, 0.0, 1.0, 0.0)
        gl.glTranslatef(1.0, 2.0, 0.5)
        gl.glTexGenfv(gl.GL_R, gl.GL_EYE_PLANE, (0.5, 0.25, 1.0, 2.0))
        gl.glTexGenfv(gl.GL_Q, gl.GL_OBJECT_PLANE, (1.5, -1.7, 2.5, 3.0))
        gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
        gl.glTexGeni(gl.GL_R, gl.GL_TEXTURE_GEN_MODE, gl.GL_REFLECTION_MAP)
        gl.glEnable(gl.GL_TEXTURE_GEN_Q)
        res = []
        for c in (gl.GL_S, gl.GL_T, gl.GL_R, gl.GL_Q):
            res.append(int(gl.glGetTexGeniv(c, gl.GL_TEXTURE_GEN_MODE)))
            res.append(np.round(gl.glGetTexGenfv(c, gl.GL_EYE_PLANE), 5).tolist())
            res.append(np.round(gl.glGetTexGendv(c, gl.GL_OBJECT_PLANE), 5).tolist())
            res.append(gl.glGetTexGeniv(c, gl.GL_OBJECT_PLANE).tolist())
        res.append([bool(gl.glIsEnabled(gl.GL_TEXTURE_GEN_S + i)) for i in range(4)])
        return res

    out = []
    diff.mesa.render(lambda: out.append(run(PGL)))
    diff.glemu.reset()
    ours = run(EG)
    assert ours == out[0]
    assert ours[4] == int(EG.GL_SPHERE_MAP) and ours[-1] == [False, False, False, True]


ERRORS = {
    "bad_coord": lambda gl: gl.glTexGeni(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_GEN_MODE,
                                         gl.GL_EYE_LINEAR),
    "bad_mode": lambda gl: gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_LINEAR),
    "sphere_on_r": lambda gl: gl.glTexGeni(gl.GL_R, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP),
    "sphere_on_q": lambda gl: gl.glTexGeni(gl.GL_Q, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP),
    "reflection_on_q": lambda gl: gl.glTexGeni(gl.GL_Q, gl.GL_TEXTURE_GEN_MODE,
                                               gl.GL_REFLECTION_MAP),
    "bad_pname": lambda gl: gl.glTexGenfv(gl.GL_S, gl.GL_TEXTURE_2D, (1.0, 0.0, 0.0, 0.0)),
    "get_bad_coord": lambda gl: gl.glGetTexGenfv(gl.GL_TEXTURE_2D, gl.GL_EYE_PLANE),
    "get_bad_pname": lambda gl: gl.glGetTexGeniv(gl.GL_S, gl.GL_TEXTURE_2D),
    "in_begin": lambda gl: (gl.glBegin(gl.GL_POINTS),
                            gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR),
                            gl.glEnd()),
    "ok": lambda gl: gl.glTexGeni(gl.GL_R, gl.GL_TEXTURE_GEN_MODE, gl.GL_NORMAL_MAP),
}


@pytest.mark.parametrize("case", sorted(ERRORS))
def test_errors_match_mesa(diff, case):
    """The error on Mesa, and on glemu both raised (ERROR_CHECKING) and recorded."""
    mesa, raised, recorded = error_codes(diff, ERRORS[case])
    assert raised == recorded == mesa, f"glemu 0x{raised:X} / 0x{recorded:X}, Mesa 0x{mesa:X}"
    assert (mesa == 0) == (case == "ok")


@pytest.mark.parametrize("mode", ["GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP",
                                  "GL_REFLECTION_MAP", "GL_NORMAL_MAP"])
@pytest.mark.parametrize("texturing", [False, True])
def test_raster_position_texture_coords(diff, mode, texturing):
    """glRasterPos generates texture coordinates as a vertex does (section 2.13).

    The normal-based modes run under a modelview without rotation or scale: there Mesa's
    glRasterPos (unlike its vertex path, which the frame tests match) takes the object-space
    normal, while the spec (and glemu) take the eye-space normal (section 2.11.4); where the
    normal matrix is the identity the two agree."""
    normal_based = mode in ("GL_SPHERE_MAP", "GL_REFLECTION_MAP", "GL_NORMAL_MAP")

    def run(gl):
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glScalef(2.0, 1.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        if not normal_based:
            gl.glRotatef(25.0, 0.3, 1.0, 0.0)
        gl.glTranslatef(0.1, 0.2, -0.5)
        if texturing:
            gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexCoord4f(0.1, 0.2, 0.3, 0.9)
        gl.glNormal3f(0.3, 0.4, 0.8)
        for c in (gl.GL_S, gl.GL_T, gl.GL_R):
            gl.glTexGeni(c, gl.GL_TEXTURE_GEN_MODE, getattr(gl, mode) if mode != "GL_SPHERE_MAP"
                         or c != gl.GL_R else gl.GL_EYE_LINEAR)
            gl.glTexGenfv(c, gl.GL_OBJECT_PLANE, (0.5, 0.25, 1.0, 0.1))
            gl.glTexGenfv(c, gl.GL_EYE_PLANE, (0.2, 0.7, 0.1, 0.3))
            gl.glEnable(gl.GL_TEXTURE_GEN_S + (c - gl.GL_S))
        gl.glRasterPos3f(0.1, -0.2, 0.05)
        v = np.array(gl.glGetFloatv(gl.GL_CURRENT_RASTER_TEXTURE_COORDS), np.float64)
        gl.glDisable(gl.GL_TEXTURE_2D)
        return v

    out = []
    diff.mesa.render(lambda: out.append(run(PGL)))
    diff.glemu.reset()
    ours = run(EG)
    assert np.allclose(ours, out[0], atol=1e-5), (ours, out[0])
    assert not np.allclose(ours, (0.2, 0.2, 0.3, 0.9))
