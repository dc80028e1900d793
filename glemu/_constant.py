"""Named integer constants, like PyOpenGL's ``IntConstant``: an int whose repr is its GL name."""
from __future__ import annotations


class Constant(int):
    """An ``int`` that remembers the GL name it was defined under (for error messages)."""

    # No __slots__: CPython forbids non-empty __slots__ on int subclasses.

    def __new__(cls, name: str, value: int) -> "Constant":
        obj = super().__new__(cls, value)
        obj.name = name
        return obj

    def __repr__(self) -> str:
        return self.name

    __str__ = __repr__

    def __reduce__(self):
        return (Constant, (self.name, int(self)))
