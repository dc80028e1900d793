"""Vector parameters shorter than the command reads.

glLightfv, glMaterialfv, glLightModelfv, glFogfv, glTexEnvfv, glTexGenfv, glTexParameterfv and
glPointParameterfv read as many values as their parameter has (four for a colour or a plane,
three for a direction) from the caller's array, and PyOpenGL does not check the array's length
against the parameter.  A short Python sequence (a light position given as [x, y, z], a colour
without alpha - common in course code) is passed as a ctypes array whose unused bytes are zero,
so Mesa reads zeros past its end (measured: GL_POSITION [1, 2, 3] reads back (1, 2, 3, 0), a
directional light).  glemu pads such vectors with zeros the same way instead of failing.
"""
from __future__ import annotations


def padded(values, n: int) -> tuple:
    """The first ``n`` of ``values``, padded with zeros to ``n``."""
    v = tuple(values[:n])
    return v + (0.0,) * (n - len(v)) if len(v) < n else v
