"""libGLU's quadrics (gluSphere, gluCylinder, gluDisk, gluPartialDisk) as pure-numpy generators.

The output reproduces SGI's ``libutil/quad.c`` as shipped in Mesa's libGLU 9.0.x: the same
primitives, in the same order, with the same vertex order and the same float values.  To get the
same bits the arithmetic follows the C code's precision rules exactly:

* the caches (``sinCache`` ...) and most temporaries are ``GLfloat``; the angles are computed in
  double and *stored to a GLfloat* before ``sin``/``cos`` (double libm functions) see them;
* ``float op float`` is evaluated in float, ``float op double`` in double (then rounded where the
  C code stores to a ``GLfloat`` or passes it to ``glVertex3f``/``glNormal3f``/``glTexCoord2f``);
* ``sin``/``cos`` are taken from Python's ``math`` module, i.e. the same C library functions
  (glibc ``sin``/``cos``/``sincos`` give identical results) that libGLU calls.

Where quad.c reads a cache it never filled (GLU_FLAT normals with GLU_POINT or GLU_SILHOUETTE,
and the south-pole normal of a smooth untextured sphere with ``stacks > slices``) the C library
emits whatever happens to be on its stack.  There we emit the value the cache *would* hold had it
been filled (the smooth normals; 0 for the sphere's out-of-range slice index), and say so.

Constants: the GLU tokens are not in the GL registry (gl.xml); the values below are those of
the GLU 1.3 specification / ``<GL/glu.h>``.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from glemu._constant import Constant as _C
from glemu.shapes.primitive import (
    GL_LINE_STRIP,
    GL_POINTS,
    GL_QUAD_STRIP,
    GL_TRIANGLE_FAN,
    Primitive,
    make_primitive,
)

__all__ = [
    "GLU_FILL",
    "GLU_FLAT",
    "GLU_INSIDE",
    "GLU_INVALID_ENUM",
    "GLU_INVALID_VALUE",
    "GLU_LINE",
    "GLU_NONE",
    "GLU_OUTSIDE",
    "GLU_POINT",
    "GLU_SILHOUETTE",
    "GLU_SMOOTH",
    "QuadricError",
    "cylinder",
    "disk",
    "partial_disk",
    "sphere",
]

# --- GLU 1.3 tokens (glu.h) -------------------------------------------------------------------
# QuadricNormal
GLU_SMOOTH = _C("GLU_SMOOTH", 100000)
GLU_FLAT = _C("GLU_FLAT", 100001)
GLU_NONE = _C("GLU_NONE", 100002)
# QuadricDrawStyle
GLU_POINT = _C("GLU_POINT", 100010)
GLU_LINE = _C("GLU_LINE", 100011)
GLU_FILL = _C("GLU_FILL", 100012)
GLU_SILHOUETTE = _C("GLU_SILHOUETTE", 100013)
# QuadricOrientation
GLU_OUTSIDE = _C("GLU_OUTSIDE", 100020)
GLU_INSIDE = _C("GLU_INSIDE", 100021)
# ErrorCode
GLU_INVALID_ENUM = _C("GLU_INVALID_ENUM", 100900)
GLU_INVALID_VALUE = _C("GLU_INVALID_VALUE", 100901)

_DRAW_STYLES = (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE)
_NORMALS = (GLU_SMOOTH, GLU_FLAT, GLU_NONE)
_ORIENTATIONS = (GLU_OUTSIDE, GLU_INSIDE)

#: quad.c's CACHE_SIZE: slices (and, for the sphere, stacks) are clamped to CACHE_SIZE - 1.
CACHE_SIZE = 240
_PI = 3.14159265358979323846  # quad.c's PI, a double
_TWO_PI = 2 * _PI  # "2 * PI" folds to this exact double

_f32 = np.float32
_f64 = np.float64


class QuadricError(ValueError):
    """Raised where libGLU would report an error through the quadric's GLU_ERROR callback
    (and draw nothing).  ``glu_error`` holds the GLU error code."""

    def __init__(self, glu_error: int, message: str):
        super().__init__(message)
        self.glu_error = glu_error


def _check_style(draw_style, normals, orientation) -> None:
    if draw_style not in _DRAW_STYLES:
        raise QuadricError(GLU_INVALID_ENUM, f"bad draw_style {draw_style!r}")
    if normals not in _NORMALS:
        raise QuadricError(GLU_INVALID_ENUM, f"bad normals {normals!r}")
    if orientation not in _ORIENTATIONS:
        raise QuadricError(GLU_INVALID_ENUM, f"bad orientation {orientation!r}")


# --- float helpers ------------------------------------------------------------------------------


def _sincos(angles_f32: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Double sin/cos (C's libm, via ``math``) of float angles, returned as float64 arrays."""
    a = angles_f32.astype(_f64).tolist()
    return (np.array([math.sin(x) for x in a], dtype=_f64),
            np.array([math.cos(x) for x in a], dtype=_f64))


def _ratio(k: np.ndarray | int, n: int) -> np.ndarray:
    """``(float) k / n`` in C: an int converted to float, divided in float."""
    return _f32(k) / _f32(n)


def _one_minus_ratio(k, n: int) -> np.ndarray:
    """``1 - (float) k / n``, all in float."""
    return _f32(1.0) - _ratio(k, n)


def _stack3(x, y, z) -> np.ndarray:
    x, y, z = np.broadcast_arrays(*(np.asarray(v, dtype=_f32) for v in (x, y, z)))
    return np.stack([x, y, z], axis=-1)


def _stack2(s, t) -> np.ndarray:
    s, t = np.broadcast_arrays(np.asarray(s, dtype=_f32), np.asarray(t, dtype=_f32))
    return np.stack([s, t], axis=-1)


def _split(mode: int, pos: np.ndarray, nrm: np.ndarray | None, tex: np.ndarray | None
           ) -> list[Primitive]:
    """One Primitive per leading index of ``pos`` (shape (P, N, 3))."""
    out = []
    for k in range(pos.shape[0]):
        out.append(make_primitive(mode, pos[k],
                                  None if nrm is None else nrm[k],
                                  None if tex is None else tex[k]))
    return out


def _interleave(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(..., N, C) and (..., N, C) -> (..., 2N, C) as a0 b0 a1 b1 ..."""
    return np.stack([a, b], axis=-2).reshape(a.shape[:-2] + (2 * a.shape[-2], a.shape[-1]))


def _broadcast_rows(v: np.ndarray, shape: tuple) -> np.ndarray:
    return np.ascontiguousarray(np.broadcast_to(np.asarray(v, dtype=_f32), shape))


# --- gluCylinder --------------------------------------------------------------------------------


def cylinder(base: float, top: float, height: float, slices: int, stacks: int, *,
             draw_style: int = GLU_FILL, normals: int = GLU_SMOOTH, texture: bool = False,
             orientation: int = GLU_OUTSIDE,
             current_normal: Sequence[float] = (0.0, 0.0, 1.0)) -> list[Primitive]:
    """``gluCylinder(quad, base, top, height, slices, stacks)`` with the quadric's state given
    as keywords.  ``current_normal`` is accepted for symmetry with :func:`sphere` (the cylinder
    sets a normal before every vertex when it sets any)."""
    _check_style(draw_style, normals, orientation)
    base, top, height = float(base), float(top), float(height)
    slices, stacks = int(slices), int(stacks)
    if slices >= CACHE_SIZE:
        slices = CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        raise QuadricError(GLU_INVALID_VALUE, "gluCylinder: invalid value")

    delta_r = _f32(base - top)                                   # GLfloat deltaRadius
    length = _f32(math.sqrt(float(delta_r * delta_r) + height * height))
    if length == 0.0:
        raise QuadricError(GLU_INVALID_VALUE, "gluCylinder: zero length")
    z_normal = _f32(delta_r / length)                            # float / float
    xy_ratio = float(_f32(height / float(length)))               # double / float -> GLfloat

    outside = orientation == GLU_OUTSIDE
    sign = 1.0 if outside else -1.0
    i = np.arange(slices, dtype=_f64)
    s64, c64 = _sincos(((_TWO_PI * i) / slices).astype(_f32))
    sin_c = np.append(s64.astype(_f32), _f32(s64[0]))
    cos_c = np.append(c64.astype(_f32), _f32(c64[0]))
    # Cache2 (vertex normals); also used, as a stand-in, where quad.c reads it unfilled.
    sin2 = ((sign * xy_ratio) * s64).astype(_f32)
    cos2 = ((sign * xy_ratio) * c64).astype(_f32)
    sin2, cos2 = np.append(sin2, sin2[0]), np.append(cos2, cos2[0])
    # Cache3 (face normals), angles half a slice back.
    s64, c64 = _sincos(((_TWO_PI * (i - 0.5)) / slices).astype(_f32))
    sin3 = ((sign * xy_ratio) * s64).astype(_f32)
    cos3 = ((sign * xy_ratio) * c64).astype(_f32)
    sin3, cos3 = np.append(sin3, sin3[0]), np.append(cos3, cos3[0])

    # Per-stack values, j = 0 .. stacks.
    jj = np.arange(stacks + 1)
    z = ((jj.astype(_f64) * height) / stacks).astype(_f32)       # j * height / stacks
    t = _ratio(jj, stacks)                                       # (float) j / stacks
    r = (base - (delta_r * t).astype(_f64)).astype(_f32)         # base - deltaRadius * t
    ii = np.arange(slices + 1)
    s_tex = _one_minus_ratio(ii, slices)                         # 1 - (float) i / slices

    # ring[j, i] = (r_j sin_i, r_j cos_i, z_j)
    ring = _stack3(r[:, None] * sin_c[None, :], r[:, None] * cos_c[None, :], z[:, None])
    ring_tex = _stack2(s_tex[None, :], t[:, None])

    if normals == GLU_FLAT:
        line_n = _stack3(sin3, cos3, z_normal)
    elif normals == GLU_SMOOTH:
        line_n = _stack3(sin2, cos2, z_normal)
    else:
        line_n = None

    out: list[Primitive] = []
    if draw_style == GLU_FILL:
        lo, hi = ring[:-1], ring[1:]
        tlo, thi = ring_tex[:-1], ring_tex[1:]
        if outside:
            pos, tex = _interleave(lo, hi), _interleave(tlo, thi)
        else:
            pos, tex = _interleave(hi, lo), _interleave(thi, tlo)
        nrm = None
        if line_n is not None:
            nrm = _broadcast_rows(np.repeat(line_n, 2, axis=0), pos.shape)
        out = _split(GL_QUAD_STRIP, pos, nrm, tex if texture else None)
    elif draw_style == GLU_POINT:
        # column i: vertices j = 0..stacks; normal (sinCache2, cosCache2, zNormal) per column
        pos = ring[:, :slices].transpose(1, 0, 2).reshape(-1, 3)
        tex = ring_tex[:, :slices].transpose(1, 0, 2).reshape(-1, 2)
        nrm = None
        if normals != GLU_NONE:
            nrm = np.repeat(_stack3(sin2[:slices], cos2[:slices], z_normal), stacks + 1, axis=0)
        out = [make_primitive(GL_POINTS, pos, nrm, tex if texture else None)]
    else:  # GLU_LINE (inner circles, then the silhouette) / GLU_SILHOUETTE
        circles = list(range(1, stacks)) if draw_style == GLU_LINE else []
        circles += [0, stacks]
        for j in circles:
            nrm = None if line_n is None else line_n
            out.append(make_primitive(GL_LINE_STRIP, ring[j], nrm,
                                      ring_tex[j] if texture else None))
        for k in range(slices):
            nrm = None
            if normals != GLU_NONE:
                nrm = _broadcast_rows(np.array([sin2[k], cos2[k], 0.0], dtype=_f32),
                                      (stacks + 1, 3))
            out.append(make_primitive(GL_LINE_STRIP, ring[:, k], nrm,
                                      ring_tex[:, k] if texture else None))
    return out


# --- gluDisk / gluPartialDisk -------------------------------------------------------------------


def disk(inner: float, outer: float, slices: int, loops: int, *,
         draw_style: int = GLU_FILL, normals: int = GLU_SMOOTH, texture: bool = False,
         orientation: int = GLU_OUTSIDE,
         current_normal: Sequence[float] = (0.0, 0.0, 1.0)) -> list[Primitive]:
    """``gluDisk(quad, inner, outer, slices, loops)`` = a partial disk from 0 sweeping 360."""
    return partial_disk(inner, outer, slices, loops, 0.0, 360.0, draw_style=draw_style,
                        normals=normals, texture=texture, orientation=orientation,
                        current_normal=current_normal)


def partial_disk(inner: float, outer: float, slices: int, loops: int, start: float,
                 sweep: float, *, draw_style: int = GLU_FILL, normals: int = GLU_SMOOTH,
                 texture: bool = False, orientation: int = GLU_OUTSIDE,
                 current_normal: Sequence[float] = (0.0, 0.0, 1.0)) -> list[Primitive]:
    """``gluPartialDisk(quad, inner, outer, slices, loops, start, sweep)`` (angles in degrees,
    clockwise from +y).  The disk sets one normal, (0, 0, +-1), for all its vertices."""
    _check_style(draw_style, normals, orientation)
    inner, outer, start, sweep = float(inner), float(outer), float(start), float(sweep)
    slices, loops = int(slices), int(loops)
    if slices >= CACHE_SIZE:
        slices = CACHE_SIZE - 1
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        raise QuadricError(GLU_INVALID_VALUE, "gluPartialDisk: invalid value")

    if sweep < -360.0:
        sweep = 360.0  # sic: quad.c maps sweeps below -360 to +360
    sweep = min(sweep, 360.0)
    if sweep < 0:
        start += sweep
        sweep = -sweep
    full = sweep == 360.0
    slices2 = slices if full else slices + 1

    delta_r = _f32(outer - inner)
    angle_offset = float(_f32(start / 180.0 * _PI))
    i = np.arange(slices + 1, dtype=_f64)
    s64, c64 = _sincos((angle_offset + (((_PI * sweep) / 180.0) * i) / slices).astype(_f32))
    sin_c, cos_c = s64.astype(_f32), c64.astype(_f32)
    if full:
        sin_c[slices], cos_c[slices] = sin_c[0], cos_c[0]

    outside = orientation == GLU_OUTSIDE
    nz = 1.0 if outside else -1.0

    jj = np.arange(loops + 1)
    r = (outer - (delta_r * _ratio(jj, loops)).astype(_f64)).astype(_f32)
    tex_r = ((r.astype(_f64) / outer) / 2).astype(_f32)      # radiusLow / outerRadius / 2

    # ring[j, i], and its texture coordinates texLow * sin + 0.5 (float product, double sum)
    ring = _stack3(r[:, None] * sin_c[None, :], r[:, None] * cos_c[None, :], 0.0)
    ring_tex = _stack2(((tex_r[:, None] * sin_c[None, :]).astype(_f64) + 0.5),
                       ((tex_r[:, None] * cos_c[None, :]).astype(_f64) + 0.5))

    def prim(mode, pos, tex):
        nrm = None
        if normals != GLU_NONE:
            nrm = _broadcast_rows(np.array([0.0, 0.0, nz], dtype=_f32), (len(pos), 3))
        return make_primitive(mode, pos, nrm, tex if texture else None)

    out: list[Primitive] = []
    if draw_style == GLU_FILL:
        if inner == 0.0:
            finish = loops - 1
            order = np.arange(slices, -1, -1) if outside else np.arange(slices + 1)
            j = loops - 1
            pos = np.concatenate([np.zeros((1, 3), _f32), ring[j, order]])
            tex = np.concatenate([np.full((1, 2), 0.5, _f32), ring_tex[j, order]])
            out.append(prim(GL_TRIANGLE_FAN, pos, tex))
        else:
            finish = loops
        for j in range(finish):
            a, b = (j, j + 1) if outside else (j + 1, j)
            pos = _interleave(ring[a], ring[b])
            tex = _interleave(ring_tex[a], ring_tex[b])
            out.append(prim(GL_QUAD_STRIP, pos, tex))
    elif draw_style == GLU_POINT:
        pos = ring[:, :slices2].transpose(1, 0, 2).reshape(-1, 3)
        tex = ring_tex[:, :slices2].transpose(1, 0, 2).reshape(-1, 2)
        out.append(prim(GL_POINTS, pos, tex))
    elif draw_style == GLU_LINE:
        if inner == outer:
            pos = _stack3((inner * sin_c.astype(_f64)), (inner * cos_c.astype(_f64)), 0.0)
            tex = _stack2((sin_c / _f32(2)).astype(_f64) + 0.5,
                          (cos_c / _f32(2)).astype(_f64) + 0.5)
            out.append(prim(GL_LINE_STRIP, pos, tex))
            return out
        for j in range(loops + 1):
            out.append(prim(GL_LINE_STRIP, ring[j], ring_tex[j]))
        for k in range(slices2):
            out.append(prim(GL_LINE_STRIP, ring[:, k], ring_tex[:, k]))
    else:  # GLU_SILHOUETTE
        if sweep < 360.0:
            for k in (0, slices):
                out.append(prim(GL_LINE_STRIP, ring[:, k], ring_tex[:, k]))
        for j in (0, loops):
            out.append(prim(GL_LINE_STRIP, ring[j], ring_tex[j]))
            if inner == outer:
                break
    return out


# --- gluSphere ----------------------------------------------------------------------------------


def sphere(radius: float, slices: int, stacks: int, *, draw_style: int = GLU_FILL,
           normals: int = GLU_SMOOTH, texture: bool = False, orientation: int = GLU_OUTSIDE,
           current_normal: Sequence[float] = (0.0, 0.0, 1.0)) -> list[Primitive]:
    """``gluSphere(quad, radius, slices, stacks)``.

    ``current_normal`` is the GL current normal when the call begins (GL's initial value is
    (0, 0, 1)).  With GLU_FLAT normals and GLU_FILL, quad.c issues a few vertices (the pole of
    the first fan, and the first vertex of some strips) without setting a normal, so they take
    whatever normal is current; it is tracked here exactly as GL would.
    """
    _check_style(draw_style, normals, orientation)
    radius = float(radius)
    slices, stacks = int(slices), int(stacks)
    if slices >= CACHE_SIZE:
        slices = CACHE_SIZE - 1
    if stacks >= CACHE_SIZE:
        stacks = CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or radius < 0.0:
        raise QuadricError(GLU_INVALID_VALUE, "gluSphere: invalid value")

    outside = orientation == GLU_OUTSIDE
    sign = 1.0 if outside else -1.0

    # "a" caches: around the z axis (slices); "b" caches: pole to pole (stacks).
    i = np.arange(slices, dtype=_f64)
    s64, c64 = _sincos(((_TWO_PI * i) / slices).astype(_f32))
    sin1a = np.append(s64.astype(_f32), _f32(s64[0]))
    cos1a = np.append(c64.astype(_f32), _f32(c64[0]))
    sin2a, cos2a = sin1a, cos1a
    j = np.arange(stacks + 1, dtype=_f64)
    s64, c64 = _sincos(((_PI * j) / stacks).astype(_f32))
    sin2b, cos2b = (sign * s64).astype(_f32), (sign * c64).astype(_f32)
    sin1b, cos1b = (radius * s64).astype(_f32), (radius * c64).astype(_f32)
    sin1b[0] = 0.0  # "Make sure it comes to a point"
    sin1b[stacks] = 0.0
    s64, c64 = _sincos(((_TWO_PI * (i - 0.5)) / slices).astype(_f32))
    sin3a = np.append(s64.astype(_f32), _f32(s64[0]))
    cos3a = np.append(c64.astype(_f32), _f32(c64[0]))
    s64, c64 = _sincos(((_PI * (j - 0.5)) / stacks).astype(_f32))
    sin3b, cos3b = (sign * s64).astype(_f32), (sign * c64).astype(_f32)

    ii = np.arange(slices + 1)
    s_tex = _one_minus_ratio(ii, slices)                       # 1 - (float) i / slices
    t_tex = _one_minus_ratio(np.arange(stacks + 1), stacks)    # 1 - (float) j / stacks
    # grid[j, i] = (sin1b_j sin1a_i, sin1b_j cos1a_i, cos1b_j)
    grid = _stack3(sin1b[:, None] * sin1a[None, :], sin1b[:, None] * cos1a[None, :],
                   cos1b[:, None])
    grid_tex = _stack2(s_tex[None, :], t_tex[:, None])

    def smooth_n(ja: np.ndarray, jb) -> np.ndarray:
        """(sin2a[i] * sin2b[jb], cos2a[i] * sin2b[jb], cos2b[jb]) for i in ja."""
        return _stack3(sin2a[ja] * sin2b[jb], cos2a[ja] * sin2b[jb], cos2b[jb])

    def flat_n(ja: np.ndarray, jb) -> np.ndarray:
        return _stack3(sin3a[ja] * sin3b[jb], cos3a[ja] * sin3b[jb], cos3b[jb])

    out: list[Primitive] = []
    cur = np.asarray(current_normal, dtype=_f32).reshape(3)   # GL's current normal

    if draw_style == GLU_FILL:
        if not texture:
            start, finish = 1, stacks - 1
            # North pole fan (j == 0 iteration).
            order = np.arange(slices, -1, -1) if outside else np.arange(slices + 1)
            pos = np.concatenate([[[0.0, 0.0, radius]], grid[1, order]]).astype(_f32)
            nrm = None
            if normals == GLU_SMOOTH:
                pole = smooth_n(np.array([0]), 0)
                nrm = np.concatenate([pole, smooth_n(order, 1)])
            elif normals == GLU_FLAT:
                if outside:  # the i == slices vertex sets no normal
                    rim = np.concatenate([cur[None], flat_n(order[1:] + 1, 1)])
                else:
                    rim = flat_n(order, 1)
                nrm = np.concatenate([cur[None], rim])
            if nrm is not None:
                cur = nrm[-1]
            out.append(make_primitive(GL_TRIANGLE_FAN, pos, nrm, None))

            # South pole fan (j == stacks-1 iteration).
            order = np.arange(slices + 1) if outside else np.arange(slices, -1, -1)
            pos = np.concatenate([[[0.0, 0.0, -radius]], grid[stacks - 1, order]]).astype(_f32)
            nrm = None
            if normals == GLU_SMOOTH:
                # quad.c indexes the slice cache with `stacks` here; past `slices` that entry
                # was never written (undefined in C) -- use 0 for it.
                k = stacks
                sa = sin2a[k] if k <= slices else _f32(0.0)
                ca = cos2a[k] if k <= slices else _f32(0.0)
                pole = _stack3(sa * sin2b[stacks], ca * sin2b[stacks], cos2b[stacks])[None]
                nrm = np.concatenate([pole, smooth_n(order, stacks - 1)])
            elif normals == GLU_FLAT:
                if outside:
                    rim = flat_n(order, stacks)
                else:
                    rim = np.concatenate([cur[None], flat_n(order[1:] + 1, stacks)])
                nrm = np.concatenate([cur[None], rim])
            if nrm is not None:
                cur = nrm[-1]
            out.append(make_primitive(GL_TRIANGLE_FAN, pos, nrm, None))
        else:
            start, finish = 0, stacks

        for jj in range(start, finish):
            # "A" vertex then "B" vertex for each i; OUTSIDE: A on ring j+1, B on ring j.
            ja, jb = (jj + 1, jj) if outside else (jj, jj + 1)
            pos = _interleave(grid[ja], grid[jb])
            tex = _interleave(grid_tex[ja], grid_tex[jb]) if texture else None
            nrm = None
            if normals == GLU_SMOOTH:
                nrm = _interleave(smooth_n(ii, ja), smooth_n(ii, jb))
            elif normals == GLU_FLAT:
                b = flat_n(ii, jj + 1)
                a = np.concatenate([cur[None], b[:-1]])  # A takes the previous normal
                nrm = _interleave(a, b)
                cur = nrm[-1]
            out.append(make_primitive(GL_QUAD_STRIP, pos, nrm, tex))
    elif draw_style == GLU_POINT:
        pos = grid[:, :slices].reshape(-1, 3)
        tex = grid_tex[:, :slices].reshape(-1, 2) if texture else None
        nrm = None
        if normals != GLU_NONE:  # GLU_FLAT reads the unfilled smooth caches in C
            nrm = _stack3(sin2a[None, :slices] * sin2b[:, None],
                          cos2a[None, :slices] * sin2b[:, None],
                          cos2b[:, None]).reshape(-1, 3)
        out.append(make_primitive(GL_POINTS, pos, nrm, tex))
    else:  # GLU_LINE and GLU_SILHOUETTE draw the same thing
        for jj in range(1, stacks):
            nrm = None
            if normals == GLU_FLAT:
                nrm = _stack3(sin3a * sin2b[jj], cos3a * sin2b[jj], cos2b[jj])
            elif normals == GLU_SMOOTH:
                nrm = smooth_n(ii, jj)
            out.append(make_primitive(GL_LINE_STRIP, grid[jj], nrm,
                                      grid_tex[jj] if texture else None))
        for k in range(slices):
            nrm = None
            if normals == GLU_FLAT:
                nrm = _stack3(sin2a[k] * sin3b, cos2a[k] * sin3b, cos3b)
            elif normals == GLU_SMOOTH:
                nrm = _stack3(sin2a[k] * sin2b, cos2a[k] * sin2b, cos2b)
            pos = _stack3(sin1a[k] * sin1b, cos1a[k] * sin1b, cos1b)
            out.append(make_primitive(GL_LINE_STRIP, pos, nrm,
                                      grid_tex[:, k] if texture else None))
    return out
