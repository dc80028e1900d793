"""Lighting state (GL 2.1 specification, section 2.14): lights, materials, the light model.

Values a draw needs that can be computed once, when glLight is called (eye-space position,
normalized spot direction, cos(cutoff), the half vector for a distant viewer), are kept here as
derived fields, marked as such, so that no per-vertex or per-draw work recomputes them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

Vec4 = tuple[float, float, float, float]
MAX_LIGHTS = 8

GL_FRONT, GL_BACK, GL_FRONT_AND_BACK = 0x0404, 0x0405, 0x0408
GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR = 0x1200, 0x1201, 0x1202
GL_EMISSION, GL_AMBIENT_AND_DIFFUSE = 0x1600, 0x1602


@dataclass
class Light:
    """One light source, its parameters as Table 2.10 of the specification defines them."""

    ambient: Vec4 = (0.0, 0.0, 0.0, 1.0)
    diffuse: Vec4 = (0.0, 0.0, 0.0, 1.0)
    specular: Vec4 = (0.0, 0.0, 0.0, 1.0)
    #: Eye-space position (the object position times the modelview at the time of glLight).
    position: Vec4 = (0.0, 0.0, 1.0, 0.0)
    #: Eye-space spot direction (upper 3x3 of the modelview at the time of glLight).
    spot_direction: tuple[float, float, float] = (0.0, 0.0, -1.0)
    spot_exponent: float = 0.0
    spot_cutoff: float = 180.0
    constant_attenuation: float = 1.0
    linear_attenuation: float = 0.0
    quadratic_attenuation: float = 0.0
    enabled: bool = False

    # -- derived ----------------------------------------------------------------------------
    @property
    def directional(self) -> bool:
        return self.position[3] == 0.0

    @property
    def is_spot(self) -> bool:
        return self.spot_cutoff != 180.0

    @property
    def attenuated(self) -> bool:
        """Whether attenuation can differ from 1 (it never applies to directional lights)."""
        return not self.directional and (
            self.constant_attenuation != 1.0
            or self.linear_attenuation != 0.0
            or self.quadratic_attenuation != 0.0
        )

    @property
    def cos_cutoff(self) -> float:
        return math.cos(math.radians(self.spot_cutoff)) if self.is_spot else -1.0

    @property
    def normalized_spot_direction(self) -> tuple[float, float, float]:
        x, y, z = self.spot_direction
        n = math.sqrt(x * x + y * y + z * z)
        return (x / n, y / n, z / n) if n > 0.0 else (0.0, 0.0, 0.0)

    def direction_to_light(self) -> tuple[float, float, float]:
        """VP_pli for a directional light: the normalized eye-space position vector."""
        x, y, z, _ = self.position
        n = math.sqrt(x * x + y * y + z * z)
        return (x / n, y / n, z / n) if n > 0.0 else (0.0, 0.0, 0.0)

    def infinite_half_vector(self) -> tuple[float, float, float]:
        """h = normalize(VP_pli + (0, 0, 1)) for a directional light and a distant viewer."""
        x, y, z = self.direction_to_light()
        z += 1.0
        n = math.sqrt(x * x + y * y + z * z)
        return (x / n, y / n, z / n) if n > 0.0 else (0.0, 0.0, 0.0)


def default_lights() -> list[Light]:
    lights = [Light() for _ in range(MAX_LIGHTS)]
    lights[0].diffuse = (1.0, 1.0, 1.0, 1.0)
    lights[0].specular = (1.0, 1.0, 1.0, 1.0)
    return lights


#: 0.2 and 0.8 as GL holds them, in single precision (what glGetMaterialiv maps to integers).
_F02, _F08 = 0.20000000298023224, 0.800000011920929


@dataclass
class Material:
    """The material parameters of one face (Table 2.9)."""

    ambient: Vec4 = (_F02, _F02, _F02, 1.0)
    diffuse: Vec4 = (_F08, _F08, _F08, 1.0)
    specular: Vec4 = (0.0, 0.0, 0.0, 1.0)
    emission: Vec4 = (0.0, 0.0, 0.0, 1.0)
    shininess: float = 0.0

    def copy(self) -> "Material":
        return Material(self.ambient, self.diffuse, self.specular, self.emission, self.shininess)


@dataclass
class LightingState:
    """GL_LIGHTING_BIT state."""

    enabled: bool = False
    lights: list[Light] = field(default_factory=default_lights)
    #: ``materials[0]`` is the front material, ``materials[1]`` the back.
    materials: list[Material] = field(default_factory=lambda: [Material(), Material()])
    model_ambient: Vec4 = (_F02, _F02, _F02, 1.0)
    local_viewer: bool = False
    two_side: bool = False
    separate_specular: bool = False
    #: glemu extension: mirror-vector (Phong) instead of half-vector (Blinn) specular.
    mirror_specular: bool = False
    shade_model: int = 0x1D01  # GL_SMOOTH
    color_material: bool = False
    color_material_face: int = GL_FRONT_AND_BACK
    color_material_mode: int = GL_AMBIENT_AND_DIFFUSE
    #: Bumped on every change of lights or light model (uniform upload tracking).
    serial: int = 0
    #: Bumped on every change of the materials.
    material_serial: int = 0

    def touch(self) -> None:
        self.serial += 1

    def color_material_targets(self) -> list[tuple[int, str]]:
        """(face index, attribute) pairs the current colour replaces while GL_COLOR_MATERIAL."""
        faces = {GL_FRONT: (0,), GL_BACK: (1,), GL_FRONT_AND_BACK: (0, 1)}[
            self.color_material_face]
        attrs = {
            GL_AMBIENT: ("ambient",),
            GL_DIFFUSE: ("diffuse",),
            GL_SPECULAR: ("specular",),
            GL_EMISSION: ("emission",),
            GL_AMBIENT_AND_DIFFUSE: ("ambient", "diffuse"),
        }[self.color_material_mode]
        return [(f, a) for f in faces for a in attrs]
