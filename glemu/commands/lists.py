"""Display-list commands (GL 2.1 specification, section 5.4)."""
from __future__ import annotations

import numpy as np

from glemu import _enums as E
from glemu.commands.errors import invalid_enum, invalid_operation, invalid_value
from glemu.context import RECORDER
from glemu.geometry import display_lists as DL

_CALL_LISTS_TYPES = {int(E.GL_BYTE): np.int8, int(E.GL_UNSIGNED_BYTE): np.uint8,
                     int(E.GL_SHORT): np.int16, int(E.GL_UNSIGNED_SHORT): np.uint16,
                     int(E.GL_INT): np.int32, int(E.GL_UNSIGNED_INT): np.uint32,
                     int(E.GL_FLOAT): np.float32}


def gen_lists(ctx, n: int) -> int:
    if n < 0:
        raise invalid_value("negative range")
    if n == 0:
        return 0
    start = 1
    names = sorted(ctx.lists)
    # the first run of n unused names
    for name in names:
        if name - start >= n:
            break
        if name >= start:
            start = name + 1
    for i in range(n):
        ctx.lists[start + i] = DL.DisplayList()
    return start


def new_list(ctx, name: int, mode: int) -> None:
    if name == 0:
        raise invalid_value("list name 0")
    if int(mode) not in (int(E.GL_COMPILE), int(E.GL_COMPILE_AND_EXECUTE)):
        raise invalid_enum("list mode")
    if ctx.compiling is not None:
        raise invalid_operation("glNewList while a list is being compiled")
    ctx.flush()
    ctx.compiling = DL.ListBuilder(int(name), int(mode))
    RECORDER.reset()
    RECORDER.open = True
    RECORDER.normal[0], RECORDER.base_color, RECORDER.base_tex = DL.NAN3, DL.NAN4, DL.NAN4


def end_list(ctx) -> None:
    builder = ctx.compiling
    if builder is None:
        raise invalid_operation("glEndList without glNewList")
    ctx.close_list_chunk()
    RECORDER.reset()
    ctx.compiling = None
    old = ctx.lists.get(builder.name)
    if old is not None:
        old.release()
    ctx.lists[builder.name] = DL.DisplayList(builder.items)


def call_list(ctx, name: int) -> None:
    ctx.execute_list(int(name))


def call_lists(ctx, n: int, gltype: int, lists) -> None:
    if n < 0:
        raise invalid_value("negative count")
    t = int(gltype)
    base = ctx.state.lists.base
    if t in _CALL_LISTS_TYPES:
        if isinstance(lists, (bytes, bytearray)):
            names = np.frombuffer(lists, dtype=_CALL_LISTS_TYPES[t])[:n]
        elif isinstance(lists, str):
            names = np.frombuffer(lists.encode("latin-1"), dtype=np.uint8)[:n]
        else:
            names = np.asarray(lists).reshape(-1)[:n]
        for v in names.tolist():
            # names are GLuint: the sum wraps (a GL_UNSIGNED_INT 0xFFFFFFFF is base - 1)
            ctx.execute_list((base + int(v)) & 0xFFFFFFFF)
    elif t in (int(E.GL_2_BYTES), int(E.GL_3_BYTES), int(E.GL_4_BYTES)):
        k = t - int(E.GL_2_BYTES) + 2
        data = bytes(lists)
        for i in range(n):
            v = 0
            for b in data[i * k:(i + 1) * k]:
                v = v * 256 + b
            ctx.execute_list((base + v) & 0xFFFFFFFF)
    else:
        raise invalid_enum("glCallLists type")


def list_base(ctx, base: int) -> None:
    ctx.state.lists.base = int(base)


def delete_lists(ctx, name: int, n: int) -> None:
    if n < 0:
        raise invalid_value("negative range")
    for i in range(int(name), int(name) + int(n)):
        lst = ctx.lists.pop(i, None)
        if lst is not None:
            lst.release()


def is_list(ctx, name: int) -> bool:
    return int(name) in ctx.lists and bool(ctx.lists[int(name)].items or True)
