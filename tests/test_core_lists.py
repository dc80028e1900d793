"""Display lists against Mesa (GL 2.1 section 5.4): compile modes, state calls in lists,
attributes inherited at execution, glCallLists with glListBase, nesting, deletion, arrays
dereferenced at compile time, lists called many times."""
from __future__ import annotations

import numpy as np
import pytest
from core_support import glemu_query, mesa_query, ortho


def _shape(gl, with_color=True):
    """A smooth-shaded quad and a line strip; colours only when ``with_color``."""
    gl.glBegin(gl.GL_QUADS)
    for c, v in (((1, 0, 0), (-0.3, -0.25)), ((0, 1, 0), (0.35, -0.3)),
                 ((0, 0, 1), (0.3, 0.28)), ((1, 1, 0), (-0.25, 0.33))):
        if with_color:
            gl.glColor3f(*c)
        gl.glVertex2f(*v)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_STRIP)
    for v in ((-0.4, -0.4), (0.0, 0.42), (0.41, -0.38)):
        gl.glVertex2f(*v)
    gl.glEnd()


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
def test_compile_modes(diff, mode):
    """GL_COMPILE draws nothing while compiling; GL_COMPILE_AND_EXECUTE draws once."""
    def scene(gl):
        ortho(gl)
        name = gl.glGenLists(1)
        gl.glTranslatef(-0.45, -0.45, 0.0)
        gl.glNewList(name, getattr(gl, mode))
        _shape(gl)
        gl.glEndList()
        gl.glTranslatef(0.9, 0.9, 0.0)
        gl.glCallList(name)
        gl.glDeleteLists(name, 1)

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=300)


def test_compile_and_execute_runs_each_command_at_once(diff):
    """GL_COMPILE_AND_EXECUTE executes the commands as they are compiled: queries made
    while the list is open see their effect, and the geometry is drawn then (as immediate
    mode - Mesa splits its quads as immediate mode does), not at glEndList."""
    def query(gl):
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE_AND_EXECUTE)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glTranslatef(0.25, 0.5, 0.0)
        gl.glColor3f(0.5, 0.25, 1.0)
        out = [gl.glIsEnabled(gl.GL_DEPTH_TEST),
               np.array(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX))[3].tolist(),
               np.array(gl.glGetFloatv(gl.GL_CURRENT_COLOR)).tolist(),
               int(gl.glGetIntegerv(gl.GL_LIST_INDEX)) == name,
               int(gl.glGetIntegerv(gl.GL_LIST_MODE))]
        gl.glEndList()
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glLoadIdentity()
        gl.glCallList(name)
        out += [gl.glIsEnabled(gl.GL_DEPTH_TEST), int(gl.glGetIntegerv(gl.GL_LIST_INDEX))]
        gl.glDeleteLists(name, 1)
        return out

    expected, actual = mesa_query(diff, query), glemu_query(diff, query)
    assert actual == expected
    assert actual[0] == 1 and actual[1] == [0.25, 0.5, 0.0, 1.0]


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
def test_compile_arrays_and_execute(diff, mode):
    pos = np.array([[-0.6, -0.5], [0.5, -0.6], [0.6, 0.5], [-0.5, 0.6]], np.float32)
    col = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], np.float32)

    def scene(gl):
        ortho(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, col)
        gl.glColor3f(0.3, 0.3, 0.9)
        name = gl.glGenLists(2)
        gl.glScalef(0.5, 0.5, 1.0)
        gl.glTranslatef(-0.9, -0.9, 0.0)
        # (Mesa 22.3 reports GL_INVALID_OPERATION at glEndList when client state changes
        # between two draws of a GL_COMPILE_AND_EXECUTE list, so each list has one state.)
        gl.glNewList(name, getattr(gl, mode))
        gl.glDrawArrays(gl.GL_QUADS, 0, 4)  # colour array off: the current colour
        gl.glEndList()
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glTranslatef(0.0, 1.8, 0.0)
        gl.glNewList(name + 1, getattr(gl, mode))
        gl.glDrawArrays(gl.GL_QUADS, 0, 4)
        gl.glEndList()
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glColor3f(0.9, 0.9, 0.2)
        gl.glTranslatef(1.8, 1.8, 0.0)
        gl.glCallList(name + 1)
        gl.glTranslatef(0.0, -1.8, 0.0)
        gl.glCallList(name)
        gl.glDeleteLists(name, 2)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=300)


def test_state_calls_inside_a_list(diff):
    """Matrix operations, colours, enables and rasterization state recorded in the list act
    when it runs, on the state of the moment."""
    def scene(gl):
        ortho(gl)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glPushMatrix()
        gl.glTranslatef(0.2, 0.1, 0.0)
        gl.glRotatef(30.0, 0.0, 0.0, 1.0)
        gl.glScalef(0.8, 0.8, 1.0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glLineWidth(3.0)
        _shape(gl)
        gl.glColor3f(0.9, 0.5, 0.1)
        gl.glRectf(-0.1, -0.1, 0.1, 0.1)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glPopMatrix()
        gl.glEndList()
        gl.glTranslatef(-0.4, -0.4, 0.0)
        gl.glCallList(name)
        gl.glTranslatef(0.7, 0.7, 0.0)
        gl.glCallList(name)
        # state the list left: flat shading, width 3, the orange colour
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(-0.6, 0.6)
        gl.glVertex2f(0.0, 0.6)
        gl.glEnd()
        gl.glDeleteLists(name, 1)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=500)


def test_list_inherits_current_colour_and_leaves_its_own(diff):
    """A list without glColor draws in the colour current when it is called; a list ending
    with glColor leaves that colour current (section 5.4: lists hold commands, not state)."""
    def scene(gl):
        ortho(gl)
        plain, colored = gl.glGenLists(2), None
        colored = plain + 1
        gl.glNewList(plain, gl.GL_COMPILE)
        _shape(gl, with_color=False)
        gl.glEndList()
        gl.glNewList(colored, gl.GL_COMPILE)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(-0.2, -0.2)  # before the list's first glColor: inherited
        gl.glColor3f(0.1, 0.9, 0.4)
        gl.glVertex2f(0.2, -0.2)
        gl.glVertex2f(0.0, 0.2)
        gl.glEnd()
        gl.glEndList()
        for k, col in enumerate(((1, 0, 0), (0.2, 0.4, 1.0), (1, 1, 1))):
            gl.glColor3f(*col)
            gl.glPushMatrix()
            gl.glTranslatef(-0.6 + 0.6 * k, 0.5, 0.0)
            gl.glScalef(0.6, 0.6, 1.0)
            gl.glCallList(plain)
            gl.glTranslatef(0.0, -1.4, 0.0)
            gl.glCallList(colored)
            gl.glPopMatrix()
        gl.glRectf(0.7, -0.1, 0.9, 0.1)  # in the colour the last list left
        gl.glDeleteLists(plain, 2)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=500)

    def current_after(gl):
        scene(gl)
        return np.array(gl.glGetFloatv(gl.GL_CURRENT_COLOR))

    np.testing.assert_allclose(glemu_query(diff, current_after),
                               mesa_query(diff, current_after), atol=1e-6)


def test_call_lists_with_list_base(diff):
    """glCallLists offsets every name by glListBase; PyOpenGL's one-argument form."""
    def scene(gl):
        ortho(gl)
        base = gl.glGenLists(4)
        for k in range(4):
            gl.glNewList(base + k, gl.GL_COMPILE)
            gl.glColor3f(k / 3.0, 1.0 - k / 3.0, 0.5)
            gl.glRectf(-0.2, -0.2, 0.05 + 0.05 * k, 0.2)
            gl.glTranslatef(0.35, 0.0, 0.0)  # each list moves the next one along
            gl.glEndList()
        gl.glTranslatef(-0.8, 0.6, 0.0)
        gl.glListBase(base)
        gl.glCallLists([0, 2, 1, 3])
        gl.glLoadIdentity()
        gl.glTranslatef(-0.8, 0.0, 0.0)
        gl.glCallLists(3, gl.GL_UNSIGNED_BYTE, bytes([3, 3, 0]))
        gl.glLoadIdentity()
        gl.glTranslatef(-0.8, -0.6, 0.0)
        gl.glListBase(base + 1)
        gl.glCallLists(np.array([2, 0, 1, -1], dtype=np.int32))
        gl.glListBase(0)
        gl.glDeleteLists(base, 4)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=800)


def test_nested_lists(diff):
    """A list calling another, which is (re)defined after the outer one was compiled: the call
    is by name, resolved at execution."""
    def scene(gl):
        ortho(gl)
        inner, outer = 20, 21
        gl.glNewList(outer, gl.GL_COMPILE)
        gl.glPushMatrix()
        gl.glTranslatef(-0.4, 0.0, 0.0)
        gl.glCallList(inner)
        gl.glTranslatef(0.8, 0.0, 0.0)
        gl.glCallList(inner)
        gl.glCallList(99)  # never defined: nothing
        gl.glPopMatrix()
        gl.glEndList()
        gl.glNewList(inner, gl.GL_COMPILE)
        gl.glScalef(0.7, 0.7, 1.0)
        _shape(gl)
        gl.glEndList()
        gl.glCallList(outer)
        gl.glNewList(inner, gl.GL_COMPILE)  # replaced
        gl.glColor3f(1, 1, 1)
        gl.glRectf(-0.1, -0.8, 0.1, -0.6)
        gl.glEndList()
        gl.glCallList(outer)
        gl.glDeleteLists(inner, 2)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=300)


def test_delete_and_is_list(diff):
    def query(gl):
        base = gl.glGenLists(3)
        out = [type(base).__name__, gl.glIsList(base), gl.glIsList(base + 2)]
        gl.glNewList(base + 1, gl.GL_COMPILE)
        gl.glRectf(0, 0, 1, 1)
        gl.glEndList()
        out += [gl.glIsList(base + 1), gl.glIsList(base + 7)]
        gl.glDeleteLists(base, 2)
        out += [gl.glIsList(base), gl.glIsList(base + 1), gl.glIsList(base + 2)]
        gl.glDeleteLists(base + 2, 1)
        out += [gl.glIsList(base + 2), type(gl.glIsList(base)).__name__]
        gl.glNewList(base, gl.GL_COMPILE)  # a deleted name can be compiled again
        gl.glEndList()
        out += [gl.glIsList(base), int(gl.glGenLists(0))]
        gl.glDeleteLists(base, 1)
        return out

    expected, actual = mesa_query(diff, query), glemu_query(diff, query)
    assert actual == expected


def test_draw_arrays_compiled_dereferences_at_compile_time(diff):
    """Section 5.4: glDrawArrays in a list takes the array data when the list is compiled;
    changing the arrays afterwards does not change what the list draws."""
    def scene(gl):
        ortho(gl)
        pos = np.array([[-0.6, -0.5], [0.5, -0.6], [0.6, 0.5], [-0.5, 0.6]], np.float32)
        col = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], np.float32)
        idx = np.array([0, 1, 2], np.uint8)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, col)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glDrawArrays(gl.GL_QUADS, 0, 4)
        gl.glDrawElements(gl.GL_LINE_LOOP, 3, gl.GL_UNSIGNED_BYTE, idx)
        gl.glEndList()
        pos *= 0.3
        col[:] = 0.5
        idx[:] = 3
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glCallList(name)
        gl.glColor3f(1, 1, 0)
        gl.glDrawArrays(gl.GL_LINE_LOOP, 0, 4)  # the changed data, drawn directly
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glDeleteLists(name, 1)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


def test_array_with_disabled_colour_inherits_at_execution(diff):
    """A glDrawArrays compiled with the colour array disabled takes the colour current when
    the list runs."""
    def scene(gl):
        ortho(gl)
        pos = np.array([[-0.3, -0.3], [0.3, -0.28], [0.02, 0.31]], np.float32)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        gl.glEndList()
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        for k, c in enumerate(((1, 0, 0), (0, 1, 0), (0, 0, 1))):
            gl.glColor3f(*c)
            gl.glLoadIdentity()
            gl.glTranslatef(-0.6 + 0.6 * k, 0.0, 0.0)
            gl.glCallList(name)
        gl.glDeleteLists(name, 1)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=300)


def test_list_called_many_times(diff96):
    def scene(gl):
        ortho(gl)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(-0.04, -0.03)
        gl.glVertex2f(0.05, -0.04)
        gl.glVertex2f(0.01, 0.06)
        gl.glEnd()
        gl.glEndList()
        for k in range(100):
            gl.glLoadIdentity()
            gl.glTranslatef(-0.9 + 0.18 * (k % 10), -0.9 + 0.18 * (k // 10), 0.0)
            gl.glRotatef(7.0 * k, 0.0, 0.0, 1.0)
            gl.glColor3f((k % 7) / 6.0, (k % 5) / 4.0, (k % 3) / 2.0)
            gl.glCallList(name)
        gl.glDeleteLists(name, 1)

    diff96.compare(scene).assert_close(max_pixels=0, min_drawn=800)


def test_attrib_push_pop_and_non_list_commands_inside_a_list(diff):
    """glPushAttrib/glPopAttrib are compiled; client-state and query commands execute at
    once while a list is compiled (section 5.4)."""
    def scene(gl):
        ortho(gl)
        pos = np.array([[-0.8, 0.6], [-0.5, 0.9], [-0.9, 0.9]], np.float32)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glPushAttrib(gl.GL_CURRENT_BIT | gl.GL_ENABLE_BIT | gl.GL_POLYGON_BIT)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(gl.GL_FRONT)
        gl.glColor3f(0.2, 0.9, 0.9)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)  # executes now
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
        gl.glRectf(-0.5, -0.5, 0.5, 0.5)  # CCW: culled
        gl.glRectf(0.6, 0.6, 0.2, 0.2)  # CCW too (both corners swapped): culled
        gl.glRectf(0.9, -0.6, 0.6, -0.9)  # CW: drawn
        gl.glPopAttrib()
        gl.glEndList()
        gl.glColor3f(1.0, 0.5, 0.0)
        gl.glCallList(name)
        gl.glRectf(-0.2, -0.2, 0.2, 0.2)  # orange again, culling off again
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)  # the array state the compile set up
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glDeleteLists(name, 1)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=200)


def test_compile_and_execute_calling_another_list(diff):
    """A list called while a GL_COMPILE_AND_EXECUTE list is compiled runs once, and only the
    call - not the called list's commands - is compiled into the new list."""
    def scene(gl):
        ortho(gl)
        inner, outer = gl.glGenLists(2), None
        outer = inner + 1
        gl.glNewList(inner, gl.GL_COMPILE)
        gl.glTranslatef(0.3, 0.2, 0.0)
        gl.glColor3f(0.9, 0.3, 0.1)
        gl.glRectf(-0.2, -0.2, 0.1, 0.1)
        gl.glEndList()
        gl.glTranslatef(-0.7, -0.6, 0.0)
        gl.glNewList(outer, gl.GL_COMPILE_AND_EXECUTE)
        gl.glCallList(inner)
        gl.glRotatef(10.0, 0.0, 0.0, 1.0)
        gl.glEndList()
        gl.glCallList(outer)
        gl.glCallList(outer)
        gl.glDeleteLists(inner, 2)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=200)
