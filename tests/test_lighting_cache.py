"""The program cache and the uniform-block uploads under lighting state changes
(glemu/render/shader_key.py, programs.py, uniforms.py, renderer.py).

The shader key holds only what changes the generated program (lighting on/off, each enabled
light's kind: directional / spot / attenuated, two-side, local viewer, colour material
targets, normal scaling, shade model, per-vertex materials ...); colours, positions, matrices
and other continuous values are uniforms.  So a change of a value compiles nothing, a change of
kind compiles one program the first time and nothing when it comes back, and a frame that
repeats the previous one uploads no block whose state did not change.

A fresh context per test, given an empty program cache of its own (glemu contexts normally
share the cache of the GL context they draw through), so the counts are exact.
"""
from __future__ import annotations

import pytest

import glemu
import glemu.GL as gl


@pytest.fixture
def ctx():
    from glemu.render.programs import ProgramCache

    c = glemu.Context(16, 16)
    c.renderer.programs = ProgramCache(c.mgl)
    c.make_current()
    yield c
    c.release()


def _compilations(ctx) -> int:
    return ctx.renderer.programs.compilations


def _uploads(ctx) -> int:
    return ctx.renderer.uniform_uploads


def _triangle(colour=(1.0, 1.0, 1.0), dx=0.0, material=None):
    gl.glBegin(gl.GL_TRIANGLES)
    for k, (x, y) in enumerate(((-0.8, -0.8), (0.8, -0.8), (0.0, 0.8))):
        if material is not None:
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.3 * k, material, 0.5, 1.0))
        gl.glColor3f(*colour)
        gl.glNormal3f(0.1 * k, 0.0, 1.0)
        gl.glVertex3f(x + dx, y, 0.0)
    gl.glEnd()
    gl.glFlush()


def _step(ctx, change, draw=_triangle) -> int:
    """Compilations caused by ``change()`` followed by a draw."""
    before = _compilations(ctx)
    change()
    draw()
    return _compilations(ctx) - before


def _nothing():
    pass


def test_compilations_for_a_sequence_of_state_changes(ctx):
    L1 = gl.GL_LIGHT1
    steps = [
        ("first unlit draw", _nothing, 1),
        ("same again", _nothing, 0),
        ("glEnable(GL_LIGHTING), LIGHT0", lambda: (gl.glEnable(gl.GL_LIGHTING),
                                                   gl.glEnable(gl.GL_LIGHT0)), 1),
        ("LIGHT1 on (point light)", lambda: (gl.glLightfv(L1, gl.GL_POSITION, (1, 1, 1, 1)),
                                             gl.glEnable(L1)), 1),
        ("LIGHT1 moved (still a point)", lambda: gl.glLightfv(L1, gl.GL_POSITION,
                                                               (2, 0, 1, 1)), 0),
        ("LIGHT1 directional", lambda: gl.glLightfv(L1, gl.GL_POSITION, (0, 0, 1, 0)), 1),
        ("LIGHT1 a point again: cached", lambda: gl.glLightfv(L1, gl.GL_POSITION,
                                                               (0, 1, 1, 1)), 0),
        ("LIGHT1 attenuated", lambda: gl.glLightf(L1, gl.GL_LINEAR_ATTENUATION, 0.5), 1),
        ("other attenuation value", lambda: gl.glLightf(L1, gl.GL_LINEAR_ATTENUATION, 0.9), 0),
        ("LIGHT1 a spotlight", lambda: gl.glLightf(L1, gl.GL_SPOT_CUTOFF, 30.0), 1),
        ("cutoff / exponent / direction values",
         lambda: (gl.glLightf(L1, gl.GL_SPOT_CUTOFF, 45.0),
                  gl.glLightf(L1, gl.GL_SPOT_EXPONENT, 9.0),
                  gl.glLightfv(L1, gl.GL_SPOT_DIRECTION, (0.0, 1.0, -1.0))), 0),
        ("light colours, material, model ambient",
         lambda: (gl.glLightfv(L1, gl.GL_DIFFUSE, (0.3, 0.2, 0.1, 1)),
                  gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1)),
                  gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (0.2, 0.9, 0.1, 1)),
                  gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 77.0),
                  gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.1, 0.1, 1))), 0),
        ("modelview, projection", lambda: (gl.glRotatef(30, 0, 0, 1),
                                           gl.glMatrixMode(gl.GL_PROJECTION),
                                           gl.glOrtho(-2, 2, -2, 2, -2, 2),
                                           gl.glMatrixMode(gl.GL_MODELVIEW)), 0),
        ("two-sided", lambda: gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1), 1),
        ("local viewer", lambda: gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1), 1),
        ("separate specular", lambda: gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL,
                                                       gl.GL_SEPARATE_SPECULAR_COLOR), 1),
        ("GL_NORMALIZE", lambda: gl.glEnable(gl.GL_NORMALIZE), 1),
        ("GL_COLOR_MATERIAL", lambda: gl.glEnable(gl.GL_COLOR_MATERIAL), 1),
        ("colour material mode", lambda: gl.glColorMaterial(gl.GL_FRONT, gl.GL_SPECULAR), 1),
        ("GL_FLAT", lambda: gl.glShadeModel(gl.GL_FLAT), 1),
        ("GL_PHONG_WIN", lambda: gl.glShadeModel(gl.GL_PHONG_WIN), 1),
        ("back to GL_SMOOTH: cached", lambda: gl.glShadeModel(gl.GL_SMOOTH), 0),
        ("LIGHT1 off again: the 1-light program is a new key",
         lambda: gl.glDisable(L1), 1),
        ("glDisable(GL_LIGHTING): the unlit program is cached",
         lambda: gl.glDisable(gl.GL_LIGHTING), 0),
    ]
    got = [(name, _step(ctx, change)) for name, change, _ in steps]
    assert got == [(name, n) for name, _, n in steps]
    assert len(ctx.renderer.programs) == _compilations(ctx) == sum(n for *_, n in steps)


def test_lighting_kinds_not_values_make_the_key(ctx):
    """With lighting off, light kinds, two-side and colour material do not matter: no new
    program."""
    _triangle()
    before = _compilations(ctx)
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_POSITION, (0, 0, 1, 0))
    gl.glEnable(gl.GL_LIGHT2)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glEnable(gl.GL_NORMALIZE)
    _triangle()
    assert _compilations(ctx) == before


def test_colours_and_positions_compile_nothing(ctx):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    _triangle()
    before, draws = _compilations(ctx), ctx.renderer.draw_calls
    for i in range(20):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.1 * i, 1.0, 1.0, 0.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.05 * i, 0.5, 0.5, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.5, 0.05 * i, 0.5, 1.0))
        gl.glTranslatef(0.01, 0.0, 0.0)
        _triangle(colour=(0.05 * i, 0.2, 0.9), dx=0.01 * i)
    assert _compilations(ctx) == before
    assert ctx.renderer.draw_calls - draws == 20


def test_per_vertex_materials_one_program(ctx):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    _triangle()
    assert _step(ctx, _nothing, lambda: _triangle(material=0.2)) == 1  # PER_VERTEX_MATERIAL
    assert _step(ctx, _nothing, lambda: _triangle(material=0.7)) == 0
    gl.glShadeModel(gl.GL_PHONG_WIN)  # Phong with per-vertex materials: its own variant
    assert _step(ctx, _nothing, lambda: _triangle(material=0.4)) == 1
    assert _step(ctx, _nothing, lambda: _triangle(material=0.9)) == 0


def _frame(moved: float = 0.0, material: float | None = None):
    """What a display callback does: clear and draw; ``moved`` / ``material`` change one
    piece of state first."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    if moved:
        gl.glTranslatef(moved, 0.0, 0.0)
    if material is not None:
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (material, 0.5, 0.5, 1.0))
    _triangle()
    _triangle(dx=0.1)
    gl.glFinish()


def test_uniform_uploads_follow_state_changes(ctx):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _frame()
    compiled, uploads = _compilations(ctx), _uploads(ctx)
    _frame()  # the same frame: nothing compiled, nothing uploaded
    assert (_compilations(ctx) - compiled, _uploads(ctx) - uploads) == (0, 0)
    uploads = _uploads(ctx)
    _frame(moved=0.1)  # the modelview changed: the Transform block only
    assert _uploads(ctx) - uploads == 1
    uploads = _uploads(ctx)
    _frame(material=0.3)  # a material changed: the Lighting block only
    assert _uploads(ctx) - uploads == 1
    uploads = _uploads(ctx)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 0.0, 1.0, 0.0))
    gl.glFogf(gl.GL_FOG_DENSITY, 0.5)  # Fragment block state, though fog is off
    _frame()
    assert _uploads(ctx) - uploads == 2  # Lighting and Fragment, not Transform
    uploads = _uploads(ctx)
    _frame()
    assert _uploads(ctx) - uploads == 0
    assert _compilations(ctx) == compiled


def test_unlit_draws_skip_the_lighting_block(ctx):
    _frame()
    uploads = _uploads(ctx)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.1, 0.2, 0.3, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.1, 0.2, 0.3, 1.0))
    _frame()
    assert _uploads(ctx) - uploads == 0  # the Lighting block is not used: not uploaded
    gl.glEnable(gl.GL_LIGHTING)
    _frame()
    assert _uploads(ctx) - uploads == 1  # now it is, with the values set while unlit
