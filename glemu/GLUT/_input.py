"""Input for GLUT windows: glfw's events turned into freeglut's callbacks.

Follows freeglut 3.4's X11 event handling (fg_main_x11.c, fgPlatformProcessSingleEvent):

* A key that X's XLookupString turns into a character (printable Latin-1, Return 13, Tab 9,
  BackSpace 8, Escape 27, Delete 127, Ctrl+letter the control code) goes to the keyboard
  callback as that byte; others (F1-F12, arrows, Page Up/Down, Home, End, Insert, Num Lock,
  keypad Begin and Delete, Shift/Ctrl/Alt/Super left and right) go to the special callback as
  GLUT_KEY_*; anything else is dropped.  Key up goes to the *Up callbacks the same way.
* Mouse buttons are GLUT_LEFT/MIDDLE/RIGHT_BUTTON with GLUT_DOWN/GLUT_UP.  The vertical wheel
  is buttons 3 (up) and 4 (down): with a wheel callback one call (wheel 0, direction +1/-1) per
  press, without one a mouse down and up; the horizontal wheel is buttons 5 and 6.
* Motion with a button held goes to the motion callback, else to the passive motion callback.
* glutGetModifiers is valid inside keyboard, special and mouse callbacks (Shift or Caps Lock:
  GLUT_ACTIVE_SHIFT, Ctrl, Alt, Super).
* A button a menu is attached to opens the menu instead of reaching the mouse callback.

Events are queued while glfw runs its callbacks and delivered by glutMainLoopEvent, so a GLUT
callback never runs inside a glfw callback.  The ``deliver_*`` functions are also how ``glemu
run --event`` and tests inject input into headless windows.
"""
from __future__ import annotations

import sys
from typing import Any

from glemu.GLUT import _constants as K
from glemu.GLUT import _core as C
from glemu.GLUT._core import STATE, Window

# glfw key codes (GLFW/glfw3.h) -> freeglut special keys (fg_main_x11.c's keysym table).
_GLFW_SPECIAL = {
    290: K.GLUT_KEY_F1, 291: K.GLUT_KEY_F2, 292: K.GLUT_KEY_F3, 293: K.GLUT_KEY_F4,
    294: K.GLUT_KEY_F5, 295: K.GLUT_KEY_F6, 296: K.GLUT_KEY_F7, 297: K.GLUT_KEY_F8,
    298: K.GLUT_KEY_F9, 299: K.GLUT_KEY_F10, 300: K.GLUT_KEY_F11, 301: K.GLUT_KEY_F12,
    263: K.GLUT_KEY_LEFT, 262: K.GLUT_KEY_RIGHT, 265: K.GLUT_KEY_UP, 264: K.GLUT_KEY_DOWN,
    266: K.GLUT_KEY_PAGE_UP, 267: K.GLUT_KEY_PAGE_DOWN, 268: K.GLUT_KEY_HOME,
    269: K.GLUT_KEY_END, 260: K.GLUT_KEY_INSERT, 282: K.GLUT_KEY_NUM_LOCK,
    340: K.GLUT_KEY_SHIFT_L, 344: K.GLUT_KEY_SHIFT_R, 341: K.GLUT_KEY_CTRL_L,
    345: K.GLUT_KEY_CTRL_R, 342: K.GLUT_KEY_ALT_L, 346: K.GLUT_KEY_ALT_R,
    343: K.GLUT_KEY_SUPER_L, 347: K.GLUT_KEY_SUPER_R,
}
# Keys XLookupString turns into a control character: glfw key -> byte.
_GLFW_CONTROL = {256: 27, 257: 13, 335: 13, 258: 9, 259: 8, 261: 127}
_GLFW_MOD_SHIFT, _GLFW_MOD_CONTROL, _GLFW_MOD_ALT, _GLFW_MOD_SUPER = 0x1, 0x2, 0x4, 0x8
_GLFW_MOD_CAPS_LOCK = 0x10
_GLFW_PRESS, _GLFW_RELEASE, _GLFW_REPEAT = 1, 0, 2

#: Special key names for ``--event`` specs and tests.
SPECIAL_NAMES = {name[len("GLUT_KEY_"):]: int(getattr(K, name)) for name in dir(K)
                 if name.startswith("GLUT_KEY_") and name not in ("GLUT_KEY_REPEAT_OFF",
                                                                  "GLUT_KEY_REPEAT_ON",
                                                                  "GLUT_KEY_REPEAT_DEFAULT")}
BUTTON_NAMES = {"left": 0, "middle": 1, "right": 2}


def glfw_modifiers(mods: int) -> int:
    out = 0
    if mods & (_GLFW_MOD_SHIFT | _GLFW_MOD_CAPS_LOCK):
        out |= int(K.GLUT_ACTIVE_SHIFT)
    if mods & _GLFW_MOD_CONTROL:
        out |= int(K.GLUT_ACTIVE_CTRL)
    if mods & _GLFW_MOD_ALT:
        out |= int(K.GLUT_ACTIVE_ALT)
    if mods & _GLFW_MOD_SUPER:
        out |= int(K.GLUT_ACTIVE_SUPER)
    return out


# --------------------------------------------------------------------------- delivery

def _with_modifiers(win: Window, name: str, modifiers: int, *args: Any) -> bool:
    STATE.modifiers = int(modifiers)
    try:
        return C.invoke(win, name, *args)
    finally:
        STATE.modifiers = None


def deliver_key(win: Window, key: bytes | str | int, x: int | None = None,
                y: int | None = None, modifiers: int = 0, up: bool = False) -> None:
    """A key that gives a character: the keyboard (up) callback gets it as one byte."""
    if isinstance(key, int):
        key = bytes([key & 0xFF])
    elif isinstance(key, str):
        key = key.encode("latin-1")
    x, y = _position(win, x, y)
    key = bytes(key[:1])
    if up and key in _SWALLOWED:
        _SWALLOWED.discard(key)
        return
    if STATE.active_menu is not None:
        if not up:
            _SWALLOWED.add(key)
            text_menu_key(key)
        return
    _with_modifiers(win, "KeyboardUp" if up else "Keyboard", modifiers, key, x, y)


#: Keys whose press went to a menu: their release goes nowhere either.
_SWALLOWED: set[bytes] = set()


def deliver_special(win: Window, key: int, x: int | None = None, y: int | None = None,
                    modifiers: int = 0, up: bool = False) -> None:
    """A special key (GLUT_KEY_*): the special (up) callback."""
    x, y = _position(win, x, y)
    if STATE.active_menu is not None:
        return
    _with_modifiers(win, "SpecialUp" if up else "Special", modifiers, int(key), x, y)


def deliver_mouse(win: Window, button: int, state: int, x: int | None = None,
                  y: int | None = None, modifiers: int = 0) -> None:
    """A mouse button (GLUT button numbering: X's button - 1) going down or up."""
    x, y = _position(win, x, y)
    win.mouse = (x, y)
    pressed = int(state) == int(K.GLUT_DOWN)
    if pressed:
        win.buttons_down.add(int(button))
    else:
        win.buttons_down.discard(int(button))
    if _menu_absorbs(win, int(button), pressed, x, y):
        return
    if "Mouse" not in win.callbacks and "MouseWheel" not in win.callbacks:
        return
    if int(button) in (3, 4) and "MouseWheel" in win.callbacks:
        if pressed:
            _with_modifiers(win, "MouseWheel", modifiers, 0, 1 if int(button) & 1 else -1, x, y)
        return
    _with_modifiers(win, "Mouse", modifiers, int(button), int(state), x, y)


def deliver_motion(win: Window, x: int, y: int, modifiers: int = 0) -> None:
    """Pointer motion: motion callback with a button down, passive motion without."""
    win.mouse = (int(x), int(y))
    if STATE.active_menu is not None and STATE.active_menu[0] is win:
        return
    name = "Motion" if win.buttons_down else "Passive"
    _with_modifiers(win, name, modifiers, int(x), int(y))


def deliver_entry(win: Window, entered: bool) -> None:
    C.invoke(win, "Entry", int(K.GLUT_ENTERED if entered else K.GLUT_LEFT))


def deliver_scroll(win: Window, dx: float, dy: float, modifiers: int = 0) -> None:
    """glfw scroll offsets as X wheel buttons (4/5 vertical, 6/7 horizontal)."""
    for amount, (pos_button, neg_button) in ((dy, (3, 4)), (dx, (5, 6))):
        steps = int(round(abs(amount)))
        button = pos_button if amount > 0 else neg_button
        for _ in range(steps):
            deliver_mouse(win, button, int(K.GLUT_DOWN), modifiers=modifiers)
            deliver_mouse(win, button, int(K.GLUT_UP), modifiers=modifiers)


def _position(win: Window, x: int | None, y: int | None) -> tuple[int, int]:
    if x is None or y is None:
        return win.mouse
    win.mouse = (int(x), int(y))
    return int(x), int(y)


# --------------------------------------------------------------------------- glfw handler

class GlfwEvents:
    """The handler object a window's GlfwBackend forwards glfw's callbacks to: it queues
    GLUT events, which :func:`dispatch` delivers from glutMainLoopEvent."""

    def __init__(self, win: Window) -> None:
        self.win = win
        self.queue: list[tuple] = []
        self._pressed_chars: dict[int, bytes] = {}
        self._pending_key: tuple | None = None  # a press waiting for its char event
        self._suppress_char = False  # an ignored auto-repeat: drop its char event too

    def on_key(self, key: int, scancode: int, action: int, mods: int) -> None:
        win = self.win
        modifiers = glfw_modifiers(mods)
        repeat = action == _GLFW_REPEAT
        self._suppress_char = False
        if repeat and (STATE.key_repeat == int(K.GLUT_KEY_REPEAT_OFF) or win.ignore_key_repeat):
            self._suppress_char = True
            return
        up = action == _GLFW_RELEASE
        x, y = win.mouse
        if key in _GLFW_SPECIAL:
            self.queue.append(("special", int(_GLFW_SPECIAL[key]), x, y, modifiers, up))
            return
        if key in _GLFW_CONTROL:
            self.queue.append(("key", bytes([_GLFW_CONTROL[key]]), x, y, modifiers, up))
            return
        if up:
            char = self._pressed_chars.pop(key, None)
            if char is not None and 65 <= key <= 90:
                # X looks the release up with the modifiers held at release time.
                if mods & _GLFW_MOD_CONTROL:
                    char = bytes([key - 64])
                else:
                    upper = bool(mods & _GLFW_MOD_SHIFT) != bool(mods & _GLFW_MOD_CAPS_LOCK)
                    char = bytes([key if upper else key + 32])
            if char is not None:
                self.queue.append(("key", char, x, y, modifiers, True))
            return
        if mods & _GLFW_MOD_CONTROL and 65 <= key <= 90:
            # XLookupString with Control: the letter's control code (Ctrl+A = 1); glfw sends
            # no char event for it.
            char = bytes([key - 64])
            self._pressed_chars[key] = char
            self.queue.append(("key", char, x, y, modifiers, False))
            return
        # A printable key: its character arrives in on_char, right after this event.
        self._pending_key = (key, modifiers)

    def on_char(self, codepoint: int) -> None:
        if self._suppress_char:
            self._suppress_char = False
            return
        if codepoint > 0xFF:
            return  # XLookupString gives no Latin-1 byte: freeglut drops the key
        pending, self._pending_key = self._pending_key, None
        key, modifiers = pending if pending is not None else (None, 0)
        char = bytes([codepoint])
        if key is not None:
            self._pressed_chars[key] = char
        x, y = self.win.mouse
        self.queue.append(("key", char, x, y, modifiers, False))

    def on_mouse_button(self, button: int, action: int, mods: int) -> None:
        # glfw: 0 left, 1 right, 2 middle; GLUT: 0 left, 1 middle, 2 right.
        glut_button = {0: 0, 1: 2, 2: 1}.get(button, button)
        state = K.GLUT_DOWN if action == _GLFW_PRESS else K.GLUT_UP
        x, y = self.win.mouse
        self.queue.append(("mouse", glut_button, int(state), x, y, glfw_modifiers(mods)))

    def on_cursor_pos(self, x: float, y: float) -> None:
        self.queue.append(("motion", int(x), int(y), 0))

    def on_cursor_enter(self, entered: int) -> None:
        self.queue.append(("entry", bool(entered)))

    def on_scroll(self, dx: float, dy: float) -> None:
        self.queue.append(("scroll", dx, dy, 0))

    def on_resize(self, width: int, height: int) -> None:
        self.queue.append(("resize", int(width), int(height)))

    def on_move(self, x: int, y: int) -> None:
        self.queue.append(("move", int(x), int(y)))

    def on_close(self) -> None:
        self.queue.append(("close",))

    def on_iconify(self, iconified: int) -> None:
        self.queue.append(("iconify", bool(iconified)))


def dispatch(win: Window, event: tuple) -> None:
    """Deliver one queued or injected event to ``win`` (freeglut's event switch)."""
    if win.destroyed:
        return
    kind = event[0]
    if kind == "key":
        _k, key, x, y, mods, up = event
        deliver_key(win, key, x, y, mods, up)
    elif kind == "special":
        _k, key, x, y, mods, up = event
        deliver_special(win, key, x, y, mods, up)
    elif kind == "mouse":
        _k, button, state, x, y, mods = event
        deliver_mouse(win, button, state, x, y, mods)
    elif kind == "motion":
        _k, x, y, mods = event
        deliver_motion(win, x, y, mods)
    elif kind == "entry":
        deliver_entry(win, event[1])
    elif kind == "scroll":
        _k, dx, dy, mods = event
        deliver_scroll(win, dx, dy, mods)
    elif kind == "resize":
        from glemu.GLUT._window import on_resized

        on_resized(win, event[1], event[2])
    elif kind == "move":
        win.position = (event[1], event[2])
    elif kind == "close":
        from glemu.GLUT._window import on_close_request

        on_close_request(win)
    elif kind == "iconify":
        win.iconic = event[1]
        win.visible = not event[1]
        C.invoke(win, "WindowStatus", int(K.GLUT_HIDDEN if event[1] else K.GLUT_FULLY_RETAINED))
        if not event[1]:
            win.work |= C.DISPLAY_WORK
    elif kind == "menu":
        _k, button, labels = event
        select_menu_entry(win, button, labels)
    else:  # pragma: no cover - a bug in glemu, not in the program
        raise ValueError(f"unknown GLUT event {event!r}")


# --------------------------------------------------------------------------- menus

def _menu_status(win: Window, menu: C.Menu, status: int) -> None:
    """The menu state/status callbacks (fghActivateMenu / fgDeactivateMenu)."""
    if STATE.menu_state_callback is None and STATE.menu_status_callback is None:
        return
    STATE.current_menu = menu
    C.make_current(win)
    if STATE.menu_state_callback is not None:
        STATE.menu_state_callback(status)
    if STATE.menu_status_callback is not None:
        STATE.menu_status_callback(status, win.mouse[0], win.mouse[1])


def _activate(win: Window, button: int) -> None:
    menu = win.menus[button]
    STATE.active_menu = (win, [menu], button)
    _menu_status(win, menu, int(K.GLUT_MENU_IN_USE))
    if win.backend is not None:
        _print_menu(win, menu)


def _deactivate() -> None:
    active = STATE.active_menu
    if active is None:
        return
    win, stack, _button = active
    STATE.active_menu = None
    if win.backend is not None and not win.destroyed:
        win.backend.set_title(win.title)
    _menu_status(win, stack[0], int(K.GLUT_MENU_NOT_IN_USE))


def _choose(entry: C.MenuEntry, menu: C.Menu) -> None:
    """A leaf entry was chosen: the menu goes away, then its callback runs with the window the
    menu belongs to current and ``menu`` (a submenu, maybe) as the current menu."""
    win = STATE.active_menu[0]
    saved_window, saved_menu = STATE.current_window, STATE.current_menu
    _deactivate()
    C.make_current(win)
    STATE.current_menu = menu
    try:
        if menu.callback is not None:
            menu.callback(entry.value)
    finally:
        C.make_current(saved_window if saved_window is not None and not saved_window.destroyed
                       else None)
        STATE.current_menu = saved_menu


def _menu_absorbs(win: Window, button: int, pressed: bool, x: int, y: int) -> bool:
    """fgCheckActiveMenu: an open menu takes the click (a click closes glemu's text menu); a
    press of a button with a menu attached opens the menu."""
    if STATE.active_menu is not None:
        if pressed:
            _deactivate()
        return True
    if pressed and 0 <= button < C.MAX_MENUS and win.menus[button] is not None:
        if 0 <= x < win.width and 0 <= y < win.height:
            _activate(win, button)
            return True
    return False


_MENU_KEYS = "123456789abcdefghijklmnopqrstuvwxyz"


def _print_menu(win: Window, menu: C.Menu) -> None:
    lines = [f"glemu: GLUT menu {menu.id} of window {win.id} (press a key to choose, "
             "Esc to close):"]
    for key, entry in zip(_MENU_KEYS, menu.entries):
        arrow = "  >" if entry.submenu is not None else ""
        lines.append(f"  [{key}] {entry.label}{arrow}")
    print("\n".join(lines), file=sys.stderr, flush=True)
    win.backend.set_title(f"{win.title} - menu: press 1-{_MENU_KEYS[max(0, len(menu.entries) - 1)]}"
                          ", Esc closes")


def text_menu_key(key: bytes) -> bool:
    """A key press while a window shows glemu's text menu: choose, descend or close."""
    active = STATE.active_menu
    if active is None:
        return False
    win, stack, _button = active
    char = key.decode("latin-1").lower()
    if key == b"\x1b":
        _deactivate()
        return True
    menu = stack[-1]
    index = _MENU_KEYS.find(char)
    if index < 0 or index >= len(menu.entries):
        return True  # swallowed, as a click outside the entries would be
    entry = menu.entries[index]
    if entry.submenu is not None:
        stack.append(entry.submenu)
        if win.backend is not None:
            _print_menu(win, entry.submenu)
        return True
    _choose(entry, menu)
    return True


def select_menu_entry(win: Window, button: int, labels: list[str] | tuple[str, ...]) -> None:
    """Open the menu attached to ``button`` of ``win`` and choose the entry that ``labels``
    names (submenu labels first): what a user does with the mouse in freeglut's menus."""
    if not 0 <= int(button) < C.MAX_MENUS or win.menus[int(button)] is None:
        raise ValueError(f"no menu is attached to button {button} of GLUT window {win.id}")
    if STATE.active_menu is not None:
        _deactivate()
    _activate(win, int(button))
    menu = win.menus[int(button)]
    for depth, label in enumerate(labels):
        found = [e for e in menu.entries if e.label == label]
        if not found:
            names = ", ".join(repr(e.label) for e in menu.entries)
            _deactivate()
            raise ValueError(f"GLUT menu {menu.id} has no entry {label!r} (entries: {names})")
        entry = found[0]
        last = depth == len(labels) - 1
        if entry.submenu is not None:
            if last:
                _deactivate()
                raise ValueError(f"menu entry {label!r} opens a submenu: name an entry in it")
            STATE.active_menu[1].append(entry.submenu)
            menu = entry.submenu
            continue
        if not last:
            _deactivate()
            raise ValueError(f"menu entry {label!r} is not a submenu")
        _choose(entry, menu)
        return
    _deactivate()
    raise ValueError("select_menu_entry needs at least one label")
