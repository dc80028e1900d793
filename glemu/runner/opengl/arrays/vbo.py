"""``OpenGL.arrays.vbo``: PyOpenGL's VBO helper on glemu's buffer objects (GL 2.1, section 2.9).

A bound ``VBO`` (or ``vbo + offset``) passed as the pointer of glVertexPointer & co. means an
offset into the bound buffer, as with PyOpenGL; both are ints for glemu's GL functions (a VBO
is offset 0).
"""
from __future__ import annotations

import numpy as np

from glemu import _enums as E


def _enum(value):
    return getattr(E, value) if isinstance(value, str) else value


class VBOOffset(int):
    """A byte offset into a VBO's buffer."""

    def __new__(cls, vbo: VBO, offset: int) -> VBOOffset:
        obj = super().__new__(cls, int(offset))
        obj.vbo = vbo
        return obj

    def __add__(self, other):
        return VBOOffset(self.vbo, int(self) + int(other))


class VBO(int):
    """``VBO(data, usage="GL_DYNAMIC_DRAW", target="GL_ARRAY_BUFFER", size=None)``."""

    def __new__(cls, data, usage="GL_DYNAMIC_DRAW", target="GL_ARRAY_BUFFER", size=None):
        return super().__new__(cls, 0)

    def __init__(self, data, usage="GL_DYNAMIC_DRAW", target="GL_ARRAY_BUFFER", size=None):
        self.usage, self.target = _enum(usage), _enum(target)
        self.buffers: list[int] = []
        self.data, self.size = None, None
        self.copied = False
        self.set_array(data, size)

    def __bool__(self) -> bool:
        return True

    def __repr__(self) -> str:
        return f"<VBO buffers={self.buffers} size={self.size}>"

    def __hash__(self) -> int:
        return id(self)

    def __eq__(self, other) -> bool:
        return other is self

    def set_array(self, data, size=None) -> None:
        self.data = np.ascontiguousarray(data)
        self.size = int(size) if size is not None else self.data.nbytes
        self.copied = False

    def create_buffers(self) -> list[int]:
        from glemu.GL import glGenBuffers

        if not self.buffers:
            self.buffers = [int(glGenBuffers(1))]
        return self.buffers

    def copy_data(self) -> None:
        from glemu.GL import glBufferData

        if not self.copied:
            glBufferData(self.target, self.size, self.data, self.usage)
            self.copied = True

    def bind(self) -> None:
        from glemu.GL import glBindBuffer

        self.create_buffers()
        glBindBuffer(self.target, self.buffers[0])
        self.copy_data()

    def unbind(self) -> None:
        from glemu.GL import glBindBuffer

        glBindBuffer(self.target, 0)

    def delete(self) -> None:
        from glemu.GL import glDeleteBuffers

        if self.buffers:
            glDeleteBuffers(len(self.buffers), self.buffers)
            self.buffers = []

    def __add__(self, other):
        return VBOOffset(self, int(other))

    def __enter__(self) -> VBO:
        self.bind()
        return self

    def __exit__(self, *exc) -> None:
        self.unbind()


__all__ = ["VBO", "VBOOffset"]
