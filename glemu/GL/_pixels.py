"""Pixel storage, pixel transfer, the raster position and pixel rectangles (GL 2.1
specification, sections 2.13, 3.6 and 3.7): glPixelStore, glPixelTransfer, glPixelMap,
glGetPixelMap, glPixelZoom, glRasterPos, glWindowPos, glBitmap, glDrawPixels.
"""
from __future__ import annotations

import numpy as np

from glemu import _enums as E
from glemu.commands import pixel_transfer as PT
from glemu.commands import pixels as PX
from glemu.GL._immediate import _ctx


# -- pixel storage (client state: run at once, never compiled) ------------------------------------
def glPixelStorei(pname, param):
    return _ctx().call("glPixelStorei", PX.pixel_store, pname, param, False, compiled=False)


def glPixelStoref(pname, param):
    return _ctx().call("glPixelStoref", PX.pixel_store, pname, param, True, compiled=False)


def glPixelZoom(xfactor, yfactor):
    return _ctx().call("glPixelZoom", PX.pixel_zoom, float(xfactor), float(yfactor))


# -- the raster position ---------------------------------------------------------------------------
def _rp(x, y, z=0.0, w=1.0):
    return _ctx().call("glRasterPos", PX.raster_pos, float(x), float(y), float(z), float(w))


def glRasterPos2f(x, y):
    return _rp(x, y)


def glRasterPos3f(x, y, z):
    return _rp(x, y, z)


def glRasterPos4f(x, y, z, w):
    return _rp(x, y, z, w)


def glRasterPos2fv(v):
    return _rp(v[0], v[1])


def glRasterPos3fv(v):
    return _rp(v[0], v[1], v[2])


def glRasterPos4fv(v):
    return _rp(v[0], v[1], v[2], v[3])


def glRasterPos(*args):
    """PyOpenGL's polymorphic form: 2 to 4 coordinates, or one sequence of them."""
    if len(args) == 1:
        args = tuple(args[0])
    if not 2 <= len(args) <= 4:
        raise TypeError(f"glRasterPos takes 2, 3 or 4 coordinates, got {len(args)}")
    return _rp(*args)


glRasterPos2d = glRasterPos2i = glRasterPos2s = glRasterPos2f
glRasterPos3d = glRasterPos3i = glRasterPos3s = glRasterPos3f
glRasterPos4d = glRasterPos4i = glRasterPos4s = glRasterPos4f
glRasterPos2dv = glRasterPos2iv = glRasterPos2sv = glRasterPos2fv
glRasterPos3dv = glRasterPos3iv = glRasterPos3sv = glRasterPos3fv
glRasterPos4dv = glRasterPos4iv = glRasterPos4sv = glRasterPos4fv


def _wp(x, y, z=0.0):
    return _ctx().call("glWindowPos", PX.window_pos, float(x), float(y), float(z))


def glWindowPos2f(x, y):
    return _wp(x, y)


def glWindowPos3f(x, y, z):
    return _wp(x, y, z)


def glWindowPos2fv(v):
    return _wp(v[0], v[1])


def glWindowPos3fv(v):
    return _wp(v[0], v[1], v[2])


glWindowPos2d = glWindowPos2i = glWindowPos2s = glWindowPos2f
glWindowPos3d = glWindowPos3i = glWindowPos3s = glWindowPos3f
glWindowPos2dv = glWindowPos2iv = glWindowPos2sv = glWindowPos2fv
glWindowPos3dv = glWindowPos3iv = glWindowPos3sv = glWindowPos3fv


# -- pixel rectangles ----------------------------------------------------------------------------
def glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap):
    """``bitmap``: bytes, a uint8 array or a sequence of byte values, rows padded to
    GL_UNPACK_ALIGNMENT as GL reads client memory (PyOpenGL passes it through)."""
    ctx = _ctx()
    w, h = int(width), int(height)
    bits = PX.unpack_bitmap(ctx, w, h, bitmap) if w > 0 and h > 0 else None
    return ctx.call("glBitmap", PX.bitmap, w, h, float(xorig), float(yorig), float(xmove),
                    float(ymove), bits)


def _rgba_image(ctx, w, h, fmt, gltype, pixels):
    """The client image unpacked now: RGBA colours, or the indices of GL_COLOR_INDEX and
    GL_STENCIL_INDEX data and the depths of GL_DEPTH_COMPONENT data (converted when the
    command runs, under the pixel transfer modes of that time)."""
    if pixels is None or w <= 0 or h <= 0:
        return None
    if not PX.can_unpack(fmt, gltype):
        return None
    img = PX.unpack(ctx, w, h, fmt, gltype, pixels)
    if int(fmt) in PX.SINGLE_FORMATS:
        return img
    if img.dtype == np.uint8:
        # 8-bit data keep their exact values (the common case): RGBA8 texels.
        rgba = np.rint(PX.to_rgba(img.astype(np.float64) / 255.0, fmt) * 255.0)
        return rgba.astype(np.uint8)
    # Clamped to [0, 1] when the command runs, after the pixel transfer operations.
    return PX.to_rgba(PX.normalized(img), fmt).astype(np.float32)


def glDrawPixels(width, height, format, type, pixels):
    ctx = _ctx()
    w, h = _int(width), _int(height)
    rgba = _rgba_image(ctx, w, h, format, type, pixels)
    return ctx.call("glDrawPixels", PX.draw_pixels, w, h, int(format), int(type), rgba)


def glPixelTransferf(pname, param):
    return _ctx().call("glPixelTransferf", PX.pixel_transfer, pname, float(param))


def glPixelTransferi(pname, param):
    return _ctx().call("glPixelTransferi", PX.pixel_transfer, pname, int(param))


# -- pixel maps (section 3.6.3) ---------------------------------------------------------------
_MAP_TYPES = {"f": np.float64, "ui": np.uint32, "us": np.uint16}


def _pixel_map(kind: str):
    name = f"glPixelMap{kind}v"

    def pixel_map(map, mapsize, values):
        """PyOpenGL's form: (map, mapsize, values) - values a sequence, array or number, of
        which the first ``mapsize`` are read."""
        n = int(mapsize)
        arr = np.asarray(values if values is not None else [], dtype=_MAP_TYPES[kind]).reshape(-1)
        if 1 <= n <= PT.MAX_PIXEL_MAP_TABLE and arr.size < n:
            raise ValueError(f"{name}: {arr.size} values given for a map of {n} entries")
        return _ctx().call(name, PT.pixel_map, map, n, arr[:max(n, 0)].copy(), kind)

    pixel_map.__name__ = name
    return pixel_map


glPixelMapfv = _pixel_map("f")
glPixelMapuiv = _pixel_map("ui")
glPixelMapusv = _pixel_map("us")


def _get_pixel_map(kind: str):
    name = f"glGetPixelMap{kind}v"

    def get_pixel_map(map, values=None):
        """PyOpenGL's return: a numpy array of the map's entries (float32, uint32, uint16), a
        numpy scalar for a map of one entry; copied into ``values`` too when given."""
        out = _ctx().call(name, PT.get_pixel_map, map, kind, compiled=False)
        if out is None:
            return None
        if values is not None:
            np.copyto(np.asarray(values).reshape(-1)[:out.size], out, casting="unsafe")
        return out[0] if out.size == 1 else out

    get_pixel_map.__name__ = name
    return get_pixel_map


glGetPixelMapfv = _get_pixel_map("f")
glGetPixelMapuiv = _get_pixel_map("ui")
glGetPixelMapusv = _get_pixel_map("us")


def glCopyPixels(x, y, width, height, type):
    return _ctx().call("glCopyPixels", PX.copy_pixels, _int(x), _int(y), _int(width),
                       _int(height), int(type))


def _int(v) -> int:
    return round(v) if isinstance(v, float) else int(v)


def _draw_typed(gltype, dtype):
    """PyOpenGL's glDrawPixels{ub,f,...}(format, pixels): width and height are the array's
    first two dimensions."""
    def draw(format, pixels):
        arr = np.asarray(pixels, dtype=dtype)
        return glDrawPixels(arr.shape[0], arr.shape[1], format, gltype, arr)
    return draw


glDrawPixelsub = _draw_typed(E.GL_UNSIGNED_BYTE, np.uint8)
glDrawPixelsb = _draw_typed(E.GL_BYTE, np.int8)
glDrawPixelsus = _draw_typed(E.GL_UNSIGNED_SHORT, np.uint16)
glDrawPixelss = _draw_typed(E.GL_SHORT, np.int16)
glDrawPixelsui = _draw_typed(E.GL_UNSIGNED_INT, np.uint32)
glDrawPixelsi = _draw_typed(E.GL_INT, np.int32)
glDrawPixelsf = _draw_typed(E.GL_FLOAT, np.float32)
