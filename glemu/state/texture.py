"""Texture state (GL 2.1 specification, section 3.8): texture objects and the texture units."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_MODULATE = 0x2702, 0x2601, 0x2901, 0x2100


@dataclass
class TextureObject:
    """A texture object's images and parameters (Table 6.17).  ``gpu`` is the renderer's copy."""

    name: int
    target: int = 0
    #: level -> (width, height, internal format, base format code, RGBA float32 or uint8 array)
    levels: dict[int, Any] = field(default_factory=dict)
    min_filter: int = GL_NEAREST_MIPMAP_LINEAR
    mag_filter: int = GL_LINEAR
    wrap_s: int = GL_REPEAT
    wrap_t: int = GL_REPEAT
    border_color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    generate_mipmap: bool = False
    priority: float = 1.0
    serial: int = 0
    gpu: Any = None
    gpu_serial: int = -1


@dataclass
class TextureUnit:
    """Per-unit state: the enables, the bound objects, the texture environment."""

    enabled_1d: bool = False
    enabled_2d: bool = False
    bound_1d: int = 0
    bound_2d: int = 0
    env_mode: int = GL_MODULATE
    env_color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    gen_enabled: tuple[bool, bool, bool, bool] = (False, False, False, False)


@dataclass
class TextureState:
    """GL_TEXTURE_BIT, for the texture units glemu emulates."""

    units: list[TextureUnit] = field(default_factory=lambda: [TextureUnit()])
    active: int = 0
