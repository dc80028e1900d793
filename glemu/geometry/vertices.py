"""The vertex layout every glemu draw uses, and a batch of vertices ready to upload.

One interleaved float32 array: position (4), normal (3), colour (4), texture coordinates (4).
Optional per-vertex materials (glMaterial between glBegin and glEnd, section 2.14.3) travel in a
second array: for the front then the back face, ambient, diffuse, specular, emission (4 each) and
shininess (1), 34 floats.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

POS, NRM, COL, TEX = slice(0, 4), slice(4, 7), slice(7, 11), slice(11, 15)
STRIDE = 15
MATERIAL_STRIDE = 34
#: moderngl buffer format and attribute names of the interleaved layout.
FORMAT = "4f 3f 4f 4f"
ATTRIBUTES = ("in_position", "in_normal", "in_color", "in_texcoord")
MATERIAL_FORMAT = "4f 4f 4f 4f 1f 4f 4f 4f 4f 1f"
MATERIAL_ATTRIBUTES = (
    "in_mat_front_ambient", "in_mat_front_diffuse", "in_mat_front_specular",
    "in_mat_front_emission", "in_mat_front_shininess",
    "in_mat_back_ambient", "in_mat_back_diffuse", "in_mat_back_specular",
    "in_mat_back_emission", "in_mat_back_shininess",
)


@dataclass
class Batch:
    """Vertices and the base primitives (points, lines or triangles) drawn from them.

    ``edges`` (triangles only, optional): per triangle corner, whether the edge it starts is a
    boundary edge of the original GL polygon, for glPolygonMode(GL_LINE / GL_POINT).
    """

    base_mode: int
    vertices: np.ndarray  # (n, STRIDE) float32
    indices: np.ndarray  # int32
    materials: np.ndarray | None = None  # (n, MATERIAL_STRIDE) float32
    edges: np.ndarray | None = None  # (triangles, 3) bool
    #: True when the colours are all the same (GL_COLOR_MATERIAL can then be folded).
    meta: dict = field(default_factory=dict)


def empty_vertices(n: int, normal, color, texcoord) -> np.ndarray:
    """``n`` vertices whose attributes are the given current values."""
    v = np.empty((n, STRIDE), dtype=np.float32)
    v[:, POS] = (0.0, 0.0, 0.0, 1.0)
    v[:, NRM] = normal
    v[:, COL] = color
    v[:, TEX] = texcoord
    return v
