"""Every GL 1.0 - 2.1 command glemu does not emulate: calling one raises NotEmulatedError,
naming it (never a silent no-op)."""
from __future__ import annotations

from glemu._commands import GL_COMMANDS
from glemu.error import NotEmulatedError


def _make(name: str):
    def not_emulated(*args, **kwargs):
        raise NotEmulatedError(name)

    not_emulated.__name__ = name
    not_emulated.__qualname__ = name
    not_emulated.__doc__ = f"{name} is not emulated by glemu; calling it raises NotEmulatedError."
    return not_emulated


def missing(defined: dict) -> dict:
    return {n: _make(n) for n in GL_COMMANDS if n not in defined}
