"""Texture coordinate generation (GL 2.1 specification, section 2.11.4): glTexGen, glGetTexGen.

Generation itself happens in the vertex stage (shaders/ff.vert, before the texture matrix); the
shader key carries each coordinate's mode, the planes are uniforms of the Transform block.
"""
from __future__ import annotations

from glemu._glm import glm
import numpy as np

from glemu.commands.errors import invalid_enum
from glemu.commands.params import padded
from glemu.render.shader_key import TEXGEN_CODES
from glemu.state import next_serial

GL_S, GL_T, GL_R, GL_Q = 0x2000, 0x2001, 0x2002, 0x2003
GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE = 0x2500, 0x2501, 0x2502
GL_EYE_LINEAR, GL_OBJECT_LINEAR, GL_SPHERE_MAP = 0x2400, 0x2401, 0x2402
GL_NORMAL_MAP, GL_REFLECTION_MAP = 0x8511, 0x8512
MODE_CODES = TEXGEN_CODES  # the modes glTexGen takes
#: modes each coordinate accepts: GL_SPHERE_MAP only for S and T, the cube-map modes not for Q
_LEGAL = {0: set(MODE_CODES), 1: set(MODE_CODES),
          2: {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_REFLECTION_MAP, GL_NORMAL_MAP},
          3: {GL_OBJECT_LINEAR, GL_EYE_LINEAR}}


def _coord(coord: int) -> int:
    i = int(coord) - GL_S
    if not 0 <= i < 4:
        raise invalid_enum(f"glTexGen coord 0x{int(coord):X}")
    return i


def _replace(t: tuple, i: int, v) -> tuple:
    return t[:i] + (v,) + t[i + 1:]


def tex_gen(ctx, coord: int, pname: int, values: tuple, vector: bool) -> None:
    """glTexGen{i,f,d}[v].  The scalar forms take only GL_TEXTURE_GEN_MODE (section 2.11.4);
    a GL_EYE_PLANE is transformed by the inverse of the modelview matrix current now."""
    i = _coord(coord)
    unit = ctx.state.texture.units[ctx.state.texture.active]
    p = int(pname)
    if p == GL_TEXTURE_GEN_MODE:
        mode = int(values[0])
        if mode not in _LEGAL[i]:
            raise invalid_enum(f"glTexGen mode 0x{mode:X} for coordinate {'STRQ'[i]}")
        unit.gen_modes = _replace(unit.gen_modes, i, mode)
        return
    if p not in (GL_OBJECT_PLANE, GL_EYE_PLANE) or not vector:
        raise invalid_enum(f"glTexGen parameter 0x{p:X}")
    plane = tuple(float(np.float32(v)) for v in padded(values, 4))
    if p == GL_OBJECT_PLANE:
        unit.object_planes = _replace(unit.object_planes, i, plane)
    else:
        inv = glm.inverse(ctx.state.transform.modelview.top)
        eye = glm.vec4(*plane) * inv  # the row vector p times M^-1
        unit.eye_planes = _replace(unit.eye_planes, i, tuple(float(x) for x in eye))
    unit.gen_serial = next_serial()


def get_tex_gen(ctx, coord: int, pname: int) -> tuple:
    i = _coord(coord)
    unit = ctx.state.texture.units[ctx.state.texture.active]
    p = int(pname)
    if p == GL_TEXTURE_GEN_MODE:
        return (unit.gen_modes[i],)
    if p == GL_OBJECT_PLANE:
        return unit.object_planes[i]
    if p == GL_EYE_PLANE:
        return unit.eye_planes[i]
    raise invalid_enum(f"glGetTexGen parameter 0x{p:X}")


def generate(ctx, unit, obj, eye, normal, current=None) -> tuple[float, float, float, float]:
    """The texture coordinates generated for one vertex (for glRasterPos, section 2.13), as
    shaders/ff.vert generates them: ``obj`` and ``eye`` 4-vectors, ``normal`` the object
    normal (transformed by the normal matrix here, normalized under GL_NORMALIZE);
    ``current``: the unit's current coordinates (those of set 0 when None)."""
    st = ctx.state
    tc = list(st.current.texcoord if current is None else current)
    mv = st.transform.modelview.top
    n = glm.transpose(glm.inverse(glm.mat3(mv))) * glm.vec3(*normal)
    if st.transform.normalize:
        n = glm.normalize(n)
    elif st.transform.rescale_normal:
        inv = glm.inverse(mv)
        n = n / glm.length(glm.vec3(inv[0][2], inv[1][2], inv[2][2]))
    e = glm.vec4(*(float(c) for c in eye))
    u = glm.normalize(glm.vec3(e))
    r = u - 2.0 * glm.dot(n, u) * n
    m = r + glm.vec3(0.0, 0.0, 1.0)
    inv_m = 0.5 / glm.length(m) if glm.length(m) > 0.0 else 0.0
    o = glm.vec4(*(float(c) for c in obj))
    for i, (mode, on) in enumerate(zip(unit.gen_modes, unit.gen_enabled)):
        if not on:
            continue
        if mode == GL_OBJECT_LINEAR:
            tc[i] = glm.dot(glm.vec4(*unit.object_planes[i]), o)
        elif mode == GL_EYE_LINEAR:
            tc[i] = glm.dot(glm.vec4(*unit.eye_planes[i]), e)
        elif mode == GL_SPHERE_MAP:
            tc[i] = r[i] * inv_m + 0.5
        elif mode == GL_REFLECTION_MAP:
            tc[i] = r[i]
        else:
            tc[i] = n[i]
    return tuple(float(c) for c in tc)
