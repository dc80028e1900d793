"""GLU's matrix helpers and coordinate projection (GLU 1.3 specification, sections 4.1 - 4.3),
with libGLU's arithmetic (SGI's libutil/project.c, as Mesa's libGLU 9.0 ships it).

The helpers build their matrix the way libGLU does - gluPerspective in double, gluLookAt in
GLfloat - and hand it to glemu's GL (glMultMatrixd / glMultMatrixf, glTranslated, glOrtho ...),
which converts to GLfloat and multiplies exactly as a glMultMatrix from the program would.  So
they compile into display lists, and their errors are the GL calls' errors.

gluProject / gluUnProject / gluUnProject4 are plain double arithmetic, in libGLU's order of
operations (so the results are bit-identical).  As in PyOpenGL, the matrices and the viewport
default to the current ones, the results come back as a tuple and a failed projection (w == 0
or a singular matrix) raises ValueError.
"""
from __future__ import annotations

import math

import numpy as np

from glemu import _enums as E
from glemu.GL import (
    glGetDoublev,
    glGetIntegerv,
    glMultMatrixd,
    glMultMatrixf,
    glOrtho,
    glScalef,
    glTranslated,
    glTranslatef,
)

__all__ = ["gluLookAt", "gluOrtho2D", "gluPerspective", "gluPickMatrix", "gluProject",
           "gluUnProject", "gluUnProject4"]

_PI = 3.14159265358979323846  # project.c's __glPi
_f32 = np.float32


def gluOrtho2D(left, right, bottom, top):
    """GLU 1.3, section 4.1: ``glOrtho(left, right, bottom, top, -1, 1)``."""
    glOrtho(left, right, bottom, top, -1.0, 1.0)


def gluPerspective(fovy, aspect, zNear, zFar):
    """GLU 1.3, section 4.1: a perspective projection, multiplied onto the current matrix.

    As libGLU does, nothing happens when ``zFar == zNear``, ``aspect == 0`` or
    ``sin(fovy / 2) == 0``.
    """
    fovy, aspect, zNear, zFar = float(fovy), float(aspect), float(zNear), float(zFar)
    radians = fovy / 2 * _PI / 180
    delta_z = zFar - zNear
    sine = math.sin(radians)
    if delta_z == 0 or sine == 0 or aspect == 0:
        return
    cotangent = math.cos(radians) / sine
    glMultMatrixd([cotangent / aspect, 0.0, 0.0, 0.0,
                   0.0, cotangent, 0.0, 0.0,
                   0.0, 0.0, -(zFar + zNear) / delta_z, -1.0,
                   0.0, 0.0, -2 * zNear * zFar / delta_z, 0.0])


def _normalize(v: list) -> list:
    """project.c's normalize(): in GLfloat, with a double square root; a zero vector stays."""
    r = _f32(math.sqrt(float(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])))
    if r == 0.0:
        return v
    return [v[0] / r, v[1] / r, v[2] / r]


def _cross(a: list, b: list) -> list:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def gluLookAt(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ):
    """GLU 1.3, section 4.1: a viewing transformation from the eye, centre and up vector.

    libGLU works in GLfloat here (the differences ``center - eye`` are rounded to float) and
    ends with ``glTranslated(-eye)``.
    """
    eye = [float(eyeX), float(eyeY), float(eyeZ)]
    forward = _normalize([_f32(float(c) - e) for c, e in zip((centerX, centerY, centerZ), eye)])
    up = [_f32(float(u)) for u in (upX, upY, upZ)]
    side = _normalize(_cross(forward, up))
    up = _cross(side, forward)
    glMultMatrixf([side[0], up[0], -forward[0], 0.0,
                   side[1], up[1], -forward[1], 0.0,
                   side[2], up[2], -forward[2], 0.0,
                   0.0, 0.0, 0.0, 1.0])
    glTranslated(-eye[0], -eye[1], -eye[2])


def _viewport(view) -> list[int]:
    if view is None:
        view = glGetIntegerv(E.GL_VIEWPORT)
    vp = [int(v) for v in np.asarray(view).reshape(-1)[:4]]
    if len(vp) != 4:
        raise ValueError(f"a viewport needs 4 values, got {len(vp)}")
    return vp


def gluPickMatrix(x, y, delX, delY, viewport=None):
    """GLU 1.3, section 4.2: restrict drawing to a ``delX`` x ``delY`` region centred on
    (``x``, ``y``) of ``viewport`` (PyOpenGL requires it; here it defaults to the current one).
    Nothing happens when ``delX`` or ``delY`` is not positive, as in libGLU."""
    x, y, delX, delY = float(x), float(y), float(delX), float(delY)
    if delX <= 0 or delY <= 0:
        return
    vp = _viewport(viewport)
    glTranslatef((vp[2] - 2 * (x - vp[0])) / delX, (vp[3] - 2 * (y - vp[1])) / delY, 0.0)
    glScalef(vp[2] / delX, vp[3] / delY, 1.0)


# --- projection (doubles, project.c's order of operations) ------------------------------------


def _matrix(m, pname) -> list[float]:
    """16 doubles in GL (column-major) memory order; the current matrix when ``m`` is None."""
    if m is None:
        m = glGetDoublev(pname)
    a = np.asarray(m, dtype=np.float64).reshape(-1)
    if a.size != 16:
        raise ValueError(f"a matrix needs 16 values, got {a.size}")
    return a.tolist()


def _mult_vec(m: list, v: list) -> list:
    """out[i] = v0 m[i] + v1 m[4+i] + v2 m[8+i] + v3 m[12+i] (__gluMultMatrixVecd)."""
    return [v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i]
            for i in range(4)]


def _mult_matrices(a: list, b: list) -> list:
    """r[4i+j] = sum_k a[4i+k] b[4k+j], summed in k order (__gluMultMatricesd)."""
    return [a[4 * i] * b[j] + a[4 * i + 1] * b[4 + j] + a[4 * i + 2] * b[8 + j]
            + a[4 * i + 3] * b[12 + j] for i in range(4) for j in range(4)]


def _cofactor(m: list, g: int, o: int) -> float:
    """Entry 4g+o of the adjugate: the signed 3x3 minor without column ``o`` and row ``g`` (in
    memory terms: without group o = m[4o..4o+3] and without offset g within each group).

    The minor is expanded along its first remaining offset, the groups in increasing order, each
    term a left-to-right product, summed left to right: the order of operations of libGLU's
    __gluInvertMatrixd (the cofactor inverse of Mesa bug #6748), so the result is the same
    double."""
    groups = [k for k in range(4) if k != o]
    r1, r2, r3 = (k for k in range(4) if k != g)
    sign = 1.0 if (g + o) % 2 == 0 else -1.0
    acc = None
    for n, a in enumerate(groups):
        b, c = (k for k in groups if k != a)
        s = sign if n % 2 == 0 else -sign
        for term_sign, (p, q) in ((s, (r2, r3)), (-s, (r3, r2))):
            t = m[4 * a + r1] * m[4 * b + p] * m[4 * c + q]
            if acc is None:
                acc = t if term_sign > 0 else -t
            elif term_sign > 0:
                acc = acc + t
            else:
                acc = acc - t
    return acc


def _invert(m: list) -> list | None:
    inv = [_cofactor(m, i // 4, i % 4) for i in range(16)]
    det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12]
    if det == 0:
        return None
    det = 1.0 / det
    return [v * det for v in inv]


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """GLU 1.3, section 4.3: object coordinates -> window coordinates ``(winX, winY, winZ)``.

    ``model`` / ``proj``: 16 values in GL order (e.g. glGetDoublev's 4x4 array), ``view``: the
    viewport; each defaults to the current one.  Raises ValueError when the clip w is 0.
    """
    m = _matrix(model, E.GL_MODELVIEW_MATRIX)
    p = _matrix(proj, E.GL_PROJECTION_MATRIX)
    vp = _viewport(view)
    v = _mult_vec(p, _mult_vec(m, [float(objX), float(objY), float(objZ), 1.0]))
    if v[3] == 0.0:
        raise ValueError("Projection failed!")
    x, y, z = v[0] / v[3], v[1] / v[3], v[2] / v[3]
    x, y, z = x * 0.5 + 0.5, y * 0.5 + 0.5, z * 0.5 + 0.5
    return x * vp[2] + vp[0], y * vp[3] + vp[1], z


def _unproject(win: list, clip_w: float, model, proj, view, near: float | None,
               far: float | None) -> list:
    final = _invert(_mult_matrices(_matrix(model, E.GL_MODELVIEW_MATRIX),
                                   _matrix(proj, E.GL_PROJECTION_MATRIX)))
    if final is None:
        raise ValueError("Projection failed!")
    vp = _viewport(view)
    x = (win[0] - vp[0]) / vp[2]
    y = (win[1] - vp[1]) / vp[3]
    z = win[2] if near is None else (win[2] - near) / (far - near)
    out = _mult_vec(final, [x * 2 - 1, y * 2 - 1, z * 2 - 1, clip_w])
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return out


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    """GLU 1.3, section 4.3: window coordinates -> object coordinates ``(objX, objY, objZ)``.

    Defaults and errors as :func:`gluProject` (also ValueError for a singular ``proj * model``).
    """
    out = _unproject([float(winX), float(winY), float(winZ)], 1.0, model, proj, view,
                     None, None)
    return out[0] / out[3], out[1] / out[3], out[2] / out[3]


def gluUnProject4(winX, winY, winZ, clipW, model=None, proj=None, view=None, near=0.0,
                  far=1.0):
    """GLU 1.3, section 4.3: :func:`gluUnProject` for a clip-space ``clipW`` and the depth range
    ``near`` .. ``far``; returns ``(objX, objY, objZ, objW)`` without the division by w."""
    out = _unproject([float(winX), float(winY), float(winZ)], float(clipW), model, proj, view,
                     float(near), float(far))
    return out[0], out[1], out[2], out[3]

