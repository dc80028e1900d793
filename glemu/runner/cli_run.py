"""``glemu run [options] SCRIPT.py [script args]``: run a legacy PyOpenGL + GLUT program on glemu.

Exit status: 0 when the frame target was reached (and the snapshot written) or, with no target,
the status the program exits with; 1 when the program raised (its traceback is printed), called
something glemu does not emulate (named, with the file and line of the call), or ended before
its frame; 2 for bad options.
"""
from __future__ import annotations

import argparse
import os
import sys
from typing import Any

_EPILOG = """\
frames and time:
  The N-th frame is the one the N-th display callback presents in the script's first window.
  Frame 1 is the script's initial state; idle and timer callbacks start after it.  Unless
  --real-time is given (or a window runs with no frame target), a virtual clock (time.time,
  time.perf_counter, time.monotonic, glutGet(GLUT_ELAPSED_TIME)) advances --dt per frame and
  timers fire by it without waiting; random and numpy.random are seeded with --seed.  Two runs
  give the same frames.

events (--event FRAME:KIND[:ARGS], repeatable; delivered before frame FRAME >= 2):
  key:a  key:esc  key:ctrl+c  keydown:X  keyup:X  special:F1  special:UP
  click:left:X:Y  mousedown:right:X:Y  mouseup:...  motion:X:Y  wheel:up:X:Y
  menu:right:Label/Sub label  reshape:WxH  close

menus:
  In a window, pressing a button a GLUT menu is attached to prints the menu (stderr and the
  window title); press the entry's key (1-9, a-z) to choose it, Esc to close.  Headless, use
  --event N:menu:BUTTON:LABEL.
"""


def _size(text: str) -> tuple[int, int]:
    w, sep, h = text.lower().partition("x")
    try:
        width, height = int(w), int(h)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT, got {text!r}") from None
    if not sep or width < 1 or height < 1:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT (positive), got {text!r}")
    return width, height


def _positive(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def _dt(text: str):
    from glemu.runner.clock import parse_dt

    try:
        return parse_dt(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text!r}")
    return value


def add_run_parser(subparsers: Any) -> None:
    """Register ``glemu run``."""
    p = subparsers.add_parser(
        "run",
        help="run a legacy PyOpenGL/GLUT script on glemu",
        description="Run SCRIPT as __main__ with `import OpenGL...` resolved to glemu, in a "
                    "window or headless.",
        epilog=_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--headless", action="store_true",
                   help="no window: render offscreen (EGL, OSMesa as fallback)")
    p.add_argument("--frames", type=_positive, default=None, metavar="N",
                   help="stop after frame N (default 1 with --headless or --snapshot; a "
                        "window otherwise runs until the program ends)")
    p.add_argument("--snapshot", metavar="OUT.png",
                   help="write frame N to OUT.png and exit with status 0")
    p.add_argument("--size", type=_size, default=None, metavar="WxH",
                   help="the first window's size, overriding glutInitWindowSize")
    p.add_argument("--dt", type=_dt, default=None, metavar="SECONDS",
                   help="virtual time per frame (default 1/60)")
    p.add_argument("--seed", type=int, default=0, help="seed of random and numpy.random "
                                                       "(default 0)")
    p.add_argument("--real-time", action="store_true",
                   help="real time instead of the virtual clock")
    p.add_argument("--event", action="append", default=[], metavar="FRAME:KIND[:ARGS]",
                   help="input to deliver before frame FRAME (see below)")
    p.add_argument("--timeout", type=_seconds, default=None, metavar="SECONDS",
                   help="give up after this much wall-clock time")
    p.add_argument("script", metavar="SCRIPT.py", help="the program to run")
    p.add_argument("args", nargs=argparse.REMAINDER, metavar="...",
                   help="arguments for the program (its sys.argv[1:])")
    p.set_defaults(func=_cmd_run)


def _err(message: str) -> None:
    print(f"glemu run: error: {message}", file=sys.stderr)


def _cmd_run(args: argparse.Namespace) -> int:
    from glemu.error import BackendUnavailable, NotEmulatedError
    from glemu.runner.events import EventSpecError, parse_event
    from glemu.runner.session import (
        FrameNotReached,
        RunOptions,
        Session,
        describe_unreached,
    )

    try:
        events = [parse_event(spec) for spec in args.event]
    except EventSpecError as exc:
        _err(str(exc))
        return 2
    headless = bool(args.headless)
    frames = args.frames
    if frames is None and (headless or args.snapshot):
        frames = 1
    # An interactive window (no frame target) runs in real time; frames that are counted
    # (headless, --frames, --snapshot) run on the virtual clock unless --real-time.
    real_time = bool(args.real_time) or (not headless and frames is None)
    opts = RunOptions(frames=frames, size=args.size, argv=tuple(args.args), seed=args.seed,
                      real_time=real_time, headless=headless, events=events,
                      timeout=args.timeout)
    if args.dt is not None:
        opts.dt = args.dt
    if args.real_time and args.dt is not None:
        _err("--dt sets the virtual clock's step; it has no meaning with --real-time")
        return 2
    script = args.script
    if not os.path.isfile(script):
        _err(f"no such script: {script}")
        return 2
    if args.snapshot:
        folder = os.path.dirname(os.path.abspath(args.snapshot))
        if not os.path.isdir(folder):
            _err(f"cannot write {args.snapshot}: {folder} is not a folder")
            return 2
    session = Session(script, opts)
    try:
        outcome = session.run()
    except FrameNotReached as exc:
        _err(str(exc))
        return 1
    except BackendUnavailable as exc:
        _err(str(exc))
        return 1
    except KeyboardInterrupt:
        return 130
    except NotEmulatedError as exc:
        print_script_traceback(exc, session.script)
        where = call_site(exc)
        _err(f"{exc}" + (f" (called at {where})" if where else ""))
        return 1
    except BaseException as exc:  # noqa: BLE001 - the program's own error: its traceback
        print_script_traceback(exc, session.script)
        return 1
    if outcome.reached:
        if args.snapshot:
            from PIL import Image

            Image.fromarray(outcome.frame, "RGBA").save(args.snapshot)
        return 0
    if frames is not None:
        _err(describe_unreached(outcome, frames))
        status = _exit_status(outcome.exit_code) if outcome.exited else 0
        return status if status else 1
    if outcome.exited:
        return _exit_status(outcome.exit_code)
    return 0


def _exit_status(code: Any) -> int:
    """What the interpreter makes of ``sys.exit(code)``."""
    if code is None:
        return 0
    if isinstance(code, int):
        return code
    print(code, file=sys.stderr)
    return 1


# --------------------------------------------------------------------------- tracebacks

def _package_dir(name: str) -> str:
    import importlib

    return os.path.dirname(os.path.abspath(importlib.import_module(name).__file__))


def _is_runner_frame(filename: str) -> bool:
    import runpy

    if filename == "<frozen runpy>":
        return True
    path = os.path.abspath(filename)
    return path.startswith(_package_dir("glemu.runner") + os.sep) or \
        path == os.path.abspath(runpy.__file__)


def print_script_traceback(exc: BaseException, script: str) -> None:
    """The program's traceback without the runner's own frames in front of it."""
    import traceback

    te = traceback.TracebackException.from_exception(exc)
    _trim(te, set())
    print("".join(te.format()), end="", file=sys.stderr)


def _is_glemu_frame(filename: str) -> bool:
    return os.path.abspath(filename).startswith(_package_dir("glemu") + os.sep)


def _trim(te, seen: set) -> None:
    """Drop the runner's frames in front of the program's, and glemu's frames between two of
    the program's (GLUT's main loop calling a callback); glemu frames after the program's
    last one (where an error was raised) stay."""
    import traceback

    if id(te) in seen:
        return
    seen.add(id(te))
    frames = list(te.stack)
    while frames and _is_runner_frame(frames[0].filename):
        frames.pop(0)
    last_own = max((i for i, f in enumerate(frames) if not _is_glemu_frame(f.filename)),
                   default=-1)
    frames = [f for i, f in enumerate(frames) if i > last_own or not _is_glemu_frame(f.filename)]
    te.stack = traceback.StackSummary.from_list(frames)
    for other in (te.__cause__, te.__context__):
        if other is not None:
            _trim(other, seen)


def call_site(exc: BaseException) -> str | None:
    """``file:line (in function)`` of the innermost frame outside glemu: where the program
    called the function that raised ``exc``."""
    import traceback

    glemu_dir = _package_dir("glemu")
    site = None
    for frame in traceback.extract_tb(exc.__traceback__):
        path = os.path.abspath(frame.filename)
        if not path.startswith(glemu_dir + os.sep) and not _is_runner_frame(path):
            site = f"{frame.filename}:{frame.lineno} (in {frame.name})"
    return site
