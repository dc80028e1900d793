"""Queries, errors and pixel reads, shaped as PyOpenGL returns them (numpy arrays; scalars for
single values; bytes for strings)."""
from __future__ import annotations

import numpy as np

from glemu import _enums as E
from glemu.commands import enable as EN
from glemu.commands import lighting as LI
from glemu.commands import query as Q
from glemu.commands.errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from glemu.context import RECORDER
from glemu.GL._immediate import _ctx


def _get(name, pname):
    ctx = _ctx()
    return ctx.call(name, Q.value, pname, compiled=False)


def _shape(pname, values, dtype):
    if values is None:
        return None
    arr = np.array([float(v) if not isinstance(v, bool) else v for v in values], dtype=dtype)
    if int(pname) in Q.MATRIX_PNAMES:
        return arr.reshape(4, 4)
    if arr.size == 1:
        return arr[0]
    return arr


def glGetFloatv(pname):
    return _shape(pname, _get("glGetFloatv", pname), np.float32)


def glGetDoublev(pname):
    return _shape(pname, _get("glGetDoublev", pname), np.float64)


def glGetIntegerv(pname):
    values = _get("glGetIntegerv", pname)
    if values is None:
        return None
    p = int(pname)
    if p in Q.COLOR_PNAMES:
        # Section 6.1.2: colours and normals map linearly to the full integer range.
        values = [int(round(float(v) * 2147483647.0)) for v in values]
    else:
        values = [int(round(float(v))) for v in values]
    return _shape(pname, values, np.int32)


def glGetBooleanv(pname):
    values = _get("glGetBooleanv", pname)
    if values is None:
        return None
    return _shape(pname, [1 if float(v) != 0.0 else 0 for v in values], np.uint8)


glGetFloat, glGetDouble, glGetInteger, glGetBoolean = (glGetFloatv, glGetDoublev,
                                                        glGetIntegerv, glGetBooleanv)


def glIsEnabled(cap):
    ctx = _ctx()
    r = ctx.call("glIsEnabled", EN.is_enabled, cap, compiled=False)
    return None if r is None else int(bool(r))


def glGetError():
    ctx = _ctx()
    if RECORDER.active:
        return GL_INVALID_OPERATION
    return ctx.take_error()


def glGetString(name):
    return _ctx().call("glGetString", Q.get_string, name, compiled=False)


def _vec(values, dtype):
    arr = np.array(values, dtype=dtype)
    return arr[0] if arr.size == 1 else arr


def glGetLightfv(light, pname):
    v = _ctx().call("glGetLightfv", LI.get_light, light, pname, compiled=False)
    return None if v is None else _vec(v, np.float32)


def glGetLightiv(light, pname):
    v = _ctx().call("glGetLightiv", LI.get_light, light, pname, compiled=False)
    if v is None:
        return None
    if int(pname) in (0x1200, 0x1201, 0x1202):
        v = [round(x * 2147483647.0) for x in v]
    return _vec([int(round(x)) for x in v], np.int32)


def glGetMaterialfv(face, pname):
    v = _ctx().call("glGetMaterialfv", LI.get_material, face, pname, compiled=False)
    return None if v is None else _vec(v, np.float32)


def glGetMaterialiv(face, pname):
    v = _ctx().call("glGetMaterialiv", LI.get_material, face, pname, compiled=False)
    if v is None:
        return None
    if int(pname) != 0x1601:
        v = [round(x * 2147483647.0) for x in v]
    return _vec([int(round(x)) for x in v], np.int32)


_READ_FORMATS = {int(E.GL_RGBA): 4, int(E.GL_RGB): 3, int(E.GL_RED): 1, int(E.GL_GREEN): 1,
                 int(E.GL_BLUE): 1, int(E.GL_ALPHA): 1, int(E.GL_LUMINANCE): 1,
                 int(E.GL_LUMINANCE_ALPHA): 2, int(E.GL_BGRA): 4, int(E.GL_BGR): 3,
                 int(E.GL_DEPTH_COMPONENT): 1, int(E.GL_STENCIL_INDEX): 1}
_READ_TYPES = {int(E.GL_UNSIGNED_BYTE): np.uint8, int(E.GL_FLOAT): np.float32,
               int(E.GL_UNSIGNED_SHORT): np.uint16, int(E.GL_UNSIGNED_INT): np.uint32,
               int(E.GL_BYTE): np.int8, int(E.GL_SHORT): np.int16, int(E.GL_INT): np.int32}


def _read_pixels(ctx, x, y, w, h, fmt, gltype):
    from glemu.context import GLErrorCode

    if w < 0 or h < 0:
        raise GLErrorCode(GL_INVALID_VALUE, "negative size")
    f, t = int(fmt), int(gltype)
    if f not in _READ_FORMATS or t not in _READ_TYPES:
        raise GLErrorCode(GL_INVALID_ENUM, "format or type")
    fb = ctx.framebuffer
    if f == int(E.GL_DEPTH_COMPONENT) and not fb.depth:
        raise GLErrorCode(GL_INVALID_OPERATION, "no depth buffer")
    if f == int(E.GL_STENCIL_INDEX) and not fb.stencil:
        raise GLErrorCode(GL_INVALID_OPERATION, "no stencil buffer")
    if f in (int(E.GL_LUMINANCE), int(E.GL_LUMINANCE_ALPHA)):
        raise GLErrorCode(GL_INVALID_OPERATION, "luminance reads are not supported by glemu")
    return fb.read(int(x), int(y), int(w), int(h), f, t, _READ_TYPES[t], _READ_FORMATS[f])


def glReadPixels(x, y, width, height, format, type, array=None):
    """Rows bottom-up, as GL returns them; PyOpenGL's shape conventions: unsigned bytes come back
    as ``bytes``, other types as a numpy array (width, height[, components]) ..."""
    ctx = _ctx()
    data = ctx.call("glReadPixels", _read_pixels, x, y, width, height, format, type,
                    compiled=False)
    if data is None:
        return None
    if int(type) == int(E.GL_UNSIGNED_BYTE) and array is None:
        return data.tobytes()
    # PyOpenGL returns non-byte reads shaped (width, height[, components]): the raw buffer
    # reinterpreted with the first two axes named the other way round.
    comps = data.shape[2]
    out = data.reshape(int(width), int(height), comps) if comps > 1 else data.reshape(
        int(width), int(height))
    if array is not None:
        np.copyto(np.asarray(array).reshape(out.shape), out)
        return array
    return out


glReadPixelsub = None  # set below


def _readub(x, y, w, h, fmt):
    ctx = _ctx()
    data = ctx.call("glReadPixels", _read_pixels, x, y, w, h, fmt, E.GL_UNSIGNED_BYTE,
                    compiled=False)
    if data is None:
        return None
    comps = data.shape[2]
    return data.reshape(int(w), int(h), comps) if comps > 1 else data.reshape(int(w), int(h))


def _readf(x, y, w, h, fmt):
    return glReadPixels(x, y, w, h, fmt, E.GL_FLOAT)


glReadPixelsub = _readub
glReadPixelsf = _readf
