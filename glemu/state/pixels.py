"""Pixel storage and pixel rectangle state (GL 2.1 specification, sections 3.6.1, 3.6.4).

``PixelStoreState`` is client state (glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT));
``PixelState`` is the server state of GL_PIXEL_MODE_BIT that glemu emulates (the zoom).
"""
from __future__ import annotations

from dataclasses import dataclass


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
    """GL_PIXEL_MODE_BIT, the part glemu emulates: glPixelZoom and the colour scale and bias
    of glPixelTransfer (section 3.6.4)."""

    zoom_x: float = 1.0
    zoom_y: float = 1.0
    scale: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)
    bias: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
