"""A glfw window with a GL 3.3 core context: what a GLUT window is when glemu runs windowed.

glemu never draws into the window's own framebuffer: it renders into its offscreen framebuffer
(:class:`glemu.render.framebuffer.Framebuffer`, with the buffers the program's display mode asks
for) exactly as it does headless, and :meth:`GlfwBackend.present` blits that framebuffer to the
window and swaps.  So a windowed frame and a headless frame of the same program are the same
pixels; the window only shows them.

glfw's input callbacks are forwarded to ``handlers`` (an object with ``on_key``, ``on_char``,
``on_mouse_button``, ``on_cursor_pos``, ``on_cursor_enter``, ``on_scroll``, ``on_resize``,
``on_move``, ``on_close``, ``on_iconify`` methods); the GLUT layer turns them into GLUT callbacks.
"""
from __future__ import annotations

import ctypes
import os
from typing import Any

import moderngl

from glemu.backends.base import Backend
from glemu.error import BackendUnavailable

GL_READ_FRAMEBUFFER, GL_DRAW_FRAMEBUFFER = 0x8CA8, 0x8CA9
GL_COLOR_BUFFER_BIT, GL_NEAREST, GL_SCISSOR_TEST = 0x4000, 0x2600, 0x0C11
GL_BACK = 0x0405

_glfw_ready = False


def _glfw():
    """Import and initialise glfw once; BackendUnavailable (with the reason) when it cannot."""
    global _glfw_ready
    try:
        import glfw
    except ImportError as exc:  # pragma: no cover - glfw is a dependency
        raise BackendUnavailable(f"glfw is not installed: {exc}") from exc
    if not _glfw_ready:
        errors: list[str] = []
        glfw.set_error_callback(lambda code, text: errors.append(
            text.decode() if isinstance(text, bytes) else str(text)))
        if not glfw.init():
            detail = "; ".join(errors) or "glfw.init() failed"
            where = os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
            hint = "" if where else " (no DISPLAY is set)"
            raise BackendUnavailable(f"cannot open a window{hint}: {detail}. Run headless with "
                                     "--headless, or start an X server (e.g. Xvfb).")
        glfw.set_error_callback(None)
        _glfw_ready = True
    return glfw


def display_available() -> bool:
    """Whether a glfw window could be opened here (a display is reachable)."""
    try:
        _glfw()
    except BackendUnavailable:
        return False
    return True


def screen_size() -> tuple[int, int, int, int]:
    """(width, height, width_mm, height_mm) of the primary monitor."""
    glfw = _glfw()
    monitor = glfw.get_primary_monitor()
    mode = glfw.get_video_mode(monitor)
    mm_w, mm_h = glfw.get_monitor_physical_size(monitor)
    return int(mode.size.width), int(mode.size.height), int(mm_w), int(mm_h)


class GlfwBackend(Backend):
    """One glfw window (and its GL 3.3 core context)."""

    name = "glfw"
    window_framebuffer = 0

    def __init__(self, width: int, height: int, title: str = "", *,
                 position: tuple[int, int] | None = None, decorated: bool = True,
                 visible: bool = True, swap_interval: int = 0,
                 handlers: Any = None) -> None:
        glfw = _glfw()
        self._glfw = glfw
        glfw.default_window_hints()
        glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
        glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
        glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
        glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, True)
        # The window's own buffers only receive the blit: no depth, stencil or samples needed.
        glfw.window_hint(glfw.DEPTH_BITS, 0)
        glfw.window_hint(glfw.STENCIL_BITS, 0)
        glfw.window_hint(glfw.SAMPLES, 0)
        glfw.window_hint(glfw.DOUBLEBUFFER, True)
        glfw.window_hint(glfw.DECORATED, bool(decorated))
        glfw.window_hint(glfw.VISIBLE, False)
        glfw.window_hint(glfw.FOCUS_ON_SHOW, True)
        win = glfw.create_window(int(width), int(height), title or " ", None, None)
        if not win:
            raise BackendUnavailable("glfw could not create a window with a GL 3.3 core context")
        self.window = win
        if position is not None:
            glfw.set_window_pos(win, int(position[0]), int(position[1]))
        glfw.make_context_current(win)
        glfw.swap_interval(int(swap_interval))
        self.ctx = moderngl.create_context()
        self.handlers = handlers
        self._install_callbacks()
        if visible:
            glfw.show_window(win)

    # -- Backend -------------------------------------------------------------------------------
    def get_proc_address(self, name: str) -> int:
        self._glfw.make_context_current(self.window)
        addr = self._glfw.get_proc_address(name)
        return int(addr or 0)

    def make_current(self) -> None:
        self._glfw.make_context_current(self.window)

    def present(self, source_fbo: int, width: int, height: int, raw) -> None:
        """Blit glemu's (resolved) framebuffer ``source_fbo`` to the window and swap.

        The blit is subject to the scissor test (GL 3.3 core, section 4.3.2), so it is turned
        off for the copy; the caller re-applies glemu's pipeline state afterwards.
        """
        glfw = self._glfw
        glfw.make_context_current(self.window)
        fb_w, fb_h = glfw.get_framebuffer_size(self.window)
        raw.glDisable(GL_SCISSOR_TEST)
        raw.glColorMask(1, 1, 1, 1)
        raw.glBindFramebuffer(GL_READ_FRAMEBUFFER, source_fbo)
        raw.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0)
        raw.glDrawBuffer(GL_BACK)
        raw.glBlitFramebuffer(0, 0, int(width), int(height), 0, 0, int(fb_w), int(fb_h),
                              GL_COLOR_BUFFER_BIT, GL_NEAREST)
        glfw.swap_buffers(self.window)

    def read_window(self, raw) -> Any:
        """The window's back buffer as (H, W, 4) uint8, top row first (for tests: call right
        after a blit, before anything else draws)."""
        import numpy as np

        glfw = self._glfw
        glfw.make_context_current(self.window)
        w, h = glfw.get_framebuffer_size(self.window)
        out = np.empty((h, w, 4), np.uint8)
        raw.glBindFramebuffer(GL_READ_FRAMEBUFFER, 0)
        raw.glReadBuffer(GL_BACK)
        raw.glPixelStorei(0x0D05, 1)  # GL_PACK_ALIGNMENT
        raw.glReadPixels(0, 0, w, h, 0x1908, 0x1401, out.ctypes.data_as(ctypes.c_void_p))
        return np.ascontiguousarray(out[::-1])

    def release(self) -> None:
        if self.window is None:
            return
        glfw = self._glfw
        try:
            glfw.make_context_current(self.window)
            self.ctx.release()
        except Exception:  # noqa: BLE001 - a dead context must not stop the window closing
            pass
        glfw.destroy_window(self.window)
        self.window = None

    # -- window operations ----------------------------------------------------------------------
    def set_title(self, title: str) -> None:
        self._glfw.set_window_title(self.window, title or " ")

    def set_size(self, width: int, height: int) -> None:
        self._glfw.set_window_size(self.window, int(width), int(height))

    def size(self) -> tuple[int, int]:
        w, h = self._glfw.get_framebuffer_size(self.window)
        return int(w), int(h)

    def set_position(self, x: int, y: int) -> None:
        self._glfw.set_window_pos(self.window, int(x), int(y))

    def position(self) -> tuple[int, int]:
        x, y = self._glfw.get_window_pos(self.window)
        return int(x), int(y)

    def frame_size(self) -> tuple[int, int, int, int]:
        """(left, top, right, bottom) decoration sizes."""
        return tuple(int(v) for v in self._glfw.get_window_frame_size(self.window))

    def show(self) -> None:
        self._glfw.show_window(self.window)

    def hide(self) -> None:
        self._glfw.hide_window(self.window)

    def iconify(self) -> None:
        self._glfw.iconify_window(self.window)

    def raise_window(self) -> None:
        self._glfw.focus_window(self.window)

    def set_fullscreen(self, on: bool, restore: tuple[int, int, int, int] | None = None) -> None:
        glfw = self._glfw
        if on:
            monitor = glfw.get_primary_monitor()
            mode = glfw.get_video_mode(monitor)
            glfw.set_window_monitor(self.window, monitor, 0, 0, mode.size.width,
                                    mode.size.height, mode.refresh_rate)
        else:
            x, y, w, h = restore if restore is not None else (0, 0, 300, 300)
            glfw.set_window_monitor(self.window, None, x, y, w, h, 0)

    def set_cursor(self, shape: int | None) -> None:
        """A glfw standard cursor shape, or None to hide the cursor."""
        glfw = self._glfw
        if shape is None:
            glfw.set_input_mode(self.window, glfw.CURSOR, glfw.CURSOR_HIDDEN)
            return
        glfw.set_input_mode(self.window, glfw.CURSOR, glfw.CURSOR_NORMAL)
        glfw.set_cursor(self.window, glfw.create_standard_cursor(shape) if shape else None)

    def warp_pointer(self, x: int, y: int) -> None:
        self._glfw.set_cursor_pos(self.window, float(x), float(y))

    def cursor_pos(self) -> tuple[int, int]:
        x, y = self._glfw.get_cursor_pos(self.window)
        return int(x), int(y)

    def should_close(self) -> bool:
        return bool(self._glfw.window_should_close(self.window))

    def clear_close(self) -> None:
        self._glfw.set_window_should_close(self.window, False)

    # -- events -----------------------------------------------------------------------------------
    def _install_callbacks(self) -> None:
        glfw, win = self._glfw, self.window
        glfw.set_input_mode(win, glfw.LOCK_KEY_MODS, True)

        def forward(method: str):
            def callback(_window, *args):
                handler = getattr(self.handlers, method, None)
                if handler is not None:
                    handler(*args)
            return callback

        # Keep references: glfw holds only the ctypes wrappers.
        self._callbacks = {
            "key": forward("on_key"), "char": forward("on_char"),
            "button": forward("on_mouse_button"), "pos": forward("on_cursor_pos"),
            "enter": forward("on_cursor_enter"), "scroll": forward("on_scroll"),
            "size": forward("on_resize"), "move": forward("on_move"),
            "close": forward("on_close"), "iconify": forward("on_iconify"),
        }
        glfw.set_key_callback(win, self._callbacks["key"])
        glfw.set_char_callback(win, self._callbacks["char"])
        glfw.set_mouse_button_callback(win, self._callbacks["button"])
        glfw.set_cursor_pos_callback(win, self._callbacks["pos"])
        glfw.set_cursor_enter_callback(win, self._callbacks["enter"])
        glfw.set_scroll_callback(win, self._callbacks["scroll"])
        glfw.set_framebuffer_size_callback(win, self._callbacks["size"])
        glfw.set_window_pos_callback(win, self._callbacks["move"])
        glfw.set_window_close_callback(win, self._callbacks["close"])
        glfw.set_window_iconify_callback(win, self._callbacks["iconify"])


def poll_events() -> None:
    _glfw().poll_events()


def wait_events(timeout: float | None) -> None:
    glfw = _glfw()
    if timeout is None:
        glfw.wait_events()
    else:
        glfw.wait_events_timeout(max(0.0, float(timeout)))


__all__ = ["GlfwBackend", "display_available", "poll_events", "screen_size", "wait_events"]
