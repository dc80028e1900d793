"""Queries, errors and pixel reads, shaped as PyOpenGL returns them (numpy arrays; scalars for
single values; bytes for strings)."""
from __future__ import annotations

import math

import numpy as np

from glemu import _enums as E
from glemu.commands import enable as EN
from glemu.commands import lighting as LI
from glemu.commands import pixel_transfer as PT
from glemu.commands import pixels as PX
from glemu.commands import query as Q
from glemu.commands.errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from glemu.context import RECORDER
from glemu.error import NotEmulatedError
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


def colour_ints(values) -> list[int]:
    """Colours and normals as integers (section 6.1.2: mapped linearly, 1.0 to the largest
    integer; the rounding is left open): GL holds them in single precision, and Mesa's
    FLOAT_TO_INT truncates the product - glemu does the same."""
    return [int(float(np.float32(v)) * 2147483647.0) for v in values]


def glGetDoublev(pname):
    return _shape(pname, _get("glGetDoublev", pname), np.float64)


def glGetIntegerv(pname):
    values = _get("glGetIntegerv", pname)
    if values is None:
        return None
    p = int(pname)
    if p in Q.COLOR_PNAMES:
        values = colour_ints(values)
    else:
        values = [_iround(float(v)) for v in values]
    return _shape(pname, values, np.int32)


def _iround(v: float) -> int:
    """Nearest integer, halves away from zero (as Mesa rounds glGetIntegerv values)."""
    return math.floor(v + 0.5) if v >= 0.0 else -math.floor(0.5 - v)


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
    """The recorded error, cleared (section 2.5).  Between glBegin and glEnd it is itself
    GL_INVALID_OPERATION and returns 0, as on Mesa."""
    ctx = _ctx()
    if RECORDER.active:
        if ctx.error == 0:
            ctx.error = GL_INVALID_OPERATION
        return 0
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
        return _vec(colour_ints(v), np.int32)
    return _vec([int(round(x)) for x in v], np.int32)


def glGetMaterialfv(face, pname):
    v = _ctx().call("glGetMaterialfv", LI.get_material, face, pname, compiled=False)
    return None if v is None else _vec(v, np.float32)


def glGetMaterialiv(face, pname):
    v = _ctx().call("glGetMaterialiv", LI.get_material, face, pname, compiled=False)
    if v is None:
        return None
    if int(pname) != 0x1601:
        return _vec(colour_ints(v), np.int32)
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
    if f == int(E.GL_COLOR_INDEX) and t in _READ_TYPES:
        raise GLErrorCode(GL_INVALID_OPERATION, "GL_COLOR_INDEX read in RGBA mode")
    if f in _READ_FORMATS and t in PX.PACKED_TYPES:
        return _read_packed(ctx, int(x), int(y), int(w), int(h), f, t)
    if f not in _READ_FORMATS or t not in _READ_TYPES:
        raise GLErrorCode(GL_INVALID_ENUM, "format or type")
    fb = ctx.framebuffer
    if f == int(E.GL_DEPTH_COMPONENT) and not fb.depth:
        raise GLErrorCode(GL_INVALID_OPERATION, "no depth buffer")
    if f == int(E.GL_STENCIL_INDEX) and not fb.stencil:
        raise GLErrorCode(GL_INVALID_OPERATION, "no stencil buffer")
    if f == int(E.GL_STENCIL_INDEX) and PT.stencil_active(ctx):
        return _read_stencil_transferred(ctx, int(x), int(y), int(w), int(h), t)
    if f == int(E.GL_DEPTH_COMPONENT) and PT.depth_active(ctx):
        return _read_depth_transferred(ctx, int(x), int(y), int(w), int(h), t)
    if PX.transfer_active(ctx) and f not in (int(E.GL_DEPTH_COMPONENT),
                                             int(E.GL_STENCIL_INDEX)):
        return _read_transferred(ctx, int(x), int(y), int(w), int(h), f, t)
    if f in (int(E.GL_LUMINANCE), int(E.GL_LUMINANCE_ALPHA)):
        return _read_luminance(fb, int(x), int(y), int(w), int(h), f, t)
    return fb.read(int(x), int(y), int(w), int(h), f, t, _READ_TYPES[t], _READ_FORMATS[f])




def _read_packed(ctx, x, y, w, h, f, t):
    """glReadPixels into a packed type (section 4.3.2): the colours in the format's component
    order, packed by their fields (GL_INVALID_OPERATION for a format the type does not fit)."""
    from glemu.context import GLErrorCode

    if not PX.can_unpack(f, t):
        raise GLErrorCode(GL_INVALID_OPERATION, "a packed type with a format it does not fit")
    if PX.transfer_active(ctx):
        raise NotEmulatedError(f"glReadPixels into packed type 0x{t:X} with the pixel transfer")
    rgba = ctx.framebuffer.read(x, y, w, h, int(E.GL_RGBA), int(E.GL_UNSIGNED_BYTE), np.uint8, 4)
    if not ctx.framebuffer.alpha:
        rgba[..., 3] = 255
    return PX.pack_fields(rgba[..., PX.RGBA_COMPONENTS[f]], t)


def _read_transferred(ctx, x, y, w, h, f, t):
    """glReadPixels of colours under a non-identity pixel transfer (section 4.3.2): the colours
    as floats, scaled, biased and clamped (not for GL_FLOAT, as on Mesa), then packed as Mesa
    packs floats (unsigned bytes rounded to nearest even; other types are not emulated here)."""
    if t not in (int(E.GL_FLOAT), int(E.GL_UNSIGNED_BYTE)):
        raise NotEmulatedError(f"glReadPixels of type 0x{t:X} with glPixelTransfer scale/bias")
    rgba = ctx.framebuffer.read(x, y, w, h, int(E.GL_RGBA), int(E.GL_FLOAT), np.float32, 4)
    # Mesa leaves the values of float reads unclamped.
    rgba = PX.apply_transfer(ctx, rgba, clamp=t != int(E.GL_FLOAT))
    if f in PX.RGBA_COMPONENTS:
        out = rgba[..., PX.RGBA_COMPONENTS[f]]
    else:
        # Mesa clamps the components it sums (also for float reads).
        rgb = np.clip(rgba[..., :3], np.float32(0.0), np.float32(1.0))
        lum = np.minimum(rgb.sum(axis=2, dtype=np.float32), np.float32(1.0))
        out = np.stack([lum] if f == int(E.GL_LUMINANCE) else [lum, rgba[..., 3]], axis=2)
    if t == int(E.GL_FLOAT):
        return np.ascontiguousarray(out, dtype=np.float32)
    return np.rint(out * np.float32(255.0)).astype(np.uint8)


def _read_stencil_transferred(ctx, x, y, w, h, t):
    """Stencil reads under index shift / offset or GL_MAP_STENCIL (section 4.3.2): the indices
    transferred, then packed as integers masked to the type's width (floats as they are)."""
    s = ctx.framebuffer.read(x, y, w, h, int(E.GL_STENCIL_INDEX), int(E.GL_UNSIGNED_INT),
                             np.uint32, 1)
    v = PT.stencil_transfer(ctx, s)
    dt = np.dtype(_READ_TYPES[t])
    if dt.kind == "f":
        return v.astype(dt)
    return (v & np.uint32((1 << (8 * dt.itemsize)) - 1)).astype(dt)


def _read_depth_transferred(ctx, x, y, w, h, t):
    """Depth reads under GL_DEPTH_SCALE / GL_DEPTH_BIAS (section 4.3.2): scaled, biased and
    clamped to [0, 1], then converted as Mesa converts them (d * (2^n - 1),
    rounded for unsigned shorts, truncated for bytes and ints)."""
    d = ctx.framebuffer.read(x, y, w, h, int(E.GL_DEPTH_COMPONENT), int(E.GL_FLOAT),
                             np.float32, 1)
    d = PT.depth_transfer(ctx, d)
    dt = np.dtype(_READ_TYPES[t])
    if dt.kind == "f":
        return d
    if dt.kind != "u":
        raise NotEmulatedError("glReadPixels", "GL_DEPTH_COMPONENT reads into signed types "
                               "under glPixelTransfer depth scale / bias")
    scaled = d.astype(np.float64) * float(np.iinfo(dt).max)
    return (np.floor(scaled + 0.5) if dt.itemsize == 2 else np.trunc(scaled)).astype(dt)


def _read_luminance(fb, x, y, w, h, f, t):
    """Section 4.3.2: L = R + G + B, clamped to [0, 1] (and A), converted to the type as the
    driver converts colours (float, or unsigned normalized; other types are not emulated)."""
    rgba = fb.read(x, y, w, h, int(E.GL_RGBA), int(E.GL_UNSIGNED_BYTE), np.uint8, 4)
    lum = np.minimum(rgba[..., :3].astype(np.int32).sum(axis=2), 255)
    parts = [lum] if f == int(E.GL_LUMINANCE) else [lum, rgba[..., 3].astype(np.int32)]
    out = np.stack(parts, axis=2)
    dt = np.dtype(_READ_TYPES[t])
    if dt.kind == "f":
        return (out / 255.0).astype(dt)
    if dt.kind == "u":
        # an 8-bit value v is v / 255; unsigned n-bit normalized: v * (2^n - 1) / 255 exactly
        return (out.astype(np.uint64) * np.iinfo(dt).max // 255).astype(dt)
    from glemu.error import NotEmulatedError

    raise NotEmulatedError("glReadPixels", "GL_LUMINANCE reads into signed integer types")


def glReadPixels(x, y, width, height, format, type, array=None):
    """Rows bottom-up, as GL returns them; PyOpenGL's shape conventions: unsigned bytes come back
    as ``bytes``, other types as a numpy array (width, height[, components]) ..."""
    ctx = _ctx()
    data = ctx.call("glReadPixels", _read_pixels, x, y, width, height, format, type,
                    compiled=False)
    if data is None:
        return None
    if array is None:
        # PyOpenGL packs its result tightly, setting these pixel-store modes to do so.
        from glemu.commands.pixels import store

        ps = store(ctx)
        ps.pack_skip_images, ps.pack_image_height, ps.pack_alignment = 0, 0, 1
    if int(type) == int(E.GL_UNSIGNED_BYTE) and array is None:
        return data.tobytes()
    return pyopengl_pixels(data, (int(width), int(height)), array)


def pyopengl_pixels(data: np.ndarray, dims: tuple, array=None):
    """A (rows, columns, components) read as PyOpenGL returns non-byte reads: shaped
    ``dims`` + (components,) - (width, height) for images, (width,) for 1D textures - the raw
    buffer reinterpreted with the axes named the other way round; copied into ``array`` when
    the caller passed one."""
    comps = data.shape[2]
    out = data.reshape(dims + ((comps,) if comps > 1 else ()))
    if array is not None:
        np.copyto(np.asarray(array).reshape(out.shape), out)
        return array
    return out


def _typed_read(suffix: str, gltype):
    def read(x, y, width, height, format, array=None):
        return glReadPixels(x, y, width, height, format, gltype, array)

    read.__name__ = f"glReadPixels{suffix}"
    read.__doc__ = f"PyOpenGL's glReadPixels{suffix}: glReadPixels with type {gltype!r}."
    return read


glReadPixelsub = _typed_read("ub", E.GL_UNSIGNED_BYTE)
glReadPixelsb = _typed_read("b", E.GL_BYTE)
glReadPixelsus = _typed_read("us", E.GL_UNSIGNED_SHORT)
glReadPixelss = _typed_read("s", E.GL_SHORT)
glReadPixelsui = _typed_read("ui", E.GL_UNSIGNED_INT)
glReadPixelsi = _typed_read("i", E.GL_INT)
glReadPixelsf = _typed_read("f", E.GL_FLOAT)
glReadPixelsd = _typed_read("d", E.GL_DOUBLE)  # GL_INVALID_ENUM, as on Mesa
