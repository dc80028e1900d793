"""glemu.GLU quadrics against Mesa running the real libGLU (PyOpenGL's OpenGL.GLU), frame for
frame, and the shape cache they draw from.

Each scene is drawn three times: by Mesa with libGLU, by glemu from its shape cache, and by glemu
with the same shapes issued through its immediate mode (glBegin / glNormal3f / glVertex3f, the
calls libGLU makes; ``immediate_shapes``).  The cached frame must equal the immediate one byte
for byte: the cache changes how the geometry reaches the GPU, never what is drawn.

Tolerance against Mesa: 0 differing pixels (a channel off by more than 1; tests/differential.py),
except GLU_POINT: glemu's point rasterization (core renderer, the same in its immediate mode)
puts a point whose window x or y is exactly an integer one pixel lower than Mesa does (GL 2.1
section 3.4: the fragment at floor(x)); here the sphere's poles, the cone's apex and the disk's
centre land on the centre column x = 32.0, so up to 4 pixels differ there.

Where libGLU emits normals from a cache it never filled (GLU_FLAT with GLU_POINT or
GLU_SILHOUETTE for the sphere and cylinder: uninitialised stack memory in quad.c) the frame is
unlit, and the current normal afterwards is not compared.
"""
from __future__ import annotations

import itertools
from contextlib import contextmanager
from types import SimpleNamespace

import numpy as np
import pytest
from differential import Comparison

import glemu.GL as EGL
from glemu.error import GLError, GLUError, NotEmulatedError
from glemu.geometry import shape_cache

pytestmark = pytest.mark.oracle

CURRENT_NORMAL = (0.25, 0.5, 0.8125)
CURRENT_TEXCOORD = (0.25, 0.75)

QUADRICS = {
    "sphere": ("gluSphere", (1.0, 12, 8)),
    "cylinder": ("gluCylinder", (0.9, 0.4, 1.6, 11, 3)),
    "cone": ("gluCylinder", (0.0, 1.1, 1.2, 9, 2)),
    "disk": ("gluDisk", (0.35, 1.2, 13, 3)),
    "disk_center": ("gluDisk", (0.0, 1.2, 13, 3)),
    "partial_disk": ("gluPartialDisk", (0.3, 1.2, 9, 2, 30.0, 250.0)),
}
STYLES = ("GLU_FILL", "GLU_LINE", "GLU_SILHOUETTE", "GLU_POINT")
NORMALS = ("GLU_SMOOTH", "GLU_FLAT", "GLU_NONE")
ORIENTATIONS = ("GLU_OUTSIDE", "GLU_INSIDE")


def defined_normals(shape: str, style: str, normals: str) -> bool:
    return not (QUADRICS[shape][0] in ("gluSphere", "gluCylinder") and normals == "GLU_FLAT"
                and style in ("GLU_POINT", "GLU_SILHOUETTE"))


def setup_scene(gl, lit: bool = True, two_side: bool = True, depth_test: bool = True) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.5, 2.0, 3.0, 1.0))
    gl.glTranslatef(0.0, 0.0, -5.0)
    gl.glRotatef(-62.0, 1.0, 0.0, 0.0)
    gl.glRotatef(33.0, 0.0, 0.0, 1.0)
    if depth_test:
        gl.glEnable(gl.GL_DEPTH_TEST)
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE if two_side else gl.GL_FALSE)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.9, 0.85, 0.8, 1.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (0.35, 0.6, 0.9, 1.0))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.9, 0.45, 0.3, 1.0))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 24.0)
    else:
        gl.glColor4f(0.9, 0.7, 0.3, 1.0)
    gl.glNormal3f(*CURRENT_NORMAL)
    gl.glTexCoord2f(*CURRENT_TEXCOORD)


def new_quadric(gl, glu, style="GLU_FILL", normals="GLU_SMOOTH", orient="GLU_OUTSIDE",
                tex=False):
    q = glu.gluNewQuadric()
    glu.gluQuadricDrawStyle(q, getattr(glu, style))
    glu.gluQuadricNormals(q, getattr(glu, normals))
    glu.gluQuadricOrientation(q, getattr(glu, orient))
    glu.gluQuadricTexture(q, gl.GL_TRUE if tex else gl.GL_FALSE)
    return q


@contextmanager
def immediate_shapes():
    """Within: glemu's GLU / GLUT shapes issue their primitives through glemu's immediate mode,
    as the C libraries do, instead of drawing from the cache (the reference for the cache).
    Normals the shape leaves unset (NaN) are not issued; like freeglut's vertex arrays, shapes
    drawn with ``set_current=False`` leave the current normal and texture coordinates alone."""
    gl = EGL
    saved = shape_cache.draw

    def draw(name, key, generate, set_current=True):
        prims = generate()
        if not set_current:
            normal = gl.glGetFloatv(gl.GL_CURRENT_NORMAL).tolist()
            texcoord = gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS).tolist()
        for p in prims:
            gl.glBegin(p.mode)
            for k, v in enumerate(p.positions.tolist()):
                if p.normals is not None and not np.isnan(p.normals[k, 0]):
                    gl.glNormal3f(*p.normals[k].tolist())
                if p.texcoords is not None:
                    gl.glTexCoord2f(*p.texcoords[k].tolist())
                gl.glVertex3f(*v)
            gl.glEnd()
        if not set_current:
            gl.glNormal3f(*normal)
            gl.glTexCoord4f(*texcoord)
        return SimpleNamespace(geometry=SimpleNamespace(count=sum(p.count for p in prims)))

    shape_cache.draw = draw
    try:
        yield
    finally:
        shape_cache.draw = saved


def both(diff, scene, check_immediate: bool = True):
    """Run ``scene(gl, glu, out)`` on Mesa, on glemu and on glemu in immediate mode; check the
    last two frames are identical.  Returns (Comparison, Mesa's out, glemu's out).  (The outs
    of the immediate run are not compared: glemu's immediate mode loses the current normal
    when a batch is flushed, a core bug fixed on the core-tests branch.)"""
    real, ours, imm = [], [], []
    expected = diff.mesa_frame(lambda gl, glu: scene(gl, glu, real))
    actual = diff.glemu_frame(lambda gl, glu: scene(gl, glu, ours))
    if not check_immediate:
        return Comparison(expected, actual), real, ours
    with immediate_shapes():
        immediate = diff.glemu_frame(lambda gl, glu: scene(gl, glu, imm))
    assert np.array_equal(actual, immediate), (
        f"{int((actual != immediate).any(axis=2).sum())} pixels differ between the cached "
        "drawing and the same primitives in glemu's immediate mode")
    return Comparison(expected, actual), real, ours


def current_values(gl):
    return (gl.glGetFloatv(gl.GL_CURRENT_NORMAL).tolist(),
            gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS).tolist(),
            gl.glGetFloatv(gl.GL_CURRENT_COLOR).tolist())


COMBOS = [pytest.param(shape, style, normals, orient, tex,
                       id=f"{shape}-{style[4:].lower()}-{normals[4:].lower()}-"
                          f"{orient[4:].lower()}{'-tex' if tex else ''}")
          for shape, style, normals, orient, tex in itertools.product(
              QUADRICS, STYLES, NORMALS, ORIENTATIONS, (False, True))]


@pytest.mark.parametrize("shape,style,normals,orient,tex", COMBOS)
def test_quadric_frame(diff, shape, style, normals, orient, tex):
    """Every quadric in every draw style, normal mode, orientation and texture flag, lit; and
    the current normal / texture coordinates / colour it leaves behind."""
    fn, args = QUADRICS[shape]
    lit = defined_normals(shape, style, normals)

    def scene(gl, glu, out):
        setup_scene(gl, lit)
        q = new_quadric(gl, glu, style, normals, orient, tex)
        getattr(glu, fn)(q, *args)
        out.append(current_values(gl))
        glu.gluDeleteQuadric(q)

    cmp, real, ours = both(diff, scene)
    if style == "GLU_POINT":  # see the module docstring: integral window x, core renderer
        cmp.assert_close(4, min_drawn=10)
    else:
        cmp.assert_close(0, min_drawn=40)
    (rn, rt, rc), (on, ot, oc) = real[0], ours[0]
    assert (ot, oc) == (rt, rc)
    if lit:
        assert on == rn


def _glemu_has_textures(diff) -> bool:
    diff.glemu.make_current()
    try:
        EGL.glGenTextures(1)
    except NotEmulatedError:
        return False
    return True


def _checker_texture(gl):
    checker = np.zeros((8, 8, 4), np.uint8)
    checker[...] = (60, 60, 60, 255)
    checker[(np.add.outer(np.arange(8), np.arange(8)) % 2) == 0] = (255, 230, 200, 255)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA8, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    checker.tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    return tex


@pytest.mark.parametrize("shape", list(QUADRICS))
@pytest.mark.parametrize("orient", ORIENTATIONS)
def test_quadric_textured_frame(diff, shape, orient):
    """Texture coordinates seen through a modulated checker texture (needs glemu texturing)."""
    if not _glemu_has_textures(diff):
        pytest.skip("glemu.GL has no texture objects yet (glTexImage2D is not emulated)")
    fn, args = QUADRICS[shape]

    def scene(gl, glu, out):
        setup_scene(gl)
        tex = _checker_texture(gl)
        q = new_quadric(gl, glu, "GLU_FILL", "GLU_SMOOTH", orient, True)
        getattr(glu, fn)(q, *args)
        glu.gluDeleteQuadric(q)
        gl.glDeleteTextures([tex])

    both(diff, scene)[0].assert_close(0, min_drawn=40)


# --- display lists ----------------------------------------------------------------------------


def test_quadrics_in_display_list(diff):
    """GL_COMPILE: the shapes are replayed with the current values of each glCallList (the
    colour, and the normal the GLU_FLAT sphere's first vertices take); GL_COMPILE_AND_EXECUTE
    draws at once.  The current normal after glCallList is the list's last one."""

    def scene(gl, glu, out):
        setup_scene(gl)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        base = gl.glGenLists(2)
        gl.glNewList(base, gl.GL_COMPILE)
        q = new_quadric(gl, glu, "GLU_FILL", "GLU_FLAT")
        glu.gluSphere(q, 0.7, 10, 6)
        glu.gluQuadricDrawStyle(q, glu.GLU_LINE)
        glu.gluQuadricNormals(q, glu.GLU_NONE)
        gl.glTranslatef(0.0, 0.0, 0.8)
        glu.gluCylinder(q, 0.5, 0.2, 0.6, 7, 2)
        gl.glEndList()
        out.append(current_values(gl))  # GL_COMPILE changed nothing
        for k, (color, normal) in enumerate((((1.0, 0.3, 0.2, 1.0), (0.0, 0.0, 1.0)),
                                             ((0.2, 1.0, 0.4, 1.0), (1.0, 0.0, 0.0)))):
            gl.glPushMatrix()
            gl.glTranslatef(1.1 * k - 0.6, 0.4 * k - 0.2, 0.0)
            gl.glColor4f(*color)
            gl.glNormal3f(*normal)
            gl.glCallList(base)
            gl.glPopMatrix()
            out.append(current_values(gl))
        gl.glNewList(base + 1, gl.GL_COMPILE_AND_EXECUTE)
        glu.gluQuadricDrawStyle(q, glu.GLU_FILL)
        glu.gluQuadricNormals(q, glu.GLU_SMOOTH)
        gl.glTranslatef(-1.2, 0.8, -0.8)
        glu.gluDisk(q, 0.1, 0.5, 9, 2)
        gl.glEndList()
        out.append(current_values(gl))
        glu.gluDeleteQuadric(q)
        gl.glDeleteLists(base, 2)

    cmp, real, ours = both(diff, scene)
    cmp.assert_close(0, min_drawn=300)
    assert ours == real


def test_display_list_keeps_its_geometry(diff):
    """A list owns its buffers: deleting it leaves the cache intact and evicting the cache
    leaves a compiled list drawable."""
    gl, glu = diff.egl, diff.eglu
    diff.glemu.reset()
    cache = shape_cache.cache_for(diff.glemu)
    q = glu.gluNewQuadric()
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    glu.gluSphere(q, 0.123, 7, 5)
    gl.glEndList()
    key = ("gluSphere", (0.123, 7, 5), glu.GLU_FILL, glu.GLU_SMOOTH, False, glu.GLU_OUTSIDE)
    entry = cache._entries[key]
    list_item = diff.glemu.lists[lst].items[0][1]
    assert list_item.source is not entry.item.source
    gl.glDeleteLists(lst, 1)
    assert entry.item.source.vbo is not None  # still alive
    gl.glCallList(lst)  # deleted: nothing, no error
    assert diff.glemu.take_error() == 0


# --- the cache ----------------------------------------------------------------------------------


def test_many_draws_per_frame_use_one_cache_entry(diff):
    """300 spheres a frame, two frames: one build, no stream uploads, no vertex rewrites (the
    inherited colour and texture coordinates do not change), and still Mesa's frame.  (A
    GLU_FLAT sphere would be rewritten twice a frame: its first vertices take the current
    normal, which the previous sphere changed.)"""
    glu = diff.eglu

    def scene(gl, glu):
        setup_scene(gl)
        q = glu.gluNewQuadric()
        for k in range(300):
            gl.glPushMatrix()
            gl.glTranslatef((k % 20) * 0.1 - 1.0, (k // 20) * 0.13 - 1.0, 0.0)
            glu.gluSphere(q, 0.06, 9, 6)
            gl.glPopMatrix()
        glu.gluDeleteQuadric(q)

    cache = shape_cache.cache_for(diff.glemu)
    diff.glemu_frame(scene)  # warm: the entry exists from here on
    key = ("gluSphere", (0.06, 9, 6), glu.GLU_FILL, glu.GLU_SMOOTH, False, glu.GLU_OUTSIDE)
    entry = cache._entries[key]
    rewrites = []
    source = entry.item.source
    original = source.rewrite_vertices
    source.rewrite_vertices = lambda v: (rewrites.append(1), original(v))
    builds, size = cache.builds, len(cache)
    renderer = diff.glemu.renderer
    draws = renderer.draw_calls
    try:
        for _ in range(2):
            cmp = Comparison(diff.mesa_frame(scene), diff.glemu_frame(scene))
    finally:
        del source.rewrite_vertices
    cmp.assert_close(0, min_drawn=400)
    assert cache.builds == builds and len(cache) == size
    assert cache._entries[key] is entry
    assert rewrites == []
    # the small spheres join one immediate-mode batch after another (Context.join_geometry):
    # a handful of draws a frame, not one per sphere
    assert renderer.draw_calls - draws <= 2 * 10


def test_inherited_colour_change_rewrites_vertices_not_geometry(diff):
    """A different current colour per draw is taken at draw time (GL_COLOR_MATERIAL on): the
    cached vertices are rewritten with it, nothing is rebuilt."""

    def scene(gl, glu):
        setup_scene(gl)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        q = glu.gluNewQuadric()
        for k in range(12):
            gl.glColor3f(k / 11.0, 1.0 - k / 11.0, 0.5)
            gl.glPushMatrix()
            gl.glTranslatef((k % 4) * 0.5 - 0.75, (k // 4) * 0.6 - 0.6, 0.0)
            glu.gluCylinder(q, 0.2, 0.1, 0.3, 8, 1)
            gl.glPopMatrix()
        glu.gluDeleteQuadric(q)

    cache = shape_cache.cache_for(diff.glemu)
    diff.glemu_frame(scene)
    builds = cache.builds
    Comparison(diff.mesa_frame(scene), diff.glemu_frame(scene)).assert_close(0, min_drawn=300)
    assert cache.builds == builds


def test_cache_is_bounded(diff, monkeypatch):
    """Per-frame parameter changes cannot grow the cache: it keeps the most recent shapes,
    in entries and in vertices, and frees the GPU buffers of those it drops."""
    glu = diff.eglu
    diff.glemu.reset()
    cache = shape_cache.cache_for(diff.glemu)
    monkeypatch.setattr(cache, "max_entries", 16)
    q = glu.gluNewQuadric()
    first = None
    for k in range(60):
        glu.gluSphere(q, 0.5 + k * 1e-3, 6, 4)
        if first is None:
            first = next(reversed(cache._entries.values()))
        assert len(cache) <= 16
    assert first.item is None  # evicted and released
    assert cache.evictions >= 44
    monkeypatch.setattr(cache, "max_vertices", 5000)
    glu.gluSphere(q, 1.0, 60, 40)  # ~4800 vertices: the older ones go
    assert cache.vertices <= 5000 or len(cache) == 1
    glu.gluSphere(q, 1.0, 100, 80)  # larger than the budget alone: kept, alone
    assert len(cache) == 1
    diff.glemu.read_pixels()
    assert diff.glemu.take_error() == 0


def test_cache_freed_with_its_context():
    import glemu

    ctx = glemu.Context(8, 8)
    try:
        from glemu import GLU

        GLU.gluSphere(GLU.gluNewQuadric(), 1.0, 5, 3)
        cache = shape_cache.cache_for(ctx)
        entry = next(iter(cache._entries.values()))
    finally:
        ctx.release()
    assert entry.item is None and len(cache) == 0


# --- errors and state ---------------------------------------------------------------------------


def _mesa_error(diff, fn) -> int:
    """The GL error Mesa reports for ``fn(GL, GLU)`` (PyOpenGL raises it from a later call)."""
    from OpenGL import GL, GLU
    from OpenGL.error import GLError as PGLError

    codes = []

    def run():
        try:
            fn(GL, GLU)
        except PGLError as e:
            codes.append(e.err)
        codes.append(GL.glGetError())

    diff.mesa.render(run)
    return next((c for c in codes if c), 0)


def test_inside_begin_end_is_invalid_operation(diff):
    """libGLU's glBegin inside the program's glBegin is GL_INVALID_OPERATION (section 2.6.3);
    glemu draws nothing, and glEnd raises the GLError, as PyOpenGL does."""

    def mesa(gl, glu):
        q = glu.gluNewQuadric()
        gl.glBegin(gl.GL_POINTS)
        glu.gluSphere(q, 1.0, 6, 4)
        gl.glEnd()

    assert _mesa_error(diff, mesa) == EGL.GL_INVALID_OPERATION
    gl, glu = diff.egl, diff.eglu
    diff.glemu.reset()
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    q = glu.gluNewQuadric()
    gl.glBegin(gl.GL_POINTS)
    glu.gluDisk(q, 0.0, 1.0, 6, 2)
    with pytest.raises(GLError) as e:  # as PyOpenGL: errors made inside are raised by glEnd
        gl.glEnd()
    assert e.value.err == gl.GL_INVALID_OPERATION
    assert not diff.glemu.read_pixels().any()


def set_error_callback(glu, q, fn):
    """gluQuadricCallback(q, GLU_ERROR, fn).  PyOpenGL's cannot call libGLU (it passes the
    quadric struct by value: ffi_prep_cif fails), so on Mesa libGLU's is called through ctypes.
    Returns what must stay alive while the callback may be called."""
    if glu.__name__.startswith("glemu"):
        return glu.gluQuadricCallback(q, glu.GLU_ERROR, fn)
    import ctypes

    from OpenGL.platform import PLATFORM

    c_fn = ctypes.CFUNCTYPE(None, ctypes.c_uint)(fn) if fn is not None else None
    raw = PLATFORM.GLU.gluQuadricCallback
    raw.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_void_p]
    raw.restype = None
    raw(ctypes.cast(q, ctypes.c_void_p), glu.GLU_ERROR,
        ctypes.cast(c_fn, ctypes.c_void_p) if c_fn is not None else None)
    return c_fn


def test_error_callback(diff):
    """GLU_INVALID_VALUE for bad sizes, GLU_INVALID_ENUM for bad state (left unchanged): the
    same codes libGLU passes to the callback, and the same (unchanged) drawing."""

    def scene(gl, glu, out):
        setup_scene(gl)
        q = glu.gluNewQuadric()
        keep = set_error_callback(glu, q, lambda code: out.append(int(code)))
        glu.gluSphere(q, 1.0, 1, 4)  # slices < 2
        glu.gluCylinder(q, 1.0, 1.0, 0.0, 8, 2)  # zero length
        glu.gluPartialDisk(q, 1.0, 0.5, 8, 2, 0.0, 90.0)  # inner > outer
        glu.gluQuadricDrawStyle(q, glu.GLU_SMOOTH)  # not a draw style: stays GLU_FILL
        glu.gluQuadricNormals(q, glu.GLU_LINE)
        glu.gluQuadricOrientation(q, 7)
        glu.gluDisk(q, 0.2, 1.0, 10, 2)
        keep = set_error_callback(glu, q, None)
        glu.gluSphere(q, -1.0, 8, 4)  # silent without a callback
        out.append(current_values(gl))
        glu.gluDeleteQuadric(q)
        del keep

    cmp, real, ours = both(diff, scene)
    cmp.assert_close(0, min_drawn=300)
    assert real[:6] == [100901, 100901, 100901, 100900, 100900, 100900]
    assert ours == real


def test_quadric_object_errors(diff):
    from OpenGL import GLU as PGLU

    glu = diff.eglu
    diff.glemu.make_current()
    q = glu.gluNewQuadric()
    with pytest.raises(ValueError):
        glu.gluQuadricCallback(q, glu.GLU_TESS_BEGIN, lambda c: None)
    diff.mesa.make_current()
    pq = PGLU.gluNewQuadric()
    with pytest.raises(ValueError):  # PyOpenGL refuses the same
        PGLU.gluQuadricCallback(getattr(pq, "contents", pq), PGLU.GLU_TESS_BEGIN, lambda c: None)
    PGLU.gluDeleteQuadric(pq)
    glu.gluDeleteQuadric(q)
    with pytest.raises(GLUError):
        glu.gluSphere(q, 1.0, 8, 4)
    with pytest.raises(TypeError):
        glu.gluSphere(None, 1.0, 8, 4)
    assert "deleted" in repr(q)


@pytest.mark.parametrize("edge_flag", [True, False])
@pytest.mark.parametrize("shape", ["sphere", "cylinder", "disk_center"])
def test_polygon_mode_outlines(diff, shape, edge_flag):
    """glPolygonMode(GL_LINE) outlines the quad strips' quads and the fans' triangles; with the
    edge flag off before the call no edge is drawn (section 3.5.4).  Tolerance 1 pixel: where
    two outlines meet in one pixel of the cylinder glemu's core keeps the other one (the same
    in glemu's immediate mode, which ``both`` checks the cache against)."""
    fn, args = QUADRICS[shape]

    def scene(gl, glu, out):
        setup_scene(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glEdgeFlag(gl.GL_TRUE if edge_flag else gl.GL_FALSE)
        q = glu.gluNewQuadric()
        getattr(glu, fn)(q, *args)
        glu.gluDeleteQuadric(q)

    # glemu's immediate mode ignores a glEdgeFlag(GL_FALSE) made before glBegin (core bug), so
    # it is no reference for that case: the cached drawing is compared with Mesa only.
    cmp = both(diff, scene, check_immediate=edge_flag)[0]
    if edge_flag:
        cmp.assert_close(1, min_drawn=100)
    else:
        assert cmp.drawn == 0 and cmp.differing == 0
