"""Display lists (GL 2.1 specification, section 5.4)."""
from __future__ import annotations

from glemu.commands import lists as LS
from glemu.context import RECORDER
from glemu.error import NotEmulatedError
from glemu.GL._immediate import _ctx


def glGenLists(range):
    return _ctx().call("glGenLists", LS.gen_lists, int(range), compiled=False)


def glNewList(list, mode):
    return _ctx().call("glNewList", LS.new_list, int(list), mode, compiled=False)


def glEndList():
    return _ctx().call("glEndList", LS.end_list, compiled=False)


def _not_inside_begin(name):
    """Section 2.6.3 allows glCallList(s) between glBegin and glEnd, for lists of vertex
    commands; glemu compiles a list's geometry into whole primitives, so it cannot splice a
    list into an open one."""
    if RECORDER.active:
        raise NotEmulatedError(name, "between glBegin and glEnd")


def glCallList(list):
    _not_inside_begin("glCallList")
    return _ctx().call_list("glCallList", LS.call_list, int(list))


def glCallLists(*args):
    """glCallLists(n, type, lists) or PyOpenGL's glCallLists(lists)."""
    _not_inside_begin("glCallLists")
    if len(args) == 1:
        lists = args[0]
        if isinstance(lists, (bytes, bytearray, str)):
            n, t = len(lists), 0x1401
        else:
            import numpy as np

            arr = np.asarray(lists)
            n, t = arr.size, 0x1405  # GL_UNSIGNED_INT
            lists = arr.astype(np.uint32)
        return _ctx().call_list("glCallLists", LS.call_lists, n, t, lists)
    n, t, lists = args
    return _ctx().call_list("glCallLists", LS.call_lists, int(n), t, lists)


def glListBase(base):
    return _ctx().call("glListBase", LS.list_base, int(base))


def glDeleteLists(list, range):
    return _ctx().call("glDeleteLists", LS.delete_lists, int(list), int(range), compiled=False)


def glIsList(list):
    """1 or 0, an int as PyOpenGL returns GLboolean results."""
    r = _ctx().call("glIsList", LS.is_list, int(list), compiled=False)
    return None if r is None else int(bool(r))
