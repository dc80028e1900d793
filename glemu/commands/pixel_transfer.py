"""Pixel transfer modes and pixel maps (GL 2.1 specification, section 3.6.3) and the pixel
transfer operations (section 3.6.5) that glDrawPixels, glCopyPixels, glReadPixels (4.3.2) and
the texture image commands (3.8.1) apply, on the CPU with numpy.

Colour index and stencil index values are integers here: the specification leaves the number
of fraction bits of an index to the implementation, and Mesa keeps none (floating-point indices
are truncated when unpacked, shifts are integer shifts).  Lookups follow section 3.6.5: an
index is ANDed with the map size minus one; a colour component is clamped to [0, 1] and the
entry round(c * (size - 1)) is taken (halves to even, as Mesa's CPU path rounds them).
"""
from __future__ import annotations

import math

import numpy as np

from glemu import _enums as E
from glemu.commands.errors import invalid_enum, invalid_value
from glemu.state.pixels import PIXEL_MAP_NAMES

F32 = np.float32
MAX_PIXEL_MAP_TABLE = 256  # as Mesa

_FIRST_MAP = int(E.GL_PIXEL_MAP_I_TO_I)
_FIRST_SIZE = int(E.GL_PIXEL_MAP_I_TO_I_SIZE)
#: The maps indexed by an index (their sizes must be powers of two) and those holding indices.
_INDEXED = {"I_TO_I", "S_TO_S", "I_TO_R", "I_TO_G", "I_TO_B", "I_TO_A"}
_INDEX_VALUED = {"I_TO_I", "S_TO_S"}


def map_name(pname) -> str:
    """GL_PIXEL_MAP_x_TO_y -> "x_TO_y" (INVALID_ENUM for other values)."""
    i = int(pname) - _FIRST_MAP
    if not 0 <= i < len(PIXEL_MAP_NAMES):
        raise invalid_enum(f"pixel map 0x{int(pname):X}")
    return PIXEL_MAP_NAMES[i]


def size_query(pname: int) -> str | None:
    """The map a GL_PIXEL_MAP_x_TO_y_SIZE query names, or None."""
    i = int(pname) - _FIRST_SIZE
    return PIXEL_MAP_NAMES[i] if 0 <= i < len(PIXEL_MAP_NAMES) else None


# -- glPixelMap / glGetPixelMap (sections 3.6.3, 6.1.3) ----------------------------------------
def pixel_map(ctx, pname, mapsize: int, values: np.ndarray, kind: str) -> None:
    """glPixelMap{fv,uiv,usv}: ``values`` the first ``mapsize`` client values (float64 for fv,
    the unsigned integers otherwise).  Sizes run from 1 to GL_MAX_PIXEL_MAP_TABLE, and maps
    indexed by an index need a power of two (INVALID_VALUE).  Colour maps given as floats are
    clamped to [0, 1], as unsigned integers mapped so that the type's maximum is 1.0; index
    maps take the values as numbers (S_TO_S rounded to integers, as stencil values are)."""
    name = map_name(pname)
    n = int(mapsize)
    if n < 1 or n > MAX_PIXEL_MAP_TABLE:
        raise invalid_value(f"glPixelMap size {n}")
    if name in _INDEXED and n & (n - 1):
        raise invalid_value(f"glPixelMap size {n} of GL_PIXEL_MAP_{name} is not a power of two")
    v = np.asarray(values)
    if name in _INDEX_VALUED:
        entries = v.astype(np.float64)
        if name == "S_TO_S":
            entries = np.where(entries >= 0, np.floor(entries + 0.5), -np.floor(0.5 - entries))
    elif kind == "f":
        entries = np.clip(v.astype(np.float64), 0.0, 1.0)
    elif kind == "ui":
        entries = v.astype(np.float64) * (1.0 / 4294967295.0)
    else:  # Mesa multiplies by the single-precision reciprocal
        entries = v.astype(F32) * (F32(1.0) / F32(65535.0))
    ctx.state.pixel_maps.maps[name] = entries.astype(F32)


def get_pixel_map(ctx, pname, kind: str) -> np.ndarray:
    """glGetPixelMap{fv,uiv,usv}: the entries as float32, uint32 or uint16.  Colour maps map
    [0, 1] linearly onto the unsigned range (uiv truncating, usv rounding to nearest, as Mesa);
    index maps return their indices as integers, clamped to the type's range."""
    name = map_name(pname)
    m = ctx.state.pixel_maps.maps[name]
    if kind == "f":
        return m.copy()
    dtype = np.uint32 if kind == "ui" else np.uint16
    top = float(np.iinfo(dtype).max)
    if name in _INDEX_VALUED:
        return np.trunc(np.clip(m.astype(np.float64), 0.0, top)).astype(dtype)
    if kind == "ui":
        return np.trunc(m.astype(np.float64) * top).astype(dtype)
    return np.rint(m * F32(top)).astype(dtype)


def map_size(ctx, name: str) -> int:
    return int(ctx.state.pixel_maps.maps[name].size)


# -- glPixelTransfer (section 3.6.3, Table 3.2) -------------------------------------------------
_SCALE_BIAS = {int(getattr(E, f"GL_{c}_{k}")): (k, i)
               for i, c in enumerate(("RED", "GREEN", "BLUE", "ALPHA")) for k in ("SCALE", "BIAS")}
_BOOL_MODES = {int(E.GL_MAP_COLOR): "map_color", int(E.GL_MAP_STENCIL): "map_stencil"}
_INT_MODES = {int(E.GL_INDEX_SHIFT): "index_shift", int(E.GL_INDEX_OFFSET): "index_offset"}
_FLOAT_MODES = {int(E.GL_DEPTH_SCALE): "depth_scale", int(E.GL_DEPTH_BIAS): "depth_bias"}


def _round_half_away(v: float) -> int:
    return math.floor(v + 0.5) if v >= 0 else -math.floor(0.5 - v)


def pixel_transfer(ctx, pname, value) -> None:
    """glPixelTransfer{i,f}.  Boolean modes take value != 0; the integer modes (index shift
    and offset) are rounded to the nearest integer, as section 3.6.3 says for glPixelStoref."""
    p = int(pname)
    px = ctx.state.pixel
    if p in _SCALE_BIAS:
        kind, i = _SCALE_BIAS[p]
        attr = "scale" if kind == "SCALE" else "bias"
        values = list(getattr(px, attr))
        values[i] = float(F32(value))
        setattr(px, attr, tuple(values))
    elif p in _BOOL_MODES:
        setattr(px, _BOOL_MODES[p], float(value) != 0.0)
    elif p in _INT_MODES:
        setattr(px, _INT_MODES[p], _round_half_away(float(value)))
    elif p in _FLOAT_MODES:
        setattr(px, _FLOAT_MODES[p], float(F32(value)))
    else:
        raise invalid_enum(f"glPixelTransfer parameter 0x{p:X}")


def transfer_value(ctx, pname: int):
    """glGet of a pixel transfer mode or a map size, or None when ``pname`` is neither."""
    p = int(pname)
    px = ctx.state.pixel
    hit = _SCALE_BIAS.get(p)
    if hit is not None:
        kind, i = hit
        return (px.scale if kind == "SCALE" else px.bias)[i]
    for table in (_BOOL_MODES, _INT_MODES, _FLOAT_MODES):
        if p in table:
            return getattr(px, table[p])
    name = size_query(p)
    return None if name is None else map_size(ctx, name)


TRANSFER_PNAMES = (*_SCALE_BIAS, *_BOOL_MODES, *_INT_MODES, *_FLOAT_MODES,
                   *range(_FIRST_SIZE, _FIRST_SIZE + len(PIXEL_MAP_NAMES)))


# -- the operations on RGBA groups (section 3.6.5) ------------------------------------------------
def transfer_active(ctx) -> bool:
    """Whether the RGBA operations change colours: a scale or bias, or GL_MAP_COLOR."""
    px = ctx.state.pixel
    return px.map_color or px.scale != (1.0, 1.0, 1.0, 1.0) or px.bias != (0.0, 0.0, 0.0, 0.0)


def _lookup_components(ctx, c: np.ndarray) -> np.ndarray:
    """RGBA to RGBA lookup: each component clamped to [0, 1], then replaced by the entry
    round(c * (size - 1)) of its map (R_TO_R ... A_TO_A)."""
    maps = ctx.state.pixel_maps.maps
    out = np.empty_like(c)
    for i, name in enumerate(("R_TO_R", "G_TO_G", "B_TO_B", "A_TO_A")):
        m = maps[name]
        k = np.rint(np.clip(c[..., i], F32(0.0), F32(1.0)) * F32(m.size - 1)).astype(np.intp)
        out[..., i] = m[k]
    return out


def apply_transfer(ctx, rgba: np.ndarray, clamp: bool = True) -> np.ndarray:
    """Scale and bias (float32, as Mesa) of RGBA colours (uint8 or float), the RGBA to RGBA
    lookup when GL_MAP_COLOR is on, then the final clamp to [0, 1] (``clamp``): a float32
    image.  Mesa applies them to all four components, also to those the format lacked and
    unpacking filled in (alpha 1 of GL_RGB ...)."""
    # Mesa converts unsigned bytes by multiplying with the single-precision 1/255
    c = rgba.astype(F32) * (F32(1.0) / F32(255.0)) if rgba.dtype == np.uint8 \
        else rgba.astype(F32)
    px = ctx.state.pixel
    out = (c * np.asarray(px.scale, F32) + np.asarray(px.bias, F32)).astype(F32)
    if px.map_color:
        out = _lookup_components(ctx, out)
    return np.clip(out, F32(0.0), F32(1.0)).astype(F32) if clamp else out


# -- the operations on index groups (section 3.6.5) ---------------------------------------------
def index_values(image: np.ndarray) -> np.ndarray:
    """Unpacked colour or stencil indices (any element type; bool for GL_BITMAP) -> uint32, as
    Mesa unpacks them: floats truncated toward zero, signed values wrapped."""
    a = image[..., 0] if image.ndim == 3 else image
    if a.dtype.kind == "f":
        a = np.trunc(a.astype(np.float64))
    return a.astype(np.int64).astype(np.uint32)


def shift_offset(ctx, idx: np.ndarray) -> np.ndarray:
    """Arithmetic on indices: shifted left by GL_INDEX_SHIFT bits (right when negative), then
    GL_INDEX_OFFSET added (modulo 2^32, as unsigned integers)."""
    px = ctx.state.pixel
    s, o = px.index_shift, px.index_offset
    if s == 0 and o == 0:
        return idx
    v = idx.astype(np.uint64)
    if s > 0:
        v = v << np.uint64(min(s, 63))
    elif s < 0:
        v = v >> np.uint64(min(-s, 63))
    return ((v + np.uint64(o % (1 << 32))) & np.uint64(0xFFFFFFFF)).astype(np.uint32)


def index_to_rgba(ctx, image: np.ndarray) -> np.ndarray:
    """A colour index image in RGBA mode: shift and offset, then the colour index lookup
    (I_TO_R, I_TO_G, I_TO_B, I_TO_A, each index ANDed with its map's size minus one).  The
    RGBA scale, bias and RGBA to RGBA lookup do not apply to these groups."""
    idx = shift_offset(ctx, index_values(image))
    maps = ctx.state.pixel_maps.maps
    out = np.empty(idx.shape + (4,), dtype=F32)
    for i, name in enumerate(("I_TO_R", "I_TO_G", "I_TO_B", "I_TO_A")):
        m = maps[name]
        out[..., i] = m[(idx & np.uint32(m.size - 1)).astype(np.intp)]
    return out


def stencil_transfer(ctx, idx: np.ndarray) -> np.ndarray:
    """Stencil indices: shift and offset, then the S_TO_S lookup when GL_MAP_STENCIL is on."""
    v = shift_offset(ctx, idx.astype(np.uint32))
    if ctx.state.pixel.map_stencil:
        m = ctx.state.pixel_maps.maps["S_TO_S"]
        v = m[(v & np.uint32(m.size - 1)).astype(np.intp)].astype(np.int64).astype(np.uint32)
    return v


def stencil_active(ctx) -> bool:
    px = ctx.state.pixel
    return px.map_stencil or px.index_shift != 0 or px.index_offset != 0


def depth_active(ctx) -> bool:
    px = ctx.state.pixel
    return px.depth_scale != 1.0 or px.depth_bias != 0.0


def depth_transfer(ctx, depth: np.ndarray) -> np.ndarray:
    """Depth components: scaled and biased (float32), then clamped to [0, 1]."""
    px = ctx.state.pixel
    d = depth.astype(F32) * F32(px.depth_scale) + F32(px.depth_bias)
    return np.clip(d, F32(0.0), F32(1.0)).astype(F32)
