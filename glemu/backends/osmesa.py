"""OSMesa: Mesa's off-screen renderer through ctypes, handed to moderngl as its function loader."""
from __future__ import annotations

import ctypes
import ctypes.util
from collections import deque

import moderngl

from glemu.backends.base import Backend

# OSMesa attribute tokens (GL/osmesa.h, Mesa).
_OSMESA_FORMAT = 0x22
_OSMESA_RGBA = 0x1908
_OSMESA_DEPTH_BITS = 0x30
_OSMESA_STENCIL_BITS = 0x31
_OSMESA_ACCUM_BITS = 0x32
_OSMESA_PROFILE = 0x33
_OSMESA_CORE_PROFILE = 0x34
_OSMESA_CONTEXT_MAJOR_VERSION = 0x36
_OSMESA_CONTEXT_MINOR_VERSION = 0x37
_GL_UNSIGNED_BYTE = 0x1401


def _load_library() -> ctypes.CDLL:
    for candidate in (ctypes.util.find_library("OSMesa"), "libOSMesa.so.8", "libOSMesa.so.6",
                      "libOSMesa.so"):
        if not candidate:
            continue
        try:
            return ctypes.CDLL(candidate)
        except OSError:
            continue
    raise OSError("libOSMesa not found (Debian/Ubuntu: apt-get install libosmesa6)")


class _Loader:
    """The object moderngl's ``create_context(context=...)`` calls into."""

    def __init__(self, backend: "OSMesaBackend") -> None:
        self._backend = backend

    def load_opengl_function(self, name: str) -> int:
        return self._backend.get_proc_address(name)

    def __enter__(self) -> None:
        self._backend._make_current_raw()

    def __exit__(self, *exc: object) -> None:
        pass

    def release(self) -> None:
        self._backend._destroy()


class OSMesaBackend(Backend):
    name = "osmesa"

    def __init__(self) -> None:
        lib = _load_library()
        lib.OSMesaCreateContextAttribs.restype = ctypes.c_void_p
        lib.OSMesaCreateContextAttribs.argtypes = [ctypes.POINTER(ctypes.c_int), ctypes.c_void_p]
        lib.OSMesaMakeCurrent.restype = ctypes.c_ubyte
        lib.OSMesaMakeCurrent.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint,
                                          ctypes.c_int, ctypes.c_int]
        lib.OSMesaGetProcAddress.restype = ctypes.c_void_p
        lib.OSMesaGetProcAddress.argtypes = [ctypes.c_char_p]
        lib.OSMesaDestroyContext.argtypes = [ctypes.c_void_p]
        self._lib = lib
        attrs = (ctypes.c_int * 13)(
            _OSMESA_FORMAT, _OSMESA_RGBA, _OSMESA_DEPTH_BITS, 24, _OSMESA_STENCIL_BITS, 8,
            _OSMESA_PROFILE, _OSMESA_CORE_PROFILE, _OSMESA_CONTEXT_MAJOR_VERSION, 3,
            _OSMESA_CONTEXT_MINOR_VERSION, 3, 0,
        )
        self._handle = lib.OSMesaCreateContextAttribs(attrs, None)
        if not self._handle:
            raise RuntimeError("OSMesaCreateContextAttribs failed for a 3.3 core context")
        # OSMesa needs a client buffer to be current; glemu renders into its own framebuffer
        # objects, so a 1x1 buffer is enough.
        self._buffer = (ctypes.c_ubyte * 4)()
        self._make_current_raw()
        ctx = moderngl.Context.__new__(moderngl.Context)
        ctx.mglo, ctx.version_code = moderngl.mgl.create_context(context=_Loader(self))
        ctx._info = None
        ctx._extensions = None
        ctx.extra = None
        ctx._gc_mode = None
        ctx._objects = deque()
        ctx._screen = None
        ctx.fbo = None
        if ctx.version_code < 330:
            raise RuntimeError(f"OSMesa gave GL {ctx.version_code}, glemu needs 3.3")
        self.ctx = ctx

    def _make_current_raw(self) -> None:
        if not self._lib.OSMesaMakeCurrent(self._handle, self._buffer, _GL_UNSIGNED_BYTE, 1, 1):
            raise RuntimeError("OSMesaMakeCurrent failed")

    def _destroy(self) -> None:
        if self._handle:
            self._lib.OSMesaDestroyContext(self._handle)
            self._handle = None

    def get_proc_address(self, name: str) -> int:
        return self._lib.OSMesaGetProcAddress(name.encode("ascii")) or 0
