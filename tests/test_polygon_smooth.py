"""GL_POLYGON_SMOOTH (GL 2.1 section 3.5.6): an antialiased polygon produces a fragment wherever
its interior intersects the fragment's square, and the fragment's alpha is multiplied by the
coverage (section 3.12).

Mesa's llvmpipe ignores the enable (it draws the polygons aliased: measured, identical frames
with and without it), so the coverage is checked against an exact model instead: the area of
each pixel square clipped by the polygon, computed here in double precision.  Tolerance: one
level of the 8-bit alpha (the shader computes the area in float32 and the write rounds it).
Where coverage is complete, the colours are Mesa's (its aliased frame) to the usual one level.
The state (enable, queries, attribute stacks) is compared with Mesa's."""
from __future__ import annotations

import math

import numpy as np
import pytest
from core_support import glemu_query, mesa_query

SIZE = 64


def _square_clip_area(poly, x: int, y: int) -> float:
    """Area of pixel square [x, x+1] x [y, y+1] inside the convex polygon ``poly``."""
    out = [(x, y), (x + 1, y), (x + 1, y + 1), (x, y + 1)]
    n = len(poly)
    twice = sum(poly[i][0] * poly[(i + 1) % n][1] - poly[(i + 1) % n][0] * poly[i][1]
                for i in range(n))
    s = 1.0 if twice > 0 else -1.0
    for i in range(n):
        (ax, ay), (bx, by) = poly[i], poly[(i + 1) % n]
        nx, ny = -s * (by - ay), s * (bx - ax)
        c = nx * ax + ny * ay
        clipped = []
        for k in range(len(out)):
            p, q = out[k], out[(k + 1) % len(out)]
            dp, dq = nx * p[0] + ny * p[1] - c, nx * q[0] + ny * q[1] - c
            if dp >= 0:
                clipped.append(p)
            if (dp >= 0) != (dq >= 0):
                t = dp / (dp - dq)
                clipped.append((p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t))
        out = clipped
        if len(out) < 3:
            return 0.0
    m = len(out)
    return abs(sum(out[k][0] * out[(k + 1) % m][1] - out[(k + 1) % m][0] * out[k][1]
                   for k in range(m))) / 2.0


def coverage_model(polygons) -> np.ndarray:
    """The alpha (0..1, bottom row first) that ``polygons`` (window coordinates), drawn in order
    in opaque white without blending, leave: the coverage of the last polygon touching each
    pixel."""
    alpha = np.zeros((SIZE, SIZE))
    for poly in polygons:
        xs, ys = [p[0] for p in poly], [p[1] for p in poly]
        for y in range(max(0, int(min(ys)) - 1), min(SIZE, int(max(ys)) + 2)):
            for x in range(max(0, int(min(xs)) - 1), min(SIZE, int(max(xs)) + 2)):
                c = _square_clip_area(poly, x, y)
                if c > 0.0:
                    alpha[y, x] = c
    return alpha


def _regular(n, cx, cy, r, phase):
    return [(cx + r * math.cos(phase + 2 * math.pi * i / n),
             cy + r * math.sin(phase + 2 * math.pi * i / n)) for i in range(n)]


QUAD = [(7.3, 9.1), (50.2, 4.6), (57.7, 49.4), (11.6, 55.2)]
HEPTAGON = _regular(7, 32.4, 31.7, 25.3, 0.3)
TRIANGLES = [[(4.2, 5.5), (40.7, 12.3), (18.1, 44.9)], [(30.5, 58.2), (36.2, 26.7), (60.1, 50.3)]]
FAN = [(32.2, 30.9)] + _regular(9, 32.2, 30.9, 24.6, 0.1)[:9] + [_regular(9, 32.2, 30.9, 24.6, 0.1)[0]]
STRIP = [(6.2, 10.4), (7.9, 52.1), (23.5, 8.2), (24.8, 50.6), (41.1, 12.9), (39.7, 55.3),
         (58.3, 9.6), (57.1, 51.8)]

# (primitive name, vertices, the polygons GL makes of them in drawing order)
SHAPES = {
    "triangles": ("GL_TRIANGLES", TRIANGLES[0] + TRIANGLES[1], TRIANGLES),
    "quad": ("GL_QUADS", QUAD, [QUAD]),
    "polygon": ("GL_POLYGON", HEPTAGON, [HEPTAGON]),
    # strips and fans: each triangle / quad is a polygon of its own (section 2.6.1)
    "fan": ("GL_TRIANGLE_FAN", FAN, [[FAN[0], FAN[i], FAN[i + 1]] for i in range(1, len(FAN) - 1)]),
    "quad_strip": ("GL_QUAD_STRIP", STRIP, [[STRIP[2 * i], STRIP[2 * i + 2], STRIP[2 * i + 3],
                                             STRIP[2 * i + 1]] for i in range(3)]),
}


def _ortho(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, SIZE, 0, SIZE, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)


def _draw(gl, mode, verts, how):
    if how == "immediate":
        gl.glBegin(getattr(gl, mode))
        for v in verts:
            gl.glVertex2f(*v)
        gl.glEnd()
    elif how == "list":
        n = gl.glGenLists(1)
        gl.glNewList(n, gl.GL_COMPILE)
        _draw(gl, mode, verts, "immediate")
        gl.glEndList()
        gl.glCallList(n)
        gl.glDeleteLists(n, 1)
    else:  # client arrays
        data = np.array(verts, dtype=np.float32)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, data)
        gl.glDrawArrays(getattr(gl, mode), 0, len(verts))
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def _alpha(frame) -> np.ndarray:
    return frame[::-1, :, 3].astype(np.float64) / 255.0


@pytest.mark.parametrize("how", ["immediate", "list", "arrays"])
@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_coverage_is_the_area(diff, shape, how):
    mode, verts, polygons = SHAPES[shape]

    def scene(gl):
        _ortho(gl)
        gl.glEnable(gl.GL_POLYGON_SMOOTH)
        gl.glColor3f(1, 1, 1)
        _draw(gl, mode, verts, how)

    frame = diff.glemu_frame(scene)
    expected = coverage_model(polygons)
    err = np.abs(_alpha(frame) * 255.0 - expected * 255.0)
    assert ((expected > 0) & (expected < 1)).sum() > 40  # there are edges to antialias
    assert err.max() <= 1.0, f"coverage off by {err.max():.1f} levels at {np.argwhere(err > 1)[:5]}"
    # the colour is the polygon's wherever it drew; nothing is drawn outside it
    drawn = frame[::-1, :, 3] > 0
    assert (frame[::-1][drawn][:, :3] == 255).all()
    assert not drawn[expected == 0].any()


def test_without_the_enable_polygons_are_aliased(diff):
    def scene(gl):
        _ortho(gl)
        gl.glColor3f(1, 1, 1)
        _draw(gl, "GL_POLYGON", HEPTAGON, "immediate")

    diff.compare(scene).assert_close(max_pixels=0)
    assert set(np.unique(diff.glemu_frame(scene)[..., 3])) == {0, 255}


def test_saturate_blending_sums_coverage(diff):
    """The Red Book's antipoly.c blend: (GL_SRC_ALPHA_SATURATE, GL_ONE) onto black, alpha 0:
    each fragment adds colour x min(coverage, 1 - destination alpha).  Two triangles sharing an
    edge (as separate polygons) add up to the full colour along it, within a level or two."""
    a, b, c, d = (8.3, 7.2), (55.6, 12.9), (50.1, 57.4), (10.8, 52.6)

    def scene(gl):
        _ortho(gl)
        gl.glEnable(gl.GL_POLYGON_SMOOTH)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA_SATURATE, gl.GL_ONE)
        gl.glColor4f(1, 1, 1, 1)
        gl.glBegin(gl.GL_TRIANGLES)
        for v in (a, b, c, a, c, d):
            gl.glVertex2f(*v)
        gl.glEnd()

    frame = diff.glemu_frame(scene)
    rgb = frame[::-1, :, 0].astype(np.float64)
    whole = coverage_model([[a, b, c, d]]) * 255.0
    # Where both triangles cover part of a pixel the sum is their coverage, capped by what the
    # first left (1 - alpha): exact to 2 levels (two roundings of the 8-bit buffer).
    assert np.abs(rgb - whole).max() <= 2.0
    assert (rgb[whole == 255.0] >= 254).all()


LIT_SCENES = ["sphere", "flat_sphere", "two_side_quads", "textured_quad"]


def _lit_scene(name, smooth):
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(40.0, 1.0, 1.0, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0.0, 0.0, -5.0)
        if smooth:
            gl.glEnable(gl.GL_POLYGON_SMOOTH)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 30.0)
        if name in ("sphere", "flat_sphere"):
            if name == "flat_sphere":
                gl.glShadeModel(gl.GL_FLAT)
            gl.glEnable(gl.GL_DEPTH_TEST)
            q = glu.gluNewQuadric()
            glu.gluSphere(q, 1.4, 12, 9)
            glu.gluDeleteQuadric(q)
        elif name == "two_side_quads":
            gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
            gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.9, 0.3, 1.0))
            gl.glRotatef(65.0, 0.0, 1.0, 0.0)
            gl.glBegin(gl.GL_QUADS)
            gl.glNormal3f(0, 0, 1)
            for x, y in ((-1.5, -1.2), (1.4, -1.4), (1.2, 1.3), (-1.3, 1.1)):
                gl.glVertex3f(x, y, 0.2)
            for x, y in ((-1.5, -1.2), (-1.3, 1.1), (1.2, 1.3), (1.4, -1.4)):
                gl.glVertex3f(x * 0.6, y * 0.6, -0.4)
            gl.glEnd()
        else:
            tex = gl.glGenTextures(1)
            gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
            img = np.zeros((8, 8, 3), np.uint8)
            img[::2, ::2] = (250, 40, 30)
            img[1::2, 1::2] = (30, 220, 90)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB,
                            gl.GL_UNSIGNED_BYTE, img)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
            gl.glEnable(gl.GL_TEXTURE_2D)
            gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
            gl.glBegin(gl.GL_QUADS)
            gl.glNormal3f(0, 0, 1)
            for s, t, x, y in ((0, 0, -1.6, -1.5), (1, 0, 1.5, -1.6), (1, 1, 1.4, 1.5),
                               (0, 1, -1.5, 1.6)):
                gl.glTexCoord2f(s, t)
                gl.glVertex3f(x, y, 0.0)
            gl.glEnd()
            gl.glDisable(gl.GL_TEXTURE_2D)
            gl.glDeleteTextures([tex])
    return scene


@pytest.mark.parametrize("name", LIT_SCENES)
def test_fully_covered_pixels_are_mesas(diff, name):
    """Perspective, lighting (two-sided, flat), depth and texturing through the widened
    triangles: every pixel the polygons cover completely has Mesa's colour, and every pixel
    Mesa draws (aliased) is drawn.  (Its alpha may be 0: where two polygons of the sphere share
    an edge, each antialiases it, and the depth test may let the one covering a sliver of the
    pixel write last - which is why antialiased polygons are drawn blended, sorted.)"""
    mesa = diff.mesa_frame(_lit_scene(name, smooth=False))
    ours = diff.glemu_frame(_lit_scene(name, smooth=True))
    full = ours[..., 3] == 255
    assert full.sum() > 300
    d = np.abs(mesa.astype(int) - ours.astype(int))[..., :3].max(axis=2)
    assert (d[full] > 1).sum() == 0, f"{(d[full] > 1).sum()} fully covered pixels differ"
    mesa_drawn = (mesa != mesa[0, 0]).any(axis=2)
    assert (ours != ours[0, 0]).any(axis=2)[mesa_drawn].all()
    partial = (ours[..., 3] > 0) & (ours[..., 3] < 255)
    assert partial.sum() > 40


def test_culling_and_polygon_modes(diff):
    """Culled faces produce nothing; with back faces in GL_LINE mode the front faces are still
    filled antialiased."""
    front = [(8.5, 8.2), (30.4, 9.9), (20.6, 30.3)]
    back = [(40.2, 36.6), (55.7, 58.1), (58.3, 38.4)]  # clockwise

    def scene(gl, cull):
        _ortho(gl)
        gl.glEnable(gl.GL_POLYGON_SMOOTH)
        gl.glColor3f(1, 1, 1)
        if cull:
            gl.glEnable(gl.GL_CULL_FACE)
            gl.glCullFace(gl.GL_BACK)
        else:
            gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_TRIANGLES)
        for v in front + back:
            gl.glVertex2f(*v)
        gl.glEnd()

    culled = _alpha(diff.glemu_frame(lambda gl: scene(gl, True)))
    expected = coverage_model([front])
    assert np.abs(culled - expected).max() * 255 <= 1.0
    lined = diff.glemu_frame(lambda gl: scene(gl, False))
    a = _alpha(lined)
    assert np.abs(a[:32, :32] - expected[:32, :32]).max() * 255 <= 1.0
    # the back triangle's outline is drawn aliased by the line pass (alpha 1 on its pixels)
    assert (a[34:, 38:] == 1.0).sum() > 20 and (a[34:, 38:] == 0.0).sum() > 20


def test_objects_under_their_own_matrices(diff):
    """Small objects under glPushMatrix / glTranslate / glPopMatrix (which glemu otherwise
    batches with a matrix palette) are each antialiased under their own matrix."""
    tri = [(0.0, 0.0), (14.3, 2.1), (5.2, 12.7)]
    offsets = [(4.4, 6.1), (30.2, 8.7), (12.9, 38.3), (41.6, 44.4)]

    def scene(gl):
        _ortho(gl)
        gl.glEnable(gl.GL_POLYGON_SMOOTH)
        gl.glColor3f(1, 1, 1)
        for ox, oy in offsets:
            gl.glPushMatrix()
            gl.glTranslatef(ox, oy, 0.0)
            gl.glBegin(gl.GL_TRIANGLES)
            for v in tri:
                gl.glVertex2f(*v)
            gl.glEnd()
            gl.glPopMatrix()

    a = _alpha(diff.glemu_frame(scene))
    expected = coverage_model([[(x + ox, y + oy) for x, y in tri] for ox, oy in offsets])
    assert np.abs(a - expected).max() * 255 <= 1.0


def test_state_like_mesa(diff):
    def fn(gl):
        got = [bool(gl.glIsEnabled(gl.GL_POLYGON_SMOOTH))]
        gl.glEnable(gl.GL_POLYGON_SMOOTH)
        got.append(bool(gl.glIsEnabled(gl.GL_POLYGON_SMOOTH)))
        got.append(bool(gl.glGetBooleanv(gl.GL_POLYGON_SMOOTH)))
        for bit in (gl.GL_ENABLE_BIT, gl.GL_POLYGON_BIT):
            gl.glPushAttrib(bit)
            gl.glDisable(gl.GL_POLYGON_SMOOTH)
            got.append(bool(gl.glIsEnabled(gl.GL_POLYGON_SMOOTH)))
            gl.glPopAttrib()
            got.append(bool(gl.glIsEnabled(gl.GL_POLYGON_SMOOTH)))
        gl.glHint(gl.GL_POLYGON_SMOOTH_HINT, gl.GL_NICEST)
        got.append(int(gl.glGetIntegerv(gl.GL_POLYGON_SMOOTH_HINT)))
        gl.glDisable(gl.GL_POLYGON_SMOOTH)
        gl.glHint(gl.GL_POLYGON_SMOOTH_HINT, gl.GL_DONT_CARE)
        return got

    assert glemu_query(diff, fn) == mesa_query(diff, fn) == [
        False, True, True, False, True, False, True, 0x1102]


def test_two_texture_units_through_the_widened_triangles(diff):
    """Coordinate sets 0 and 1 (one given per vertex, one current) reach the fragments of the
    widened triangles: fully covered pixels have Mesa's colours."""
    def scene(gl, smooth):
        _ortho(gl)
        if smooth:
            gl.glEnable(gl.GL_POLYGON_SMOOTH)
        textures = gl.glGenTextures(2)
        for unit, tex in enumerate(textures):
            gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
            gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
            img = np.random.default_rng(unit).integers(0, 256, (4, 4, 3), dtype=np.uint8)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB,
                            gl.GL_UNSIGNED_BYTE, img)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
            gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.6, 0.3)
        gl.glBegin(gl.GL_QUADS)
        for (s, t), v in zip(((0, 0), (1, 0), (1, 1), (0, 1)), QUAD):
            gl.glMultiTexCoord2f(gl.GL_TEXTURE0, s, t)
            gl.glVertex2f(*v)
        gl.glEnd()
        for unit in (1, 0):
            gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
            gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glDeleteTextures(textures)

    mesa = diff.mesa_frame(lambda gl: scene(gl, False))
    ours = diff.glemu_frame(lambda gl: scene(gl, True))
    full = ours[..., 3] == 255
    assert full.sum() > 1500
    d = np.abs(mesa.astype(int) - ours.astype(int))[..., :3].max(axis=2)
    assert (d[full] > 1).sum() == 0
