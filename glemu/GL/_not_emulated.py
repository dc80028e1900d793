"""Every GL 1.0 - 2.1 command glemu does not emulate: calling one raises NotEmulatedError,
naming it (never a silent no-op)."""
from __future__ import annotations

from glemu._commands import GL_COMMANDS
from glemu.error import NotEmulatedError


class NotEmulatedFunction:
    """A GL entry point glemu does not emulate.  Calling it raises NotEmulatedError naming it;
    its truth value is False, as PyOpenGL's is for an entry point the driver lacks, so the
    legacy ``if glFoo:`` / ``bool(glFoo)`` availability check says "not available"."""

    def __init__(self, name: str, detail: str = "") -> None:
        self.__name__ = self.__qualname__ = name
        self.detail = detail
        self.__doc__ = f"{name} is not emulated by glemu; calling it raises NotEmulatedError."

    def __call__(self, *args, **kwargs):
        raise NotEmulatedError(self.__name__, self.detail)

    def __bool__(self) -> bool:
        return False

    def __repr__(self) -> str:
        return f"<{self.__name__}: not emulated by glemu>"


def emulated(function) -> bool:
    """Whether ``function`` (a glemu.GL entry point, or None) is one glemu emulates."""
    return function is not None and not isinstance(function, NotEmulatedFunction)


def missing(defined: dict) -> dict:
    return {n: NotEmulatedFunction(n) for n in GL_COMMANDS if n not in defined}
