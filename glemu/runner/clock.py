"""The virtual clock of deterministic runs.

While installed, ``time.time``, ``time.perf_counter``, ``time.monotonic`` (and their ``_ns``
forms) return the virtual time, and ``time.sleep`` advances it instead of waiting.  The clock
only moves when told to: one step per presented frame (``--dt``, default 1/60 s), to the next
timer when the main loop would wait for it, and by what the program sleeps.  Time is kept as
an exact fraction, so millisecond values (GLUT_ELAPSED_TIME, timers) never drift.

``time.time`` starts at 2000-01-01T00:00:00Z (946684800), the others at 0.
"""
from __future__ import annotations

import math
import time
from fractions import Fraction

EPOCH = 946684800
_PATCHED = ("time", "time_ns", "perf_counter", "perf_counter_ns", "monotonic", "monotonic_ns",
            "sleep")


def parse_dt(text: str | float | Fraction) -> Fraction:
    """A frame step: ``1/60``, ``0.02`` or a number (seconds, > 0)."""
    try:
        value = Fraction(str(text).strip()) if not isinstance(text, Fraction) else text
    except (ValueError, ZeroDivisionError):
        raise ValueError(f"not a time step: {text!r} (give seconds, e.g. 1/60 or 0.02)") from None
    if value <= 0:
        raise ValueError(f"the time step must be positive, got {text!r}")
    return value


class VirtualClock:
    """Seconds since the run started, as a Fraction; patched into the ``time`` module."""

    def __init__(self, dt: Fraction | str | float = Fraction(1, 60)) -> None:
        self.dt = parse_dt(dt)
        self.t = Fraction(0)
        self._saved: dict[str, object] | None = None

    # -- reading ------------------------------------------------------------------------------
    def seconds(self) -> float:
        return float(self.t)

    def now_ms(self) -> int:
        return math.floor(self.t * 1000)

    # -- moving -------------------------------------------------------------------------------
    def step(self) -> None:
        """One frame's step."""
        self.t += self.dt

    def advance(self, seconds: Fraction | float) -> None:
        if seconds > 0:
            self.t += Fraction(seconds)

    def advance_to_ms(self, ms: int) -> None:
        """Jump forward to ``ms`` milliseconds (never backwards)."""
        target = Fraction(int(ms), 1000)
        self.t = max(self.t, target)

    # -- the time module ------------------------------------------------------------------------
    def install(self) -> None:
        if self._saved is not None:
            return
        self._saved = {name: getattr(time, name) for name in _PATCHED}
        time.time = lambda: float(EPOCH + self.t)
        time.time_ns = lambda: int((EPOCH + self.t) * 1_000_000_000)
        time.perf_counter = lambda: float(self.t)
        time.perf_counter_ns = lambda: int(self.t * 1_000_000_000)
        time.monotonic = lambda: float(self.t)
        time.monotonic_ns = lambda: int(self.t * 1_000_000_000)

        def sleep(seconds: float) -> None:
            if seconds < 0:
                raise ValueError("sleep length must be non-negative")
            self.advance(Fraction(seconds))

        time.sleep = sleep

    def uninstall(self) -> None:
        if self._saved is None:
            return
        for name, fn in self._saved.items():
            setattr(time, name, fn)
        self._saved = None

    @property
    def installed(self) -> bool:
        return self._saved is not None
