"""The vertex layout every glemu draw uses.

One interleaved float32 array: position (4), normal (3), colour (4), texture coordinates (4) of
set 0.  Geometry that carries coordinates of sets 1 .. 7 of its own (glMultiTexCoord between
glBegin and glEnd, a texture coordinate array of another set) uses the wide layout: four more
floats per set after those (WIDE_STRIDE); in the narrow layout the vertex stage reads sets
1 .. 7 as constant attributes, their current values (render/renderer.py).
Optional per-vertex materials (glMaterial between glBegin and glEnd, section 2.14.3) travel in a
second array: for the front then the back face, ambient, diffuse, specular, emission (4 each) and
shininess (1), 34 floats.
"""
from __future__ import annotations

POS, NRM, COL, TEX = slice(0, 4), slice(4, 7), slice(7, 11), slice(11, 15)
STRIDE = 15
#: the wide layout: sets 1 .. 7 follow set 0
WIDE_STRIDE = STRIDE + 4 * 7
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


def tex_columns(unit: int) -> slice:
    """The columns of texture coordinate set ``unit`` (1 .. 7) in the wide layout."""
    start = STRIDE + 4 * (unit - 1)
    return slice(start, start + 4)


def texcoord_attribute(unit: int) -> str:
    """The vertex stage's input of set ``unit`` (shaders/ff.vert)."""
    return "in_texcoord" if unit == 0 else f"in_texcoord{unit}"


#: moderngl format and attribute names of the wide layout.
WIDE_FORMAT = FORMAT + " 4f" * 7
WIDE_ATTRIBUTES = ATTRIBUTES + tuple(texcoord_attribute(u) for u in range(1, 8))
