"""GLUT in a real (glfw) window on Xvfb: the window shows exactly the headless frame, and
keyboard, mouse, resize and menu input sent with xdotool reach the callbacks as freeglut
delivers them.  Skipped with the reason when no X display can be opened."""
from __future__ import annotations

import shutil
import subprocess
import sys
import time

import numpy as np
import pytest
from glut_harness import DEMOS, HERE, ROOT, differing, xvfb_where

from glemu.runner import run_script

pytestmark = pytest.mark.window
INPUT = HERE / "glut_scripts" / "input_echo.py"


@pytest.fixture(scope="module")
def xvfb():
    yield from xvfb_where("import glfw, sys; sys.exit(0 if glfw.init() else 1)",
                          "glfw cannot open the Xvfb display")


def _windowed_frame(xvfb, tmp_path, script, frames, capture, events=()):
    out = tmp_path / f"{capture}.npy"
    code = ("import sys, numpy as np\n"
            "from glemu.runner import run_script\n"
            f"image = run_script({str(script)!r}, frames={frames}, headless=False, "
            f"capture={capture!r}, events={list(events)!r})\n"
            f"np.save({str(out)!r}, image)\n")
    proc = subprocess.run([sys.executable, "-c", code], env=xvfb.env(), capture_output=True,
                          text=True, timeout=60, cwd=str(ROOT))
    assert proc.returncode == 0, proc.stderr
    return np.load(out)


@pytest.mark.parametrize("script, frames, events", [
    (DEMOS / "spinning_cube.py", 7, ("4:key:l",)),   # double-buffered, depth, lighting
    (DEMOS / "orbits.py", 5, ("3:menu:right:Colours/Warm",)),  # single-buffered
])
def test_window_shows_the_headless_frame(xvfb, tmp_path, script, frames, events):
    headless = run_script(str(script), frames=frames, events=events)
    # What glemu rendered in the window's context, and what the window itself holds after
    # the blit (read back from its back buffer).
    rendered = _windowed_frame(xvfb, tmp_path, script, frames, "framebuffer", events)
    shown = _windowed_frame(xvfb, tmp_path, script, frames, "window", events)
    assert differing(rendered, headless, threshold=0) == 0
    assert differing(shown, headless, threshold=0) == 0


class _Interactive:
    """``glemu run SCRIPT`` in a window, driven with xdotool."""

    def __init__(self, xvfb, command):
        self.xvfb = xvfb
        self.proc = subprocess.Popen(command, env=xvfb.env(), stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True, cwd=str(ROOT))
        deadline = time.monotonic() + 30
        self.window = None
        while time.monotonic() < deadline and self.window is None:
            found = self.xdotool("search", "--name", "glemu-input-test", check=False)
            ids = found.stdout.split()
            if ids:
                self.window = ids[0]
            elif self.proc.poll() is not None:
                break
            else:
                time.sleep(0.1)
        if self.window is None:
            self.close()
            raise AssertionError(f"no window appeared: {self.proc.stderr.read()}")
        time.sleep(0.3)

    def xdotool(self, *args, check=True):
        return subprocess.run(["xdotool", *args], env=self.xvfb.env(), capture_output=True,
                              text=True, timeout=10, check=check)

    def finish(self, timeout=20):
        try:
            out, err = self.proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.close()
            raise
        return self.proc.returncode, out.splitlines(), err

    def close(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(5)


def _drive(app):
    w = app.window
    app.xdotool("mousemove", "--window", w, "50", "40")
    time.sleep(0.2)
    app.xdotool("windowfocus", w)
    for step in (["key", "a"], ["key", "shift+b"], ["key", "F1"], ["key", "ctrl+c"],
                 ["click", "1"], ["mousemove", "--window", w, "60", "50"],
                 ["mousedown", "3"], ["mousemove", "--window", w, "70", "55"],
                 ["mouseup", "3"], ["key", "Escape"], ["key", "Delete"], ["key", "Left"]):
        app.xdotool(*step)
    time.sleep(0.3)
    app.xdotool("key", "q")


EXPECTED_INPUT = [
    "passive 50 40",
    "key b'a' 50 40 0", "keyup b'a'",
    "special 112 50 40 0",                 # GLUT_KEY_SHIFT_L (freeglut 3.x)
    "key b'B' 50 40 1",
    "specialup 112", "keyup b'b'",         # xdotool lets Shift go first: the release is 'b'
    "special 1 50 40 0", "specialup 1",    # F1
    "special 114 50 40 0",                 # GLUT_KEY_CTRL_L
    "key b'\\x03' 50 40 2",                # Ctrl+C is the control code
    "specialup 114", "keyup b'c'",
    "mouse 0 0 50 40 0", "mouse 0 1 50 40 0",
    "passive 60 50",
    "mouse 2 0 60 50 0", "motion 70 55", "mouse 2 1 70 55 0",
    "key b'\\x1b' 70 55 0", "keyup b'\\x1b'",
    "key b'\\x7f' 70 55 0", "keyup b'\\x7f'",
    "special 100 70 55 0", "specialup 100",  # GLUT_KEY_LEFT
    "key b'q' 70 55 0",
]


def _input_lines(lines):
    return [line for line in lines if not line.startswith(("ready", "reshape", "entry"))]


@pytest.mark.skipif(shutil.which("xdotool") is None, reason="xdotool is not installed "
                    "(apt-get install xdotool) to send input to the window")
def _with_retries(check, attempts=3):
    """Synthetic input on a loaded virtual X server can lose its timing (xdotool sends events
    while the window is still being mapped or focused); such a run is repeated, up to
    ``attempts`` times, and the last failure is reported.  A wrong glemu never passes."""
    for k in range(attempts):
        try:
            return check()
        except AssertionError:
            if k == attempts - 1:
                raise


def test_keyboard_and_mouse_reach_the_callbacks(xvfb):
    def check():
        app = _Interactive(xvfb, [sys.executable, "-m", "glemu", "run", str(INPUT)])
        try:
            _drive(app)
            code, lines, err = app.finish()
        finally:
            app.close()
        assert code == 0, err
        assert lines[0] == "ready" and lines[1] == "reshape 200 150"
        assert _input_lines(lines) == EXPECTED_INPUT

    _with_retries(check)


@pytest.mark.skipif(shutil.which("xdotool") is None, reason="xdotool is not installed")
def test_freeglut_gets_the_same_input(xvfb):
    """The expectation above is freeglut's: PyOpenGL + freeglut given the same xdotool input
    prints the same lines (it cannot be stopped by sys.exit in a callback: PyOpenGL prints the
    SystemExit and carries on, so it is killed)."""
    def check():
        app = _Interactive(xvfb, [sys.executable, str(INPUT)])
        try:
            _drive(app)
            time.sleep(0.5)
        finally:
            app.close()
        out = app.proc.stdout.read().splitlines()
        err = app.proc.stderr.read()
        assert "SystemExit: 0" in err
        assert _input_lines(out)[:len(EXPECTED_INPUT)] == EXPECTED_INPUT

    _with_retries(check)


@pytest.mark.skipif(shutil.which("xdotool") is None, reason="xdotool is not installed")
def test_resize_and_text_menu_in_a_window(xvfb):
    def check():
        app = _Interactive(xvfb, [sys.executable, "-m", "glemu", "run", str(INPUT)])
        try:
            w = app.window
            app.xdotool("windowsize", w, "240", "120")
            time.sleep(0.5)
            app.xdotool("mousemove", "--window", w, "30", "30")
            app.xdotool("windowfocus", w)
            app.xdotool("click", "2")          # the middle button opens the menu
            time.sleep(0.3)
            app.xdotool("key", "2")            # its second entry: Blue
            time.sleep(0.3)
            app.xdotool("key", "q")
            code, lines, err = app.finish()
        finally:
            app.close()
        assert code == 0, err
        assert "reshape 240 120" in lines
        assert "menu 2" in lines
        assert not any(line.startswith("mouse 1") for line in lines)  # the menu took the click
        assert "[1] Red" in err and "[2] Blue" in err

    _with_retries(check)
