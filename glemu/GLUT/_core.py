"""GLUT's state, windows and the driver that connects the main loop to the outside world.

Models freeglut 3.4 (fg_internal.h: SFG_State, SFG_Structure, SFG_Window): one process-wide
:class:`GlutState`, windows with a work mask (init, display, size, position, visibility, full
screen) processed by the main loop, timers sorted by trigger time in milliseconds.

A window is a :class:`glemu.Context` whose framebuffer has the buffers the display mode asks for
(as Mesa's GLX visuals give them to freeglut: GLUT_DEPTH alone gives 32 depth bits, GLUT_STENCIL
gives 24 depth + 8 stencil bits, GLUT_MULTISAMPLE 4 samples, no GLUT_ALPHA no alpha bits), on a
headless backend or on a glfw window (:mod:`glemu.backends.window`).

The :class:`Driver` decides where windows live and how time passes; ``glemu run`` installs its
own (virtual clock, frame counting, snapshots).
"""
from __future__ import annotations

import heapq
import os
import sys
import time as _time
from dataclasses import dataclass, field
from typing import Any, Callable

from glemu.error import GLUTError, NotEmulatedError
from glemu.GLUT import _constants as K

# freeglut work mask bits (fg_internal.h).
INIT_WORK, POSITION_WORK, SIZE_WORK, ZORDER_WORK = 1 << 0, 1 << 1, 1 << 2, 1 << 3
FULL_SCREEN_WORK, VISIBILITY_WORK, DISPLAY_WORK = 1 << 4, 1 << 5, 1 << 6

EXEC_INIT, EXEC_RUNNING, EXEC_STOP = 0, 1, 2
MAX_MENUS = 3  # FREEGLUT_MAX_MENUS: one menu per mouse button

#: What a headless run reports as the screen: Xvfb's default screen (1280x1024, 96 dpi-ish
#: millimetres as Xvfb gives them), so window sizes computed from it match a Xvfb run.
HEADLESS_SCREEN = (1280, 1024, 325, 260)

_real_monotonic = _time.monotonic


# --------------------------------------------------------------------------- messages

def program_name() -> str:
    return STATE.program_name or (sys.argv[0] if sys.argv else "python")


def warning(message: str) -> None:
    """fgWarning: freeglut prints and carries on."""
    print(f"glemu GLUT ({program_name()}): {message}", file=sys.stderr)


def fatal(message: str) -> GLUTError:
    """fgError: freeglut prints and exits(1); glemu raises (a traceback, exit status 1)."""
    return GLUTError(message)


def need_init(name: str) -> None:
    """FREEGLUT_EXIT_IF_NOT_INITIALISED."""
    if not STATE.initialized:
        raise fatal(f"ERROR:  Function <{name}> called without first calling 'glutInit'.")


def need_window(name: str) -> Window:
    """FREEGLUT_EXIT_IF_NOT_INITIALISED + FREEGLUT_EXIT_IF_NO_WINDOW."""
    need_init(name)
    win = STATE.current_window
    if win is None:
        raise fatal(f"ERROR:  Function <{name}> called with no current window defined.")
    return win


def as_text(value: Any) -> str:
    if isinstance(value, (bytes, bytearray)):
        return bytes(value).decode("latin-1")
    return str(value)


# --------------------------------------------------------------------------- structures

@dataclass
class MenuEntry:
    label: str
    value: int = -1
    submenu: Menu | None = None


@dataclass
class Menu:
    id: int
    callback: Callable[[int], Any] | None
    entries: list[MenuEntry] = field(default_factory=list)
    data: Any = None
    destroy_callback: Callable[[], Any] | None = None


@dataclass(order=True)
class Timer:
    due_ms: int
    seq: int
    callback: Callable[[int], Any] = field(compare=False)
    value: int = field(compare=False, default=0)


class Window:
    """A top-level GLUT window: its context, callbacks, and freeglut's per-window state."""

    def __init__(self, wid: int, title: str, width: int, height: int, mode: int,
                 position: tuple[int, int] | None) -> None:
        self.id = wid
        self.title = title
        self.width, self.height = int(width), int(height)
        self.position = position if position is not None else (0, 0)
        self.position_given = position is not None
        self.mode = int(mode)
        self.double_buffered = bool(mode & K.GLUT_DOUBLE)
        self.ctx: Any = None
        self.backend: Any = None  # GlfwBackend when windowed
        self.callbacks: dict[str, Callable] = {}
        self.work = INIT_WORK
        self.visible = False
        self.desired_size = (self.width, self.height)
        self.desired_position = self.position
        self.desired_visibility: str | None = None
        self.fullscreen = False
        self.restore_geometry: tuple[int, int, int, int] | None = None
        self.menus: list[Menu | None] = [None] * MAX_MENUS
        self.cursor = int(K.GLUT_CURSOR_INHERIT)
        self.ignore_key_repeat = False
        self.data: Any = None
        self.mouse = (0, 0)
        self.buttons_down: set[int] = set()
        self.destroyed = False
        self.iconic = False
        self.map_pending = True  # the window system has not told us about it yet
        self.events: Any = None  # glfw event queue (glemu.GLUT._input.GlfwEvents)
        self.icon_title = title
        self.desired_z = 0
        self.joystick_poll = 0

    @property
    def has_depth(self) -> bool:
        return bool(self.mode & (K.GLUT_DEPTH | K.GLUT_STENCIL))

    def __repr__(self) -> str:
        return f"<GLUT window {self.id} {self.title!r} {self.width}x{self.height}>"


class GlutState:
    """fgState and fgStructure (freeglut's fg_init.c defaults)."""

    def __init__(self) -> None:
        self.initialized = False
        self.program_name: str | None = None
        self.display_mode = int(K.GLUT_RGBA | K.GLUT_SINGLE | K.GLUT_DEPTH)
        self.init_position, self.position_use = (-1, -1), False
        self.init_size, self.size_use = (300, 300), True
        self.windows: dict[int, Window] = {}
        self.menus: dict[int, Menu] = {}
        self.next_window_id = 0
        self.next_menu_id = 0
        self.current_window: Window | None = None
        self.current_menu: Menu | None = None
        self.to_destroy: list[Window] = []
        self.idle: Callable[[], Any] | None = None
        self.timers: list[Timer] = []
        self.timer_seq = 0
        self.menu_state_callback: Callable | None = None
        self.menu_status_callback: Callable | None = None
        self.action_on_close = int(K.GLUT_ACTION_EXIT)
        self.exec_state = EXEC_INIT
        self.key_repeat = int(K.GLUT_KEY_REPEAT_ON)
        self.modifiers: int | None = None  # None: outside an input callback
        self.time_origin_ms = 0
        self.direct_context = int(K.GLUT_TRY_DIRECT_CONTEXT)
        self.use_current_context = False
        self.force_iconic = False
        self.gl_debug = False
        self.aux_buffers = 1
        self.samples = 4
        self.skip_stale_motion = False
        self.stroke_join_dots = False
        self.allow_negative_position = False
        self.visualize_normals: dict[int, bool] = {}
        self.context_version = (1, 0)
        self.context_flags = 0
        self.context_profile = 0
        #: The menu shown by glemu's text menu in a window: (window, menu stack, button).
        self.active_menu: tuple[Window, list[Menu], int] | None = None

    def live_windows(self) -> list[Window]:
        return [w for w in self.windows.values() if not w.destroyed]


STATE = GlutState()


# --------------------------------------------------------------------------- the driver

class Driver:
    """How GLUT meets the world outside the program: windows, time, frames.

    The default one is what a GLUT program gets from ``glemu.install()``: a glfw window (or
    headless when ``GLEMU_HEADLESS=1``), real time, no frame limit.  ``glemu run`` installs a
    driver of its own (:mod:`glemu.runner.session`).
    """

    #: Open glfw windows (False: headless contexts).
    def windowed(self) -> bool:
        return os.environ.get("GLEMU_HEADLESS", "").strip().lower() not in ("1", "true", "yes")

    def swap_interval(self) -> int:
        return 1

    def initial_size(self, width: int, height: int) -> tuple[int, int]:
        """The size a new window gets when the program asks for ``width`` x ``height``."""
        return width, height

    def now_ms(self) -> int:
        """Milliseconds on the clock GLUT's timers and GLUT_ELAPSED_TIME use."""
        return int(_real_monotonic() * 1000)

    def callbacks_started(self) -> bool:
        """Whether idle and timer callbacks run yet (freeglut: always)."""
        return True

    def presented(self, window: Window) -> None:
        """A frame of ``window`` was presented (glutSwapBuffers, or the end of a single-buffered
        window's display callback)."""

    def take_events(self) -> list[tuple[Window | None, tuple]]:
        """Input events to deliver now, besides the window system's."""
        return []

    def sleep(self, next_timer_ms: int | None) -> None:
        """Nothing to do until the next timer (``None``: no timer) or input event."""
        if any(w.backend is not None for w in STATE.live_windows()):
            from glemu.backends import window as W

            timeout = None if next_timer_ms is None else max(0, next_timer_ms) / 1000.0
            W.wait_events(timeout)
            return
        if next_timer_ms is None:
            raise GLUTError("glutMainLoop: headless, with no redisplay, idle function or timer "
                            "pending, the program would wait forever for input that cannot come")
        _time.sleep(max(0, next_timer_ms) / 1000.0)

    def idle_done(self, work_pending: bool) -> None:
        """The idle callback returned; ``work_pending``: some window has work (a redisplay)."""

    def loop_event_done(self) -> None:
        """One glutMainLoopEvent iteration finished."""


DRIVER: list[Driver] = [Driver()]


def driver() -> Driver:
    return DRIVER[0]


def set_driver(new: Driver | None) -> Driver:
    """Install ``new`` (None: the default driver); returns the previous one."""
    old = DRIVER[0]
    DRIVER[0] = new if new is not None else Driver()
    return old


# --------------------------------------------------------------------------- timers

def add_timer(ms: int, callback: Callable, value: int) -> None:
    STATE.timer_seq += 1
    due = driver().now_ms() - STATE.time_origin_ms + max(0, int(ms))
    heapq.heappush(STATE.timers, Timer(due, STATE.timer_seq, callback, int(value)))


def elapsed_ms() -> int:
    return driver().now_ms() - STATE.time_origin_ms


def next_timer_in() -> int | None:
    """Milliseconds until the first timer is due (0 when overdue), None with no timers."""
    if not STATE.timers:
        return None
    return max(0, STATE.timers[0].due_ms - elapsed_ms())


# --------------------------------------------------------------------------- windows, contexts

_UNSUPPORTED_MODES = (
    (K.GLUT_INDEX, "GLUT_INDEX", "color-index windows"),
    (K.GLUT_STEREO, "GLUT_STEREO", "stereo windows"),
    (K.GLUT_LUMINANCE, "GLUT_LUMINANCE", "luminance windows"),
    (K.GLUT_AUX, "GLUT_AUX", "auxiliary color buffers"),
    (K.GLUT_AUX2 | K.GLUT_AUX3 | K.GLUT_AUX4, "GLUT_AUX2..4", "auxiliary color buffers"),
    (K.GLUT_SRGB, "GLUT_SRGB", "sRGB framebuffers"),
)


def check_display_mode(mode: int) -> None:
    for bits, name, what in _UNSUPPORTED_MODES:
        if mode & int(bits):
            raise NotEmulatedError(f"glutInitDisplayMode({name})", f"glemu has no {what}")


def mode_possible(mode: int) -> bool:
    return not any(mode & int(bits) for bits, _n, _w in _UNSUPPORTED_MODES)


def framebuffer_kwargs(mode: int) -> dict:
    """glemu.Context arguments for a GLUT display mode, as a GLUT window on Mesa has them."""
    depth = bool(mode & (K.GLUT_DEPTH | K.GLUT_STENCIL))
    stencil = bool(mode & K.GLUT_STENCIL)
    return {
        "alpha": bool(mode & K.GLUT_ALPHA),
        "depth": depth,
        "stencil": stencil,
        "depth_bits": 24 if stencil else 32,
        "samples": STATE.samples if mode & K.GLUT_MULTISAMPLE else 0,
        "double_buffered": bool(mode & K.GLUT_DOUBLE),
        "accum": bool(mode & K.GLUT_ACCUM),
    }


def make_current(win: Window | None) -> None:
    """fgSetWindow: the window's context becomes current (GL calls go to it)."""
    STATE.current_window = win
    if win is not None and win.ctx is not None and not win.destroyed:
        from glemu import _current

        if _current.ctx is not win.ctx:
            win.ctx.make_current()
        elif win.backend is not None:
            win.backend.make_current()


def resize_framebuffer(win: Window, width: int, height: int) -> None:
    """Give the window's context a framebuffer of the new size (contents undefined, as after a
    window resize)."""
    from glemu.render.framebuffer import Framebuffer

    ctx = win.ctx
    width, height = max(1, int(width)), max(1, int(height))
    if ctx.size == (width, height):
        return
    ctx.make_current()
    ctx.flush()
    old = ctx.framebuffer
    ctx.framebuffer = Framebuffer(ctx.mgl, ctx.raw, width, height, alpha=old.alpha,
                                  depth=old.depth, stencil=old.stencil, samples=old.samples,
                                  depth_bits=old.depth_bits or 24)
    old.release()
    ctx.framebuffer.bind()
    ctx.renderer.pipeline.invalidate()


def present(win: Window) -> None:
    """Show the window's framebuffer: blit it to the glfw window (windowed) and swap."""
    ctx = win.ctx
    ctx.make_current()
    ctx.flush()
    if win.backend is not None:
        w, h = ctx.size
        win.backend.present(ctx.framebuffer.resolve(), w, h, ctx.raw)
        ctx.framebuffer.bind()
        ctx.renderer.pipeline.invalidate()


def invoke(win: Window, name: str, *args: Any) -> bool:
    """INVOKE_WCB: make ``win`` current and call its ``name`` callback; False when unset."""
    callback = win.callbacks.get(name)
    if callback is None or win.destroyed:
        return False
    make_current(win)
    callback(*args)
    return True


def window_by_id(wid: int) -> Window | None:
    win = STATE.windows.get(int(wid))
    return None if win is None or win.destroyed else win
