"""The current vertex attributes and raster position (GL 2.1 specification, sections 2.7, 2.13)."""
from __future__ import annotations

from dataclasses import dataclass

Vec4 = tuple[float, float, float, float]


@dataclass
class CurrentState:
    """GL_CURRENT_BIT: the current colour, normal, texture coordinates and raster position."""

    color: Vec4 = (1.0, 1.0, 1.0, 1.0)
    secondary_color: Vec4 = (0.0, 0.0, 0.0, 1.0)
    normal: tuple[float, float, float] = (0.0, 0.0, 1.0)
    texcoord: Vec4 = (0.0, 0.0, 0.0, 1.0)
    edge_flag: bool = True
    index: float = 1.0  # the colour index: kept, no effect in RGBA mode (section 2.7)
    raster_position: Vec4 = (0.0, 0.0, 0.0, 1.0)  # window coordinates
    raster_distance: float = 0.0
    raster_color: Vec4 = (1.0, 1.0, 1.0, 1.0)
    raster_texcoord: Vec4 = (0.0, 0.0, 0.0, 1.0)
    raster_valid: bool = True
