"""GL_COMBINE texture environments (GL 1.3 texture_env_combine, with 1.4's crossbar sources:
GL 2.1 specification section 3.8.13, Tables 3.23 - 3.25): the glTexEnv parameters, their
validation and queries."""
from __future__ import annotations

from glemu import _enums as E
from glemu.commands.errors import invalid_enum, invalid_value
from glemu.render.shader_key import (
    COMBINE_FUNCTION_CODES,
    COMBINE_OPERAND_CODES,
    COMBINE_SOURCE_CODES,
)

# The legal values and their codes are the shader key's (the fragment stage is compiled from
# the codes); COMBINE_ALPHA takes every RGB function but the two DOT3s, alpha operands only
# the alpha ones.
FUNCTIONS = COMBINE_FUNCTION_CODES
_ALPHA_FUNCTIONS = {k: v for k, v in FUNCTIONS.items() if v <= 6}
SOURCES = COMBINE_SOURCE_CODES
OPERANDS = COMBINE_OPERAND_CODES
_ALPHA_OPERANDS = {k: v for k, v in OPERANDS.items() if v >= 2}

_SOURCE_RGB = [int(getattr(E, f"GL_SOURCE{i}_RGB")) for i in range(3)]
_SOURCE_ALPHA = [int(getattr(E, f"GL_SOURCE{i}_ALPHA")) for i in range(3)]
_OPERAND_RGB = [int(getattr(E, f"GL_OPERAND{i}_RGB")) for i in range(3)]
_OPERAND_ALPHA = [int(getattr(E, f"GL_OPERAND{i}_ALPHA")) for i in range(3)]
PNAMES = {int(E.GL_COMBINE_RGB), int(E.GL_COMBINE_ALPHA), int(E.GL_RGB_SCALE),
          int(E.GL_ALPHA_SCALE), *_SOURCE_RGB, *_SOURCE_ALPHA, *_OPERAND_RGB, *_OPERAND_ALPHA}


def _replace(values: tuple, i: int, v: int) -> tuple:
    return values[:i] + (v,) + values[i + 1:]


def set_parameter(unit, pname: int, value) -> None:
    """glTexEnv(GL_TEXTURE_ENV, pname, value) for a GL_COMBINE parameter of ``unit``: an
    unknown value is GL_INVALID_ENUM, a scale other than 1, 2 or 4 GL_INVALID_VALUE."""
    p = int(pname)
    if p in (int(E.GL_RGB_SCALE), int(E.GL_ALPHA_SCALE)):
        scale = float(value)
        if scale not in (1.0, 2.0, 4.0):
            raise invalid_value(f"texture combiner scale {scale}")
        if p == int(E.GL_RGB_SCALE):
            unit.rgb_scale = scale
        else:
            unit.alpha_scale = scale
        return
    v = int(value)
    if p == int(E.GL_COMBINE_RGB):
        _check(v, FUNCTIONS, "GL_COMBINE_RGB")
        unit.combine_rgb = v
    elif p == int(E.GL_COMBINE_ALPHA):
        _check(v, _ALPHA_FUNCTIONS, "GL_COMBINE_ALPHA")
        unit.combine_alpha = v
    elif p in _SOURCE_RGB:
        _check(v, SOURCES, "texture combiner source")
        unit.source_rgb = _replace(unit.source_rgb, _SOURCE_RGB.index(p), v)
    elif p in _SOURCE_ALPHA:
        _check(v, SOURCES, "texture combiner source")
        unit.source_alpha = _replace(unit.source_alpha, _SOURCE_ALPHA.index(p), v)
    elif p in _OPERAND_RGB:
        _check(v, OPERANDS, "texture combiner RGB operand")
        unit.operand_rgb = _replace(unit.operand_rgb, _OPERAND_RGB.index(p), v)
    else:
        _check(v, _ALPHA_OPERANDS, "texture combiner alpha operand")
        unit.operand_alpha = _replace(unit.operand_alpha, _OPERAND_ALPHA.index(p), v)


def _check(value: int, legal: dict, what: str) -> None:
    if value not in legal:
        raise invalid_enum(f"{what} 0x{value:X}")


def get_parameter(unit, pname: int) -> tuple:
    p = int(pname)
    if p == int(E.GL_COMBINE_RGB):
        return (unit.combine_rgb,)
    if p == int(E.GL_COMBINE_ALPHA):
        return (unit.combine_alpha,)
    if p == int(E.GL_RGB_SCALE):
        return (unit.rgb_scale,)
    if p == int(E.GL_ALPHA_SCALE):
        return (unit.alpha_scale,)
    for names, values in ((_SOURCE_RGB, unit.source_rgb), (_SOURCE_ALPHA, unit.source_alpha),
                          (_OPERAND_RGB, unit.operand_rgb),
                          (_OPERAND_ALPHA, unit.operand_alpha)):
        if p in names:
            return (values[names.index(p)],)
    raise invalid_enum(f"glGetTexEnv parameter 0x{p:X}")
