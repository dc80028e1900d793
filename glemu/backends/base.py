"""The common base of glemu's backends (EGL, OSMesa, glfw window)."""
from __future__ import annotations

import abc

import moderngl


class Backend(abc.ABC):
    """A GL 3.3 core context for glemu's shaders, plus the means to reach it.

    ``ctx`` is the moderngl context; ``get_proc_address(name)`` returns the address of a GL entry
    point (for the few fixed-function-free core calls moderngl does not wrap); ``make_current()``
    makes this backend's context current on the calling thread.
    """

    name: str = "base"
    ctx: moderngl.Context
    #: GL object name of the framebuffer that "the window" is (0 for a real window).
    window_framebuffer: int | None = None

    @abc.abstractmethod
    def get_proc_address(self, name: str) -> int:
        """Address of GL function ``name`` in this context (0 when missing)."""

    def make_current(self) -> None:
        self.ctx.__enter__()

    def swap_buffers(self) -> None:
        """Present the back buffer (windowed backends); a no-op offscreen where there is none."""

    #: Set by ``open_headless``: one context shared by every glemu.Context of the process,
    #: which lives as long as the process (releasing it would break the others).
    shared: bool = False

    def release(self) -> None:
        if self.shared:
            return
        try:
            self.ctx.release()
        except Exception:  # noqa: BLE001 - releasing a dead context must not raise
            pass
