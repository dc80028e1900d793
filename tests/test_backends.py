"""Headless backends: EGL and OSMesa render the same frame; selection by GLEMU_BACKEND; the EGL
-> OSMesa fallback warns; with no backend at all one error says what was tried and what to
install."""
from __future__ import annotations

import subprocess
import sys
import textwrap

import numpy as np
import pytest

import glemu
import glemu.backends as B
from glemu.error import BackendUnavailable


def _lit_scene(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0, 0, -3)
    gl.glRotatef(30, 1, 1, 0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_QUADS)
    for n, quad in (((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
                    ((1, 0, 0), ((1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1))),
                    ((0, 1, 0), ((-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)))):
        gl.glNormal3f(*n)
        for v in quad:
            gl.glVertex3f(*v)
    gl.glEnd()


def _frame(backend: str) -> np.ndarray:
    import glemu.GL as gl

    ctx = glemu.Context(48, 48, backend=backend)
    try:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        _lit_scene(gl)
        return ctx.read_pixels()
    finally:
        ctx.release()


def test_egl_and_osmesa_draw_the_same_frame():
    pytest.importorskip("ctypes")
    egl = _frame("egl")
    osmesa = _frame("osmesa")
    assert (egl[..., :3] > 0).any(axis=2).sum() > 500  # a lit cube, not an empty frame
    # Both are Mesa's llvmpipe behind different window-system layers: identical pixels.
    assert np.array_equal(egl, osmesa)
    assert B._shared["osmesa"].name == "osmesa"


def test_glemu_backend_variable_selects_osmesa():
    code = textwrap.dedent("""
        import glemu, glemu.backends as B
        ctx = glemu.Context(8, 8)
        print(B.describe()["backend"])
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env={**__import__("os").environ, "GLEMU_BACKEND": "osmesa"}, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "osmesa"


def test_unknown_backend_name_is_a_clear_error():
    with pytest.raises(BackendUnavailable, match="unknown backend 'vulkan'"):
        B.open_headless("vulkan")


def test_fallback_to_osmesa_warns_when_egl_fails(monkeypatch):
    from glemu.backends.osmesa import OSMesaBackend

    def broken():
        raise RuntimeError("no EGL display")

    monkeypatch.setattr(B, "_factories", lambda: {"egl": broken, "osmesa": OSMesaBackend})
    monkeypatch.setattr(B, "_shared", {k: v for k, v in B._shared.items() if k != "egl"})
    monkeypatch.delenv("GLEMU_BACKEND", raising=False)
    with pytest.warns(RuntimeWarning, match="EGL could not start, using osmesa"):
        backend = B.open_headless()
    assert backend.name == "osmesa"


def test_no_backend_at_all_names_what_was_tried(monkeypatch):
    def broken(msg):
        def f():
            raise OSError(msg)
        return f

    monkeypatch.setattr(B, "_factories", lambda: {"egl": broken("libEGL.so.1: not found"),
                                                  "osmesa": broken("libOSMesa not found")})
    monkeypatch.setattr(B, "_shared", {})
    monkeypatch.delenv("GLEMU_BACKEND", raising=False)
    with pytest.raises(BackendUnavailable) as info:
        B.open_headless()
    msg = str(info.value)
    assert "egl: OSError: libEGL.so.1: not found" in msg
    assert "osmesa: OSError: libOSMesa not found" in msg
    assert "apt-get install" in msg and "libosmesa6" in msg
