"""The hot-path shortcuts (issue 5) change nothing that is drawn: each scene goes through a
shortcut and through the general path and must match Mesa's frame (0 differing pixels; a pixel
differs when a channel differs by more than 1, as everywhere in the differential tests)."""
from __future__ import annotations

import numpy as np
import pytest

from glemu.geometry import immediate as IM
from glemu.geometry import primitives as P


def _lit(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.4, 1.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)


_TRIS = [((-0.9, -0.9), (0.1, -0.8), (-0.4, 0.1)), ((0.0, 0.0), (0.9, 0.1), (0.5, 0.9)),
         ((-0.9, 0.2), (-0.2, 0.3), (-0.6, 0.9))]


def _normal(i, k):
    n = np.array([0.3 * (k - 1), 0.2 * (i - 1), 1.0])
    return tuple((n / np.linalg.norm(n)).tolist())


def _triangles(gl, per_vertex_normals=True):
    gl.glBegin(gl.GL_TRIANGLES)
    for i, tri in enumerate(_TRIS):
        if not per_vertex_normals:
            gl.glNormal3f(*_normal(i, 0))
        for k, (x, y) in enumerate(tri):
            if per_vertex_normals:
                gl.glNormal3f(*_normal(i, k))
            gl.glVertex2f(x, y)
    gl.glEnd()


@pytest.mark.parametrize("per_vertex_normals", [True, False],
                         ids=["one-normal-per-vertex", "normal-per-triangle"])
def test_immediate_triangles_unindexed(diff, per_vertex_normals):
    def scene(gl):
        _lit(gl)
        # a line strip before the triangles: an indexed segment in the same batch, and the
        # unindexed run of triangles starts at vertex 4
        gl.glBegin(gl.GL_LINE_STRIP)
        for x, y in ((0.2, -0.9), (0.9, -0.9), (0.2, -0.3), (0.9, -0.3)):
            gl.glNormal3f(0.0, 0.3, 0.95)
            gl.glVertex2f(x, y)
        gl.glEnd()
        _triangles(gl, per_vertex_normals)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=300)


def test_display_list_triangles_unindexed(diff):
    def scene(gl):
        _lit(gl)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glBegin(gl.GL_QUADS)  # an indexed segment first, then an unindexed one
        for x, y in ((0.2, -0.9), (0.9, -0.9), (0.9, -0.3), (0.2, -0.3)):
            gl.glNormal3f(0.0, 0.3, 0.95)
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(-0.9, 0.95)
        gl.glVertex2f(0.9, 0.95)
        gl.glEnd()
        _triangles(gl)
        gl.glEndList()
        gl.glCallList(lst)
        gl.glDeleteLists(lst, 1)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=300)


def test_draw_arrays_unindexed_and_elements(diff):
    pos = np.array([p for tri in _TRIS for p in tri], dtype=np.float32)
    nrm = np.array([_normal(i, k) for i in range(3) for k in range(3)], dtype=np.float32)

    def scene(gl):
        _lit(gl)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
        gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
        gl.glDrawArrays(gl.GL_TRIANGLES, 3, 6)  # from a first vertex other than 0
        gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT,
                          np.array([2, 1, 0], dtype=np.uint32))
        gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=300)


def test_identity_runs_are_the_general_indices():
    for mode in (P.GL_POINTS, P.GL_LINES, P.GL_TRIANGLES, P.GL_QUADS, P.GL_TRIANGLE_FAN):
        for first, count in ((0, 7), (5, 9), (3, 5000)):
            fast = P.run_indices(mode, first, count)
            assert np.array_equal(fast, P.indices(mode, count) + first)
            assert (P.identity_first(fast) == first) == (mode in P.IDENTITY)
    assert P.identity_first(np.arange(4, dtype=np.int32)) is None  # not a shared range


@pytest.mark.parametrize("idx", [[0, 4, 8], [0, 4, 4], [0, 8], [4, 8, 12], [], [0, 4, 8, 12]])
def test_event_expansion_fast_path_matches_general(idx):
    n = 3
    vals = [0.1 * v for v in range(3 * len(idx))]
    events = [x for k, at in enumerate(idx) for x in (at, *vals[3 * k:3 * k + 3])]
    out = np.empty((n, 3), np.float32)
    IM._expand_into(out, n, (9.0, 9.0, 9.0), events, 3)
    expected = np.broadcast_to(IM._expand(n, (9.0, 9.0, 9.0), list(idx), vals, 3), (n, 3))
    assert np.array_equal(out, expected)


def test_material_only_changes_write_only_the_materials(diff):
    """glMaterial between draws rewrites the materials alone; a glLight after that the whole
    Lighting block - each draw must still see the right light and material."""
    def scene(gl):
        _lit(gl)
        for i, tri in enumerate(_TRIS):
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2 + 0.3 * i, 0.8 - 0.3 * i, 0.4, 1.0))
            if i == 2:
                gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.5, 0.9, 0.5, 1.0))
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glNormal3f(*_normal(i, 0))
            for x, y in tri:
                gl.glVertex2f(x, y)
            gl.glEnd()
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))

    d = diff.compare(scene)
    d.assert_close(max_pixels=0, min_drawn=300)
    # three distinct lit colours (a stale material would repeat one)
    drawn = d.actual[(d.actual != d.actual[0, 0]).any(axis=2)]
    assert len({tuple(px) for px in drawn[:, :3].tolist()}) >= 3


def test_fragment_state_changes_between_draws(diff):
    """The pipeline state is sent only when its inputs changed: state flipped between draws,
    and a scissored glClear in between, must all reach the driver."""
    def quad(gl, x, y, color):
        gl.glColor4f(*color)
        gl.glBegin(gl.GL_QUADS)
        for dx, dy in ((0, 0), (0.8, 0), (0.8, 0.8), (0, 0.8)):
            gl.glVertex3f(x + dx, y + dy, 0.5 * dx - 0.2)
        gl.glEnd()

    def scene(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-1, 1, -1, 1, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glEnable(gl.GL_DEPTH_TEST)
        quad(gl, -0.9, -0.9, (1.0, 0.0, 0.0, 1.0))
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        quad(gl, -0.5, -0.5, (0.0, 1.0, 0.0, 0.5))
        gl.glDisable(gl.GL_BLEND)
        quad(gl, 0.3, 0.3, (1.0, 0.0, 1.0, 1.0))
        gl.glDepthFunc(gl.GL_GREATER)  # the one change before the next draw
        quad(gl, -0.7, -0.7, (0.0, 0.0, 1.0, 1.0))
        gl.glDepthFunc(gl.GL_LESS)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(8, 8, 16, 16)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glScissor(0, 0, 40, 64)
        quad(gl, 0.0, 0.0, (1.0, 1.0, 0.0, 1.0))
        gl.glDisable(gl.GL_SCISSOR_TEST)
        gl.glColorMask(1, 0, 1, 1)
        quad(gl, 0.1, -0.9, (1.0, 1.0, 1.0, 1.0))
        gl.glColorMask(1, 1, 1, 1)
        quad(gl, 0.5, -0.9, (0.5, 0.5, 0.5, 1.0))
        gl.glDisable(gl.GL_DEPTH_TEST)

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=800)


def test_shader_key_follows_state_between_draws(diff):
    """Shader keys are cached by state values and the lighting serial: a light switched on, a
    light made a spotlight, the shade model and GL_NORMALIZE changed between draws must each
    pick another program."""
    def scene(gl):
        _lit(gl)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.5, 0.4, 0.3, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.0, 0.0, 0.8, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-0.5, 0.0, 0.5, 1.0))
        steps = [lambda: None,
                 lambda: gl.glEnable(gl.GL_LIGHT1),
                 lambda: gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 40.0),
                 lambda: gl.glShadeModel(gl.GL_FLAT),
                 lambda: gl.glEnable(gl.GL_NORMALIZE)]
        for i, step in enumerate(steps):
            step()
            gl.glBegin(gl.GL_TRIANGLES)
            x = -0.95 + 0.38 * i
            for k, (dx, dy) in enumerate(((0, -0.9), (0.35, -0.9), (0.15, 0.9))):
                n = _normal(i % 3, k)
                gl.glNormal3f(n[0] / 2, n[1] / 2, n[2] / 2)  # unnormalized: NORMALIZE matters
                gl.glVertex2f(x + dx, dy)
            gl.glEnd()
        gl.glDisable(gl.GL_NORMALIZE)
        gl.glShadeModel(gl.GL_SMOOTH)
        gl.glDisable(gl.GL_LIGHT1)

    d = diff.compare(scene)
    d.assert_close(max_pixels=0, min_drawn=300)
    row = d.expected[32]
    columns = [round((-0.95 + 0.38 * i + 0.17 + 1) / 2 * 64) for i in range(5)]
    assert len({tuple(row[c, :3]) for c in columns}) == 5  # each step changed the colour


def test_draw_arrays_redraw_sees_data_changed_in_place(diff):
    """A glDrawArrays of the same arrays with the same bytes reuses the uploaded batch; data
    changed in place, a new current colour or another range must be drawn anew (GL reads the
    client arrays at each draw)."""
    pos = np.array([p for tri in _TRIS for p in tri], dtype=np.float32)

    def scene(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-1, 1, -1, 1, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        work = pos.copy()
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, work)
        gl.glColor3f(1.0, 0.0, 0.0)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)  # the same again
        gl.glColor3f(0.0, 1.0, 0.0)
        gl.glDrawArrays(gl.GL_TRIANGLES, 3, 3)
        work[6:9] += 0.05  # in place: the pointer's data moves
        gl.glDrawArrays(gl.GL_TRIANGLES, 3, 3)
        gl.glColor3f(0.0, 0.0, 1.0)
        gl.glDrawArrays(gl.GL_TRIANGLES, 3, 3)
        gl.glDrawArrays(gl.GL_TRIANGLES, 6, 3)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    d = diff.compare(scene)
    d.assert_close(max_pixels=0, min_drawn=300)
    assert (d.actual[..., 2] > 200).sum() > 50  # the last colour reached the redraws


def _material_chart(gl, two_side=False, color_material=False):
    _lit(gl)
    if two_side:
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    if color_material:
        gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    for i in range(12):
        x, y = -0.95 + 0.32 * (i % 6), -0.9 + 0.9 * (i // 6)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.1 + 0.07 * i, 0.9 - 0.07 * i, 0.4, 1.0))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.9, 0.1 + 0.05 * i, 0.2, 1.0))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, (0.02 * i, 0.1, 0.1, 1.0))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 5.0 + 10 * i)
        if color_material:
            gl.glColor3f(0.5, 0.08 * i, 0.3)
        gl.glBegin(gl.GL_TRIANGLES if i % 2 else gl.GL_QUADS)
        gl.glNormal3f(0.1 * (i % 3 - 1), 0.2, 0.97)
        corners = ((0, 0), (0.28, 0), (0.28, 0.8), (0, 0.8))
        if i % 4 == 1:  # clockwise: the back face shows under two-sided lighting
            corners = corners[::-1]
        for dx, dy in corners[: 3 if i % 2 else 4]:
            gl.glVertex2f(x + dx, y + dy)
        gl.glEnd()
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 0)


@pytest.mark.parametrize("two_side,color_material", [(False, False), (True, False),
                                                     (False, True)])
def test_materials_between_small_blocks_join_one_batch(diff, two_side, color_material):
    """glMaterial between the glBegin/glEnd blocks of a small pending batch becomes a
    per-vertex material event: the blocks are drawn together, lit as Mesa lights them."""
    r = diff.glemu.renderer
    before = r.draw_calls
    d = diff.compare(lambda gl: _material_chart(gl, two_side, color_material))
    assert r.draw_calls - before == 1  # twelve objects, one draw
    d.assert_close(max_pixels=0, min_drawn=600)
    # and the material state afterwards is the last one set, as on Mesa
    gl = diff.egl
    diff.glemu.reset()
    _material_chart(gl, two_side, color_material)
    assert np.allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT), (0.22, 0.1, 0.1, 1.0))
    assert float(np.ravel(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS))[0]) == pytest.approx(115.0)


def test_materials_after_a_large_batch_draw_it_first(diff):
    """Past the size limit a glMaterial draws the pending batch, as any state change does."""
    import glemu.GL._immediate as IMM

    def scene(gl):
        _lit(gl)
        _triangles(gl)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.2, 0.2, 1.0))
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((0.3, -0.9), (0.9, -0.9), (0.6, -0.4)):
            gl.glNormal3f(0.0, 0.0, 1.0)
            gl.glVertex2f(x, y)
        gl.glEnd()

    limit = IMM._MATERIAL_BATCH_MAX_VERTICES
    IMM._MATERIAL_BATCH_MAX_VERTICES = 4
    try:
        r = diff.glemu.renderer
        before = r.draw_calls
        d = diff.compare(scene)
        assert r.draw_calls - before == 2
    finally:
        IMM._MATERIAL_BATCH_MAX_VERTICES = limit
    d.assert_close(max_pixels=0, min_drawn=300)


def test_joined_quads_split_as_mesa_splits_them(diff):
    """Quads of several objects with a glMaterial between them: Mesa keeps collecting their
    vertices in one chunk, and splits the chunk's quads along v0-v2 only if none of it needs
    clipping - here the first and last objects stick out of the view, so no quad is split
    v0-v2.  Joined into one batch, glemu decides the same way (drawn object by object, as
    before this change, 2503 pixels differed)."""
    def scene(gl):
        _lit(gl)
        for i in range(6):
            x = -1.3 + 0.45 * i  # the first and the last quads are clipped
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2 + 0.12 * i, 0.5, 0.8 - 0.1 * i, 1.0))
            gl.glBegin(gl.GL_QUADS)
            for k, (dx, dy) in enumerate(((0, -0.8), (0.4, -0.8), (0.4, 0.8), (0, 0.8))):
                n = np.array([0.8 * (k % 2) - 0.4, 0.7 * (k // 2) - 0.35, 1.0])
                gl.glNormal3f(*(n / np.linalg.norm(n)).tolist())
                gl.glVertex2f(x + dx, dy)
            gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=1000)


def _grid_mesh(gl, n=6, colour_from=None, material_every=0):
    """A lit n x n grid as GL_TRIANGLES: every inner vertex is repeated by six triangles."""
    def vertex(i, j):
        x, y = -0.9 + 1.8 * i / n, -0.9 + 1.8 * j / n
        nz = np.array([0.3 * (i / n - 0.5), 0.3 * (j / n - 0.5), 1.0])
        gl.glNormal3f(*(nz / np.linalg.norm(nz)).tolist())
        if colour_from is not None:
            gl.glColor3f(*colour_from(i, j))
        gl.glVertex2f(x, y)

    gl.glBegin(gl.GL_TRIANGLES)
    for j in range(n):
        for i in range(n):
            if material_every and (i + j * n) % material_every == 0:
                gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.3, 0.9 - 0.02 * i, 0.4, 1.0))
            for a, b in ((i, j), (i + 1, j), (i + 1, j + 1), (i, j), (i + 1, j + 1), (i, j + 1)):
                vertex(a, b)
    gl.glEnd()


@pytest.mark.parametrize("variant", ["plain", "inherited-colour", "flat", "materials"])
def test_display_list_stores_shared_vertices_once(diff, variant):
    """A compiled mesh keeps each distinct vertex once (display_lists.share_vertices) and
    draws indexed: the frame is Mesa's, with an inherited colour (the list's NaN rows filled at
    execution), flat shading (the provoking vertex) and per-vertex materials."""
    import glemu.GL as EGL

    def scene(gl):
        _lit(gl)
        if variant == "inherited-colour":
            gl.glDisable(gl.GL_LIGHTING)
        if variant == "flat":
            gl.glShadeModel(gl.GL_FLAT)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        _grid_mesh(gl, colour_from=(lambda i, j: (0.1 * i, 0.5, 0.1 * j)) if variant == "flat"
                   else None, material_every=5 if variant == "materials" else 0)
        gl.glEndList()
        gl.glColor3f(0.9, 0.4, 0.1)  # what the list's vertices inherit
        gl.glCallList(lst)
        if gl is EGL:
            item = diff.glemu.lists[lst].items[0][1]
            stored.append(len(item.source.vertices))
        gl.glDeleteLists(lst, 1)

    stored: list[int] = []
    diff.compare(scene).assert_close(max_pixels=0, min_drawn=2000)
    assert stored and stored[0] < 6 * 6 * 6 * 0.75  # 216 compiled vertices, shared


def test_light_products_follow_material_and_light_changes(diff):
    """With a uniform material the lighting reads material x light products computed on the
    CPU (uniforms.light_products_bytes, as Mesa's ffvertex_prog has them): they must follow a
    material-only change (the partial Lighting-block write), a light colour change, the light
    model ambient and two-sided lighting's back material, frame for frame as Mesa."""
    def scene(gl):
        _lit(gl)
        gl.glEnable(gl.GL_LIGHT1)
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-0.5, 0.2, 1.0, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.2, 0.5, 0.9, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_AMBIENT, (0.1, 0.05, 0.0, 1.0))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.9, 0.8, 0.1, 1.0))
        steps = [
            lambda: None,
            lambda: gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.6, 0.1, 0.1, 1.0)),
            lambda: gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.0, 0.15, 0.1, 1.0)),
            lambda: gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.2, 0.9, 0.3, 1.0)),
            lambda: gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.4, 0.3, 0.1, 1.0)),
            lambda: gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.3, 0.3, 0.8, 1.0)),
        ]
        for i, step in enumerate(steps):
            step()
            x = -0.95 + 0.32 * i
            gl.glBegin(gl.GL_TRIANGLES)
            for k, (dx, dy) in enumerate(((0.0, -0.9), (0.3, -0.9), (0.15, 0.9))):
                if i % 2 and k == 0:  # every other triangle wound clockwise: its back
                    dx, dy = 0.3, 0.9
                gl.glNormal3f(*_normal(i % 3, k))
                gl.glVertex2f(x + dx, dy)
            gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=800)
    keys = list(diff.glemu.renderer.programs._programs)
    assert any(k.lighting and "LIGHT_PRODUCTS" in k.defines() for k in keys)


def test_transform_block_parts_follow_every_change():
    """The Transform block's cached parts (everything but the modelview) are rebuilt by each
    change they depend on: after each step the block equals one packed from scratch."""
    import glemu
    import glemu.GL as gl
    from glemu.render import uniforms as U

    ctx = glemu.Context(16, 16)
    try:
        steps = [
            lambda: None,
            lambda: gl.glTranslatef(0.5, 0.0, 0.0),
            lambda: (gl.glMatrixMode(gl.GL_PROJECTION), gl.glOrtho(-2, 2, -1, 1, -1, 1),
                     gl.glMatrixMode(gl.GL_MODELVIEW)),
            lambda: (gl.glMatrixMode(gl.GL_TEXTURE), gl.glScalef(2.0, 1.0, 1.0),
                     gl.glMatrixMode(gl.GL_MODELVIEW)),
            lambda: gl.glViewport(1, 2, 8, 9),
            lambda: gl.glTexGenfv(gl.GL_S, gl.GL_EYE_PLANE, (0.0, 1.0, 0.0, 0.5)),
            lambda: gl.glTexGenfv(gl.GL_T, gl.GL_OBJECT_PLANE, (1.0, 0.0, 1.0, 0.0)),
            lambda: gl.glClipPlane(gl.GL_CLIP_PLANE2, (1.0, 0.0, 0.0, 0.25)),
            lambda: (gl.glEnable(gl.GL_RESCALE_NORMAL), gl.glScalef(3.0, 3.0, 3.0)),
            lambda: gl.glPointSize(4.0),
            lambda: gl.glPushAttrib(gl.GL_VIEWPORT_BIT | gl.GL_TRANSFORM_BIT),
            lambda: (gl.glViewport(0, 0, 3, 3), gl.glPopAttrib()),
        ]
        for step in steps:
            step()
            cached = U.transform_block(ctx.state)
            U._parts_cache[:] = [None, None, None, None]
            assert cached == U.transform_block(ctx.state)
    finally:
        ctx.release()
