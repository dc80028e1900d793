"""Shorthands for raising GL errors from commands."""
from __future__ import annotations

from glemu.context import GLErrorCode

GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION = 0x0500, 0x0501, 0x0502
GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW, GL_OUT_OF_MEMORY = 0x0503, 0x0504, 0x0505


def invalid_enum(detail: str = "") -> GLErrorCode:
    return GLErrorCode(GL_INVALID_ENUM, detail)


def invalid_value(detail: str = "") -> GLErrorCode:
    return GLErrorCode(GL_INVALID_VALUE, detail)


def invalid_operation(detail: str = "") -> GLErrorCode:
    return GLErrorCode(GL_INVALID_OPERATION, detail)


def check_enum(value: int, allowed, what: str) -> int:
    v = int(value)
    if v not in allowed:
        raise invalid_enum(f"{what} 0x{v:X}")
    return v
