"""Shared pieces of the lighting tests (tests/test_lighting_*.py): geometry issued through
immediate mode on whichever GL module a scene is handed, the usual view set-ups, and small
numpy helpers.

Geometry comes from glemu.shapes (bit-exact libGLU / freeglut), but is *issued* with
``gl.glBegin`` / ``gl.glNormal3f`` / ``gl.glVertex3f`` so that the very same calls reach Mesa and
glemu.
"""
from __future__ import annotations

from functools import cache

import numpy as np

from glemu.shapes import glut_shapes, quadrics


@cache
def sphere_prims(radius: float = 0.8, slices: int = 24, stacks: int = 16):
    return tuple(quadrics.sphere(radius, slices, stacks))


@cache
def cylinder_prims(radius: float = 0.5, height: float = 1.2, slices: int = 20, stacks: int = 3):
    """An open gluCylinder: from most angles its inside shows back faces."""
    return tuple(quadrics.cylinder(radius, radius, height, slices, stacks))


@cache
def torus_prims(inner: float = 0.25, outer: float = 0.6, sides: int = 12, rings: int = 20):
    return tuple(glut_shapes.solid_torus(inner, outer, sides, rings))


def issue(gl, prims, normals: bool = True) -> None:
    """Issue primitives through immediate mode on ``gl`` (OpenGL.GL or glemu.GL)."""
    for p in prims:
        pos = p.positions.tolist()
        nrm = p.normals.tolist() if (normals and p.normals is not None) else None
        gl.glBegin(p.mode)
        for k, v in enumerate(pos):
            if nrm is not None:
                gl.glNormal3f(*nrm[k])
            gl.glVertex3f(*v)
        gl.glEnd()


def ortho(gl, half: float = 1.0) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-half, half, -half, half, -10.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def perspective(gl, distance: float = 3.0) -> None:
    """A frustum looking down -z; the modelview moves the scene ``distance`` away."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -distance)


def lit(gl, *, lights=(0,), shininess: float = 20.0) -> None:
    """Lighting on, the given lights enabled, a specular material (both faces)."""
    gl.glEnable(gl.GL_LIGHTING)
    for i in lights:
        gl.glEnable(gl.GL_LIGHT0 + i)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, shininess)
    gl.glEnable(gl.GL_DEPTH_TEST)


def normalize(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


# --- a numpy evaluation of the lighting equation (GL 2.1 section 2.14.1) ---------------------
# Written from the specification independently of shaders/lighting.glsl, in float64.


class RefLight:
    """One light in eye space, as the equation sees it."""

    def __init__(self, position, diffuse=(1.0, 1.0, 1.0), specular=(1.0, 1.0, 1.0),
                 ambient=(0.0, 0.0, 0.0), spot_direction=(0.0, 0.0, -1.0),
                 spot_cutoff=180.0, spot_exponent=0.0, attenuation=(1.0, 0.0, 0.0)):
        self.position = np.asarray(position, dtype=np.float64)
        self.diffuse = np.asarray(diffuse, dtype=np.float64)[:3]
        self.specular = np.asarray(specular, dtype=np.float64)[:3]
        self.ambient = np.asarray(ambient, dtype=np.float64)[:3]
        self.spot_direction = normalize(np.asarray(spot_direction, dtype=np.float64))
        self.spot_cutoff = float(spot_cutoff)
        self.spot_exponent = float(spot_exponent)
        self.attenuation = attenuation

    def gl(self, gl, index: int) -> None:
        """Set this light on ``gl`` (under an identity modelview: the values are eye space)."""
        light = gl.GL_LIGHT0 + index
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_POSITION, tuple(self.position))
        gl.glLightfv(light, gl.GL_DIFFUSE, (*self.diffuse, 1.0))
        gl.glLightfv(light, gl.GL_SPECULAR, (*self.specular, 1.0))
        gl.glLightfv(light, gl.GL_AMBIENT, (*self.ambient, 1.0))
        gl.glLightfv(light, gl.GL_SPOT_DIRECTION, tuple(self.spot_direction))
        gl.glLightf(light, gl.GL_SPOT_CUTOFF, self.spot_cutoff)
        gl.glLightf(light, gl.GL_SPOT_EXPONENT, self.spot_exponent)
        for pname, k in zip((gl.GL_CONSTANT_ATTENUATION, gl.GL_LINEAR_ATTENUATION,
                             gl.GL_QUADRATIC_ATTENUATION), self.attenuation):
            gl.glLightf(light, pname, k)


class RefMaterial:
    def __init__(self, ambient=(0.2, 0.2, 0.2), diffuse=(0.8, 0.8, 0.8),
                 specular=(0.0, 0.0, 0.0), emission=(0.0, 0.0, 0.0), shininess=0.0):
        # Each may also be an array (..., 3) (shininess (...)): a per-pixel material.
        self.ambient = np.asarray(ambient, dtype=np.float64)[..., :3]
        self.diffuse = np.asarray(diffuse, dtype=np.float64)[..., :3]
        self.specular = np.asarray(specular, dtype=np.float64)[..., :3]
        self.emission = np.asarray(emission, dtype=np.float64)[..., :3]
        self.shininess = np.asarray(shininess, dtype=np.float64)

    def gl(self, gl, face) -> None:
        gl.glMaterialfv(face, gl.GL_AMBIENT, (*self.ambient, 1.0))
        gl.glMaterialfv(face, gl.GL_DIFFUSE, (*self.diffuse, 1.0))
        gl.glMaterialfv(face, gl.GL_SPECULAR, (*self.specular, 1.0))
        gl.glMaterialfv(face, gl.GL_EMISSION, (*self.emission, 1.0))
        gl.glMaterialf(face, gl.GL_SHININESS, float(self.shininess))


def _power(base: np.ndarray, exponent) -> np.ndarray:
    """base^exponent with x^0 = 1 (also 0^0) and 0 for base <= 0 otherwise."""
    exponent = np.asarray(exponent, dtype=np.float64)
    safe = np.where(base > 0.0, base, 1.0)
    return np.where(exponent == 0.0, 1.0, np.where(base > 0.0, safe ** exponent, 0.0))


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.sum(a * b, axis=-1)


def ref_lighting(P, N, m: RefMaterial, lights, model_ambient=(0.2, 0.2, 0.2),
                 local_viewer=False, separate_specular=False, reflection=False):
    """Colour (..., 3) in [0, 1] at eye-space points P (..., 3) with normals N (..., 3; used as
    given).  Section 2.14.1: c = e + a*a_cs + sum att*spot*(a*a_cl + (n.VP) d*d_cl
    + f (n.h)^s s*s_cl), f = 1 where n.VP > 0.  ``reflection``: the glemu extension's specular
    term (R.V, R = VP mirrored about n) instead of n.h.  The colour sum (section 3.9) is
    included: with separate specular the two colours are clamped separately, then added."""
    P = np.asarray(P, dtype=np.float64)
    N = np.asarray(N, dtype=np.float64)
    V = normalize(-P) if local_viewer else np.broadcast_to([0.0, 0.0, 1.0], P.shape)
    primary = m.emission + m.ambient * np.asarray(model_ambient, dtype=np.float64)[:3]
    primary = np.broadcast_to(primary, P.shape).copy()
    secondary = np.zeros(P.shape)
    for L in lights:
        if L.position[3] == 0.0:
            VP = np.broadcast_to(normalize(L.position[:3]), P.shape)
            att = np.ones(P.shape[:-1])
        else:
            d = L.position[:3] / L.position[3] - P
            dist = np.linalg.norm(d, axis=-1)
            VP = d / dist[..., None]
            k0, k1, k2 = L.attenuation
            att = 1.0 / (k0 + k1 * dist + k2 * dist * dist)
        if L.spot_cutoff != 180.0:
            c = _dot(-VP, L.spot_direction)
            att = att * np.where(c >= np.cos(np.radians(L.spot_cutoff)),
                                 _power(c, L.spot_exponent), 0.0)
        ndotl = _dot(N, VP)
        lit = ndotl > 0.0
        if reflection:
            R = 2.0 * ndotl[..., None] * N - VP
            s = _dot(R, V)
        else:
            s = _dot(N, normalize(VP + V))
        diffuse = np.maximum(ndotl, 0.0)[..., None] * m.diffuse * L.diffuse
        spec = np.where(lit, _power(s, m.shininess), 0.0)[..., None] * m.specular * L.specular
        primary += att[..., None] * (m.ambient * L.ambient + diffuse)
        if separate_specular:
            secondary += att[..., None] * spec
        else:
            primary += att[..., None] * spec
    return np.clip(np.clip(primary, 0.0, 1.0) + np.clip(secondary, 0.0, 1.0), 0.0, 1.0)


def raster_interpolate(clip: np.ndarray, attrs: np.ndarray, width: int, height: int,
                       margin: float = 1.0):
    """Perspective-correct interpolation of per-vertex ``attrs`` (3, k) of one triangle with
    clip coordinates ``clip`` (3, 4) at every pixel centre, as section 3.5.1 defines it.

    Returns (values (H, W, k) in read_pixels row order - top row first, mask (H, W) of the
    pixels whose centre lies inside the triangle by at least ``margin`` pixels)."""
    clip = np.asarray(clip, dtype=np.float64)
    w = clip[:, 3]
    ndc = clip[:, :2] / w[:, None]
    win = np.stack([(ndc[:, 0] + 1.0) * width / 2.0, (ndc[:, 1] + 1.0) * height / 2.0], 1)
    xs = np.arange(width) + 0.5
    ys = (height - 1 - np.arange(height)) + 0.5  # row 0 is the top row
    X, Y = np.meshgrid(xs, ys)
    (x0, y0), (x1, y1), (x2, y2) = win
    area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
    l0 = ((x1 - X) * (y2 - Y) - (x2 - X) * (y1 - Y)) / area
    l1 = ((x2 - X) * (y0 - Y) - (x0 - X) * (y2 - Y)) / area
    l2 = 1.0 - l0 - l1
    lam = np.stack([l0, l1, l2], -1)
    # distance of the pixel centre to each edge, in pixels: lambda_i * (2 area / |edge i|)
    edges = [np.hypot(x2 - x1, y2 - y1), np.hypot(x0 - x2, y0 - y2), np.hypot(x1 - x0, y1 - y0)]
    dist = lam * (abs(area) / np.asarray(edges))
    mask = (dist >= margin).all(-1)
    pw = lam / w
    pw = pw / pw.sum(-1, keepdims=True)
    values = pw @ np.asarray(attrs, dtype=np.float64)
    return values, mask
