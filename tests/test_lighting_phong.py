"""GL_PHONG_WIN (glShadeModel(0x80EA), GL_WIN_phong_shading): the lighting equation of section
2.14.1 evaluated per fragment, with the eye-space position and normal interpolated
(perspective-correctly) from the vertices.

Mesa has no Phong shading, so the reference is ``lighting_common.ref_lighting`` - a float64
numpy evaluation of the equation, written from the specification - applied at every pixel centre
to the position and normal reconstructed analytically from the triangle's vertices
(``raster_interpolate``).  Decision (also in shaders/ff.frag): the interpolated normal is
renormalized per fragment, whatever GL_NORMALIZE says (GL_NORMALIZE / GL_RESCALE_NORMAL still act
per vertex, before the interpolation); the reference does the same.

Tolerance: on pixels whose centre is at least 1 pixel inside the triangle, every channel within
1.0 of 255 * reference (the 8-bit rounding alone accounts for 0.5; float32 arithmetic in the
shader for the rest).  Measured: at most 0.501 levels over all scenes here.
"""
from __future__ import annotations

import numpy as np
import pytest
from differential import Comparison
from lighting_common import RefLight, RefMaterial, normalize, raster_interpolate, ref_lighting

GL_PHONG_WIN = 0x80EA
TOLERANCE = 1.0
SIZE = 96
NEAR, FAR, HALF = 1.0, 10.0, 0.5

# A large triangle in eye space, its normals spread apart, seen in perspective.
EYE = np.array([(-1.2, -1.0, -3.0), (1.3, -1.1, -2.2), (0.1, 1.4, -3.6)])
NORMALS = np.array([(-0.5, -0.3, 1.0), (0.6, -0.4, 0.8), (0.1, 0.7, 0.6)])
MATERIAL = RefMaterial(ambient=(0.2, 0.3, 0.2), diffuse=(0.7, 0.5, 0.3),
                       specular=(0.9, 0.9, 0.9), emission=(0.05, 0.0, 0.1), shininess=30.0)
MODEL_AMBIENT = (0.2, 0.2, 0.2)


def frustum_matrix(l=-HALF, r=HALF, b=-HALF, t=HALF, n=NEAR, f=FAR):
    return np.array([[2 * n / (r - l), 0, (r + l) / (r - l), 0],
                     [0, 2 * n / (t - b), (t + b) / (t - b), 0],
                     [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)],
                     [0, 0, -1, 0]])


def clip_coords(eye: np.ndarray) -> np.ndarray:
    h = np.hstack([eye, np.ones((len(eye), 1))])
    return h @ frustum_matrix().T


def _setup(gl, lights, shade=GL_PHONG_WIN, two_side=False, local_viewer=False):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-HALF, HALF, -HALF, HALF, NEAR, FAR)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (*MODEL_AMBIENT, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(local_viewer))
    for i, L in enumerate(lights):
        L.gl(gl, i)
    gl.glShadeModel(shade)


def _triangle(gl, eye=EYE, normals=NORMALS, per_vertex=None):
    gl.glBegin(gl.GL_TRIANGLES)
    for k, (e, n) in enumerate(zip(eye, normals)):
        if per_vertex:
            per_vertex(gl, k)
        gl.glNormal3f(*n)
        gl.glVertex3f(*e)
    gl.glEnd()


def _check_against_reference(img, ref, mask, min_pixels=2500):
    assert mask.sum() >= min_pixels
    err = np.abs(img[..., :3].astype(np.float64) - 255.0 * ref)[mask]
    assert err.max() <= TOLERANCE, (
        f"max error {err.max():.3f} levels (mean {err.mean():.3f}) on {mask.sum()} pixels")
    return err


LIGHTS = {
    "directional": [RefLight((0.3, 0.5, 1.0, 0.0))],
    "point": [RefLight((0.5, 0.5, -1.0, 1.0))],
    "point-attenuated": [RefLight((0.5, 0.5, -1.0, 1.0), attenuation=(0.6, 0.2, 0.1))],
    "spot": [RefLight((0.0, 0.0, 0.0, 1.0), spot_direction=(0.1, 0.05, -1.0), spot_cutoff=15.0,
                      spot_exponent=5.0)],
    "directional-spot": [RefLight((0.2, 0.1, 1.0, 0.0), spot_direction=(-0.1, 0.0, -1.0),
                                  spot_cutoff=30.0, spot_exponent=20.0)],
    "three-coloured": [RefLight((0.3, 0.5, 1.0, 0.0), diffuse=(0.6, 0.1, 0.1),
                                specular=(0.5, 0.2, 0.2), ambient=(0.1, 0.0, 0.0)),
                       RefLight((-0.8, 0.2, -2.0, 1.0), diffuse=(0.1, 0.6, 0.1),
                                specular=(0.2, 0.6, 0.2), attenuation=(1.0, 0.3, 0.0)),
                       RefLight((0.6, -0.5, -1.0, 1.0), diffuse=(0.1, 0.1, 0.7),
                                spot_direction=(0.0, 0.0, -1.0), spot_cutoff=40.0,
                                spot_exponent=2.0)],
}


@pytest.mark.parametrize("local_viewer", [False, True], ids=["distant", "local"])
@pytest.mark.parametrize("name", list(LIGHTS))
def test_phong_matches_the_equation_per_pixel(diff96, name, local_viewer):
    lights = LIGHTS[name]

    def scene(gl):
        _setup(gl, lights, local_viewer=local_viewer)
        MATERIAL.gl(gl, gl.GL_FRONT)
        _triangle(gl)

    img = diff96.glemu_frame(scene)
    vals, mask = raster_interpolate(clip_coords(EYE), np.hstack([EYE, NORMALS]), SIZE, SIZE)
    ref = ref_lighting(vals[..., :3], normalize(vals[..., 3:]), MATERIAL, lights,
                       MODEL_AMBIENT, local_viewer=local_viewer)
    _check_against_reference(img, ref, mask)
    assert np.ptp(ref[mask].sum(-1)) > 0.3  # the light really varies over the triangle


def test_phong_under_a_modelview_transform(diff96):
    """Positions and normals reach the fragment stage in eye space: the modelview and the
    normal matrix (its inverse transpose) apply per vertex."""
    lights = LIGHTS["point-attenuated"]
    obj = np.array([(-1.0, -1.0, 0.0), (1.2, -0.8, 0.3), (0.0, 1.1, -0.2)])
    obj_n = np.array([(-0.3, -0.2, 1.0), (0.4, -0.3, 1.0), (0.0, 0.5, 1.0)])
    # the modelview: translate (0, 0, -3) * rotate 25 deg about y * scale (1, 1.5, 1)
    a = np.radians(25.0)
    rot = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
    m3 = rot @ np.diag([1.0, 1.5, 1.0])
    eye = obj @ m3.T + (0.0, 0.0, -3.0)
    eye_n = obj_n @ np.linalg.inv(m3)  # (M^-T n) as rows

    def scene(gl):
        _setup(gl, lights)
        MATERIAL.gl(gl, gl.GL_FRONT)
        gl.glTranslatef(0.0, 0.0, -3.0)
        gl.glRotatef(25.0, 0.0, 1.0, 0.0)
        gl.glScalef(1.0, 1.5, 1.0)
        _triangle(gl, obj, obj_n)

    img = diff96.glemu_frame(scene)
    vals, mask = raster_interpolate(clip_coords(eye), np.hstack([eye, eye_n]), SIZE, SIZE)
    ref = ref_lighting(vals[..., :3], normalize(vals[..., 3:]), MATERIAL, lights, MODEL_AMBIENT)
    _check_against_reference(img, ref, mask, min_pixels=1500)


def test_phong_renormalizes_interpolated_unnormalized_normals(diff96):
    """Without GL_NORMALIZE the vertex normals keep their lengths (3, 0.5, 1); the fragment
    stage normalizes the *interpolated* normal, so the long normal pulls the direction."""
    lights = LIGHTS["directional"]
    normals = NORMALS / np.linalg.norm(NORMALS, axis=1, keepdims=True) * [[3.0], [0.5], [1.0]]

    def scene(gl):
        _setup(gl, lights)
        MATERIAL.gl(gl, gl.GL_FRONT)
        _triangle(gl, EYE, normals)

    img = diff96.glemu_frame(scene)
    vals, mask = raster_interpolate(clip_coords(EYE), np.hstack([EYE, normals]), SIZE, SIZE)
    ref = ref_lighting(vals[..., :3], normalize(vals[..., 3:]), MATERIAL, lights, MODEL_AMBIENT)
    _check_against_reference(img, ref, mask)
    # with unit vertex normals the picture is a different one
    unit = normalize(raster_interpolate(clip_coords(EYE), np.hstack([EYE, normalize(normals)]),
                                        SIZE, SIZE)[0][..., 3:])
    other = ref_lighting(vals[..., :3], unit, MATERIAL, lights, MODEL_AMBIENT)
    assert (np.abs(other - ref)[mask] * 255 > 3).any(-1).sum() > 300


def test_phong_highlight_inside_a_large_triangle(diff96):
    """One normal for the whole triangle and a point light just in front of its middle: each
    vertex sees the light at a grazing angle, so Gouraud (which matches Mesa exactly) cannot
    show the highlight that Phong puts in the interior, under the light."""
    eye = np.array([(-1.6, -1.4, -3.0), (1.6, -1.4, -3.0), (0.0, 1.8, -3.0)])
    normals = np.tile((0.0, 0.0, 1.0), (3, 1))
    light = [RefLight((0.0, -0.3, -2.7, 1.0), diffuse=(0.3, 0.3, 0.3), specular=(1, 1, 1))]
    mat = RefMaterial(diffuse=(0.3, 0.3, 0.8), specular=(1.0, 1.0, 1.0), shininess=60.0)

    def scene(shade):
        def draw(gl):
            _setup(gl, light, shade=shade, local_viewer=True)
            mat.gl(gl, gl.GL_FRONT)
            _triangle(gl, eye, normals)

        return draw

    phong = diff96.glemu_frame(scene(GL_PHONG_WIN))
    gouraud = diff96.compare(scene(0x1D01))  # GL_SMOOTH, on Mesa too
    gouraud.assert_close(max_pixels=0, min_drawn=3000)
    vals, mask = raster_interpolate(clip_coords(eye), np.hstack([eye, normals]), SIZE, SIZE)
    ref = ref_lighting(vals[..., :3], normals[0], mat, light, (0.2, 0.2, 0.2), local_viewer=True)
    _check_against_reference(phong, ref, mask)
    p = phong[..., :3].astype(int).sum(-1)
    g = gouraud.actual[..., :3].astype(int).sum(-1)
    assert p[mask].max() >= 700 and g[mask].max() <= 300, (p[mask].max(), g[mask].max())
    # the highlight peaks where n.h = 1: on the eye's line to the light's mirror image
    # (0, -0.3, -3.3), which meets the plane z = -3 at y = -0.2727: window (48, 39.3)
    y, x = np.unravel_index(np.argmax(np.where(mask, p, 0)), p.shape)
    assert abs(x + 0.5 - 48.0) <= 1.0 and abs((SIZE - 1 - y) + 0.5 - 39.3) <= 1.0, (x, y)


BACK = RefMaterial(ambient=(0.3, 0.1, 0.1), diffuse=(0.9, 0.3, 0.2), specular=(0.2, 0.9, 0.2),
                   emission=(0.0, 0.0, 0.15), shininess=8.0)


@pytest.mark.parametrize("name", ["directional", "point-attenuated", "spot"])
def test_phong_two_sided(diff96, name):
    """A back-facing triangle under two-sided lighting: the back material and the reversed
    normal, per fragment (the front material must not show)."""
    lights = LIGHTS[name]
    eye = EYE[[0, 2, 1]]  # clockwise: a back face
    normals = -NORMALS[[0, 2, 1]]  # pointing away from the viewer; reversed they face it

    def scene(gl):
        _setup(gl, lights, two_side=True)
        MATERIAL.gl(gl, gl.GL_FRONT)
        BACK.gl(gl, gl.GL_BACK)
        _triangle(gl, eye, normals)

    img = diff96.glemu_frame(scene)
    vals, mask = raster_interpolate(clip_coords(eye), np.hstack([eye, normals]), SIZE, SIZE)
    ref = ref_lighting(vals[..., :3], -normalize(vals[..., 3:]), BACK, lights, MODEL_AMBIENT)
    _check_against_reference(img, ref, mask)
    # one-sided: the same face is lit with the front material and the unreversed normal
    one = diff96.glemu_frame(lambda gl: (_setup(gl, lights), MATERIAL.gl(gl, gl.GL_FRONT),
                                         BACK.gl(gl, gl.GL_BACK), _triangle(gl, eye, normals)))
    ref1 = ref_lighting(vals[..., :3], normalize(vals[..., 3:]), MATERIAL, lights, MODEL_AMBIENT)
    _check_against_reference(one, ref1, mask)


_PV_DIFFUSE = np.array([(1.0, 0.2, 0.1), (0.1, 0.9, 0.2), (0.2, 0.3, 1.0)])
_PV_SPECULAR = np.array([(0.9, 0.9, 0.9), (0.2, 0.2, 0.2), (0.6, 0.6, 0.1)])
_PV_SHININESS = np.array([10.0, 60.0, 30.0])


@pytest.mark.parametrize("two_side", [False, True], ids=["one-sided", "two-sided"])
def test_phong_per_vertex_material(diff96, two_side):
    """glMaterial between glBegin and glEnd under Phong: the materials are interpolated like
    the other attributes and light each fragment."""
    lights = LIGHTS["point-attenuated"]
    face = "GL_FRONT_AND_BACK" if two_side else "GL_FRONT"

    def per_vertex(gl, k):
        f = getattr(gl, face)
        gl.glMaterialfv(f, gl.GL_DIFFUSE, (*_PV_DIFFUSE[k], 1.0))
        gl.glMaterialfv(f, gl.GL_SPECULAR, (*_PV_SPECULAR[k], 1.0))
        gl.glMaterialf(f, gl.GL_SHININESS, float(_PV_SHININESS[k]))

    def scene(gl):
        _setup(gl, lights, two_side=two_side)
        _triangle(gl, per_vertex=per_vertex)

    img = diff96.glemu_frame(scene)
    attrs = np.hstack([EYE, NORMALS, _PV_DIFFUSE, _PV_SPECULAR, _PV_SHININESS[:, None]])
    vals, mask = raster_interpolate(clip_coords(EYE), attrs, SIZE, SIZE)
    mat = RefMaterial(diffuse=vals[..., 6:9], specular=vals[..., 9:12], shininess=vals[..., 12])
    ref = ref_lighting(vals[..., :3], normalize(vals[..., 3:6]), mat, lights, MODEL_AMBIENT)
    _check_against_reference(img, ref, mask)
    # the uniform material would give another picture
    plain = ref_lighting(vals[..., :3], normalize(vals[..., 3:6]), RefMaterial(), lights,
                         MODEL_AMBIENT)
    assert (np.abs(plain - ref)[mask] * 255 > 3).any(-1).sum() > 1000


def test_phong_back_per_vertex_material(diff96):
    lights = LIGHTS["directional"]
    eye, normals = EYE[[0, 2, 1]], -NORMALS[[0, 2, 1]]
    diffuse = _PV_DIFFUSE[[0, 2, 1]]

    def per_vertex(gl, k):
        gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (*diffuse[k], 1.0))

    def scene(gl):
        _setup(gl, lights, two_side=True)
        _triangle(gl, eye, normals, per_vertex)

    img = diff96.glemu_frame(scene)
    vals, mask = raster_interpolate(clip_coords(eye), np.hstack([eye, normals, diffuse]), SIZE,
                                    SIZE)
    mat = RefMaterial(ambient=vals[..., 6:9], diffuse=vals[..., 6:9])
    ref = ref_lighting(vals[..., :3], -normalize(vals[..., 3:6]), mat, lights, MODEL_AMBIENT)
    _check_against_reference(img, ref, mask)


def test_phong_color_material(diff96):
    """GL_COLOR_MATERIAL under Phong: the interpolated vertex colour replaces the tracked
    material parameter per fragment."""
    lights = LIGHTS["point"]
    colours = np.array([(0.9, 0.1, 0.1), (0.1, 0.9, 0.1), (0.1, 0.1, 0.9)])

    def scene(gl):
        _setup(gl, lights)
        MATERIAL.gl(gl, gl.GL_FRONT)
        gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        _triangle(gl, per_vertex=lambda gl, k: gl.glColor3f(*colours[k]))

    img = diff96.glemu_frame(scene)
    vals, mask = raster_interpolate(clip_coords(EYE), np.hstack([EYE, NORMALS, colours]),
                                    SIZE, SIZE)
    mat = RefMaterial(MATERIAL.ambient, vals[..., 6:9], MATERIAL.specular, MATERIAL.emission,
                      MATERIAL.shininess)
    ref = ref_lighting(vals[..., :3], normalize(vals[..., 3:6]), mat, lights, MODEL_AMBIENT)
    _check_against_reference(img, ref, mask)


def test_phong_without_lighting_is_smooth_shading(diff96):
    """GL_PHONG_WIN changes only how lighting is evaluated: unlit, colours interpolate as under
    GL_SMOOTH (compared with Mesa's GL_SMOOTH frame)."""

    def scene(shade):
        def draw(gl):
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glFrustum(-HALF, HALF, -HALF, HALF, NEAR, FAR)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glShadeModel(shade)
            _triangle(gl, per_vertex=lambda gl, k: gl.glColor3f(*_PV_DIFFUSE[k]))

        return draw

    Comparison(diff96.mesa_frame(scene(0x1D01)), diff96.glemu_frame(scene(GL_PHONG_WIN))
               ).assert_close(max_pixels=0, min_drawn=3000)


def test_phong_lit_lines_and_points(diff96):
    """Lines and points are lit per fragment too; a point is one fragment position, so its
    colour is the equation at the point's (interpolated = vertex) position and normal."""
    lights = LIGHTS["point"]
    pts = np.array([(-0.81, -0.49, -2.0), (0.31, 0.23, -2.5), (0.53, -0.71, -2.2)])
    nrm = np.array([(0.0, 0.0, 1.0), (0.5, 0.2, 1.0), (-0.4, 0.3, 1.0)])

    def scene(gl):
        _setup(gl, lights)
        MATERIAL.gl(gl, gl.GL_FRONT)
        gl.glPointSize(1.0)
        gl.glBegin(gl.GL_POINTS)
        for p, n in zip(pts, nrm):
            gl.glNormal3f(*n)
            gl.glVertex3f(*p)
        gl.glEnd()

    img = diff96.glemu_frame(scene)
    clip = clip_coords(pts)
    win = (clip[:, :2] / clip[:, 3:] + 1.0) * SIZE / 2.0
    for (x, y), p, n in zip(win, pts, nrm):
        # the fragment's position is the pixel centre; the varyings are the vertex's
        ref = ref_lighting(p, normalize(n), MATERIAL, lights, MODEL_AMBIENT)
        got = img[SIZE - 1 - int(y), int(x), :3].astype(float)
        assert np.abs(got - 255 * ref).max() <= TOLERANCE, (got, 255 * ref)


@pytest.mark.parametrize("two_side", [False, True], ids=["one-sided", "two-sided"])
def test_phong_per_vertex_material_polygon_mode_line(diff96, two_side):
    """Through the polygon-mode geometry stage (glPolygonMode GL_LINE) the interpolated
    materials must survive: where the outline covers a pixel the filled triangle covers too,
    the two frames agree within 1 level (the colour changes at most 3 levels per pixel here, and
    both sample the same interpolated attributes at the pixel centre)."""
    lights = LIGHTS["point-attenuated"]

    def per_vertex(gl, k):
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (*_PV_DIFFUSE[k], 1.0))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, float(_PV_SHININESS[k]))

    def scene(mode, pv=per_vertex):
        def draw(gl):
            _setup(gl, lights, two_side=two_side)
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, mode)
            _triangle(gl, per_vertex=pv)

        return draw

    fill = diff96.glemu_frame(scene(0x1B02))  # GL_FILL
    line = diff96.glemu_frame(scene(0x1B01))  # GL_LINE
    both = line.any(-1) & fill.any(-1)
    assert both.sum() > 80
    assert np.abs(fill.astype(int) - line.astype(int)).max(-1)[both].max() <= 1
    plain = diff96.glemu_frame(scene(0x1B01, pv=None))
    assert (np.abs(plain.astype(int) - line.astype(int)).max(-1)[both] > 3).sum() > 40
