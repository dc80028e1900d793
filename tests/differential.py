"""The differential harness: one drawing function, run on Mesa's fixed-function pipeline
(PyOpenGL on a headless EGL compatibility context) and on glemu, and the two frames compared.

A scene is ``scene(gl)`` or ``scene(gl, glu)``: it calls ``gl.glBegin(...)`` etc. on whichever
module it is handed (``OpenGL.GL`` or ``glemu.GL``), so the very same calls reach both.

Tolerance: a pixel *differs* when any channel differs by more than ``max_diff`` (default 1: a
careful GLSL evaluation of the fixed-function equations matches Mesa to within one level per
channel).  ``Comparison.assert_close(max_pixels=N)`` allows N such pixels (edge pixels where a
vertex lands exactly on a pixel centre can round either way).
"""
from __future__ import annotations

import inspect
from dataclasses import dataclass

import mesa_reference as MR  # noqa: F401  (must be imported before OpenGL)
import numpy as np
import OpenGL.GL as PGL
import OpenGL.GLU as PGLU


@dataclass
class Comparison:
    expected: np.ndarray  # Mesa
    actual: np.ndarray  # glemu
    max_diff: int = 1

    @property
    def diff(self) -> np.ndarray:
        return np.abs(self.expected.astype(np.int16) - self.actual.astype(np.int16)).max(axis=2)

    @property
    def differing(self) -> int:
        return int((self.diff > self.max_diff).sum())

    @property
    def drawn(self) -> int:
        """Pixels Mesa drew (not the clear colour) - to check a scene is not empty."""
        return int((self.expected != self.expected[0, 0]).any(axis=2).sum())

    def assert_close(self, max_pixels: int = 0, min_drawn: int = 1) -> None:
        assert self.drawn >= min_drawn, f"the scene drew only {self.drawn} pixels on Mesa"
        assert self.differing <= max_pixels, (
            f"{self.differing} pixels differ by more than {self.max_diff} "
            f"(allowed {max_pixels}); largest difference {int(self.diff.max())}")


def _call(scene, gl, glu):
    n = len(inspect.signature(scene).parameters)
    return scene(gl, glu) if n >= 2 else scene(gl)


class Differential:
    """A Mesa reference context and a glemu context of the same size."""

    def __init__(self, width: int = 64, height: int = 64) -> None:
        import glemu
        import glemu.GL as EGL
        import glemu.GLU as EGLU

        self.width, self.height = width, height
        self.mesa = MR.MesaReference(width, height)
        self.glemu = glemu.Context(width, height)
        self.egl, self.eglu = EGL, EGLU

    def mesa_frame(self, scene, clear=(0.0, 0.0, 0.0, 0.0)) -> np.ndarray:
        return self.mesa.render(lambda: _call(scene, PGL, PGLU), clear_color=clear)

    def glemu_frame(self, scene, clear=(0.0, 0.0, 0.0, 0.0)) -> np.ndarray:
        gl = self.egl
        self.glemu.reset()
        gl.glClearColor(*clear)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        _call(scene, gl, self.eglu)
        err = self.glemu.take_error()
        assert err == 0, f"glemu left GL error 0x{err:X}"
        return self.glemu.read_pixels()

    def compare(self, scene, clear=(0.0, 0.0, 0.0, 0.0), max_diff: int = 1) -> Comparison:
        expected = self.mesa_frame(scene, clear)
        actual = self.glemu_frame(scene, clear)
        return Comparison(expected, actual, max_diff)

    def close(self) -> None:
        self.glemu.release()
        self.mesa.close()
