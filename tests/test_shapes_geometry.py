"""glemu.shapes against the real libGLU and freeglut, rendered by Mesa.

Two independent checks per shape, both on one headless Mesa context (tests/mesa_reference.py):

* stream: GL feedback mode (GL_4D_COLOR_TEXTURE) of the C library's drawing and of our
  Primitives issued through glBegin/glNormal3f/glTexCoord2f/glVertex3f.  The transforms are
  chosen to be exact (power-of-two scales, a permutation matrix to read z), and the normals are
  read back through GL_NORMAL_MAP texgen, so positions, normals, texture coordinates, primitive
  decomposition and vertex order are compared bit for bit (tolerance: none).
* image: the same drawing lit (a positional light, specular material, two-sided lighting for
  the quadrics,
  Gouraud shading, optionally a modulated checker texture) into a 96x96 RGBA8 framebuffer;
  the images must be identical (tolerance: 0 differing pixels).

The freeglut tests need an X server for glutInit: an Xvfb is started for the session (skipped
when Xvfb or libglut is missing).  freeglut draws into whatever context is current, so its
shapes are drawn into the same EGL context as ours.

Combinations where libGLU reads a cache it never filled (GLU_FLAT normals with GLU_POINT or
GLU_SILHOUETTE for the sphere and cylinder: uninitialised stack memory in quad.c) have no
defined normals; there the normals are left out of the comparison and the image is unlit.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import itertools
import shutil

import numpy as np
import pytest

# mesa_reference first: it selects PyOpenGL's EGL platform, which OpenGL fixes at import
from mesa_reference import MesaReference, MesaUnavailable, issue_primitives, parse_feedback  # isort: skip
from OpenGL import GL, GLU  # isort: skip

from glemu.shapes import glut_shapes as G
from glemu.shapes import quadrics as Q
from glemu.shapes.primitive import Primitive

pytestmark = pytest.mark.oracle

SIZE = 96
CURRENT_NORMAL = (0.25, 0.5, 0.8125)  # the GL current normal when each shape is drawn
CURRENT_TEXCOORD = (0.25, 0.75)
TEAPOT_FIRST_SIZE = 1.0  # the size freeglut's teapot normal caches are primed with


# --- the Mesa context -----------------------------------------------------------------------


@pytest.fixture(scope="session")
def mesa():
    try:
        ref = MesaReference(SIZE, SIZE)
    except MesaUnavailable as exc:
        pytest.skip(f"no headless Mesa GL context: {exc}")
    # texture 1: white 1x1, so that texturing (hence texgen) is active during feedback
    ref.white_tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, ref.white_tex)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, 1, 1, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    b"\xff" * 4)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    # texture 2: an 8x8 checker for the textured images
    checker = np.zeros((8, 8, 4), np.uint8)
    checker[...] = (60, 60, 60, 255)
    checker[(np.add.outer(np.arange(8), np.arange(8)) % 2) == 0] = (255, 230, 200, 255)
    ref.checker_tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, ref.checker_tex)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, 8, 8, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    checker.tobytes())
    for pname in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
        GL.glTexParameteri(GL.GL_TEXTURE_2D, pname, GL.GL_NEAREST)
    GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
    yield ref
    ref.close()


# --- feedback capture -----------------------------------------------------------------------

# Loaded column-major: window x = object z, window y = object x (exact: 0*a + 1*b + 0*c).
_PERMUTE = np.array([[0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 0], [0, 0, 0, 1]], np.float32)


def _feedback_setup(ref: MesaReference, read_z: bool) -> None:
    # clip = 0.25 * object; viewport (-4, -4, 8, 8): window = 4 * clip + 0  -> exact
    GL.glViewport(-4, -4, 8, 8)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glScalef(0.25, 0.25, 0.25)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glBindTexture(GL.GL_TEXTURE_2D, ref.white_tex)
    GL.glEnable(GL.GL_TEXTURE_2D)
    if read_z:
        GL.glLoadMatrixf(_PERMUTE)
    else:  # texture coordinates := eye-space normal (= object normal; modelview is identity)
        for coord in (GL.GL_S, GL.GL_T, GL.GL_R):
            GL.glTexGeni(coord, GL.GL_TEXTURE_GEN_MODE, GL.GL_NORMAL_MAP)
        for cap in (GL.GL_TEXTURE_GEN_S, GL.GL_TEXTURE_GEN_T, GL.GL_TEXTURE_GEN_R):
            GL.glEnable(cap)
    GL.glNormal3f(*CURRENT_NORMAL)
    GL.glTexCoord2f(*CURRENT_TEXCOORD)


def capture(ref: MesaReference, draw) -> dict:
    """The vertex stream as GL sees it after primitive assembly: feedback tokens and, per
    vertex, object-space x, y, z, normal and texture coordinate."""
    out = {}
    for read_z in (False, True):
        def run(read_z=read_z):
            _feedback_setup(ref, read_z)
            draw()
        records = parse_feedback(ref.feedback(run))
        verts = (np.concatenate([v for _, v in records]) if records
                 else np.zeros((0, 12), np.float32))
        tokens = [(t, len(v)) for t, v in records]
        if read_z:
            out["tokens_z"] = tokens
            out["z"] = verts[:, 0]
            out["texcoord"] = verts[:, 8:10]
        else:
            out["tokens"] = tokens
            out["xy"] = verts[:, 0:2]
            out["normal"] = verts[:, 8:11]
    return out


def assert_same_stream(real: dict, ours: dict, compare_normals: bool = True,
                       normal_atol: float = 0.0) -> None:
    """Bit-exact comparison (NaN == NaN); normals within ``normal_atol`` if that is > 0."""
    assert len(real["xy"]) > 0, "the C library drew nothing: the comparison would be vacuous"
    assert ours["tokens"] == real["tokens"], "different primitives / vertex counts"
    assert ours["tokens_z"] == real["tokens_z"]
    keys = ["xy", "z", "texcoord"] + (["normal"] if compare_normals and not normal_atol else [])
    if compare_normals and normal_atol:
        np.testing.assert_allclose(ours["normal"], real["normal"], rtol=0, atol=normal_atol)
    for key in keys:
        a, b = real[key], ours[key]
        same = (a == b) | (np.isnan(a) & np.isnan(b))
        if not same.all():
            bad = np.nonzero(~same.reshape(len(a), -1).all(axis=1))[0]
            k = bad[0]
            raise AssertionError(
                f"{key} differs at {len(bad)} of {len(a)} feedback vertices; first at {k}: "
                f"C library {a[k]!r}, glemu {b[k]!r}")


# --- lit images -----------------------------------------------------------------------------


def _scene(ref: MesaReference, draw, lit: bool, textured: bool, two_side: bool) -> None:
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.5, 2.0, 3.0, 1.0))  # eye space
    GL.glTranslatef(0.0, 0.0, -5.5)
    GL.glRotatef(-62.0, 1.0, 0.0, 0.0)
    GL.glRotatef(33.0, 0.0, 0.0, 1.0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glShadeModel(GL.GL_SMOOTH)
    if lit:
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE if two_side else GL.GL_FALSE)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.9, 0.85, 0.8, 1.0))
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT_AND_DIFFUSE, (0.35, 0.6, 0.9, 1.0))
        GL.glMaterialfv(GL.GL_BACK, GL.GL_AMBIENT_AND_DIFFUSE, (0.9, 0.45, 0.3, 1.0))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
        GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 24.0)
    else:
        GL.glColor4f(0.9, 0.7, 0.3, 1.0)
    if textured:
        GL.glBindTexture(GL.GL_TEXTURE_2D, ref.checker_tex)
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glNormal3f(*CURRENT_NORMAL)
    GL.glTexCoord2f(*CURRENT_TEXCOORD)
    draw()


def render(ref: MesaReference, draw, lit: bool = True, textured: bool = False,
           two_side: bool = True) -> np.ndarray:
    return ref.render(lambda: _scene(ref, draw, lit, textured, two_side))


def assert_same_image(real: np.ndarray, ours: np.ndarray) -> None:
    covered = np.count_nonzero(real.any(axis=-1))
    assert covered > 0, "the C library drew no pixels: the comparison would be vacuous"
    differing = np.count_nonzero((real != ours).any(axis=-1))
    assert differing == 0, (f"{differing} of {covered} covered pixels differ "
                            f"(max channel difference "
                            f"{np.abs(real.astype(int) - ours.astype(int)).max()})")


def draw_ours(prims: list[Primitive]):
    return lambda: issue_primitives(prims)


# --- libGLU quadrics ------------------------------------------------------------------------

QUADRICS = {
    # name: (GLU function, our generator, arguments)
    "sphere": (GLU.gluSphere, Q.sphere, (1.0, 12, 8)),
    "cylinder": (GLU.gluCylinder, Q.cylinder, (0.9, 0.4, 1.6, 11, 3)),
    "disk": (GLU.gluDisk, Q.disk, (0.35, 1.2, 13, 3)),
    "disk_center": (GLU.gluDisk, Q.disk, (0.0, 1.2, 13, 3)),
    "partial_disk": (GLU.gluPartialDisk, Q.partial_disk, (0.3, 1.2, 9, 2, 30.0, 250.0)),
    "annulus_zero_width": (GLU.gluPartialDisk, Q.partial_disk, (1.0, 1.0, 10, 2, -20.0, 300.0)),
}
STYLES = {"fill": Q.GLU_FILL, "line": Q.GLU_LINE, "silhouette": Q.GLU_SILHOUETTE,
          "point": Q.GLU_POINT}
NORMALS = {"smooth": Q.GLU_SMOOTH, "flat": Q.GLU_FLAT, "none": Q.GLU_NONE}
ORIENTATIONS = {"outside": Q.GLU_OUTSIDE, "inside": Q.GLU_INSIDE}

COMBOS = [pytest.param(shape, style, normals, orient, tex,
                       id=f"{shape}-{style}-{normals}-{orient}{'-tex' if tex else ''}")
          for shape, style, normals, orient, tex in itertools.product(
              QUADRICS, STYLES, NORMALS, ORIENTATIONS, (False, True))]


def glu_state(style, normals, orient, tex) -> dict:
    return {"draw_style": STYLES[style], "normals": NORMALS[normals],
            "orientation": ORIENTATIONS[orient], "texture": tex}


def draw_glu(fn, args, state: dict):
    def draw():
        q = GLU.gluNewQuadric()
        try:
            GLU.gluQuadricDrawStyle(q, state["draw_style"])
            GLU.gluQuadricNormals(q, state["normals"])
            GLU.gluQuadricOrientation(q, state["orientation"])
            GLU.gluQuadricTexture(q, GL.GL_TRUE if state["texture"] else GL.GL_FALSE)
            fn(q, *args)
        finally:
            GLU.gluDeleteQuadric(q)
    return draw


def normals_defined(shape: str, state: dict) -> bool:
    """False where quad.c emits normals from caches it never filled (undefined in C)."""
    return not (shape in ("sphere", "cylinder") and state["normals"] == Q.GLU_FLAT
                and state["draw_style"] in (Q.GLU_POINT, Q.GLU_SILHOUETTE))


@pytest.mark.parametrize("shape,style,normals,orient,tex", COMBOS)
def test_quadric_stream(mesa, shape, style, normals, orient, tex):
    glu_fn, ours_fn, args = QUADRICS[shape]
    state = glu_state(style, normals, orient, tex)
    ours = ours_fn(*args, **state, current_normal=CURRENT_NORMAL)
    assert_same_stream(capture(mesa, draw_glu(glu_fn, args, state)),
                       capture(mesa, draw_ours(ours)),
                       compare_normals=normals_defined(shape, state))


@pytest.mark.parametrize("shape,style,normals,orient,tex", COMBOS)
def test_quadric_image(mesa, shape, style, normals, orient, tex):
    glu_fn, ours_fn, args = QUADRICS[shape]
    state = glu_state(style, normals, orient, tex)
    ours = ours_fn(*args, **state, current_normal=CURRENT_NORMAL)
    lit = normals_defined(shape, state)
    real = render(mesa, draw_glu(glu_fn, args, state), lit, tex)
    mine = render(mesa, draw_ours(ours), lit, tex)
    if shape == "annulus_zero_width" and style == "fill":  # zero-area quads: no pixels
        assert not real.any() and not mine.any()
        return
    assert_same_image(real, mine)


@pytest.mark.parametrize("name,glu_fn,ours_fn,args", [
    ("sphere_slices_clamped", GLU.gluSphere, Q.sphere, (1.0, 300, 3)),
    ("sphere_stacks_clamped", GLU.gluSphere, Q.sphere, (1.0, 4, 260)),
    ("sphere_one_stack", GLU.gluSphere, Q.sphere, (1.0, 6, 1)),
    ("sphere_two_slices", GLU.gluSphere, Q.sphere, (1.0, 2, 3)),
    ("cylinder_clamped", GLU.gluCylinder, Q.cylinder, (1.0, 1.0, 1.0, 400, 2)),
    ("cylinder_flat_height0", GLU.gluCylinder, Q.cylinder, (1.0, 0.5, 0.0, 7, 2)),
    ("cone_inverted", GLU.gluCylinder, Q.cylinder, (0.0, 1.3, 1.1, 9, 4)),
    ("disk_clamped", GLU.gluDisk, Q.disk, (0.1, 1.0, 250, 2)),
    ("partial_disk_negative_sweep", GLU.gluPartialDisk, Q.partial_disk,
     (0.0, 1.0, 7, 3, 10.0, -120.0)),
    ("partial_disk_sweep_below_minus_360", GLU.gluPartialDisk, Q.partial_disk,
     (0.2, 1.0, 7, 2, 15.0, -400.0)),
    ("partial_disk_sweep_above_360", GLU.gluPartialDisk, Q.partial_disk,
     (0.2, 1.0, 7, 2, 15.0, 500.0)),
    ("partial_disk_zero_sweep", GLU.gluPartialDisk, Q.partial_disk,
     (0.2, 1.0, 5, 2, 40.0, 0.0)),
])
@pytest.mark.parametrize("style", list(STYLES))
def test_quadric_edge_cases(mesa, name, glu_fn, ours_fn, args, style):
    for normals, orient, tex in (("smooth", "outside", True), ("flat", "inside", False)):
        state = glu_state(style, normals, orient, tex)
        ours = ours_fn(*args, **state, current_normal=CURRENT_NORMAL)
        shape = "sphere" if glu_fn is GLU.gluSphere else "cylinder"
        # a smooth untextured sphere with stacks > slices reads one unfilled cache entry
        # (see test_sphere_more_stacks_than_slices)
        atol = 1e-6 if shape == "sphere" and min(args[2], 239) > min(args[1], 239) else 0.0
        assert_same_stream(capture(mesa, draw_glu(glu_fn, args, state)),
                           capture(mesa, draw_ours(ours)),
                           compare_normals=normals_defined(shape, state), normal_atol=atol)


def test_sphere_more_stacks_than_slices(mesa):
    """quad.c reads sinCache2a[stacks] for the south pole's normal: past `slices` that entry
    is uninitialised (we use 0).  It is multiplied by sin(pi) ~ 1.2e-16, so only that pole's
    normal x/y may differ, by a negligible amount; everything else is exact."""
    args, state = (1.0, 5, 9), glu_state("fill", "smooth", "outside", False)
    real = capture(mesa, draw_glu(GLU.gluSphere, args, state))
    ours = capture(mesa, draw_ours(Q.sphere(*args, **state)))
    assert_same_stream(real, ours, normal_atol=1e-6)


def test_quadric_errors():
    with pytest.raises(Q.QuadricError) as e:
        Q.sphere(1.0, 1, 4)
    assert e.value.glu_error == Q.GLU_INVALID_VALUE == 100901
    with pytest.raises(Q.QuadricError):
        Q.cylinder(1.0, 1.0, 0.0, 8, 2)  # zero length
    with pytest.raises(Q.QuadricError):
        Q.partial_disk(1.0, 0.5, 8, 2, 0.0, 90.0)  # inner > outer
    with pytest.raises(Q.QuadricError) as e:
        Q.disk(0.0, 1.0, 8, 2, draw_style=Q.GLU_SMOOTH)
    assert e.value.glu_error == Q.GLU_INVALID_ENUM


def test_primitive_layout():
    for prims in (Q.sphere(1.0, 8, 4, texture=True), G.solid_teapot(1.0), G.wire_cube()):
        for p in prims:
            assert isinstance(p, Primitive)
            assert p.positions.dtype == np.float32 and p.positions.shape == (p.count, 3)
            assert p.positions.flags.c_contiguous
            if p.normals is not None:
                assert p.normals.dtype == np.float32 and p.normals.shape == (p.count, 3)
            if p.texcoords is not None:
                assert p.texcoords.dtype == np.float32 and p.texcoords.shape == (p.count, 2)
    assert Q.sphere(1.0, 8, 4, normals=Q.GLU_NONE)[0].normals is None
    assert [p.mode for p in Q.disk(0.0, 1.0, 8, 2)] == [GL.GL_TRIANGLE_FAN, GL.GL_QUAD_STRIP]


# --- freeglut -------------------------------------------------------------------------------


def _load_glut():
    names = [ctypes.util.find_library("glut"), "libglut.so.3.12", "libglut.so.3", "libglut.so"]
    for name in filter(None, names):
        try:
            return ctypes.CDLL(name)
        except OSError:
            continue
    return None


class Glut:
    """freeglut, initialised on an Xvfb display, drawing into the Mesa EGL context."""

    def __init__(self, lib):
        self.lib = lib

    def call(self, name: str, *args):
        fn = getattr(self.lib, "glut" + name)
        types, values = [], []
        for a in args:
            if isinstance(a, tuple):
                types.append(ctypes.POINTER(ctypes.c_double))
                values.append((ctypes.c_double * len(a))(*a))
            elif isinstance(a, float):
                types.append(ctypes.c_double)
                values.append(a)
            else:
                types.append(ctypes.c_int)
                values.append(a)
        fn.argtypes, fn.restype = types, None
        fn(*values)


@pytest.fixture(scope="session")
def glut(mesa):
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        pytest.skip("Xvfb is not installed (freeglut's glutInit needs an X display)")
    lib = _load_glut()
    if lib is None:
        pytest.skip("freeglut (libglut) is not installed")
    from glut_harness import freeglut_in_process

    try:
        session = freeglut_in_process(lib, mesa, b"glemu shapes")
        session.__enter__()
    except RuntimeError as exc:
        pytest.skip(str(exc))
    try:
        g = Glut(lib)
        # freeglut computes teapot normals on its first teapot call only: fix that size
        mesa.feedback(lambda: (g.call("SolidTeapot", TEAPOT_FIRST_SIZE),
                               g.call("WireTeapot", TEAPOT_FIRST_SIZE)))
        yield g
    finally:
        session.__exit__(None, None, None)


GLUT_SHAPES = [
    # (freeglut name without glutSolid/glutWire, arguments, our solid and wire generators)
    ("Sphere", (1.0, 14, 9), G.solid_sphere, G.wire_sphere),
    ("Sphere", (1.2, 3, 2), G.solid_sphere, G.wire_sphere),
    ("Cone", (1.0, 1.5, 12, 4), G.solid_cone, G.wire_cone),
    ("Cylinder", (0.8, 1.5, 12, 3), G.solid_cylinder, G.wire_cylinder),
    ("Torus", (0.3, 0.9, 8, 14), G.solid_torus, G.wire_torus),
    ("Cube", (1.3,), G.solid_cube, G.wire_cube),
    ("Cube", (1.0,), G.solid_cube, G.wire_cube),
    ("Dodecahedron", (), G.solid_dodecahedron, G.wire_dodecahedron),
    ("Icosahedron", (), G.solid_icosahedron, G.wire_icosahedron),
    ("Octahedron", (), G.solid_octahedron, G.wire_octahedron),
    ("Tetrahedron", (), G.solid_tetrahedron, G.wire_tetrahedron),
    ("RhombicDodecahedron", (), G.solid_rhombic_dodecahedron, G.wire_rhombic_dodecahedron),
    ("SierpinskiSponge", (2, (0.1, -0.2, 0.05), 1.3), G.solid_sierpinski_sponge,
     G.wire_sierpinski_sponge),
    ("Teapot", (TEAPOT_FIRST_SIZE,), G.solid_teapot, G.wire_teapot),
    ("Teapot", (0.8,), lambda s: G.solid_teapot(s, normal_size=TEAPOT_FIRST_SIZE),
     lambda s: G.wire_teapot(s, normal_size=TEAPOT_FIRST_SIZE)),
]
GLUT_CASES = [pytest.param(name, args, solid if kind == "Solid" else wire, kind,
                           id=f"{kind}{name}{args}".replace(" ", ""))
              for name, args, solid, wire in GLUT_SHAPES for kind in ("Solid", "Wire")]


@pytest.mark.window
@pytest.mark.parametrize("name,args,ours_fn,kind", GLUT_CASES)
def test_glut_stream(mesa, glut, name, args, ours_fn, kind):
    ours = ours_fn(*args)
    assert_same_stream(capture(mesa, lambda: glut.call(kind + name, *args)),
                       capture(mesa, draw_ours(ours)))


@pytest.mark.window
@pytest.mark.parametrize("name,args,ours_fn,kind", GLUT_CASES)
def test_glut_image(mesa, glut, name, args, ours_fn, kind):
    ours = ours_fn(*args)
    textured = name == "Teapot" and kind == "Solid"  # the only shape with texcoords
    # one-sided lighting: freeglut's teapot triangles wind clockwise seen from outside
    real = render(mesa, lambda: glut.call(kind + name, *args), True, textured, two_side=False)
    assert_same_image(real, render(mesa, draw_ours(ours), True, textured, two_side=False))


@pytest.mark.window
def test_glut_teapot_normals_depend_on_first_size(mesa, glut):
    """Pins the freeglut quirk behind ``normal_size``: its cached normals are those of the
    first size drawn, which differ in the last bits from a fresh computation."""
    real = capture(mesa, lambda: glut.call("SolidTeapot", 0.8))
    fresh = capture(mesa, draw_ours(G.solid_teapot(0.8)))
    assert not np.array_equal(real["normal"], fresh["normal"], equal_nan=True)
    assert_same_stream(real, fresh, compare_normals=False)


@pytest.mark.window
def test_glut_draws_nothing_for_degenerate_counts(mesa, glut):
    for name, args, ours in (("SolidSphere", (1.0, 0, 4), G.solid_sphere(1.0, 0, 4)),
                             ("WireSphere", (1.0, 5, 1), G.wire_sphere(1.0, 5, 1)),
                             ("SolidCone", (1.0, 1.0, 4, 0), G.solid_cone(1.0, 1.0, 4, 0)),
                             ("SolidTorus", (0.2, 1.0, 1, 5), G.solid_torus(0.2, 1.0, 1, 5)),
                             ("SolidSierpinskiSponge", (-1, (0.0, 0.0, 0.0), 1.0),
                              G.solid_sierpinski_sponge(-1))):
        assert ours == []
        assert len(mesa.feedback(lambda name=name, args=args: glut.call(name, *args))) == 0
