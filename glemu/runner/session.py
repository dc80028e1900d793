"""One run of a legacy script: the import hook, the virtual clock, seeded randomness, the GLUT
driver that counts frames, and the clean-up that leaves the process as it found it.

Frames: the N-th frame is the one the N-th display callback presents (at glutSwapBuffers for a
double-buffered window, when the callback returns for a single-buffered one) in the first
window the script creates.  Frame 1 is the script's initial state: idle and timer callbacks
start after it.  When nothing is pending (no redisplay posted, no idle function, no timer) the
run posts a redisplay itself, so a script that draws only on demand still reaches frame N.

Time (unless ``real_time``): the virtual clock (:mod:`glemu.runner.clock`) advances one step
per frame; when the main loop would wait for a timer it jumps to it; an idle callback that
posts no redisplay moves it one step too (so idle code waiting for time to pass sees it pass).
"""
from __future__ import annotations

import os
import random
import runpy
import signal
import sys
import time
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np

from glemu.runner.clock import VirtualClock, parse_dt

_real_sleep = time.sleep
_real_monotonic = time.monotonic

#: Main-loop iterations after a frame without another one before a run is declared stuck.
MAX_ITERATIONS_WITHOUT_FRAME = 100_000


class FrameNotReached(RuntimeError):
    """The run ended (or could go no further) before the frame it was asked for."""

    def __init__(self, message: str, frames: int = 0, target: int | None = None) -> None:
        super().__init__(message)
        self.frames = frames
        self.target = target


class _FrameReached(BaseException):
    """Raised from the frame's presentation to end the run (the script's ``except Exception``
    blocks do not catch it)."""


class _Abort(BaseException):
    """The driver gave up (stuck main loop, timeout); becomes FrameNotReached."""


@dataclass
class ScheduledEvent:
    """GLUT input delivered after frame ``frame - 1`` is presented, before frame ``frame``."""

    frame: int
    events: list[tuple]
    spec: str = ""


@dataclass
class RunOptions:
    frames: int | None = 1           # None: no frame target (an interactive window)
    size: tuple[int, int] | None = None
    argv: tuple[str, ...] = ()
    seed: int = 0
    dt: Fraction = Fraction(1, 60)
    real_time: bool = False
    headless: bool = True
    events: list[ScheduledEvent] = field(default_factory=list)
    capture: str = "framebuffer"     # or "window": read the glfw window back (tests)
    timeout: float | None = None     # wall-clock seconds


@dataclass
class Outcome:
    frame: np.ndarray | None = None  # the target frame, (H, W, 4) uint8, top row first
    frames: int = 0                  # frames presented
    exit_code: Any = None            # SystemExit.code when the script exited
    exited: bool = False

    @property
    def reached(self) -> bool:
        return self.frame is not None


# --------------------------------------------------------------------------- the driver

def _glut():
    from glemu.GLUT import _core, _window

    return _core, _window


class RunDriver:
    """The GLUT driver of a run (see :class:`glemu.GLUT._core.Driver`)."""

    def __init__(self, session: Session) -> None:
        self.session = session
        self.opts = session.opts
        self.clock = session.clock
        self.frames = 0
        self.since_frame = 0
        self.main = None
        self.result: np.ndarray | None = None
        self._events = sorted(self.opts.events, key=lambda e: e.frame)
        self._size_used = False

    # -- windows --------------------------------------------------------------------------------
    def windowed(self) -> bool:
        return not self.opts.headless

    def swap_interval(self) -> int:
        return 1 if (self.opts.real_time and self.opts.frames is None) else 0

    def initial_size(self, width: int, height: int) -> tuple[int, int]:
        """--size is the first window's size (later windows keep the size they ask for)."""
        if self.opts.size is not None and not self._size_used:
            self._size_used = True
            return self.opts.size
        return width, height

    def _main_window(self):
        """The script's first window (after it is gone, the first of those it makes next)."""
        core, _w = _glut()
        if (self.main is None or self.main.destroyed) and core.STATE.live_windows():
            self.main = min(core.STATE.live_windows(), key=lambda w: w.id)
        return self.main

    # -- time -----------------------------------------------------------------------------------
    def now_ms(self) -> int:
        if self.clock is not None:
            return self.clock.now_ms()
        return int(_real_monotonic() * 1000)

    def callbacks_started(self) -> bool:
        return self.frames >= 1

    # -- frames ---------------------------------------------------------------------------------
    def presented(self, window) -> None:
        if window is not self._main_window():
            return
        self.frames += 1
        self.since_frame = 0
        target = self.opts.frames
        if target is not None and self.frames >= target:
            self.result = self._capture(window)
            raise _FrameReached()
        if self.clock is not None:
            self.clock.step()

    def _capture(self, window) -> np.ndarray:
        if self.opts.capture == "window" and window.backend is not None:
            return window.backend.read_window(window.ctx.raw)
        return window.ctx.read_pixels()

    def take_events(self) -> list:
        out = []
        while self._events and self.frames >= 1 and self._events[0].frame <= self.frames + 1:
            scheduled = self._events.pop(0)
            out.extend((None, event) for event in scheduled.events)
        return out

    # -- waiting --------------------------------------------------------------------------------
    def sleep(self, next_timer_ms: int | None) -> None:
        core, _w = _glut()
        windowed = any(w.backend is not None for w in core.STATE.live_windows())
        if next_timer_ms is not None:
            if self.clock is not None:
                self.clock.advance(Fraction(next_timer_ms, 1000))
                if windowed:
                    from glemu.backends import window as W

                    W.poll_events()
            elif windowed:
                from glemu.backends import window as W

                W.wait_events(next_timer_ms / 1000.0)
            else:
                _real_sleep(next_timer_ms / 1000.0)
            return
        main = self._main_window()
        if self.opts.frames is not None and main is not None and not main.destroyed:
            main.work |= core.DISPLAY_WORK  # a static script: draw the next frame anyway
            return
        if windowed:
            from glemu.backends import window as W

            W.wait_events(None)
            return
        raise _Abort(f"after frame {self.frames} nothing can happen: no window to draw, no "
                     "redisplay, idle function or timer pending")

    def idle_done(self, work_pending: bool) -> None:
        if not work_pending and self.clock is not None:
            self.clock.step()

    def loop_event_done(self) -> None:
        if self.opts.frames is None:
            return
        self.since_frame += 1
        if self.since_frame > MAX_ITERATIONS_WITHOUT_FRAME:
            core, _w = _glut()
            why = ("the idle function never posted a redisplay"
                   if core.STATE.idle is not None else
                   "timers kept firing without posting a redisplay" if core.STATE.timers else
                   "nothing posted a redisplay")
            raise _Abort(f"the main loop ran {MAX_ITERATIONS_WITHOUT_FRAME} iterations after "
                         f"frame {self.frames} without presenting another ({why})")


# --------------------------------------------------------------------------- the session

class Session:
    """Runs ``script`` once with ``opts``; :meth:`run` returns an :class:`Outcome`."""

    def __init__(self, script: str, opts: RunOptions | None = None) -> None:
        self.script = os.path.abspath(script)
        self.opts = opts or RunOptions()
        if self.opts.frames is not None and int(self.opts.frames) < 1:
            raise ValueError(f"frames must be at least 1, got {self.opts.frames}")
        self.opts.dt = parse_dt(self.opts.dt)
        self.clock = None if self.opts.real_time else VirtualClock(self.opts.dt)
        self.driver: RunDriver | None = None

    def run(self) -> Outcome:
        if not os.path.isfile(self.script):
            raise FileNotFoundError(f"no such script: {self.script}")
        # Load GLUT and GL before the clock is patched into the time module.
        import glemu.GL  # noqa: F401
        from glemu import _current, config
        from glemu.GLUT import _core, _window
        from glemu.runner import importhook

        saved_argv, saved_path = sys.argv[:], sys.path[:]
        saved_config = dict(vars(config))
        saved_ctx = _current.ctx
        py_random, np_random = random.getstate(), np.random.get_state()
        saved_default_rng = np.random.default_rng
        self.driver = RunDriver(self)
        config.CALLS_WITHOUT_CONTEXT = "ignore"  # as PyOpenGL: see glemu.config
        _current.ctx = None  # the script starts with no context, as a process of its own does
        outcome = Outcome()
        _window.reset()
        old_driver = _core.set_driver(self.driver)
        self._seed()
        if self.clock is not None:
            self.clock.install()
        old_alarm = self._arm_timeout()
        try:
            with importhook.installed_for_run():
                sys.argv = [self.script, *map(str, self.opts.argv)]
                sys.path.insert(0, os.path.dirname(self.script))
                try:
                    runpy.run_path(self.script, run_name="__main__")
                except _FrameReached:
                    pass
                except SystemExit as exc:
                    outcome.exited, outcome.exit_code = True, exc.code
                except _Abort as exc:
                    raise FrameNotReached(f"frame {self.opts.frames} was never reached: {exc}",
                                          self.driver.frames, self.opts.frames) from None
        finally:
            self._disarm_timeout(old_alarm)
            try:
                _window.reset()
            finally:
                _core.set_driver(old_driver)
                from glemu.context import release_limbo

                release_limbo()
                if self.clock is not None:
                    self.clock.uninstall()
                sys.argv[:] = saved_argv
                sys.path[:] = saved_path
                for name in [n for n in vars(config) if not n.startswith("__")]:
                    if name not in saved_config:
                        delattr(config, name)
                for name, value in saved_config.items():
                    if not name.startswith("__"):
                        setattr(config, name, value)
                random.setstate(py_random)
                np.random.set_state(np_random)
                np.random.default_rng = saved_default_rng
                if saved_ctx is not None and not saved_ctx._released:
                    saved_ctx.make_current()
                else:
                    _current.ctx = None
        outcome.frames = self.driver.frames
        outcome.frame = self.driver.result
        return outcome

    def _seed(self) -> None:
        seed = int(self.opts.seed)
        random.seed(seed)
        np.random.seed(seed % (2 ** 32))
        original = np.random.default_rng
        sequence = np.random.SeedSequence(seed)

        def default_rng(seed=None):
            if seed is None:
                seed = sequence.spawn(1)[0]
            return original(seed)

        np.random.default_rng = default_rng

    def _arm_timeout(self):
        seconds = self.opts.timeout
        if not seconds or not hasattr(signal, "setitimer"):
            return None
        import threading

        if threading.current_thread() is not threading.main_thread():
            return None

        def expired(signum, frame):
            raise _Abort(f"the run took longer than {seconds:g} s (wall clock)")

        old = signal.signal(signal.SIGALRM, expired)
        signal.setitimer(signal.ITIMER_REAL, float(seconds))
        return old

    def _disarm_timeout(self, old) -> None:
        if old is None:
            return
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def run_script(path: str, *, frames: int = 1, size: tuple[int, int] | None = None,
               argv=(), seed: int = 0, dt: Fraction | str | float = Fraction(1, 60),
               real_time: bool = False, headless: bool = True, events=(),
               capture: str = "framebuffer", timeout: float | None = None) -> np.ndarray:
    """Run a legacy PyOpenGL/GLUT script in this process and return frame ``frames`` (an
    (H, W, 4) uint8 array, top row first).

    ``events``: :class:`ScheduledEvent` objects or ``--event`` strings (``"2:key:a"``).
    Exceptions the script raises propagate; a script that ends or exits before the frame, or
    stops making frames, raises :class:`FrameNotReached`.
    """
    from glemu.runner.events import parse_event

    scheduled = [e if isinstance(e, ScheduledEvent) else parse_event(e) for e in events]
    opts = RunOptions(frames=int(frames), size=size, argv=tuple(argv), seed=seed, dt=dt,
                      real_time=real_time, headless=headless, events=scheduled,
                      capture=capture, timeout=timeout)
    outcome = Session(path, opts).run()
    if outcome.frame is None:
        raise FrameNotReached(describe_unreached(outcome, opts.frames), outcome.frames,
                              opts.frames)
    return outcome.frame


def describe_unreached(outcome: Outcome, target: int | None) -> str:
    how = (f"exited (sys.exit({outcome.exit_code!r}))" if outcome.exited
           else "ended")
    return (f"the script {how} after {outcome.frames} frame"
            f"{'' if outcome.frames == 1 else 's'}; frame {target} was never reached")
