"""GLU quadrics (GLU 1.3 specification, section 6): gluNewQuadric & co. and gluSphere,
gluCylinder, gluDisk, gluPartialDisk.

The geometry is libGLU's, bit for bit (:mod:`glemu.shapes.quadrics`), built once per parameter
set and quadric state and drawn from GPU buffers (:mod:`glemu.geometry.shape_cache`).  As in
libGLU:

* the quadric's state calls validate their argument and report GLU_INVALID_ENUM through the
  quadric's GLU_ERROR callback, leaving the state unchanged; invalid sizes (slices < 2 ...)
  report GLU_INVALID_VALUE and draw nothing; without a callback errors are silent;
* the current normal and texture coordinates afterwards are the last ones the shape set, the
  current colour is untouched; vertices the C code issues without a normal (GLU_FLAT spheres)
  take the current normal;
* inside glBegin/glEnd the shape is GL_INVALID_OPERATION (libGLU's own glBegin would be), and
  inside glNewList it is compiled into the list.
"""
from __future__ import annotations

from typing import Callable

from glemu.geometry import display_lists as DL
from glemu.geometry import shape_cache
from glemu.GLU._constants import GLU_ERROR, GLU_INVALID_ENUM
from glemu.GLU._objects import live
from glemu.shapes import quadrics as Q

__all__ = ["GLUQuadric", "GLUquadric", "GLUquadricObj", "gluCylinder", "gluDeleteQuadric",
           "gluDisk", "gluNewQuadric", "gluPartialDisk", "gluQuadricCallback",
           "gluQuadricDrawStyle", "gluQuadricNormals", "gluQuadricOrientation",
           "gluQuadricTexture", "gluSphere"]


class GLUQuadric:
    """A quadric object: libGLU's defaults are GLU_SMOOTH normals, no texture coordinates,
    GLU_OUTSIDE orientation, GLU_FILL draw style and no error callback."""

    __slots__ = ("deleted", "draw_style", "error_callback", "normals", "orientation", "texture")

    def __init__(self) -> None:
        self.normals = Q.GLU_SMOOTH
        self.texture = False
        self.orientation = Q.GLU_OUTSIDE
        self.draw_style = Q.GLU_FILL
        self.error_callback: Callable[[int], object] | None = None
        self.deleted = False

    def __repr__(self) -> str:
        state = "deleted" if self.deleted else (
            f"normals={self.normals!r}, texture={self.texture}, "
            f"orientation={self.orientation!r}, draw_style={self.draw_style!r}")
        return f"<GLUQuadric {state}>"

    def error(self, code: int) -> None:
        """gluQuadricError: report ``code`` to the GLU_ERROR callback, if there is one."""
        if self.error_callback is not None:
            self.error_callback(int(code))


GLUquadric = GLUquadricObj = GLUQuadric


def _live(quad) -> GLUQuadric:
    return live(quad, GLUQuadric, "quadric", "gluNewQuadric", "gluDeleteQuadric")


def gluNewQuadric() -> GLUQuadric:
    """GLU 1.3, section 6.1: a new quadric object."""
    return GLUQuadric()


def gluDeleteQuadric(quad) -> None:
    """GLU 1.3, section 6.1: delete ``quad``; using it afterwards raises GLUError."""
    _live(quad).deleted = True


def gluQuadricCallback(quad, which=GLU_ERROR, function=None):
    """GLU 1.3, section 6.2: ``function(error_code)`` is called for the quadric's errors
    (GLU_ERROR is the only callback; ``None`` removes it).  Another ``which`` raises ValueError,
    as PyOpenGL does before libGLU sees it.  (PyOpenGL's own gluQuadricCallback cannot pass
    its quadric to libGLU at all - ctypes' ffi_prep_cif fails; glemu's works.)"""
    q = _live(quad)
    if int(which) != int(GLU_ERROR):
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    if function is not None and not callable(function):
        raise TypeError("the GLU_ERROR callback must be callable")
    q.error_callback = function
    return function


def _set(quad, attr: str, value, allowed: tuple) -> None:
    q = _live(quad)
    if int(value) not in allowed:
        q.error(GLU_INVALID_ENUM)
        return
    setattr(q, attr, next(a for a in allowed if a == int(value)))


def gluQuadricNormals(quad, normal) -> None:
    """GLU 1.3, section 6.3: GLU_NONE, GLU_FLAT or GLU_SMOOTH normals."""
    _set(quad, "normals", normal, (Q.GLU_SMOOTH, Q.GLU_FLAT, Q.GLU_NONE))


def gluQuadricOrientation(quad, orientation) -> None:
    """GLU 1.3, section 6.3: normals pointing GLU_OUTSIDE or GLU_INSIDE."""
    _set(quad, "orientation", orientation, (Q.GLU_OUTSIDE, Q.GLU_INSIDE))


def gluQuadricDrawStyle(quad, draw) -> None:
    """GLU 1.3, section 6.3: GLU_FILL, GLU_LINE, GLU_SILHOUETTE or GLU_POINT."""
    _set(quad, "draw_style", draw, (Q.GLU_POINT, Q.GLU_LINE, Q.GLU_FILL, Q.GLU_SILHOUETTE))


def gluQuadricTexture(quad, texture) -> None:
    """GLU 1.3, section 6.3: generate texture coordinates or not (a GLboolean: any value whose
    low byte is non-zero is true, as the C ``GLboolean`` conversion has it)."""
    _live(quad).texture = (int(texture) & 0xFF) != 0


def _draw(quad, name: str, generator, args: tuple) -> None:
    q = _live(quad)
    state = {"draw_style": q.draw_style, "normals": q.normals, "texture": q.texture,
             "orientation": q.orientation}
    key = (name, args, q.draw_style, q.normals, q.texture, q.orientation)

    def generate():
        # NaN current normal: vertices libGLU issues without a glNormal stay NaN, so they take
        # the current normal when drawn (see shape_cache).
        return generator(*args, **state, current_normal=DL.NAN3)

    try:
        shape_cache.draw(name, key, generate)
    except Q.QuadricError as exc:
        q.error(exc.glu_error)


def gluSphere(quad, radius, slices, stacks) -> None:
    """GLU 1.3, section 6.4: a sphere of ``radius`` about the origin, ``slices`` around the z
    axis and ``stacks`` along it."""
    _draw(quad, "gluSphere", Q.sphere, (float(radius), int(slices), int(stacks)))


def gluCylinder(quad, base, top, height, slices, stacks) -> None:
    """GLU 1.3, section 6.5: a cylinder (or cone) along z from radius ``base`` at z = 0 to
    ``top`` at z = ``height``."""
    _draw(quad, "gluCylinder", Q.cylinder,
          (float(base), float(top), float(height), int(slices), int(stacks)))


def gluDisk(quad, inner, outer, slices, loops) -> None:
    """GLU 1.3, section 6.6: a disk (annulus) in z = 0."""
    _draw(quad, "gluDisk", Q.disk, (float(inner), float(outer), int(slices), int(loops)))


def gluPartialDisk(quad, inner, outer, slices, loops, start, sweep) -> None:
    """GLU 1.3, section 6.7: the part of a disk from ``start`` degrees (clockwise from +y)
    sweeping ``sweep`` degrees."""
    _draw(quad, "gluPartialDisk", Q.partial_disk,
          (float(inner), float(outer), int(slices), int(loops), float(start), float(sweep)))
