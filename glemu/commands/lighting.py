"""glLight, glMaterial, glLightModel, glColorMaterial, glShadeModel and their queries
(GL 2.1 specification, sections 2.14.1 - 2.14.3 and 2.14.7)."""
from __future__ import annotations

from glemu._glm import glm
import numpy as np

from glemu import _enums as E
from glemu.commands.errors import check_enum, invalid_enum, invalid_value
from glemu.commands.params import padded
from glemu.context import RECORDER
from glemu.extensions import (
    GL_HALFWAY_VECTOR_GLEMU,
    GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU,
    GL_REFLECTION_VECTOR_GLEMU,
)
from glemu.state import next_serial

_COLOR_PNAMES = {int(E.GL_AMBIENT): "ambient", int(E.GL_DIFFUSE): "diffuse",
                 int(E.GL_SPECULAR): "specular"}
_SCALAR_LIGHT = {int(E.GL_SPOT_EXPONENT), int(E.GL_SPOT_CUTOFF), int(E.GL_CONSTANT_ATTENUATION),
                 int(E.GL_LINEAR_ATTENUATION), int(E.GL_QUADRATIC_ATTENUATION)}
_VECTOR_LIGHT = set(_COLOR_PNAMES) | {int(E.GL_POSITION), int(E.GL_SPOT_DIRECTION)}
_FACES = {int(E.GL_FRONT): (0,), int(E.GL_BACK): (1,), int(E.GL_FRONT_AND_BACK): (0, 1)}
_MATERIAL_PNAMES = {
    int(E.GL_AMBIENT): ("ambient",), int(E.GL_DIFFUSE): ("diffuse",),
    int(E.GL_SPECULAR): ("specular",), int(E.GL_EMISSION): ("emission",),
    int(E.GL_AMBIENT_AND_DIFFUSE): ("ambient", "diffuse"), int(E.GL_SHININESS): ("shininess",),
    int(E.GL_COLOR_INDEXES): (),
}
_CM_MODES = {int(E.GL_EMISSION), int(E.GL_AMBIENT), int(E.GL_DIFFUSE), int(E.GL_SPECULAR),
             int(E.GL_AMBIENT_AND_DIFFUSE)}
_SHADE = {int(E.GL_FLAT), int(E.GL_SMOOTH), int(E.GL_PHONG_WIN)}


def _f32(values) -> tuple[float, ...]:
    """GL keeps these parameters in single precision: store what GL stores, so that queries
    (glGetMaterialiv's integer mapping in particular) give what a GL implementation gives."""
    return tuple(float(v) for v in np.asarray(values, dtype=np.float32))


def _light_index(light: int) -> int:
    i = int(light) - int(E.GL_LIGHT0)
    if not 0 <= i < 8:
        raise invalid_enum(f"light 0x{int(light):X}")
    return i


def light(ctx, light: int, pname: int, params: tuple, scalar: bool) -> None:
    """glLight{f,i}[v].  ``scalar``: the glLightf/glLighti form, which takes only the scalar
    parameters (a vector pname is GL_INVALID_ENUM, as the specification says; Mesa accepts it)."""
    L = ctx.state.lighting.lights[_light_index(light)]
    p = int(pname)
    if scalar and p not in _SCALAR_LIGHT:
        raise invalid_enum(f"glLight scalar form with vector parameter 0x{p:X}")
    if p in _COLOR_PNAMES:
        setattr(L, _COLOR_PNAMES[p], _f32(padded(params, 4)))
    elif p == int(E.GL_POSITION):
        v = ctx.state.transform.modelview.top * glm.vec4(*[float(x) for x in padded(params, 4)])
        L.position = (v.x, v.y, v.z, v.w)
    elif p == int(E.GL_SPOT_DIRECTION):
        d = [float(x) for x in padded(params, 3)]
        v = glm.mat3(ctx.state.transform.modelview.top) * glm.vec3(*d)
        L.spot_direction = (v.x, v.y, v.z)
    elif p == int(E.GL_SPOT_EXPONENT):
        x = _f32(params[:1])[0]
        if not 0.0 <= x <= 128.0:
            raise invalid_value("GL_SPOT_EXPONENT outside [0, 128]")
        L.spot_exponent = x
    elif p == int(E.GL_SPOT_CUTOFF):
        x = _f32(params[:1])[0]
        if not (0.0 <= x <= 90.0 or x == 180.0):
            raise invalid_value("GL_SPOT_CUTOFF outside [0, 90] and not 180")
        L.spot_cutoff = x
    elif p in (int(E.GL_CONSTANT_ATTENUATION), int(E.GL_LINEAR_ATTENUATION),
               int(E.GL_QUADRATIC_ATTENUATION)):
        x = _f32(params[:1])[0]
        if x < 0.0:
            raise invalid_value("negative attenuation")
        name = {int(E.GL_CONSTANT_ATTENUATION): "constant_attenuation",
                int(E.GL_LINEAR_ATTENUATION): "linear_attenuation",
                int(E.GL_QUADRATIC_ATTENUATION): "quadratic_attenuation"}[p]
        setattr(L, name, x)
    else:
        raise invalid_enum(f"light parameter 0x{p:X}")
    ctx.state.lighting.serial = next_serial()


def get_light(ctx, light: int, pname: int):
    L = ctx.state.lighting.lights[_light_index(light)]
    p = int(pname)
    if p in _COLOR_PNAMES:
        return getattr(L, _COLOR_PNAMES[p])
    return {
        int(E.GL_POSITION): lambda: L.position,
        int(E.GL_SPOT_DIRECTION): lambda: L.spot_direction,
        int(E.GL_SPOT_EXPONENT): lambda: (L.spot_exponent,),
        int(E.GL_SPOT_CUTOFF): lambda: (L.spot_cutoff,),
        int(E.GL_CONSTANT_ATTENUATION): lambda: (L.constant_attenuation,),
        int(E.GL_LINEAR_ATTENUATION): lambda: (L.linear_attenuation,),
        int(E.GL_QUADRATIC_ATTENUATION): lambda: (L.quadratic_attenuation,),
    }.get(p, lambda: (_ for _ in ()).throw(invalid_enum(f"light parameter 0x{p:X}")))()


def material_check(face: int, pname: int, params: tuple, scalar: bool):
    """Validate a glMaterial call; returns (faces, attributes, values)."""
    f = int(face)
    if f not in _FACES:
        raise invalid_enum(f"material face 0x{f:X}")
    p = int(pname)
    if p not in _MATERIAL_PNAMES:
        raise invalid_enum(f"material parameter 0x{p:X}")
    if scalar and p != int(E.GL_SHININESS):
        raise invalid_enum(f"glMaterial scalar form with vector parameter 0x{p:X}")
    if p == int(E.GL_SHININESS):
        x = _f32(params[:1])[0]
        if not 0.0 <= x <= 128.0:
            raise invalid_value("GL_SHININESS outside [0, 128]")
        return _FACES[f], ("shininess",), (x,)
    if p == int(E.GL_COLOR_INDEXES):
        return _FACES[f], (), ()
    return _FACES[f], _MATERIAL_PNAMES[p], _f32(padded(params, 4))


def _untracked(ctx, faces, attrs):
    """Section 2.14.3: while GL_COLOR_MATERIAL is on, glMaterial leaves the tracked parameters
    alone (they follow the current colour)."""
    lt = ctx.state.lighting
    if not lt.color_material:
        return [(f, a) for f in faces for a in attrs]
    tracked = set(lt.color_material_targets())
    return [(f, a) for f in faces for a in attrs if (f, a) not in tracked]


def material(ctx, face: int, pname: int, params: tuple, scalar: bool) -> None:
    faces, attrs, values = material_check(face, pname, params, scalar)
    lt = ctx.state.lighting
    for f, a in _untracked(ctx, faces, attrs):
        setattr(lt.materials[f], a, values[0] if a == "shininess" else values)
    lt.material_serial = next_serial()


def material_in_begin(ctx, face: int, pname: int, params: tuple, scalar: bool) -> None:
    """glMaterial between glBegin and glEnd: a per-vertex material event (section 2.14.3)."""
    faces, attrs, values = material_check(face, pname, params, scalar)
    by_attr: dict[str, list[int]] = {}
    for f, a in _untracked(ctx, faces, attrs):
        by_attr.setdefault(a, []).append(f)
    at = len(RECORDER.verts)
    for a, fs in by_attr.items():
        RECORDER.material_events.append((at, tuple(fs), a, values))


def get_material(ctx, face: int, pname: int):
    f = int(face)
    if f not in (int(E.GL_FRONT), int(E.GL_BACK)):
        raise invalid_enum(f"material face 0x{f:X}")
    m = ctx.state.lighting.materials[0 if f == int(E.GL_FRONT) else 1]
    p = int(pname)
    if p == int(E.GL_SHININESS):
        return (m.shininess,)
    if p == int(E.GL_COLOR_INDEXES):
        return (0.0, 1.0, 1.0)
    names = {int(E.GL_AMBIENT): "ambient", int(E.GL_DIFFUSE): "diffuse",
             int(E.GL_SPECULAR): "specular", int(E.GL_EMISSION): "emission"}
    if p not in names:
        raise invalid_enum(f"material parameter 0x{p:X}")
    return getattr(m, names[p])


def light_model(ctx, pname: int, params: tuple, scalar: bool) -> None:
    lt = ctx.state.lighting
    p = int(pname)
    if p == int(E.GL_LIGHT_MODEL_AMBIENT):
        if scalar:
            raise invalid_enum("glLightModel scalar form with GL_LIGHT_MODEL_AMBIENT")
        lt.model_ambient = _f32(padded(params, 4))
    elif p == int(E.GL_LIGHT_MODEL_LOCAL_VIEWER):
        lt.local_viewer = float(params[0]) != 0.0
    elif p == int(E.GL_LIGHT_MODEL_TWO_SIDE):
        lt.two_side = float(params[0]) != 0.0
    elif p == int(E.GL_LIGHT_MODEL_COLOR_CONTROL):
        v = int(params[0])
        if v == int(E.GL_SEPARATE_SPECULAR_COLOR):
            lt.separate_specular = True
        elif v == int(E.GL_SINGLE_COLOR):
            lt.separate_specular = False
        else:
            raise invalid_enum("GL_LIGHT_MODEL_COLOR_CONTROL value")
    elif p == int(GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU):
        v = int(params[0])
        if v == int(GL_REFLECTION_VECTOR_GLEMU):
            lt.mirror_specular = True
        elif v == int(GL_HALFWAY_VECTOR_GLEMU):
            lt.mirror_specular = False
        else:
            raise invalid_enum("GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU value")
    else:
        raise invalid_enum(f"light model parameter 0x{p:X}")
    lt.serial = next_serial()


def color_material(ctx, face: int, mode: int) -> None:
    lt = ctx.state.lighting
    f = check_enum(face, _FACES, "color material face")
    m = check_enum(mode, _CM_MODES, "color material mode")
    lt.color_material_face, lt.color_material_mode = f, m
    lt.serial = next_serial()
    if lt.color_material:
        ctx.color_changed()


def shade_model(ctx, mode: int) -> None:
    ctx.state.lighting.shade_model = check_enum(mode, _SHADE, "shade model")
