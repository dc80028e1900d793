"""Coordinate transformation state (GL 2.1 specification, section 2.11 and 2.12).

Plain data: the three matrix stacks, the viewport, the depth range, normal rescaling and the user
clip planes.  Matrices are ``glm.mat4`` (column-major, as GL stores them).
"""
from __future__ import annotations

from dataclasses import dataclass, field

from glemu._glm import glm

from glemu.state.serial import next_serial
from glemu.state.texture import MAX_TEXTURE_UNITS

# Mesa's stack depths (src/mesa/main/config.h); the GL minimums are 32 / 2 / 2.
MAX_MODELVIEW_STACK_DEPTH = 32
MAX_PROJECTION_STACK_DEPTH = 32
MAX_TEXTURE_STACK_DEPTH = 10
MAX_CLIP_PLANES = 8


class StackError(Exception):
    """Raised by :class:`MatrixStack` for GL_STACK_OVERFLOW (``overflow``) or underflow."""

    def __init__(self, overflow: bool) -> None:
        self.overflow = overflow
        super().__init__("overflow" if overflow else "underflow")


class MatrixStack:
    """One matrix stack (section 2.11.2): ``top`` is the current matrix."""

    __slots__ = ("_stack", "max_depth", "serial")

    def __init__(self, max_depth: int) -> None:
        self._stack = [glm.mat4(1.0)]
        self.max_depth = max_depth
        self.serial = 0

    @property
    def top(self) -> glm.mat4:
        return self._stack[-1]

    @top.setter
    def top(self, m: glm.mat4) -> None:
        self._stack[-1] = m
        self.serial = next_serial()

    @property
    def depth(self) -> int:
        return len(self._stack)

    def push(self) -> None:
        if len(self._stack) >= self.max_depth:
            raise StackError(True)
        self._stack.append(glm.mat4(self._stack[-1]))

    def pop(self) -> None:
        if len(self._stack) <= 1:
            raise StackError(False)
        self._stack.pop()
        self.serial = next_serial()

    def load(self, m: glm.mat4) -> None:
        self._stack[-1] = glm.mat4(m)
        self.serial = next_serial()

    def mult(self, m: glm.mat4) -> None:
        """C = C · M (the new matrix post-multiplies the current one)."""
        self._stack[-1] = self._stack[-1] * m
        self.serial = next_serial()

    def translate(self, x: float, y: float, z: float) -> None:
        """C = C · T(x, y, z) (section 2.11.2), computed as Mesa's _math_matrix_translate does:
        only the last column changes, C[3] = C[0] x + C[1] y + C[2] z + C[3] - the same float
        operations, in the same order, as the full product."""
        self._stack[-1] = glm.translate(self._stack[-1], glm.vec3(x, y, z))
        self.serial = next_serial()

    def scale(self, x: float, y: float, z: float) -> None:
        """C = C · S(x, y, z): the first three columns scaled (Mesa's _math_matrix_scale)."""
        self._stack[-1] = glm.scale(self._stack[-1], glm.vec3(x, y, z))
        self.serial = next_serial()


@dataclass
class TransformState:
    """GL_TRANSFORM_BIT and GL_VIEWPORT_BIT state, plus the matrix stacks."""

    modelview: MatrixStack = field(default_factory=lambda: MatrixStack(MAX_MODELVIEW_STACK_DEPTH))
    projection: MatrixStack = field(
        default_factory=lambda: MatrixStack(MAX_PROJECTION_STACK_DEPTH))
    #: one texture matrix stack per texture unit (section 2.11.2), each GL_MAX_TEXTURE_STACK_DEPTH
    #: deep
    texture_stacks: list[MatrixStack] = field(default_factory=lambda: [
        MatrixStack(MAX_TEXTURE_STACK_DEPTH) for _ in range(MAX_TEXTURE_UNITS)])
    matrix_mode: int = 0x1700  # GL_MODELVIEW
    viewport: tuple[int, int, int, int] = (0, 0, 0, 0)
    depth_range: tuple[float, float] = (0.0, 1.0)
    normalize: bool = False
    rescale_normal: bool = False
    #: Eye-space clip plane coefficients (transformed by the inverse modelview at glClipPlane).
    clip_planes: list[tuple[float, float, float, float]] = field(
        default_factory=lambda: [(0.0, 0.0, 0.0, 0.0)] * MAX_CLIP_PLANES)
    clip_enabled: list[bool] = field(default_factory=lambda: [False] * MAX_CLIP_PLANES)
    #: Bumped when a clip plane changes.
    clip_serial: int = 0

    @property
    def texture(self) -> MatrixStack:
        """Texture unit 0's stack."""
        return self.texture_stacks[0]

    def current_stack(self, active_unit: int = 0) -> MatrixStack:
        """The stack glMatrixMode selects; GL_TEXTURE: the active texture unit's."""
        mode = self.matrix_mode
        if mode == 0x1700:
            return self.modelview
        if mode == 0x1701:
            return self.projection
        return self.texture_stacks[active_unit]
