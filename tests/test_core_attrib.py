"""glPushAttrib / glPopAttrib and the client forms against Mesa (GL 2.1 section 6.1.14, Table
6.x's attribute column): each group restores its state and only its state."""
from __future__ import annotations

import numpy as np
import pytest
from core_support import glemu_query, mesa_query, ortho

#: Values read back after each scenario: (glGet name or "is:" capability).
PROBES = [
    "GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS", "GL_EDGE_FLAG",
    "GL_POINT_SIZE", "GL_LINE_WIDTH", "GL_CULL_FACE_MODE", "GL_FRONT_FACE", "GL_POLYGON_MODE",
    "GL_POLYGON_OFFSET_FACTOR", "GL_POLYGON_OFFSET_UNITS", "is:GL_CULL_FACE",
    "is:GL_POLYGON_OFFSET_FILL", "GL_SHADE_MODEL", "is:GL_LIGHTING", "is:GL_LIGHT1",
    "GL_DEPTH_FUNC", "GL_DEPTH_WRITEMASK", "GL_DEPTH_CLEAR_VALUE", "is:GL_DEPTH_TEST",
    "GL_STENCIL_FUNC", "GL_STENCIL_REF", "GL_STENCIL_CLEAR_VALUE", "is:GL_STENCIL_TEST",
    "GL_ALPHA_TEST_FUNC", "GL_ALPHA_TEST_REF", "GL_BLEND_SRC", "GL_BLEND_DST",
    "GL_COLOR_CLEAR_VALUE", "GL_COLOR_WRITEMASK", "is:GL_BLEND", "is:GL_ALPHA_TEST",
    "is:GL_DITHER", "GL_SCISSOR_BOX", "is:GL_SCISSOR_TEST", "GL_MATRIX_MODE",
    "is:GL_NORMALIZE", "is:GL_CLIP_PLANE1", "GL_VIEWPORT", "GL_DEPTH_RANGE", "GL_LIST_BASE",
    "GL_PERSPECTIVE_CORRECTION_HINT", "GL_FOG_MODE", "GL_FOG_DENSITY", "is:GL_FOG",
    "GL_MODELVIEW_MATRIX", "GL_ATTRIB_STACK_DEPTH",
]


#: The state the tests set: (function, arguments in state A, arguments in state B); strings
#: are GL enum names.  Every value differs between A and B.
STATE = [
    ("glColor4f", (0.9, 0.1, 0.2, 0.3), (0.1, 0.8, 0.7, 1.0)),
    ("glNormal3f", (0.0, 1.0, 0.0), (1.0, 0.0, 0.0)),
    ("glTexCoord2f", (0.3, 0.6), (0.9, 0.1)),
    ("glEdgeFlag", (False,), (True,)),
    ("glPointSize", (4.0,), (2.0,)),
    ("glLineWidth", (3.0,), (5.0,)),
    ("glCullFace", ("GL_FRONT",), ("GL_FRONT_AND_BACK",)),
    ("glFrontFace", ("GL_CW",), ("GL_CCW",)),
    ("glPolygonMode", ("GL_FRONT", "GL_LINE"), ("GL_FRONT_AND_BACK", "GL_POINT")),
    ("glPolygonOffset", (1.5, 2.0), (-1.0, -1.0)),
    ("glShadeModel", ("GL_FLAT",), ("GL_SMOOTH",)),
    ("glDepthFunc", ("GL_GREATER",), ("GL_EQUAL",)),
    ("glDepthMask", (False,), (True,)),
    ("glClearDepth", (0.25,), (0.9,)),
    ("glStencilFunc", ("GL_NOTEQUAL", 5, 0xFF), ("GL_GEQUAL", 1, 0x0F)),
    ("glClearStencil", (3,), (7,)),
    ("glAlphaFunc", ("GL_LESS", 0.75), ("GL_GEQUAL", 0.1)),
    ("glBlendFunc", ("GL_DST_COLOR", "GL_SRC_ALPHA"), ("GL_ONE", "GL_ONE")),
    ("glClearColor", (0.5, 0.25, 0.125, 1.0), (0.0, 1.0, 0.0, 0.5)),
    ("glColorMask", (0, 1, 0, 1), (1, 0, 1, 0)),
    ("glScissor", (4, 5, 6, 7), (1, 1, 2, 2)),
    ("glMatrixMode", ("GL_TEXTURE",), ("GL_PROJECTION",)),
    ("glViewport", (8, 9, 10, 11), (0, 1, 20, 30)),
    ("glDepthRange", (0.2, 0.8), (0.4, 0.6)),
    ("glListBase", (40,), (3,)),
    ("glHint", ("GL_PERSPECTIVE_CORRECTION_HINT", "GL_NICEST"),
     ("GL_PERSPECTIVE_CORRECTION_HINT", "GL_FASTEST")),
    ("glFogi", ("GL_FOG_MODE", "GL_LINEAR"), ("GL_FOG_MODE", "GL_EXP2")),
    ("glFogf", ("GL_FOG_DENSITY", 0.5), ("GL_FOG_DENSITY", 2.0)),
]
#: Capabilities enabled in state A (disabled in B), and the reverse.
ENABLED_A = ["GL_CULL_FACE", "GL_POLYGON_OFFSET_FILL", "GL_LIGHT1", "GL_DEPTH_TEST",
             "GL_STENCIL_TEST", "GL_BLEND", "GL_ALPHA_TEST", "GL_SCISSOR_TEST", "GL_NORMALIZE",
             "GL_CLIP_PLANE1", "GL_FOG"]
ENABLED_B = ["GL_LIGHTING", "GL_DITHER"]


def _set_state(gl, which):
    for name, a, b in STATE:
        args = a if which == "A" else b
        getattr(gl, name)(*[getattr(gl, v) if isinstance(v, str) else v for v in args])
    on, off = (ENABLED_A, ENABLED_B) if which == "A" else (ENABLED_B, ENABLED_A)
    for cap in on:
        gl.glEnable(getattr(gl, cap))
    for cap in off:
        gl.glDisable(getattr(gl, cap))
    if which == "B":
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.5, 0.0, 0.0)  # matrices are not attributes: never restored
        gl.glMatrixMode(gl.GL_PROJECTION)


def _probe(gl):
    out = {}
    for p in PROBES:
        if p.startswith("is:"):
            out[p] = float(gl.glIsEnabled(getattr(gl, p[3:])))
        else:
            out[p] = np.asarray(gl.glGetFloatv(getattr(gl, p)), dtype=np.float64)
    return out


GROUPS = ["GL_CURRENT_BIT", "GL_POINT_BIT", "GL_LINE_BIT", "GL_POLYGON_BIT", "GL_LIGHTING_BIT",
          "GL_DEPTH_BUFFER_BIT", "GL_STENCIL_BUFFER_BIT", "GL_COLOR_BUFFER_BIT",
          "GL_SCISSOR_BIT", "GL_ENABLE_BIT", "GL_TRANSFORM_BIT", "GL_VIEWPORT_BIT",
          "GL_LIST_BIT", "GL_HINT_BIT", "GL_FOG_BIT", "GL_ALL_ATTRIB_BITS",
          "GL_POLYGON_BIT | GL_DEPTH_BUFFER_BIT | GL_ENABLE_BIT"]


def _mask(gl, group):
    m = 0
    for name in group.split("|"):
        m |= int(getattr(gl, name.strip()))
    return m


@pytest.mark.parametrize("group", GROUPS)
def test_push_pop_attrib_group(diff, group):
    """Set state A, push the group, change everything to B, pop: the group's values are A
    again, everything else stays B."""
    def query(gl):
        _set_state(gl, "A")
        gl.glPushAttrib(_mask(gl, group))
        _set_state(gl, "B")
        pushed = _probe(gl)
        gl.glPopAttrib()
        out = _probe(gl)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        return pushed, out

    (e_pushed, expected), (a_pushed, actual) = mesa_query(diff, query), glemu_query(diff, query)
    depth_offset = e_pushed["GL_ATTRIB_STACK_DEPTH"] - a_pushed["GL_ATTRIB_STACK_DEPTH"]
    for p in PROBES:
        e, a = expected[p], actual[p]
        if p == "GL_ATTRIB_STACK_DEPTH":  # the Mesa reference context pushed one already
            e = e - depth_offset
        if p == "is:GL_LIGHT1" and "GL_ENABLE_BIT" in group and "ALL" not in group:
            # Table 6.x puts GL_LIGHTi in the enable group too; Mesa 22.3 restores it with
            # GL_LIGHTING_BIT only.  glemu follows the specification.
            assert a == 1.0
            continue
        np.testing.assert_allclose(a, e, rtol=1e-6, atol=1e-6, err_msg=f"{group}: {p}")
    restored = [p for p in PROBES if not np.allclose(actual[p], a_pushed[p])]
    assert len(restored) > 1, f"{group} restored nothing the probes see"


def test_nested_push_pop_and_drawing(diff):
    """State restored by nested pops draws as it should."""
    def scene(gl):
        ortho(gl)
        gl.glColor3f(1.0, 0.0, 0.0)
        gl.glPushAttrib(gl.GL_CURRENT_BIT | gl.GL_ENABLE_BIT)
        gl.glColor3f(0.0, 1.0, 0.0)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glPushAttrib(gl.GL_POLYGON_BIT | gl.GL_LINE_BIT)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glLineWidth(3.0)
        gl.glCullFace(gl.GL_FRONT)
        gl.glRectf(-0.9, -0.9, -0.1, -0.1)  # front: culled
        gl.glRectf(-0.1, -0.9, -0.9, -0.1)  # back: green outline
        gl.glPopAttrib()
        gl.glRectf(0.1, -0.9, 0.9, -0.1)  # filled green, back faces culled: drawn
        gl.glRectf(0.9, 0.1, 0.1, 0.9)  # back: culled
        gl.glPopAttrib()
        gl.glRectf(-0.9, 0.1, -0.1, 0.9)  # red, no culling
        gl.glRectf(0.8, 0.8, 0.2, 0.2)  # red, back face, no culling

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=700)


def test_pop_restores_drawing_state_for_the_renderer(diff):
    """Blending, depth and alpha test state popped in the middle of a frame."""
    def scene(gl):
        ortho(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glColor4f(0.3, 0.2, 0.1, 1.0)
        gl.glRectf(-0.8, -0.8, 0.5, 0.5)
        gl.glRectf(-0.5, -0.5, 0.8, 0.8)
        gl.glPopAttrib()
        gl.glBegin(gl.GL_TRIANGLES)  # depth test on again, no blending, white
        gl.glVertex3f(-0.9, 0.9, 0.5)
        gl.glVertex3f(0.9, 0.85, -0.5)
        gl.glVertex3f(0.0, -0.9, 0.0)
        gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1500)


def test_push_pop_client_attrib(diff):
    """GL_CLIENT_VERTEX_ARRAY_BIT restores the array enables, pointers and bindings;
    GL_CLIENT_PIXEL_STORE_BIT the pixel-store modes."""
    pos = np.array([[-0.7, -0.6], [0.6, -0.7], [0.1, 0.8]], np.float32)
    other = pos * 0.3

    def query(gl):
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 8)
        gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT | gl.GL_CLIENT_PIXEL_STORE_BIT)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 12, other)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 4)
        inner = int(gl.glGetIntegerv(gl.GL_CLIENT_ATTRIB_STACK_DEPTH))
        gl.glPopClientAttrib()
        out = [gl.glIsEnabled(gl.GL_VERTEX_ARRAY), gl.glIsEnabled(gl.GL_COLOR_ARRAY),
               int(gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_SIZE)),
               int(gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_STRIDE)),
               int(gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT)),
               int(gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT)),
               inner - int(gl.glGetIntegerv(gl.GL_CLIENT_ATTRIB_STACK_DEPTH))]
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        return out

    assert glemu_query(diff, query) == mesa_query(diff, query) == [1, 0, 2, 0, 2, 8, 1]

    def from_initial(gl):  # pushed before any array call: the pop restores the initial state
        gl.glPushClientAttrib(gl.GL_CLIENT_ALL_ATTRIB_BITS)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glNormalPointer(gl.GL_FLOAT, 0, pos)
        gl.glPopClientAttrib()
        return gl.glIsEnabled(gl.GL_NORMAL_ARRAY), int(gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_TYPE))

    assert glemu_query(diff, from_initial) == mesa_query(diff, from_initial) == (0, 0x1406)

    def scene(gl):  # and the restored pointer draws the first array
        ortho(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
        gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, other)
        gl.glPopClientAttrib()
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=800)
