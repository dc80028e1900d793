"""The vertex layout every glemu draw uses.

One interleaved float32 array: position (4), normal (3), colour (4), texture coordinates (4).
Optional per-vertex materials (glMaterial between glBegin and glEnd, section 2.14.3) travel in a
second array: for the front then the back face, ambient, diffuse, specular, emission (4 each) and
shininess (1), 34 floats.
"""
from __future__ import annotations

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
