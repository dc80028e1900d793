"""Run scenes on PyOpenGL + Mesa's OSMesa (llvmpipe), in a subprocess of the test process.

    python tests/osmesa_reference.py MODULE OUT.npz [WIDTH HEIGHT]

Each ``SCENES`` entry ``name: fn(gl)`` of the module ``MODULE`` (importable from tests/) is
drawn on a fresh OSMesa context (RGBA8, depth 24, stencil 8, a 16-bit accumulation buffer:
what Mesa's GLX visuals with GLUT_ACCUM have; EGL configs and FBOs have no accumulation buffer,
so tests/mesa_reference.py cannot give one).  ``fn`` may return a dict of extra arrays (query
results, error codes); they are saved as ``name.key`` beside the frame ``name``.  A scene whose
name ends with ``_noaccum`` gets a context without an accumulation buffer.
"""
from __future__ import annotations

import os
import sys

os.environ["PYOPENGL_PLATFORM"] = "osmesa"

import ctypes
import importlib

import numpy as np
from OpenGL import GL, osmesa


def run(module: str, width: int, height: int) -> dict[str, np.ndarray]:
    scenes = importlib.import_module(module).SCENES
    out: dict[str, np.ndarray] = {}
    for name, fn in scenes.items():
        accum_bits = 0 if name.endswith("_noaccum") else 16
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, accum_bits, None)
        buf = (ctypes.c_ubyte * (width * height * 4))()
        if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, width, height):
            raise RuntimeError("OSMesaMakeCurrent failed")
        extra = fn(GL) or {}
        GL.glFinish()
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        out[name] = np.frombuffer(data, np.uint8).reshape(height, width, 4)[::-1].copy()
        for key, value in extra.items():
            out[f"{name}.{key}"] = np.asarray(value)
        osmesa.OSMesaDestroyContext(ctx)
    return out


if __name__ == "__main__":
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    w, h = (int(sys.argv[3]), int(sys.argv[4])) if len(sys.argv) > 4 else (64, 64)
    np.savez(sys.argv[2], **run(sys.argv[1], w, h))
