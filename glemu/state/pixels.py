"""Pixel storage and pixel rectangle state (GL 2.1 specification, sections 3.6.1, 3.6.4).

``PixelStoreState`` is client state (glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT));
``PixelState`` is the server state of GL_PIXEL_MODE_BIT (Table 6.17: zoom and the pixel
transfer modes); ``PixelMapState`` holds the ten pixel maps (Table 6.18), which belong to no
attribute group: glPushAttrib does not save them.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class PixelStoreState:
    """Table 6.33 (pixel storage modes) for unpacking and packing."""

    unpack_swap_bytes: bool = False
    unpack_lsb_first: bool = False
    unpack_row_length: int = 0
    unpack_skip_rows: int = 0
    unpack_skip_pixels: int = 0
    unpack_alignment: int = 4
    unpack_image_height: int = 0
    unpack_skip_images: int = 0
    pack_swap_bytes: bool = False
    pack_lsb_first: bool = False
    pack_row_length: int = 0
    pack_skip_rows: int = 0
    pack_skip_pixels: int = 0
    pack_alignment: int = 4
    pack_image_height: int = 0
    pack_skip_images: int = 0


@dataclass
class PixelState:
    """GL_PIXEL_MODE_BIT: glPixelZoom and the glPixelTransfer modes (section 3.6.3)."""

    zoom_x: float = 1.0
    zoom_y: float = 1.0
    scale: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)
    bias: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    map_color: bool = False
    map_stencil: bool = False
    index_shift: int = 0
    index_offset: int = 0
    depth_scale: float = 1.0
    depth_bias: float = 0.0


#: The pixel maps in enum order, GL_PIXEL_MAP_I_TO_I (0x0C70) .. GL_PIXEL_MAP_A_TO_A (0x0C79).
PIXEL_MAP_NAMES = ("I_TO_I", "S_TO_S", "I_TO_R", "I_TO_G", "I_TO_B", "I_TO_A",
                   "R_TO_R", "G_TO_G", "B_TO_B", "A_TO_A")


def _initial_maps() -> dict[str, np.ndarray]:
    return {n: np.zeros(1, dtype=np.float32) for n in PIXEL_MAP_NAMES}


@dataclass
class PixelMapState:
    """Table 6.18: each map's entries as float32 (initially one entry, 0.0).  Colour maps
    hold values in [0, 1]; the index maps hold index values (S_TO_S integral)."""

    maps: dict[str, np.ndarray] = field(default_factory=_initial_maps)
