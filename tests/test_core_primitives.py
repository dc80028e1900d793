"""Every GL 1.x primitive type against Mesa: flat and smooth shading with per-vertex colours,
incomplete primitives, glRect, wide points and lines (GL 2.1 sections 2.6.1, 2.10, 3.3, 3.4)."""
from __future__ import annotations

import math

import pytest
from core_support import ortho

COLORS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1), (1, 1, 1),
          (0.5, 0.2, 0.9), (0.3, 0.8, 0.1)]

# Vertices for each mode (clockwise and counter-clockwise mixed; no vertex on a pixel centre).
SHAPES = {
    "GL_POINTS": [(-0.8, -0.8), (0.1, 0.2), (0.7, -0.3), (-0.4, 0.6), (0.3, 0.8)],
    "GL_LINES": [(-0.9, -0.7), (0.8, -0.2), (-0.6, 0.7), (0.4, -0.9), (0.1, 0.9), (0.9, 0.4)],
    "GL_LINE_STRIP": [(-0.9, -0.8), (0.7, -0.6), (-0.3, 0.1), (0.8, 0.7), (-0.7, 0.8)],
    "GL_LINE_LOOP": [(-0.8, -0.7), (0.7, -0.8), (0.6, 0.6), (-0.1, 0.3), (-0.7, 0.8)],
    "GL_TRIANGLES": [(-0.9, -0.9), (0.1, -0.8), (-0.4, 0.1), (0.2, 0.1), (0.9, 0.3),
                     (0.4, 0.9)],
    "GL_TRIANGLE_STRIP": [(-0.9, -0.6), (-0.8, 0.5), (-0.3, -0.7), (-0.1, 0.6), (0.3, -0.5),
                          (0.6, 0.8), (0.9, -0.4)],
    "GL_TRIANGLE_FAN": [(0.05, -0.1), (0.9, -0.3), (0.7, 0.6), (0.1, 0.9), (-0.6, 0.7),
                        (-0.9, -0.2), (-0.3, -0.9)],
    "GL_QUADS": [(-0.9, -0.9), (-0.1, -0.8), (-0.2, -0.1), (-0.8, -0.2),
                 (0.1, 0.2), (0.9, 0.1), (0.8, 0.9), (0.2, 0.7)],
    "GL_QUAD_STRIP": [(-0.9, -0.7), (-0.8, 0.6), (-0.3, -0.8), (-0.2, 0.7), (0.3, -0.6),
                      (0.4, 0.8), (0.9, -0.7), (0.8, 0.5)],
    "GL_POLYGON": [(0.05, -0.9), (0.8, -0.5), (0.9, 0.4), (0.2, 0.9), (-0.7, 0.6),
                   (-0.9, -0.3)],
}
MODES = list(SHAPES)


def _draw(gl, mode, verts, colors=COLORS):
    gl.glBegin(getattr(gl, mode))
    for i, v in enumerate(verts):
        gl.glColor3f(*colors[i % len(colors)])
        gl.glVertex2f(*v)
    gl.glEnd()


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("mode", MODES)
def test_primitive_shading(diff, mode, shade):
    """Each primitive with a different colour per vertex: smooth interpolation must split the
    polygons as Mesa does, flat shading must take each primitive's provoking vertex."""
    def scene(gl):
        ortho(gl)
        gl.glShadeModel(getattr(gl, shade))
        _draw(gl, mode, SHAPES[mode])

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=5 if mode == "GL_POINTS" else 60)


# Vertex counts that leave an incomplete primitive at the end (section 2.6.1: ignored).
INCOMPLETE = {
    "GL_LINES": 5, "GL_LINE_STRIP": 1, "GL_LINE_LOOP": 1, "GL_TRIANGLES": 5,
    "GL_TRIANGLE_STRIP": 2, "GL_TRIANGLE_FAN": 2, "GL_QUADS": 7, "GL_QUAD_STRIP": 7,
    "GL_POLYGON": 2,
}


@pytest.mark.parametrize("mode", list(INCOMPLETE))
def test_incomplete_primitives_are_dropped(diff, mode):
    """A trailing incomplete primitive draws nothing, and the next block still draws right."""
    n = INCOMPLETE[mode]
    verts = (SHAPES[mode] * 2)[:n]

    def scene(gl):
        ortho(gl)
        gl.glShadeModel(gl.GL_FLAT)
        _draw(gl, mode, verts)
        # a complete triangle after it, to see that nothing of the incomplete one leaks into it
        _draw(gl, "GL_TRIANGLES", [(0.3, 0.3), (0.95, 0.35), (0.6, 0.95)],
              [(0.2, 0.4, 0.6)])

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=20)


def test_incomplete_only_draws_nothing(diff):
    def scene(gl):
        ortho(gl)
        _draw(gl, "GL_TRIANGLES", [(-0.5, -0.5), (0.5, -0.5)])
        _draw(gl, "GL_QUADS", [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5)])
        _draw(gl, "GL_POLYGON", [(-0.5, -0.5), (0.5, 0.5)])
        _draw(gl, "GL_LINES", [(-0.5, -0.5)])

    c = diff.compare(scene)
    assert c.drawn == 0
    assert c.differing == 0


def test_merged_blocks_and_mixed_modes(diff):
    """Several begin/end blocks of mergeable and non-mergeable modes in one batch."""
    def scene(gl):
        ortho(gl)
        _draw(gl, "GL_TRIANGLES", SHAPES["GL_TRIANGLES"][:3])
        _draw(gl, "GL_TRIANGLES", SHAPES["GL_TRIANGLES"][3:])
        _draw(gl, "GL_LINE_STRIP", [(-0.9, 0.9), (0.9, 0.85)])
        _draw(gl, "GL_QUADS", SHAPES["GL_QUADS"][:4], [(0.5, 0.5, 0.5)])
        _draw(gl, "GL_POINTS", [(0.6, -0.6), (0.65, -0.7)])
        _draw(gl, "GL_TRIANGLE_FAN", SHAPES["GL_TRIANGLE_FAN"][:4], COLORS[3:])

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=500)


def test_color_set_before_begin_is_used(diff):
    def scene(gl):
        ortho(gl)
        gl.glColor3f(0.2, 0.6, 0.9)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(-0.8, -0.8)
        gl.glVertex2f(0.8, -0.7)
        gl.glColor4f(1.0, 0.5, 0.0, 0.5)
        gl.glVertex2f(0.1, 0.8)
        gl.glEnd()
        # the last colour stays current for the next block
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(-0.9, 0.9)
        gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=500)


def test_current_color_survives_the_flush(diff):
    """The colour the last glColor of a block left is current after the batch is drawn (a
    state change between blocks draws it)."""
    def scene(gl):
        ortho(gl)
        _draw(gl, "GL_TRIANGLES", SHAPES["GL_TRIANGLES"][:3])
        gl.glShadeModel(gl.GL_FLAT)  # flushes the pending batch
        gl.glRectf(0.3, 0.3, 0.9, 0.9)  # in the current colour: COLORS[2]

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=300)
    assert tuple(c.actual[10, 50, :3]) == (0, 0, 255)


def test_integer_and_vector_color_forms(diff):
    def scene(gl):
        ortho(gl)
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3ub(255, 128, 0)
        gl.glVertex2i(0, 0)
        gl.glColor4ubv([10, 200, 30, 255])
        gl.glVertex2fv([0.9, 0.1])
        gl.glColor3fv((0.1, 0.2, 0.7))
        gl.glVertex3f(0.8, 0.9, 0.0)
        gl.glColor3d(0.9, 0.9, 0.2)
        gl.glVertex3dv([0.1, 0.8, 0.0])
        gl.glEnd()
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3us(65535, 0, 30000)
        gl.glVertex4f(-0.9, -0.9, 0.0, 1.0)
        gl.glColor3b(127, 64, 0)
        gl.glVertex4f(-0.1, -0.9, 0.0, 1.0)
        gl.glColor4f(0.3, 0.3, 1.0, 1.0)
        gl.glVertex4f(-0.3, -0.1, 0.0, 1.0)
        gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=500)


def test_homogeneous_vertices(diff):
    """glVertex4f with w != 1 (perspective division, section 2.11)."""
    def scene(gl):
        ortho(gl)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 0, 0)
        gl.glVertex4f(-1.6, -1.6, 0.0, 2.0)
        gl.glColor3f(0, 1, 0)
        gl.glVertex4f(0.4, -0.35, 0.0, 0.5)
        gl.glColor3f(0, 0, 1)
        gl.glVertex4f(0.0, 2.4, 0.0, 3.0)
        gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=300)


@pytest.mark.parametrize("form", ["glRectf", "glRectd", "glRecti", "glRectfv", "glRects"])
def test_rect(diff, form):
    def scene(gl):
        ortho(gl)
        gl.glColor3f(0.4, 0.7, 0.2)
        if form == "glRecti":
            gl.glScalef(0.3, 0.3, 1.0)
            gl.glRecti(-3, -2, 2, 3)
        elif form == "glRects":
            gl.glScalef(0.25, 0.25, 1.0)
            gl.glRects(1, 1, -3, -2)  # reversed corners: clockwise
        elif form == "glRectfv":
            gl.glRectfv([-0.7, -0.3], [0.45, 0.8])
        else:
            getattr(gl, form)(-0.7, -0.3, 0.45, 0.8)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=300)


def test_rect_winding_with_culling(diff):
    """glRect is counter-clockwise when x1 < x2 and y1 < y2: culled as a back face otherwise."""
    def scene(gl):
        ortho(gl)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glColor3f(1, 0, 0)
        gl.glRectf(-0.9, -0.9, -0.1, -0.1)  # CCW, kept
        gl.glColor3f(0, 1, 0)
        gl.glRectf(0.9, 0.9, 0.1, 0.1)  # CCW (both reversed), kept
        gl.glColor3f(0, 0, 1)
        gl.glRectf(0.9, -0.9, 0.1, -0.1)  # CW, culled

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=300)
    assert (c.expected[..., 2] > 0).sum() == 0  # the blue one really was culled


@pytest.mark.parametrize("size", [0.4, 1.0, 1.6, 2.0, 2.5, 3.0, 4.5, 7.0])
def test_point_size(diff, size):
    """Aliased points of glPointSize (section 3.3): squares of the rounded size."""
    def scene(gl):
        ortho(gl)
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for i in range(9):
            gl.glColor3f(*COLORS[i])
            gl.glVertex2f(-0.83 + 0.2 * i, 0.37 * math.sin(i) + 0.013)
        gl.glEnd()

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=max(9, 9 * int(size) ** 2 // 2))


@pytest.mark.parametrize("width", [1.0, 1.5, 2.0, 2.5, 3.0, 5.0])
@pytest.mark.parametrize("mode", ["GL_LINES", "GL_LINE_LOOP"])
def test_line_width(diff, mode, width):
    """Aliased wide lines (section 3.4.2): glemu draws on a core profile, where widths > 1 are
    still rasterized by Mesa as the compatibility profile does (not a forward-compatible
    context)."""
    def scene(gl):
        ortho(gl)
        gl.glLineWidth(width)
        gl.glShadeModel(gl.GL_FLAT)
        _draw(gl, mode, SHAPES["GL_LINES"])

    c = diff.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=int(60 * width))


# -- the quad split ------------------------------------------------------------------------------
# GL leaves the diagonal a quad is split along to the implementation.  Mesa (llvmpipe) splits
# smooth-shaded quads of non-indexed draws along v0-v2 when it rasterizes them directly, and
# along v1-v3 when a vertex chunk needs clipping, when polygon modes are not GL_FILL, for flat
# shading, for indexed draws and for display lists.  Colours differ along the two diagonals, so
# these frames tell the splits apart (about 1900 pixels differ between them).
QUAD = [(-0.7, -0.75), (0.6, -0.8), (0.7, 0.6), (-0.6, 0.7)]


def _quad_setup(gl, kind):
    if kind == "ortho_z":
        ortho(gl, -0.5, 0.5)
        gl.glTranslatef(0.0, 0.0, 0.3)
        gl.glRotatef(40.0, 1.0, 0.0, 0.0)  # a corner beyond the far plane
        return
    ortho(gl)
    if kind == "clipped_xy":
        gl.glScalef(1.3, 1.3, 1.0)
    elif kind == "rotated_inside":
        gl.glRotatef(25.0, 0.0, 0.0, 1.0)
    elif kind in ("plane_cuts", "plane_misses"):
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.0, 0.0, 0.69 if kind == "plane_cuts" else 0.71))
        gl.glEnable(gl.GL_CLIP_PLANE0)
    elif kind == "back_line":
        gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
    elif kind == "perspective":
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-0.1, 0.1, -0.1, 0.1, 0.1, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -1.2)
        gl.glRotatef(50.0, 1.0, 0.0, 0.0)
    elif kind == "flat":
        gl.glShadeModel(gl.GL_FLAT)


def _quads(gl, verts):
    gl.glBegin(gl.GL_QUADS)
    for i, v in enumerate(verts):
        gl.glColor3f(*COLORS[i % 4])
        gl.glVertex2f(*v)
    gl.glEnd()


@pytest.mark.parametrize("draw", ["immediate", "arrays", "elements", "list"])
@pytest.mark.parametrize("kind", ["plain", "clipped_xy", "rotated_inside", "ortho_z",
                                  "plane_cuts", "plane_misses", "back_line", "perspective",
                                  "flat"])
def test_quad_split_as_mesa(diff, kind, draw):
    import numpy as np

    def scene(gl):
        _quad_setup(gl, kind)
        if draw == "immediate":
            _quads(gl, QUAD)
        elif draw == "list":
            name = gl.glGenLists(1)
            gl.glNewList(name, gl.GL_COMPILE)
            _quads(gl, QUAD)
            gl.glEndList()
            gl.glCallList(name)
            gl.glDeleteLists(name, 1)
        else:
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glEnableClientState(gl.GL_COLOR_ARRAY)
            gl.glVertexPointer(2, gl.GL_FLOAT, 0, np.array(QUAD, np.float32))
            gl.glColorPointer(3, gl.GL_FLOAT, 0, np.array(COLORS[:4], np.float32))
            if draw == "arrays":
                gl.glDrawArrays(gl.GL_QUADS, 0, 4)
            else:
                gl.glDrawElements(gl.GL_QUADS, 4, gl.GL_UNSIGNED_SHORT,
                                  np.arange(4, dtype=np.uint16))
            gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
            gl.glDisableClientState(gl.GL_COLOR_ARRAY)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=300)


def test_quad_split_per_4096_vertex_chunk(diff96):
    """One clipped quad at the start of a long GL_QUADS block changes the split of the quads in
    its 4096-vertex chunk only."""
    cells = []
    for k in range(144):
        x0, y0 = -0.95 + (k % 12) * 0.16, -0.95 + (k // 12) * 0.16
        cells.append([(x0, y0), (x0 + 0.13, y0 + 0.01), (x0 + 0.12, y0 + 0.14),
                      (x0 + 0.01, y0 + 0.12)])
    # quads 0 .. 1099 after the clipped one: the chunk boundary (vertex 4096) falls at quad
    # 1023, in the last layer of cells, so both splits show in the final frame.
    verts = [(0.9, 0.9), (1.2, 0.9), (1.2, 1.2), (0.9, 1.2)]
    for k in range(1100):
        verts += cells[k % 144]

    def scene(gl):
        ortho(gl)
        _quads(gl, verts)

    c = diff96.compare(scene)
    c.assert_close(max_pixels=0, min_drawn=3000)
