"""GLUT windows, callbacks, menus, state queries and the main loop (freeglut 3.4's API and
behaviour, with PyOpenGL's calling conventions).

What freeglut does is followed function by function (fg_init.c, fg_window.c, fg_callbacks.c,
fg_main.c, fg_state.c, fg_menu.c, fg_structure.c and the X11 platform files); where glemu
differs it says so:

* freeglut's fatal errors (fgError: print, exit(1)) raise :class:`glemu.error.GLUTError`, so
  the program ends with a traceback and exit status 1; warnings print to stderr.
* An exception raised by a callback propagates out of glutMainLoop (PyOpenGL's ctypes
  callbacks print it and carry on); ``sys.exit()`` in a callback ends the program.
* Timers due at the same instant fire in registration order; a timer a timer callback adds is
  checked on the next main-loop iteration (freeglut checks it in the same pass while its
  millisecond clock has not moved; under glemu's virtual clock that would never end).
* Menus: freeglut draws them in a window of their own; glemu shows them as text (stderr and the
  window title) when the attached button is pressed, and a key chooses the entry (see
  :mod:`glemu.GLUT._input`); ``glemu run --event N:menu:BUTTON:LABEL`` and
  :func:`glemu.GLUT._input.select_menu_entry` choose entries programmatically.
* Sub-windows, overlays, colour-index maps, game mode and video resizing are not emulated:
  those functions raise NotEmulatedError naming themselves.
"""
from __future__ import annotations

import re
from typing import Any, Callable

from glemu.error import NotEmulatedError
from glemu.GLUT import _constants as K
from glemu.GLUT import _core as C
from glemu.GLUT import _input as I
from glemu.GLUT._core import STATE, Window, fatal, need_init, need_window, warning
from glemu.render.accum import ACCUM_BITS

HAVE_FREEGLUT = True

# --------------------------------------------------------------------------- initialisation


def _as_bytes(value: Any) -> bytes:
    return value if isinstance(value, bytes) else str(value).encode("utf-8")


def glutInit(*args):
    """Initialise GLUT (fg_init.c glutInit, PyOpenGL's argument conventions).

    Accepts ``glutInit()``, ``glutInit(sys.argv)``, ``glutInit("prog", "-opt")`` and the raw
    ``glutInit(count, argv...)``.  Returns the arguments left after GLUT took its own
    (-display, -geometry, -direct, -indirect, -iconic, -gldebug, -sync) as a list of bytes.
    Like PyOpenGL, a second call returns its arguments untouched.
    """
    if STATE.initialized:
        return args
    if args:
        first, rest = args[0], args[1:]
        if isinstance(first, int):
            if first != len(rest):
                raise ValueError(f"Specified count of {first} does not match length "
                                 f"({len(rest)}) of argument list {rest}")
            argv = list(rest)
        elif isinstance(first, (bytes, str)):
            argv = [first, *rest]
        else:
            argv = list(first)
    else:
        argv = []
    argv = [_as_bytes(a) for a in argv] or [b"foo"]
    STATE.program_name = argv[0].decode("utf-8", "replace") if argv[0] else None
    remaining = _parse_arguments(argv)
    STATE.initialized = True
    STATE.exec_state = C.EXEC_INIT
    STATE.time_origin_ms = C.driver().now_ms()
    return remaining


def _parse_arguments(argv: list[bytes]) -> list[bytes]:
    """fghParseCommandLineArguments."""
    out = argv[:1]
    i = 1
    geometry = None
    while i < len(argv):
        arg = argv[i]
        if arg in (b"-display", b"-geometry"):
            if i + 1 >= len(argv):
                what = "display name" if arg == b"-display" else "window geometry settings"
                raise fatal(f"{arg.decode()} parameter must be followed by {what}")
            value = argv[i + 1].decode("utf-8", "replace")
            if arg == b"-display":
                _use_display(value)
            else:
                geometry = value
            i += 2
            continue
        if arg in (b"-direct", b"-indirect"):
            forced = K.GLUT_FORCE_DIRECT_CONTEXT if arg == b"-direct" else \
                K.GLUT_FORCE_INDIRECT_CONTEXT
            other = K.GLUT_FORCE_INDIRECT_CONTEXT if arg == b"-direct" else \
                K.GLUT_FORCE_DIRECT_CONTEXT
            if STATE.direct_context == int(other):
                raise fatal("parameters ambiguity, -direct and -indirect cannot be both "
                            "specified")
            STATE.direct_context = int(forced)
        elif arg == b"-iconic":
            STATE.force_iconic = True
        elif arg == b"-gldebug":
            STATE.gl_debug = True
        elif arg == b"-sync":
            pass  # X synchronous mode: there is no X connection of glemu's own to make sync
        else:
            out.append(arg)
        i += 1
    if geometry is not None:
        _parse_geometry(geometry)
    return out


def _use_display(name: str) -> None:
    import os

    os.environ["DISPLAY"] = name  # read by glfw when it initialises (the first window)


_GEOMETRY = re.compile(r"^=?(?:(\d+)x(\d+))?(?:([+-])(-?\d+)([+-])(-?\d+))?$")


def _parse_geometry(text: str) -> None:
    """XParseGeometry's WIDTHxHEIGHT+X+Y, as glutInit applies it."""
    m = _GEOMETRY.match(text.strip())
    if not m:
        return
    w, h, sx, x, sy, y = m.groups()
    if w and h:
        STATE.init_size, STATE.size_use = (int(w), int(h)), True
    if sx is not None:
        px, py = int(x), int(y)
        sw, sh = _screen()[:2]
        if sx == "-" and not STATE.allow_negative_position:
            px = sw - STATE.init_size[0] - px
        if sy == "-" and not STATE.allow_negative_position:
            py = sh - STATE.init_size[1] - py
        STATE.init_position, STATE.position_use = (px, py), True


def glutInitWindowPosition(x, y):
    """The position of windows created next (-1: the window system chooses)."""
    x, y = int(x), int(y)
    STATE.init_position = (x, y)
    STATE.position_use = (x >= 0 and y >= 0) or STATE.allow_negative_position


def glutInitWindowSize(width, height):
    """The size of windows created next (used when both are positive)."""
    width, height = int(width), int(height)
    STATE.init_size = (width, height)
    STATE.size_use = width > 0 and height > 0


def glutInitDisplayMode(mode):
    """The display mode of windows created next (GLUT_RGBA, GLUT_DOUBLE, GLUT_DEPTH, ...)."""
    STATE.display_mode = int(mode)


_DISPLAY_TOKENS = (
    "alpha", "acca", "acc", "blue", "buffer", "conformant", "depth", "double", "green",
    "index", "num", "red", "rgba", "rgb", "luminance", "stencil", "single", "stereo",
    "samples", "slow", "win32pdf", "win32pfd", "xvisual", "xstaticgray", "xgrayscale",
    "xstaticcolor", "xpseudocolor", "xtruecolor", "xdirectcolor", "xstaticgrey",
    "xgreyscale", "xstaticcolour", "xpseudocolour", "xtruecolour", "xdirectcolour",
    "borderless", "auxbufs",
)
_DISPLAY_FLAGS = {
    "alpha": K.GLUT_ALPHA, "acca": K.GLUT_ACCUM, "acc": K.GLUT_ACCUM, "depth": K.GLUT_DEPTH,
    "double": K.GLUT_DOUBLE, "index": K.GLUT_INDEX, "rgba": K.GLUT_RGBA, "rgb": K.GLUT_RGB,
    "luminance": K.GLUT_LUMINANCE, "stencil": K.GLUT_STENCIL, "single": K.GLUT_SINGLE,
    "stereo": K.GLUT_STEREO, "samples": K.GLUT_MULTISAMPLE, "borderless": K.GLUT_BORDERLESS,
    "auxbufs": K.GLUT_AUX,
}


def glutInitDisplayString(string):
    """The display mode from a string, as freeglut parses it (fg_init.c): each token sets its
    flag, comparisons are ignored except ``samples=N`` and ``auxbufs=N``."""
    flags = 0
    for token in C.as_text(string).split():
        clean = re.split(r"[=<>~!]", token, maxsplit=1)[0]
        # strncmp(token, Tokens[i], strlen(clean)): the first token that starts with it.
        name = next((t for t in _DISPLAY_TOKENS if t.startswith(clean)), None)
        if name is None:
            warning(f"WARNING - Display string token not recognized:  {token}")
            continue
        flags |= int(_DISPLAY_FLAGS.get(name, 0))
        if name in ("samples", "auxbufs"):
            value = None
            m = re.match(r"^[a-z]+(=)(\S+)$", token)
            if m:
                try:
                    value = int(m.group(2), 0)
                except ValueError:
                    value = None
            elif clean != token:
                warning(f"WARNING - Only '=' is supported for {name}:  {token}")
            if name == "samples":
                STATE.samples = value if value is not None else 4
            else:
                STATE.aux_buffers = value if value is not None else 1
    STATE.display_mode = flags


def glutInitContextVersion(major, minor):
    """The GL version windows created next ask for (checked at glutCreateWindow)."""
    STATE.context_version = (int(major), int(minor))


def glutInitContextFlags(flags):
    STATE.context_flags = int(flags)


def glutInitContextProfile(profile):
    STATE.context_profile = int(profile)


def _check_context_request() -> None:
    major, minor = STATE.context_version
    core = ((major, minor) >= (3, 2) and STATE.context_profile != int(K.GLUT_COMPATIBILITY_PROFILE)
            ) or STATE.context_profile == int(K.GLUT_CORE_PROFILE)
    forward = major >= 3 and STATE.context_flags & int(K.GLUT_FORWARD_COMPATIBLE)
    if core or forward:
        kind = "core-profile" if core else "forward-compatible"
        raise NotEmulatedError(f"glutInitContextVersion({major}, {minor})",
                               f"a {kind} context has no fixed-function pipeline; glemu "
                               "emulates the OpenGL 2.1 compatibility pipeline")


# --------------------------------------------------------------------------- windows

def glutCreateWindow(title):
    """Create a top-level window with the current display mode; it becomes current.  Returns
    its identifier (menus take identifiers from the same sequence, as in freeglut)."""
    need_init("glutCreateWindow")
    mode = STATE.display_mode
    C.check_display_mode(mode)
    _check_context_request()
    width, height = STATE.init_size if STATE.size_use else (300, 300)
    width, height = C.driver().initial_size(int(width), int(height))
    position = STATE.init_position if STATE.position_use else None
    STATE.next_window_id += 1
    win = Window(STATE.next_window_id, C.as_text(title), width, height, mode, position)
    _open(win)
    STATE.windows[win.id] = win
    C.make_current(win)
    return win.id


def _open(win: Window) -> None:
    from glemu.context import Context

    kwargs = C.framebuffer_kwargs(win.mode)
    if C.driver().windowed():
        from glemu.backends.window import GlfwBackend

        win.events = I.GlfwEvents(win)
        decorated = not (win.mode & (K.GLUT_BORDERLESS | K.GLUT_CAPTIONLESS))
        win.backend = GlfwBackend(win.width, win.height, win.title,
                                  position=win.position if win.position_given else None,
                                  decorated=decorated, swap_interval=C.driver().swap_interval(),
                                  handlers=win.events)
        if STATE.force_iconic:
            win.backend.iconify()
        win.ctx = Context(win.width, win.height, backend=win.backend, **kwargs)
    else:
        win.events = None
        win.ctx = Context(win.width, win.height, **kwargs)
    win.map_pending = True
    win.iconic = STATE.force_iconic


def glutCreateSubWindow(win, x, y, width, height):
    """Not emulated: glemu's windows are top-level only."""
    raise NotEmulatedError("glutCreateSubWindow", "glemu has top-level windows only")


def glutDestroyWindow(window):
    """Destroy a window: its close callback runs when the main loop next closes windows
    (fgAddToWindowDestroyList); its other callbacks stop at once."""
    need_init("glutDestroyWindow")
    win = C.window_by_id(window)
    if win is None:
        return
    if win in STATE.to_destroy:
        return
    STATE.to_destroy.append(win)
    if STATE.current_window is win:
        STATE.current_window = None
    destroy = win.callbacks.get("Destroy")
    win.callbacks = {"Destroy": destroy} if destroy is not None else {}
    win.work = 0


def _close_windows() -> None:
    """fgCloseWindows."""
    while STATE.to_destroy:
        win = STATE.to_destroy.pop(0)
        _destroy_now(win)


def _destroy_now(win: Window, call_back: bool = True) -> None:
    """fgDestroyWindow: close callback, then the window and its context go."""
    if win.destroyed:
        return
    if call_back and "Destroy" in win.callbacks:
        saved = STATE.current_window
        C.invoke(win, "Destroy")
        STATE.current_window = saved if saved is not win else None
    if STATE.active_menu is not None and STATE.active_menu[0] is win:
        STATE.active_menu = None
    win.destroyed = True
    win.callbacks = {}
    STATE.windows.pop(win.id, None)
    _release(win)
    if STATE.current_window is win:
        STATE.current_window = None


def _release(win: Window) -> None:
    from glemu import _current

    ctx = win.ctx
    if ctx is not None:
        try:
            backend = ctx.backend
            ctx.release()
            if win.backend is not None:
                win.backend.release()
            else:
                backend.release()
        finally:
            if _current.ctx is ctx:
                _current.ctx = None
    win.ctx = None


def glutSetWindow(window):
    """Make a window current (a warning, no change, when there is none with that id)."""
    need_init("glutSetWindow")
    cur = STATE.current_window
    if cur is not None and cur.id == int(window):
        return
    win = C.window_by_id(window)
    if win is None:
        warning(f"glutSetWindow(): window ID {int(window)} not found!")
        return
    C.make_current(win)


def glutGetWindow():
    """The current window's id, 0 when there is none (or before glutInit)."""
    if not STATE.initialized:
        return 0
    win = STATE.current_window
    return win.id if win is not None and not win.destroyed else 0


def glutSetWindowTitle(title):
    win = need_window("glutSetWindowTitle")
    win.title = C.as_text(title)
    if win.backend is not None:
        win.backend.set_title(win.title)


def glutSetIconTitle(title):
    win = need_window("glutSetIconTitle")
    win.icon_title = C.as_text(title)


def glutReshapeWindow(width, height):
    """Ask for a new window size; the reshape callback follows in the main loop."""
    win = need_window("glutReshapeWindow")
    if win.fullscreen:
        _leave_full_screen(win)
    win.work |= C.SIZE_WORK
    win.desired_size = (int(width), int(height))


def glutPositionWindow(x, y):
    win = need_window("glutPositionWindow")
    if win.fullscreen:
        _leave_full_screen(win)
    win.work |= C.POSITION_WORK
    win.desired_position = (int(x), int(y))


def glutPushWindow():
    """Lower the window.  Headless there are no other windows to stack against, so the order
    is only recorded; glfw cannot lower a window, so windowed this is not emulated."""
    win = need_window("glutPushWindow")
    if win.backend is not None:
        raise NotEmulatedError("glutPushWindow", "glfw cannot lower a window")
    win.work |= C.ZORDER_WORK
    win.desired_z = -1


def glutPopWindow():
    """Raise the window (glfw: focus it)."""
    win = need_window("glutPopWindow")
    win.work |= C.ZORDER_WORK
    win.desired_z = 1


def glutShowWindow():
    win = need_window("glutShowWindow")
    win.work |= C.VISIBILITY_WORK | C.DISPLAY_WORK
    win.desired_visibility = "normal"


def glutHideWindow():
    win = need_window("glutHideWindow")
    win.work |= C.VISIBILITY_WORK
    win.work &= ~C.DISPLAY_WORK
    win.desired_visibility = "hidden"


def glutIconifyWindow():
    win = need_window("glutIconifyWindow")
    win.work |= C.VISIBILITY_WORK
    win.work &= ~C.DISPLAY_WORK
    win.desired_visibility = "iconic"


def glutFullScreen():
    """Make the window cover the screen (the reshape callback follows)."""
    win = need_window("glutFullScreen")
    if not win.fullscreen:
        win.work |= C.FULL_SCREEN_WORK


def _leave_full_screen(win: Window) -> None:
    if win.fullscreen:
        win.work |= C.FULL_SCREEN_WORK


def glutFullScreenToggle():
    win = need_window("glutFullScreenToggle")
    win.work |= C.FULL_SCREEN_WORK


def glutGetWindowData():
    return need_window("glutGetWindowData").data


def glutSetWindowData(data):
    need_window("glutSetWindowData").data = data


# --------------------------------------------------------------------------- callbacks

def _callable(function, name: str):
    if function is not None and not callable(function):
        raise TypeError(f"{name}: the callback must be callable or None, got {function!r}")
    return function


def _set_callback(slot: str, function, name: str) -> None:
    """SET_CALLBACK: on the current window; nothing without one (freeglut returns)."""
    need_init(name)
    _callable(function, name)
    win = STATE.current_window
    if win is None:
        return
    if function is None:
        win.callbacks.pop(slot, None)
    else:
        win.callbacks[slot] = function


def _window_callback(slot: str, doc: str, name: str | None = None):
    name = name or f"glut{slot}Func"

    def register(function):
        _set_callback(slot, function, name)

    register.__name__ = register.__qualname__ = name
    register.__doc__ = doc
    return register


glutKeyboardFunc = _window_callback(
    "Keyboard", "``function(key: bytes, x, y)`` for a key giving a character.")
glutKeyboardUpFunc = _window_callback(
    "KeyboardUp", "``function(key: bytes, x, y)`` when such a key is released.")
glutSpecialFunc = _window_callback(
    "Special", "``function(key: GLUT_KEY_*, x, y)`` for function, arrow and other keys.")
glutSpecialUpFunc = _window_callback(
    "SpecialUp", "``function(key: GLUT_KEY_*, x, y)`` when such a key is released.")
glutMouseFunc = _window_callback(
    "Mouse", "``function(button, state, x, y)`` for mouse buttons (GLUT_DOWN / GLUT_UP).")
glutMotionFunc = _window_callback(
    "Motion", "``function(x, y)`` for pointer motion with a button down.")
glutPassiveMotionFunc = _window_callback(
    "Passive", "``function(x, y)`` for pointer motion with no button down.",
    "glutPassiveMotionFunc")
glutEntryFunc = _window_callback(
    "Entry", "``function(state)`` when the pointer enters (GLUT_ENTERED) or leaves the window.")
glutMouseWheelFunc = _window_callback(
    "MouseWheel", "``function(wheel, direction, x, y)`` for wheel turns (freeglut).")
glutCloseFunc = _window_callback(
    "Destroy", "``function()`` when the window is closed or destroyed (freeglut).",
    "glutCloseFunc")
glutWMCloseFunc = _window_callback(
    "Destroy", "Deprecated alias of glutCloseFunc (freeglut).", "glutWMCloseFunc")
glutWindowStatusFunc = _window_callback(
    "WindowStatus", "``function(state)``: GLUT_HIDDEN, GLUT_FULLY_RETAINED, ...")
# Devices glemu's windows never have (glutDeviceGet reports them absent): the callbacks are
# kept, as freeglut keeps them on a machine without the device, and never called.
glutSpaceballMotionFunc = _window_callback("SpaceballMotion", "Spaceball motion (no device).")
glutSpaceballRotateFunc = _window_callback("SpaceballRotate", "Spaceball rotation (no device).")
glutSpaceballButtonFunc = _window_callback("SpaceballButton", "Spaceball buttons (no device).")
glutButtonBoxFunc = _window_callback("ButtonBox", "Button box (no device).")
glutDialsFunc = _window_callback("Dials", "Dials (no device).")
glutTabletMotionFunc = _window_callback("TabletMotion", "Tablet motion (no device).")
glutTabletButtonFunc = _window_callback("TabletButton", "Tablet buttons (no device).")


def glutDisplayFunc(function):
    """``function()`` draws the window; required before the main loop shows it."""
    need_init("glutDisplayFunc")
    if function is None:
        raise fatal("Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ "
                    "or freeglut 2.0.1+")
    _set_callback("Display", function, "glutDisplayFunc")


def _default_reshape(width: int, height: int) -> None:
    """fghDefaultReshape: the viewport covers the window."""
    from glemu.GL import glViewport

    glViewport(0, 0, width, height)


def glutReshapeFunc(function):
    """``function(width, height)`` when the window size changes (and before the first
    display); None restores the default, which sets the viewport to the window."""
    _set_callback("Reshape", function if function is not None else _default_reshape,
                  "glutReshapeFunc")


def glutVisibilityFunc(function):
    """``function(state)``: GLUT_VISIBLE / GLUT_NOT_VISIBLE (translated from the window
    status, which it replaces, as in freeglut)."""
    need_init("glutVisibilityFunc")
    _callable(function, "glutVisibilityFunc")
    win = STATE.current_window
    if win is None:
        return
    if function is None:
        win.callbacks.pop("Visibility", None)
        win.callbacks.pop("WindowStatus", None)
        return
    win.callbacks["Visibility"] = function

    def visibility(status: int) -> None:
        hidden = status in (int(K.GLUT_HIDDEN), int(K.GLUT_FULLY_COVERED))
        C.invoke(win, "Visibility", int(K.GLUT_NOT_VISIBLE if hidden else K.GLUT_VISIBLE))

    win.callbacks["WindowStatus"] = visibility


def glutJoystickFunc(function, pollInterval):
    """The joystick callback: kept, never called (glemu's windows have no joystick)."""
    _set_callback("Joystick", function, "glutJoystickFunc")
    if STATE.current_window is not None:
        STATE.current_window.joystick_poll = int(pollInterval)


def glutForceJoystickFunc():
    raise NotEmulatedError("glutForceJoystickFunc", "glemu has no joystick input")


def glutIdleFunc(function):
    """``function()`` runs whenever the main loop has nothing else to do."""
    need_init("glutIdleFunc")
    STATE.idle = _callable(function, "glutIdleFunc")


def glutTimerFunc(milliseconds, function, value):
    """``function(value)`` once, ``milliseconds`` from now (PyOpenGL needs all three)."""
    need_init("glutTimerFunc")
    if not callable(function):
        raise TypeError(f"glutTimerFunc: the callback must be callable, got {function!r}")
    C.add_timer(int(milliseconds), function, int(value))


def glutMenuStateFunc(function):
    """Deprecated: ``function(status)`` when a menu opens or closes."""
    need_init("glutMenuStateFunc")
    STATE.menu_state_callback = _callable(function, "glutMenuStateFunc")


def glutMenuStatusFunc(function):
    """``function(status, x, y)``: GLUT_MENU_IN_USE / GLUT_MENU_NOT_IN_USE."""
    need_init("glutMenuStatusFunc")
    STATE.menu_status_callback = _callable(function, "glutMenuStatusFunc")


def glutOverlayDisplayFunc(function):
    raise NotEmulatedError("glutOverlayDisplayFunc", "glemu has no overlays")


# --------------------------------------------------------------------------- redisplay, swap

def glutPostRedisplay():
    """Ask for the current window to be redrawn (its display callback, once, soon)."""
    need_window("glutPostRedisplay").work |= C.DISPLAY_WORK


def glutPostWindowRedisplay(window):
    need_init("glutPostWindowRedisplay")
    win = C.window_by_id(window)
    if win is not None:
        win.work |= C.DISPLAY_WORK


def glutSwapBuffers():
    """Present the frame: for a double-buffered window the back buffer is shown (and counted
    as a frame); for a single-buffered one this is glFlush, as in freeglut."""
    win = need_window("glutSwapBuffers")
    win.ctx.make_current()
    win.ctx.flush()
    if not win.double_buffered:
        if win.backend is not None:
            C.present(win)
        return
    C.present(win)
    C.driver().presented(win)


# --------------------------------------------------------------------------- main loop

def _map(win: Window) -> None:
    """What the window system tells freeglut when a new window appears (ConfigureNotify,
    VisibilityNotify, Expose): the reshape and window status callbacks, then a redisplay."""
    win.map_pending = False
    if win.backend is not None:
        win.width, win.height = win.backend.size()
        if win.ctx.size != (win.width, win.height):
            C.resize_framebuffer(win, win.width, win.height)
        if not win.position_given:
            win.position = win.backend.position()
    _reshape(win, win.width, win.height, force=True)
    if win.iconic:
        return
    win.visible = True
    C.invoke(win, "WindowStatus", int(K.GLUT_FULLY_RETAINED))
    win.work |= C.DISPLAY_WORK


def _reshape(win: Window, width: int, height: int, force: bool = False) -> None:
    """fghOnReshapeNotify."""
    changed = (int(width), int(height)) != (win.width, win.height)
    win.width, win.height = int(width), int(height)
    if changed or force:
        if win.ctx.size != (win.width, win.height):
            C.resize_framebuffer(win, win.width, win.height)
        saved = STATE.current_window
        if "Reshape" in win.callbacks:
            C.invoke(win, "Reshape", win.width, win.height)
        else:
            C.make_current(win)
            _default_reshape(win.width, win.height)
        win.work |= C.DISPLAY_WORK
        if saved is not None and not saved.destroyed:
            C.make_current(saved)


def on_resized(win: Window, width: int, height: int) -> None:
    """The window system resized the window (glfw framebuffer size event)."""
    if width > 0 and height > 0:
        _reshape(win, width, height)


def on_close_request(win: Window) -> None:
    """The window manager's close button (WM_DELETE_WINDOW in fg_main_x11.c)."""
    action = STATE.action_on_close
    _destroy_now(win)
    if action == int(K.GLUT_ACTION_EXIT):
        _deinitialize()
        raise SystemExit(0)
    if action == int(K.GLUT_ACTION_GLUTMAINLOOP_RETURNS):
        STATE.exec_state = C.EXEC_STOP


def _process_events() -> None:
    """fgPlatformProcessSingleEvent: the window system's events, then injected ones."""
    windows = STATE.live_windows()
    if any(w.backend is not None for w in windows):
        from glemu.backends import window as W

        W.poll_events()
    for win in windows:
        if win.map_pending and not win.destroyed:
            _map(win)
    for win in windows:
        events = win.events
        while events is not None and events.queue and not win.destroyed:
            I.dispatch(win, events.queue.pop(0))
    for target, event in C.driver().take_events():
        win = target if target is not None else (windows[0] if windows else None)
        if win is not None and not win.destroyed:
            I.dispatch(win, event)
    pending, _PENDING_EVENTS[:] = list(_PENDING_EVENTS), []
    for win, event in pending:
        if not win.destroyed:
            I.dispatch(win, event)


#: Events glemu itself generates for the next iteration (glutWarpPointer's motion).
_PENDING_EVENTS: list[tuple[Window, tuple]] = []


def _check_timers() -> None:
    """fghCheckTimers: the timers due by now, in trigger order (registration order on ties);
    timers added meanwhile wait for the next iteration."""
    import heapq

    now = C.elapsed_ms()
    last = STATE.timer_seq
    while STATE.timers and STATE.timers[0].due_ms <= now and STATE.timers[0].seq <= last:
        timer = heapq.heappop(STATE.timers)
        timer.callback(timer.value)


def _process_work(win: Window) -> None:
    """fgProcessWork."""
    work, win.work = win.work, 0
    if work & ~C.DISPLAY_WORK:
        if work & C.INIT_WORK:
            if "Display" not in win.callbacks:
                raise fatal(f"ERROR:  No display callback registered for window {win.id}")
        if work & C.FULL_SCREEN_WORK:
            _toggle_full_screen(win)
        if work & C.POSITION_WORK:
            win.position = win.desired_position
            if win.backend is not None:
                win.backend.set_position(*win.position)
        if work & C.SIZE_WORK:
            w, h = win.desired_size
            if win.backend is not None:
                win.backend.set_size(w, h)
            _reshape(win, w, h)
        if work & C.ZORDER_WORK and win.desired_z > 0 and win.backend:
            win.backend.raise_window()
        if work & C.VISIBILITY_WORK:
            _visibility_work(win)
    if (work & C.DISPLAY_WORK or win.work & C.DISPLAY_WORK) and win.visible and not win.destroyed:
        win.work &= ~C.DISPLAY_WORK
        _redraw(win)


def _toggle_full_screen(win: Window) -> None:
    if not win.fullscreen:
        win.restore_geometry = (*win.position, win.width, win.height)
        sw, sh = _screen()[:2]
        win.fullscreen = True
        if win.backend is not None:
            win.backend.set_fullscreen(True)
        win.position = (0, 0)
        _reshape(win, sw, sh)
    else:
        x, y, w, h = win.restore_geometry or (0, 0, 300, 300)
        win.fullscreen = False
        if win.backend is not None:
            win.backend.set_fullscreen(False, (x, y, w, h))
        win.position = (x, y)
        _reshape(win, w, h)


def _visibility_work(win: Window) -> None:
    want = win.desired_visibility
    if want == "normal":
        if win.backend is not None:
            win.backend.show()
        win.visible, win.iconic = True, False
        C.invoke(win, "WindowStatus", int(K.GLUT_FULLY_RETAINED))
        win.work |= C.DISPLAY_WORK
    elif want in ("hidden", "iconic"):
        if win.backend is not None:
            (win.backend.hide if want == "hidden" else win.backend.iconify)()
        win.visible, win.iconic = False, want == "iconic"
        C.invoke(win, "WindowStatus", int(K.GLUT_HIDDEN))


def _redraw(win: Window) -> None:
    """fghRedrawWindow: the display callback with the window current.  A single-buffered
    window's frame is presented when the callback returns."""
    saved = STATE.current_window
    C.invoke(win, "Display")
    if not win.destroyed and not win.double_buffered:
        C.present(win)
        C.driver().presented(win)
    if saved is not None and not saved.destroyed:
        C.make_current(saved)
    else:
        STATE.current_window = None


def glutMainLoopEvent():
    """One iteration of the main loop: events, due timers, window work (reshape, display)."""
    need_init("glutMainLoopEvent")
    _process_events()
    if STATE.timers and C.driver().callbacks_started():
        _check_timers()
    for win in list(STATE.windows.values()):
        if win.work and not win.destroyed:
            _process_work(win)
    if STATE.gl_debug and STATE.current_window is not None:
        glutReportErrors()
    _close_windows()
    C.driver().loop_event_done()


def glutMainLoop():
    """Run until glutLeaveMainLoop or the last window closes.  With the default
    GLUT_ACTION_ON_WINDOW_CLOSE (GLUT_ACTION_EXIT) the program then exits with status 0 (as
    freeglut calls exit(0)); otherwise glutMainLoop returns and GLUT is uninitialised."""
    need_init("glutMainLoop")
    if not STATE.live_windows():
        raise fatal(" ERROR:  glutMainLoop called with no windows created.")
    drv = C.driver()
    STATE.exec_state = C.EXEC_RUNNING
    while True:
        glutMainLoopEvent()
        if STATE.exec_state != C.EXEC_RUNNING:
            break
        windows = STATE.live_windows()
        if not windows:
            STATE.exec_state = C.EXEC_STOP
            break
        if STATE.idle is not None and drv.callbacks_started():
            STATE.idle()
            drv.idle_done(any(w.work for w in STATE.live_windows()))
        elif not any(w.work or w.map_pending for w in windows) \
                and not _has_queued_events(windows):
            drv.sleep(C.next_timer_in())
    action = STATE.action_on_close
    _deinitialize()
    if action == int(K.GLUT_ACTION_EXIT):
        raise SystemExit(0)


def _has_queued_events(windows: list[Window]) -> bool:
    return bool(_PENDING_EVENTS) or any(
        w.events is not None and w.events.queue for w in windows)


def glutLeaveMainLoop():
    """Make glutMainLoop stop after this iteration (freeglut)."""
    need_init("glutLeaveMainLoop")
    STATE.exec_state = C.EXEC_STOP


def glutCheckLoop():
    raise NotEmulatedError("glutCheckLoop", "a macOS GLUT extension")


def _deinitialize(call_back: bool = True) -> None:
    """fgDeinitialize: menus and windows destroyed (their destroy callbacks run), timers
    dropped, every setting back to its default; glutInit may be called again."""
    if not STATE.initialized:
        return
    if call_back:
        _close_windows()
        for menu in list(STATE.menus.values()):
            _destroy_menu(menu)
    for win in list(STATE.windows.values()):
        _destroy_now(win, call_back=call_back)
    for win in STATE.to_destroy:
        _destroy_now(win, call_back=False)
    _PENDING_EVENTS.clear()
    STATE.__init__()


def reset() -> None:
    """Close every window and forget all GLUT state without calling the program back (for
    ``glemu run`` when a run ends, and tests)."""
    try:
        _deinitialize(call_back=False)
    finally:
        STATE.__init__()
        _PENDING_EVENTS.clear()


# --------------------------------------------------------------------------- menus

def _menu_manipulation_allowed() -> None:
    if STATE.active_menu is not None:
        raise fatal("Menu manipulation not allowed while menus in use.")


def glutCreateMenu(func):
    """Create a menu whose ``func(value)`` gets the chosen entry's value; it becomes the
    current menu.  Returns its id."""
    need_init("glutCreateMenu")
    _menu_manipulation_allowed()
    _callable(func, "glutCreateMenu")
    STATE.next_window_id += 1  # freeglut's menus live in windows of their own
    STATE.next_menu_id += 1
    menu = C.Menu(STATE.next_menu_id, func)
    STATE.menus[menu.id] = menu
    STATE.current_menu = menu
    return menu.id


def glutDestroyMenu(menu):
    need_init("glutDestroyMenu")
    found = STATE.menus.get(int(menu))
    if found is None:
        return
    _menu_manipulation_allowed()
    _destroy_menu(found)


def _destroy_menu(menu: C.Menu) -> None:
    """fgDestroyMenu: detach it everywhere, run its destroy callback, forget it."""
    for win in STATE.windows.values():
        win.menus = [None if m is menu else m for m in win.menus]
    for other in STATE.menus.values():
        for entry in other.entries:
            if entry.submenu is menu:
                entry.submenu = None
    if menu.destroy_callback is not None:
        saved = STATE.current_menu
        STATE.current_menu = menu
        try:
            menu.destroy_callback()
        finally:
            STATE.current_menu = saved
    STATE.menus.pop(menu.id, None)
    if STATE.current_menu is menu:
        STATE.current_menu = None


def glutGetMenu():
    need_init("glutGetMenu")
    return STATE.current_menu.id if STATE.current_menu is not None else 0


def glutSetMenu(menu):
    need_init("glutSetMenu")
    found = STATE.menus.get(int(menu))
    if found is not None:
        STATE.current_menu = found


def glutAddMenuEntry(label, value):
    need_init("glutAddMenuEntry")
    if STATE.current_menu is None:
        return
    _menu_manipulation_allowed()
    STATE.current_menu.entries.append(C.MenuEntry(C.as_text(label), int(value)))


def glutAddSubMenu(label, submenu):
    need_init("glutAddSubMenu")
    if STATE.current_menu is None:
        return
    _menu_manipulation_allowed()
    sub = STATE.menus.get(int(submenu))
    if sub is None:
        return
    STATE.current_menu.entries.append(C.MenuEntry(C.as_text(label), -1, sub))


def _entry(item: int) -> C.MenuEntry | None:
    menu = STATE.current_menu
    if menu is None or not 1 <= int(item) <= len(menu.entries):
        return None
    return menu.entries[int(item) - 1]


def glutChangeToMenuEntry(item, label, value):
    need_init("glutChangeToMenuEntry")
    if STATE.current_menu is None:
        return
    _menu_manipulation_allowed()
    entry = _entry(item)
    if entry is not None:
        entry.label, entry.value, entry.submenu = C.as_text(label), int(value), None


def glutChangeToSubMenu(item, label, submenu):
    need_init("glutChangeToSubMenu")
    if STATE.current_menu is None:
        return
    _menu_manipulation_allowed()
    sub = STATE.menus.get(int(submenu))
    entry = _entry(item)
    if sub is not None and entry is not None:
        entry.label, entry.value, entry.submenu = C.as_text(label), -1, sub


def glutRemoveMenuItem(item):
    need_init("glutRemoveMenuItem")
    if STATE.current_menu is None:
        return
    _menu_manipulation_allowed()
    entry = _entry(item)
    if entry is not None:
        STATE.current_menu.entries.remove(entry)


def glutAttachMenu(button):
    """Attach the current menu to a mouse button of the current window: pressing it opens
    the menu (glemu: as text, a key chooses) instead of calling the mouse callback."""
    need_init("glutAttachMenu")
    win, menu = STATE.current_window, STATE.current_menu
    if win is None or menu is None:
        return
    _menu_manipulation_allowed()
    if 0 <= int(button) < C.MAX_MENUS:
        win.menus[int(button)] = menu


def glutDetachMenu(button):
    need_init("glutDetachMenu")
    win, menu = STATE.current_window, STATE.current_menu
    if win is None or menu is None:
        return
    _menu_manipulation_allowed()
    if 0 <= int(button) < C.MAX_MENUS:
        win.menus[int(button)] = None


def glutGetMenuData():
    need_init("glutGetMenuData")
    return STATE.current_menu.data if STATE.current_menu is not None else None


def glutSetMenuData(data):
    need_init("glutSetMenuData")
    if STATE.current_menu is not None:
        STATE.current_menu.data = data


def glutMenuDestroyFunc(function):
    need_init("glutMenuDestroyFunc")
    if STATE.current_menu is not None:
        STATE.current_menu.destroy_callback = _callable(function, "glutMenuDestroyFunc")


# --------------------------------------------------------------------------- state queries

def _screen() -> tuple[int, int, int, int]:
    if C.driver().windowed():
        from glemu.backends.window import screen_size

        return screen_size()
    return C.HEADLESS_SCREEN


def _window_get(what: int) -> int | None:
    win = STATE.current_window
    fb = win.ctx.framebuffer if win is not None and win.ctx is not None else None
    accum_bits = ACCUM_BITS if fb is not None and fb.accum is not None else 0
    table: dict[int, Callable[[], int]] = {
        K.GLUT_WINDOW_X: lambda: win.position[0],
        K.GLUT_WINDOW_Y: lambda: win.position[1],
        K.GLUT_WINDOW_WIDTH: lambda: win.width,
        K.GLUT_WINDOW_HEIGHT: lambda: win.height,
        K.GLUT_WINDOW_BUFFER_SIZE: lambda: 32 if fb.alpha else 24,
        K.GLUT_WINDOW_STENCIL_SIZE: lambda: 8 if fb.stencil else 0,
        K.GLUT_WINDOW_DEPTH_SIZE: lambda: fb.depth_bits,
        K.GLUT_WINDOW_RED_SIZE: lambda: 8,
        K.GLUT_WINDOW_GREEN_SIZE: lambda: 8,
        K.GLUT_WINDOW_BLUE_SIZE: lambda: 8,
        K.GLUT_WINDOW_ALPHA_SIZE: lambda: 8 if fb.alpha else 0,
        # 16 bits a component with GLUT_ACCUM, as Mesa's visuals have (glemu.render.accum).
        K.GLUT_WINDOW_ACCUM_RED_SIZE: lambda: accum_bits,
        K.GLUT_WINDOW_ACCUM_GREEN_SIZE: lambda: accum_bits,
        K.GLUT_WINDOW_ACCUM_BLUE_SIZE: lambda: accum_bits,
        K.GLUT_WINDOW_ACCUM_ALPHA_SIZE: lambda: accum_bits,
        K.GLUT_WINDOW_DOUBLEBUFFER: lambda: int(win.double_buffered),
        K.GLUT_WINDOW_RGBA: lambda: 1,
        K.GLUT_WINDOW_COLORMAP_SIZE: lambda: 0,
        K.GLUT_WINDOW_NUM_SAMPLES: lambda: fb.samples,
        K.GLUT_WINDOW_STEREO: lambda: 0,
        K.GLUT_WINDOW_SRGB: lambda: 0,
        K.GLUT_WINDOW_BORDER_WIDTH: lambda: _frame(win)[0],
        K.GLUT_WINDOW_HEADER_HEIGHT: lambda: _frame(win)[1],
        K.GLUT_WINDOW_BORDER_HEIGHT: lambda: _frame(win)[0],
        K.GLUT_WINDOW_PARENT: lambda: 0,
        K.GLUT_WINDOW_NUM_CHILDREN: lambda: 0,
        K.GLUT_WINDOW_CURSOR: lambda: win.cursor,
        K.GLUT_FULL_SCREEN: lambda: int(win.fullscreen),
        K.GLUT_GEOMETRY_VISUALIZE_NORMALS: lambda: int(STATE.visualize_normals.get(win.id,
                                                                                   False)),
    }
    getter = table.get(int(what))
    if getter is None:
        return None
    if win is None:
        return 0
    return int(getter())


def _frame(win: Window) -> tuple[int, int]:
    if win.backend is None:
        return 0, 0
    left, top, _right, _bottom = win.backend.frame_size()
    return left, top


def glutGet(what):
    """GLUT state (fg_state.c glutGet and the X11/GLX platform queries).  Unknown enums warn
    and give -1, as in freeglut."""
    what = int(what)
    if what == K.GLUT_INIT_STATE:
        return int(STATE.initialized)
    if what == K.GLUT_ELAPSED_TIME:
        return C.elapsed_ms()
    need_init("glutGet")
    value = _window_get(what)
    if value is not None:
        return value
    screen = _screen
    table: dict[int, Callable[[], int]] = {
        K.GLUT_SCREEN_WIDTH: lambda: screen()[0],
        K.GLUT_SCREEN_HEIGHT: lambda: screen()[1],
        K.GLUT_SCREEN_WIDTH_MM: lambda: screen()[2],
        K.GLUT_SCREEN_HEIGHT_MM: lambda: screen()[3],
        K.GLUT_INIT_WINDOW_X: lambda: STATE.init_position[0] if STATE.position_use else -1,
        K.GLUT_INIT_WINDOW_Y: lambda: STATE.init_position[1] if STATE.position_use else -1,
        K.GLUT_INIT_WINDOW_WIDTH: lambda: STATE.init_size[0] if STATE.size_use else -1,
        K.GLUT_INIT_WINDOW_HEIGHT: lambda: STATE.init_size[1] if STATE.size_use else -1,
        K.GLUT_INIT_DISPLAY_MODE: lambda: STATE.display_mode,
        K.GLUT_INIT_MAJOR_VERSION: lambda: STATE.context_version[0],
        K.GLUT_INIT_MINOR_VERSION: lambda: STATE.context_version[1],
        K.GLUT_INIT_FLAGS: lambda: STATE.context_flags,
        K.GLUT_INIT_PROFILE: lambda: STATE.context_profile,
        K.GLUT_MENU_NUM_ITEMS: lambda: len(STATE.current_menu.entries)
        if STATE.current_menu is not None else 0,
        K.GLUT_ACTION_ON_WINDOW_CLOSE: lambda: STATE.action_on_close,
        K.GLUT_VERSION: lambda: 30400,  # freeglut 3.4.0, the version glemu follows
        K.GLUT_RENDERING_CONTEXT: lambda: int(K.GLUT_USE_CURRENT_CONTEXT
                                              if STATE.use_current_context
                                              else K.GLUT_CREATE_NEW_CONTEXT),
        K.GLUT_DIRECT_RENDERING: lambda: STATE.direct_context,
        K.GLUT_AUX: lambda: STATE.aux_buffers,
        K.GLUT_MULTISAMPLE: lambda: STATE.samples,
        K.GLUT_SKIP_STALE_MOTION_EVENTS: lambda: int(STATE.skip_stale_motion),
        K.GLUT_STROKE_FONT_DRAW_JOIN_DOTS: lambda: int(STATE.stroke_join_dots),
        K.GLUT_ALLOW_NEGATIVE_WINDOW_POSITION: lambda: int(STATE.allow_negative_position),
        K.GLUT_DISPLAY_MODE_POSSIBLE: lambda: int(C.mode_possible(STATE.display_mode)),
    }
    getter = table.get(what)
    if getter is None:
        if what == K.GLUT_WINDOW_FORMAT_ID:
            raise NotEmulatedError("glutGet(GLUT_WINDOW_FORMAT_ID)",
                                   "glemu's windows have no X visual")
        warning(f"glutGet(): missing enum handle {what}")
        return -1
    return int(getter())


def glutSetOption(what, value):
    """freeglut options (fg_state.c glutSetOption)."""
    need_init("glutSetOption")
    what, value = int(what), int(value)
    win = STATE.current_window
    if what == K.GLUT_INIT_WINDOW_X:
        STATE.init_position = (value, STATE.init_position[1])
    elif what == K.GLUT_INIT_WINDOW_Y:
        STATE.init_position = (STATE.init_position[0], value)
    elif what == K.GLUT_INIT_WINDOW_WIDTH:
        STATE.init_size = (value, STATE.init_size[1])
    elif what == K.GLUT_INIT_WINDOW_HEIGHT:
        STATE.init_size = (STATE.init_size[0], value)
    elif what == K.GLUT_INIT_DISPLAY_MODE:
        STATE.display_mode = value
    elif what == K.GLUT_ACTION_ON_WINDOW_CLOSE:
        STATE.action_on_close = value
    elif what == K.GLUT_RENDERING_CONTEXT:
        STATE.use_current_context = value == int(K.GLUT_USE_CURRENT_CONTEXT)
    elif what == K.GLUT_DIRECT_RENDERING:
        STATE.direct_context = value
    elif what == K.GLUT_WINDOW_CURSOR:
        if win is not None:
            glutSetCursor(value)
    elif what == K.GLUT_AUX:
        STATE.aux_buffers = value
    elif what == K.GLUT_MULTISAMPLE:
        STATE.samples = value
    elif what == K.GLUT_SKIP_STALE_MOTION_EVENTS:
        STATE.skip_stale_motion = bool(value)
    elif what == K.GLUT_GEOMETRY_VISUALIZE_NORMALS:
        if win is not None:
            STATE.visualize_normals[win.id] = bool(value)
    elif what == K.GLUT_STROKE_FONT_DRAW_JOIN_DOTS:
        STATE.stroke_join_dots = bool(value)
    elif what == K.GLUT_ALLOW_NEGATIVE_WINDOW_POSITION:
        STATE.allow_negative_position = bool(value)
    else:
        warning(f"glutSetOption(): missing enum handle {what}")


def glutDeviceGet(what):
    """Input devices: a keyboard and a three-button mouse with a wheel; no joystick,
    spaceball, dials, button box or tablet."""
    need_init("glutDeviceGet")
    what = int(what)
    win = STATE.current_window
    table = {
        K.GLUT_HAS_KEYBOARD: 1, K.GLUT_HAS_MOUSE: 1, K.GLUT_NUM_MOUSE_BUTTONS: 3,
        K.GLUT_HAS_JOYSTICK: 0, K.GLUT_OWNS_JOYSTICK: 0, K.GLUT_JOYSTICK_BUTTONS: 0,
        K.GLUT_JOYSTICK_AXES: 0, K.GLUT_HAS_DIAL_AND_BUTTON_BOX: 0, K.GLUT_NUM_DIALS: 0,
        K.GLUT_NUM_BUTTON_BOX_BUTTONS: 0, K.GLUT_HAS_SPACEBALL: 0, K.GLUT_HAS_TABLET: 0,
        K.GLUT_NUM_SPACEBALL_BUTTONS: 0, K.GLUT_NUM_TABLET_BUTTONS: 0,
    }
    if what in table:
        return int(table[what])
    if what == K.GLUT_JOYSTICK_POLL_RATE:
        return win.joystick_poll if win is not None else 0
    if what == K.GLUT_DEVICE_IGNORE_KEY_REPEAT:
        return int(win.ignore_key_repeat) if win is not None else 0
    if what == K.GLUT_DEVICE_KEY_REPEAT:
        return STATE.key_repeat
    warning(f"glutDeviceGet(): missing enum handle {what}")
    return -1


def glutGetModifiers():
    """The modifier keys (GLUT_ACTIVE_SHIFT/CTRL/ALT/SUPER) during an input callback; 0 with
    a warning elsewhere."""
    need_init("glutGetModifiers")
    if STATE.modifiers is None:
        warning("glutGetModifiers() called outside an input callback")
        return 0
    return STATE.modifiers


def glutLayerGet(what):
    """Layers: only the normal plane exists (as in freeglut, which has no overlays)."""
    need_init("glutLayerGet")
    table = {K.GLUT_OVERLAY_POSSIBLE: 0, K.GLUT_LAYER_IN_USE: int(K.GLUT_NORMAL),
             K.GLUT_HAS_OVERLAY: 0, K.GLUT_TRANSPARENT_INDEX: 0, K.GLUT_NORMAL_DAMAGED: 0,
             K.GLUT_OVERLAY_DAMAGED: -1}
    if int(what) in table:
        return int(table[int(what)])
    warning(f"glutLayerGet(): missing enum handle {int(what)}")
    return -1


def glutIgnoreKeyRepeat(ignore):
    need_window("glutIgnoreKeyRepeat").ignore_key_repeat = bool(ignore)


def glutSetKeyRepeat(repeatMode):
    need_init("glutSetKeyRepeat")
    mode = int(repeatMode)
    if mode in (int(K.GLUT_KEY_REPEAT_ON), int(K.GLUT_KEY_REPEAT_DEFAULT)):
        STATE.key_repeat = int(K.GLUT_KEY_REPEAT_ON)
    elif mode == int(K.GLUT_KEY_REPEAT_OFF):
        STATE.key_repeat = mode
    else:
        raise fatal(f"Invalid glutSetKeyRepeat mode: {mode}")


# glfw standard cursor shapes (GLFW/glfw3.h).
_ARROW, _IBEAM, _CROSSHAIR, _HAND, _HRESIZE, _VRESIZE = (0x36001, 0x36002, 0x36003, 0x36004,
                                                          0x36005, 0x36006)
_CURSORS = {
    K.GLUT_CURSOR_RIGHT_ARROW: 0, K.GLUT_CURSOR_LEFT_ARROW: 0, K.GLUT_CURSOR_INHERIT: 0,
    K.GLUT_CURSOR_INFO: _HAND, K.GLUT_CURSOR_DESTROY: _ARROW, K.GLUT_CURSOR_HELP: _ARROW,
    K.GLUT_CURSOR_CYCLE: _ARROW, K.GLUT_CURSOR_SPRAY: _CROSSHAIR, K.GLUT_CURSOR_WAIT: _ARROW,
    K.GLUT_CURSOR_TEXT: _IBEAM, K.GLUT_CURSOR_CROSSHAIR: _CROSSHAIR,
    K.GLUT_CURSOR_UP_DOWN: _VRESIZE, K.GLUT_CURSOR_LEFT_RIGHT: _HRESIZE,
    K.GLUT_CURSOR_TOP_SIDE: _VRESIZE, K.GLUT_CURSOR_BOTTOM_SIDE: _VRESIZE,
    K.GLUT_CURSOR_LEFT_SIDE: _HRESIZE, K.GLUT_CURSOR_RIGHT_SIDE: _HRESIZE,
    K.GLUT_CURSOR_TOP_LEFT_CORNER: _CROSSHAIR, K.GLUT_CURSOR_TOP_RIGHT_CORNER: _CROSSHAIR,
    K.GLUT_CURSOR_BOTTOM_RIGHT_CORNER: _CROSSHAIR,
    K.GLUT_CURSOR_BOTTOM_LEFT_CORNER: _CROSSHAIR, K.GLUT_CURSOR_FULL_CROSSHAIR: _CROSSHAIR,
}


def glutSetCursor(cursor):
    """The pointer shape over the current window (glfw's nearest standard cursor; glfw has
    fewer shapes than X's cursor font)."""
    win = need_window("glutSetCursor")
    cursor = int(cursor)
    if cursor != int(K.GLUT_CURSOR_NONE) and cursor not in {int(k) for k in _CURSORS}:
        raise fatal(f"Unknown cursor type: {cursor}")
    win.cursor = cursor
    if win.backend is not None:
        shape = None if cursor == int(K.GLUT_CURSOR_NONE) else _CURSORS[cursor]
        win.backend.set_cursor(shape)


def glutWarpPointer(x, y):
    """Move the pointer; the program then gets the motion, as X reports a warp."""
    win = need_window("glutWarpPointer")
    if win.backend is not None:
        win.backend.warp_pointer(int(x), int(y))
    _PENDING_EVENTS.append((win, ("motion", int(x), int(y), 0)))


def glutReportErrors():
    """Print each pending GL error (freeglut: ``GL error: <gluErrorString>``)."""
    from glemu.error import _ERROR_NAMES
    from glemu.GL import glGetError

    need_init("glutReportErrors")
    for _ in range(32):
        code = int(glGetError())
        if code == 0:
            break
        warning(f"GL error: {_ERROR_NAMES.get(code, f'unknown error 0x{code:04X}')}")


def glutExtensionSupported(name):
    """1 when the current context's GL_EXTENSIONS lists ``name`` (a whole word), else 0."""
    need_init("glutExtensionSupported")
    if STATE.current_window is None:
        return 0
    text = C.as_text(name)
    if " " in text or not text:
        return 0
    from glemu.GL import GL_EXTENSIONS, glGetString

    extensions = glGetString(GL_EXTENSIONS) or b""
    return int(text in C.as_text(extensions).split())


# --------------------------------------------------------------------------- not emulated

def _not_emulated(name: str, detail: str):
    def function(*args, **kwargs):
        raise NotEmulatedError(name, detail)

    function.__name__ = function.__qualname__ = name
    function.__doc__ = f"{name} is not emulated by glemu ({detail})."
    return function


_OVERLAYS = "glemu has no overlays"
_INDEX = "glemu has no color-index mode"
_GAME = "glemu has no game mode"
_VIDEO = "glemu cannot resize the video mode"
glutEstablishOverlay = _not_emulated("glutEstablishOverlay", _OVERLAYS)
glutRemoveOverlay = _not_emulated("glutRemoveOverlay", _OVERLAYS)
glutUseLayer = _not_emulated("glutUseLayer", _OVERLAYS)
glutPostOverlayRedisplay = _not_emulated("glutPostOverlayRedisplay", _OVERLAYS)
glutPostWindowOverlayRedisplay = _not_emulated("glutPostWindowOverlayRedisplay", _OVERLAYS)
glutShowOverlay = _not_emulated("glutShowOverlay", _OVERLAYS)
glutHideOverlay = _not_emulated("glutHideOverlay", _OVERLAYS)
glutSetColor = _not_emulated("glutSetColor", _INDEX)
glutGetColor = _not_emulated("glutGetColor", _INDEX)
glutCopyColormap = _not_emulated("glutCopyColormap", _INDEX)
glutGameModeString = _not_emulated("glutGameModeString", _GAME)
glutEnterGameMode = _not_emulated("glutEnterGameMode", _GAME)
glutLeaveGameMode = _not_emulated("glutLeaveGameMode", _GAME)
glutGameModeGet = _not_emulated("glutGameModeGet", _GAME)
glutVideoResizeGet = _not_emulated("glutVideoResizeGet", _VIDEO)
glutSetupVideoResizing = _not_emulated("glutSetupVideoResizing", _VIDEO)
glutStopVideoResizing = _not_emulated("glutStopVideoResizing", _VIDEO)
glutVideoResize = _not_emulated("glutVideoResize", _VIDEO)
glutVideoPan = _not_emulated("glutVideoPan", _VIDEO)
glutGetProcAddress = _not_emulated("glutGetProcAddress", "glemu has no C entry points")
glutGetModeValues = _not_emulated("glutGetModeValues", "it returns a C array of modes")


__all__ = sorted(n for n in dir() if n.startswith("glut")) + ["HAVE_FREEGLUT"]
