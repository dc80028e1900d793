"""Headless EGL: Mesa's surfaceless platform without a GPU, the GPU's driver where there is one."""
from __future__ import annotations

import ctypes
import ctypes.util
import os

import moderngl

from glemu.backends.base import Backend


class EGLBackend(Backend):
    name = "egl"

    def __init__(self) -> None:
        os.environ.setdefault("EGL_PLATFORM", "surfaceless")
        path = ctypes.util.find_library("EGL") or "libEGL.so.1"
        self._egl = ctypes.CDLL(path)
        self._egl.eglGetProcAddress.restype = ctypes.c_void_p
        self._egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
        self.ctx = moderngl.create_standalone_context(backend="egl", require=330)

    def get_proc_address(self, name: str) -> int:
        return self._egl.eglGetProcAddress(name.encode("ascii")) or 0
