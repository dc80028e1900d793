"""Rasterization and per-fragment state against Mesa: depth test, culling, polygon modes and
edge flags, polygon offset, scissor, colour mask, blending, alpha test, stencil, clears
(GL 2.1 sections 3.5, 4.1, 4.2)."""
from __future__ import annotations

import pytest
from core_support import ortho

FUNCS = ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
         "GL_GEQUAL", "GL_ALWAYS"]


def _tri(gl, color, verts):
    gl.glColor4f(*color)
    gl.glBegin(gl.GL_TRIANGLES)
    for v in verts:
        gl.glVertex3f(*v)
    gl.glEnd()


def _two_tilted(gl):
    """Two triangles crossing in depth, plus one exactly at the first's depth (for EQUAL)."""
    _tri(gl, (1.0, 0.2, 0.2, 1.0), [(-0.9, -0.8, -0.6), (0.8, -0.7, 0.6), (0.0, 0.9, 0.0)])
    _tri(gl, (0.2, 0.3, 1.0, 1.0), [(-0.8, 0.7, 0.5), (-0.7, -0.9, 0.5), (0.9, 0.1, -0.5)])
    _tri(gl, (0.1, 1.0, 0.3, 1.0), [(-0.9, -0.8, -0.6), (0.8, -0.7, 0.6), (0.0, 0.9, 0.0)])


@pytest.mark.parametrize("func", FUNCS)
def test_depth_func(diff, func):
    def scene(gl):
        ortho(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        _tri(gl, (0.5, 0.5, 0.5, 1.0), [(-0.9, -0.95, 0.1), (0.95, -0.9, 0.1), (0.9, 0.95, 0.1)])
        gl.glDepthFunc(getattr(gl, func))
        _two_tilted(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


def test_depth_mask_and_disabled_test(diff):
    def scene(gl):
        ortho(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthMask(gl.GL_FALSE)
        _tri(gl, (1, 1, 1, 1), [(-0.9, -0.9, -0.9), (0.9, -0.9, -0.9), (0, 0.9, -0.9)])
        gl.glDepthMask(gl.GL_TRUE)
        _two_tilted(gl)  # the white one wrote no depth: it is covered
        gl.glDisable(gl.GL_DEPTH_TEST)
        _tri(gl, (1, 1, 0, 1), [(0.3, 0.3, 0.9), (0.9, 0.4, 0.9), (0.6, 0.9, 0.9)])

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


@pytest.mark.parametrize("clear_depth", [0.0, 0.3, 0.75, 1.0])
def test_clear_depth(diff, clear_depth):
    def scene(gl):
        ortho(gl)
        gl.glClearDepth(clear_depth)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        _two_tilted(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=0 if clear_depth == 0 else 200)


# -- culling and polygon modes -------------------------------------------------------------------
def _mixed_windings(gl):
    """Counter-clockwise (front by default) shapes on the left, clockwise on the right, of
    several primitive types (no coordinate k/64: points drawn there would touch pixel
    centres)."""
    gl.glShadeModel(gl.GL_SMOOTH)
    for dx, flip in ((-0.5, False), (0.5, True)):
        def v(x, y, dx=dx, flip=flip):
            gl.glVertex2f(dx + (-x if flip else x), y)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 0, 0)
        v(-0.4, 0.51)
        gl.glColor3f(0, 1, 0)
        v(-0.05, 0.55)
        gl.glColor3f(0, 0, 1)
        v(-0.2, 0.9)
        gl.glEnd()
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(1, 1, 0)
        v(0.05, 0.51)
        gl.glColor3f(0, 1, 1)
        v(0.4, 0.55)
        gl.glColor3f(1, 0, 1)
        v(0.35, 0.9)
        gl.glColor3f(1, 1, 1)
        v(0.1, 0.85)
        gl.glEnd()
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for k, (x, y) in enumerate(((-0.4, -0.3), (-0.4, 0.3), (-0.1, -0.35), (-0.05, 0.26),
                                    (0.2, -0.3), (0.3, 0.35))):
            gl.glColor3f(0.2 * k, 1 - 0.15 * k, 0.5)
            v(x, y)
        gl.glEnd()
        gl.glBegin(gl.GL_POLYGON)
        for k, (x, y) in enumerate(((-0.3, -0.9), (0.1, -0.95), (0.35, -0.7), (0.2, -0.46),
                                    (-0.24, -0.49))):
            gl.glColor3f(1 - 0.2 * k, 0.3, 0.2 * k)
            v(x, y)
        gl.glEnd()


@pytest.mark.parametrize("front_face", ["GL_CCW", "GL_CW"])
@pytest.mark.parametrize("cull", [None, "GL_BACK", "GL_FRONT", "GL_FRONT_AND_BACK"])
def test_culling(diff, cull, front_face):
    def scene(gl):
        ortho(gl)
        gl.glFrontFace(getattr(gl, front_face))
        if cull:
            gl.glEnable(gl.GL_CULL_FACE)
            gl.glCullFace(getattr(gl, cull))
        _mixed_windings(gl)
        # points and lines are never culled
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(-0.95, -0.97)
        gl.glVertex2f(0.95, -0.96)
        gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=50)


MODES = ["GL_FILL", "GL_LINE", "GL_POINT"]


@pytest.mark.parametrize("back", MODES)
@pytest.mark.parametrize("front", MODES)
def test_polygon_mode(diff, front, back):
    """Front and back modes independently (section 3.5.4): outlines follow the original
    polygons' edges, not the triangles they are split into."""
    def scene(gl):
        ortho(gl)
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, front))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, back))
        gl.glPointSize(2.0)
        _mixed_windings(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=40)


@pytest.mark.parametrize("shade", ["GL_FLAT", "GL_SMOOTH"])
@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_polygon_mode_front_and_back_with_culling(diff, mode, shade):
    def scene(gl):
        ortho(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(gl.GL_BACK)
        _mixed_windings(gl)
        gl.glShadeModel(getattr(gl, shade))
        gl.glFrontFace(gl.GL_CW)
        gl.glTranslatef(0.0, 0.05, 0.0)
        gl.glScalef(0.9, 0.9, 1.0)
        _mixed_windings(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=30)


def test_polygon_mode_line_width_and_flat_colours(diff):
    def scene(gl):
        ortho(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glLineWidth(3.0)
        gl.glShadeModel(gl.GL_FLAT)
        _mixed_windings(gl)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=300)


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_edge_flags(diff, mode):
    """glEdgeFlag(GL_FALSE) before a vertex: the edge starting there is not drawn in
    GL_LINE mode, and (GL_POINT) the vertex is not drawn (section 3.5.4)."""
    def scene(gl):
        ortho(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        gl.glPointSize(3.0)
        gl.glBegin(gl.GL_POLYGON)
        # (no coordinate k/64: odd-sized points there would touch pixel centres)
        for k, (x, y) in enumerate(((-0.8, -0.7), (-0.1, -0.8), (0.01, -0.1), (-0.45, 0.2),
                                    (-0.9, -0.2))):
            gl.glEdgeFlag(k not in (1, 3))
            gl.glColor3f(1, 0.3 * k, 0.2)
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glEdgeFlag(gl.GL_TRUE)
        gl.glVertex2f(0.1, 0.1)
        gl.glEdgeFlagv([gl.GL_FALSE])
        gl.glVertex2f(0.9, 0.15)
        gl.glEdgeFlag(gl.GL_TRUE)
        gl.glVertex2f(0.52, 0.9)
        gl.glEnd()
        gl.glBegin(gl.GL_QUADS)  # the edge flag stays current across blocks
        gl.glEdgeFlag(gl.GL_FALSE)
        gl.glVertex2f(0.2, -0.8)
        gl.glEdgeFlag(gl.GL_TRUE)
        for v in ((0.8, -0.85), (0.85, -0.2), (0.26, -0.3)):
            gl.glVertex2f(*v)
        gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=20)


def test_polygon_offset_fill(diff):
    """Coplanar shapes: with polygon offset the second wins the depth test everywhere."""
    def scene(gl):
        ortho(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glRotatef(35.0, 1.0, 0.4, 0.0)
        _tri(gl, (1, 0, 0, 1), [(-0.8, -0.8, 0.0), (0.8, -0.7, 0.0), (0.0, 0.85, 0.0)])
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(-1.0, -2.0)
        _tri(gl, (0, 0, 1, 1), [(-0.6, -0.7, 0.0), (0.7, -0.6, 0.0), (0.1, 0.6, 0.0)])
        gl.glPolygonOffset(1.0, 4.0)  # pushed back: hidden
        _tri(gl, (0, 1, 0, 1), [(-0.5, -0.5, 0.0), (0.5, -0.5, 0.0), (0.0, 0.5, 0.0)])

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=1000)
    assert (c.expected[..., 1] > 0).sum() == 0


@pytest.mark.parametrize("mode,offset", [("GL_LINE", (-1.0, -1.0)), ("GL_LINE", (0.0, -4.0)),
                                         ("GL_LINE", (-2.0, 0.0)), ("GL_POINT", (-1.0, -1.0)),
                                         ("GL_LINE", (1.0, 1.0))])
def test_polygon_offset_line_and_point(diff, mode, offset):
    """Hidden-line drawing: the filled shape, then its outline (or vertices) in front of it
    through GL_POLYGON_OFFSET_LINE / _POINT (section 3.5.5) - glemu offsets the edges it
    emits itself; a positive offset pushes them behind the fill."""
    def scene(gl):
        ortho(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthRange(0.1, 0.9)
        gl.glRotatef(30.0, 1.0, 0.5, 0.0)
        _tri(gl, (0.2, 0.2, 0.8, 1), [(-0.8, -0.7, -0.6), (0.7, -0.6, 0.6), (0.1, 0.8, 0.1)])
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        gl.glPointSize(3.0)
        gl.glEnable(gl.GL_POLYGON_OFFSET_LINE if mode == "GL_LINE" else
                    gl.GL_POLYGON_OFFSET_POINT)
        gl.glPolygonOffset(*offset)
        _tri(gl, (1, 1, 0, 1), [(-0.8, -0.7, -0.6), (0.7, -0.6, 0.6), (0.1, 0.8, 0.1)])

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=500)
    yellow = int(((c.expected[..., 0] > 200) & (c.expected[..., 2] < 50)).sum())
    # (pushed back, only the outline pixels outside the filled area stay: about half)
    assert yellow < 80 if offset[0] > 0 else yellow > 20


def test_scissor(diff):
    def scene(gl):
        ortho(gl)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(10, 5, 30, 40)
        _two_tilted(gl)
        gl.glScissor(40, 40, 100, 100)
        gl.glClearColor(0.2, 0.8, 0.4, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)  # clears honour the scissor box
        gl.glDisable(gl.GL_SCISSOR_TEST)
        _tri(gl, (1, 1, 0, 1), [(-0.9, 0.5, 0), (-0.5, 0.5, 0), (-0.7, 0.9, 0)])

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


@pytest.mark.parametrize("mask", [(1, 0, 1, 1), (0, 1, 0, 0), (1, 1, 1, 0), (0, 0, 0, 0)])
def test_color_mask(diff, mask):
    def scene(gl):
        ortho(gl)
        _tri(gl, (0.3, 0.3, 0.3, 0.3), [(-1, -1, 0), (3, -1, 0), (-1, 3, 0)])
        gl.glColorMask(*mask)
        _two_tilted(gl)
        gl.glClearColor(0.9, 0.9, 0.9, 0.9)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(0, 0, 20, 20)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)  # clears honour the colour mask

    # (all masked: nothing but the full-frame background, which "drawn" does not count)
    diff.compare(scene).assert_close(max_pixels=0, min_drawn=0 if mask == (0, 0, 0, 0) else 1500)


BLENDS = {
    "alpha": lambda gl: gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA),
    "additive": lambda gl: gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE),
    "multiply": lambda gl: gl.glBlendFunc(gl.GL_DST_COLOR, gl.GL_ZERO),
    "dst_alpha": lambda gl: gl.glBlendFunc(gl.GL_ONE_MINUS_DST_ALPHA, gl.GL_DST_ALPHA),
    "saturate": lambda gl: gl.glBlendFunc(gl.GL_SRC_ALPHA_SATURATE, gl.GL_ONE),
    "subtract": lambda gl: (gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE),
                            gl.glBlendEquation(gl.GL_FUNC_SUBTRACT)),
    "reverse_subtract": lambda gl: (gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE),
                                    gl.glBlendEquation(gl.GL_FUNC_REVERSE_SUBTRACT)),
    "min": lambda gl: gl.glBlendEquation(gl.GL_MIN),
    "max": lambda gl: gl.glBlendEquation(gl.GL_MAX),
    "constant": lambda gl: (gl.glBlendColor(0.2, 0.6, 0.9, 0.4),
                            gl.glBlendFunc(gl.GL_CONSTANT_COLOR, gl.GL_ONE_MINUS_CONSTANT_ALPHA)),
    "separate": lambda gl: gl.glBlendFuncSeparate(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA,
                                                  gl.GL_ONE, gl.GL_ZERO),
}


@pytest.mark.parametrize("blend", list(BLENDS))
def test_blending(diff, blend):
    def scene(gl):
        ortho(gl)
        gl.glBegin(gl.GL_QUADS)  # a smooth background with varying alpha
        for c, v in (((1, 0, 0, 0.2), (-1, -1)), ((0, 1, 0, 0.9), (1, -1)),
                     ((0, 0, 1, 0.5), (1, 1)), ((1, 1, 1, 1.0), (-1, 1))):
            gl.glColor4f(*c)
            gl.glVertex2f(*v)
        gl.glEnd()
        gl.glEnable(gl.GL_BLEND)
        BLENDS[blend](gl)
        _tri(gl, (0.8, 0.6, 0.1, 0.6), [(-0.9, -0.8, 0), (0.8, -0.7, 0), (0.0, 0.9, 0)])
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor4f(0.1, 0.9, 0.7, 0.1)
        gl.glVertex2f(-0.8, 0.7)
        gl.glColor4f(0.9, 0.2, 0.7, 1.0)
        gl.glVertex2f(-0.7, -0.9)
        gl.glColor4f(0.4, 0.4, 0.9, 0.5)
        gl.glVertex2f(0.9, 0.1)
        gl.glEnd()

    diff.compare(scene, clear=(0.1, 0.2, 0.3, 0.4)).assert_close(max_pixels=0, min_drawn=3000)


@pytest.mark.parametrize("func", FUNCS)
@pytest.mark.parametrize("ref", [0.0, 0.37, 0.5, 1.0])
def test_alpha_test(diff, func, ref):
    """Alpha varies smoothly across the quad (between 0.05 and 0.95, so that no interpolated
    value equals a reference: an exact float tie there would depend on interpolation
    rounding); the triangle's constant alpha equals the reference (section 4.1.4)."""
    def scene(gl):
        ortho(gl)
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(getattr(gl, func), ref)
        gl.glBegin(gl.GL_QUADS)
        for c, v in (((1, 0, 0, 0.05), (-0.9, -0.9)), ((0, 1, 0, 0.95), (0.9, -0.85)),
                     ((0, 0, 1, 0.55), (0.85, 0.9)), ((1, 1, 1, 0.45), (-0.9, 0.8))):
            gl.glColor4f(*c)
            gl.glVertex2f(*v)
        gl.glEnd()
        _tri(gl, (1, 1, 0, ref), [(-0.3, -0.3, 0), (0.3, -0.3, 0), (0, 0.3, 0)])

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=0)
    if func == "GL_ALWAYS" or (func == "GL_LESS" and ref == 1.0):
        assert c.drawn > 3000
    if func == "GL_EQUAL":
        assert 100 < c.drawn < 300  # the triangle only


def test_stencil(diff):
    def scene(gl):
        ortho(gl)
        gl.glClearStencil(1)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        # write 2 where a triangle is, without touching the colour
        gl.glStencilFunc(gl.GL_ALWAYS, 2, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
        gl.glColorMask(0, 0, 0, 0)
        _tri(gl, (1, 1, 1, 1), [(-0.8, -0.8, 0), (0.8, -0.8, 0), (0, 0.8, 0)])
        # increment inside a rectangle (2 -> 3 inside the triangle, 1 -> 2 outside)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glRectf(-0.3, -0.9, 0.9, 0.2)
        gl.glColorMask(1, 1, 1, 1)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
        for ref, color in ((1, (1, 0, 0, 1)), (2, (0, 1, 0, 1)), (3, (0, 0, 1, 1))):
            gl.glStencilFunc(gl.GL_EQUAL, ref, 0xFF)
            gl.glRectf(-1, -1, 1, 1)
            gl.glColor4f(*color)
            gl.glRectf(-1, -1, 1, 1)
        # a masked comparison and a write mask
        gl.glStencilFunc(gl.GL_EQUAL, 0x12, 0x02)  # matches 2 and 3
        gl.glStencilMask(0x00)
        gl.glStencilOp(gl.GL_ZERO, gl.GL_ZERO, gl.GL_ZERO)
        gl.glColor4f(1, 1, 0, 1)
        gl.glRectf(0.4, 0.4, 1, 1)
        gl.glStencilFunc(gl.GL_LESS, 1, 0xFF)  # 1 < stencil: masked writes kept it
        gl.glColor4f(1, 0, 1, 1)
        gl.glRectf(-1, -1, -0.5, 1)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1500)


def test_clear_values_and_partial_clears(diff):
    def scene(gl):
        ortho(gl)
        gl.glClearColor(0.25, 0.5, 0.75, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glClearColor(1.5, -0.5, 0.5, 0.3)  # clamped to [0, 1]
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(8, 8, 20, 30)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glScissor(30, 20, 30, 30)
        gl.glColorMask(1, 0, 1, 1)
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1200)


@pytest.mark.parametrize("mode,shade", [("GL_FILL", "GL_SMOOTH"), ("GL_FILL", "GL_FLAT"),
                                        ("GL_LINE", "GL_SMOOTH"), ("GL_LINE", "GL_FLAT"),
                                        ("GL_POINT", "GL_FLAT")])
def test_folded_quad_strip(diff, mode, shade):
    """A quad strip folding over itself: which of its triangles is drawn last decides the
    colour where they overlap, and the outlines skip the quads' diagonals.

    Known difference, not tested: in GL_POINT mode with smooth shading two overlapping points
    of one quad can differ - Mesa's unfilled stage takes a quad strip's two triangles in the
    other order ((2i+2, 2i, 2i+3) first) than its filled paths, which glemu follows."""
    import math

    def scene(gl):
        ortho(gl)
        gl.glShadeModel(getattr(gl, shade))
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        gl.glPointSize(2.0)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for k in range(10):
            a = 0.3 + 0.8 * k
            r = 0.03 if k % 2 == 0 else 0.85
            gl.glColor3f(k % 3 / 2.0, (k * 0.37) % 1.0, 1.0 - k / 9.0)
            gl.glVertex2f(r * math.cos(a) + 0.013, r * math.sin(a) + 0.021)
        gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=15)


def test_clears_honour_depth_and_stencil_masks(diff):
    def scene(gl):
        ortho(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        _tri(gl, (1, 0, 0, 1), [(-0.9, -0.9, -0.5), (0.9, -0.9, -0.5), (0.0, 0.9, -0.5)])
        gl.glDepthMask(gl.GL_FALSE)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)  # masked: the red depth stays
        gl.glDepthMask(gl.GL_TRUE)
        _tri(gl, (0, 1, 0, 1), [(-0.9, 0.9, 0.0), (0.9, 0.9, 0.0), (0.0, -0.9, 0.0)])
        gl.glClearStencil(0xFF)
        gl.glStencilMask(0x0F)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)  # only the low bits: 0x0F
        gl.glStencilMask(0xFF)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_EQUAL, 0x0F, 0xFF)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glColor3f(0, 0, 1)
        gl.glRectf(0.5, 0.5, 0.95, 0.95)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1500)
