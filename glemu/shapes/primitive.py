"""The output type of the shape generators: one ``glBegin``/``glEnd`` (or one draw call) each.

A shape is a ``list[Primitive]`` in exactly the order the C library issues its primitives, with
the vertices in the order it issues them.  Where the C library sets a normal (or texture
coordinate) once for several vertices, the value is repeated for each vertex, so every row holds
the *current* normal / texture coordinate at the moment that vertex was issued.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from glemu._enums import (
    GL_LINE_LOOP,
    GL_LINE_STRIP,
    GL_LINES,
    GL_POINTS,
    GL_POLYGON,
    GL_QUAD_STRIP,
    GL_QUADS,
    GL_TRIANGLE_FAN,
    GL_TRIANGLE_STRIP,
    GL_TRIANGLES,
)

__all__ = [
    "GL_LINES",
    "GL_LINE_LOOP",
    "GL_LINE_STRIP",
    "GL_POINTS",
    "GL_POLYGON",
    "GL_QUADS",
    "GL_QUAD_STRIP",
    "GL_TRIANGLES",
    "GL_TRIANGLE_FAN",
    "GL_TRIANGLE_STRIP",
    "Primitive",
    "concat_vertex_count",
]


class Primitive(NamedTuple):
    """One primitive as the C library issues it.

    mode:       GL primitive enum (``GL_TRIANGLES`` = 4, ``GL_QUAD_STRIP`` = 8, ...).
    positions:  ``(N, 3)`` float32 object-space vertex positions.
    normals:    ``(N, 3)`` float32, the current normal at each vertex, or ``None`` when the
                library emits no normals (the caller's current normal applies).
    texcoords:  ``(N, 2)`` float32, the current texture coordinate at each vertex, or ``None``.
    """

    mode: int
    positions: np.ndarray
    normals: np.ndarray | None
    texcoords: np.ndarray | None

    @property
    def count(self) -> int:
        return int(self.positions.shape[0])


def _f32(a, cols: int) -> np.ndarray:
    out = np.ascontiguousarray(a, dtype=np.float32)
    return out.reshape(-1, cols)


def make_primitive(mode: int, positions, normals=None, texcoords=None) -> Primitive:
    """Build a Primitive, coercing the arrays to contiguous float32 of the right shape."""
    pos = _f32(positions, 3)
    nrm = None if normals is None else _f32(normals, 3)
    tex = None if texcoords is None else _f32(texcoords, 2)
    n = pos.shape[0]
    if nrm is not None and nrm.shape[0] != n:
        raise ValueError(f"normals has {nrm.shape[0]} rows, positions {n}")
    if tex is not None and tex.shape[0] != n:
        raise ValueError(f"texcoords has {tex.shape[0]} rows, positions {n}")
    return Primitive(int(mode), pos, nrm, tex)


def concat_vertex_count(shape: list[Primitive]) -> int:
    """Total number of vertices issued by a shape."""
    return sum(p.count for p in shape)
