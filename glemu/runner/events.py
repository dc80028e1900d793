"""``--event FRAME:KIND[:ARGS]``: input delivered to the first window after frame FRAME-1 is
presented (so its effect shows in frame FRAME, FRAME >= 2).

=================================  ======================================================
``key:a``, ``key:ctrl+c``          a key giving a character, pressed and released;
``key:esc`` (enter, tab,           named keys; ``ctrl+`` gives the control code as X
backspace, delete, space)          does (``ctrl+c`` -> ``b"\\x03"``); ``shift+``, ``alt+``
``keydown:X``, ``keyup:X``         only the press or the release
``special:F1`` (UP, LEFT, ...)     a special key pressed and released (GLUT_KEY_ names)
``specialdown:X``/``specialup:X``
``click:left:X:Y``                 a button pressed and released at X, Y (window pixels,
                                   top-left origin); ``mousedown``/``mouseup`` alone
``motion:X:Y``                     the pointer moves (motion or passive motion callback)
``wheel:up:X:Y`` / ``wheel:down``  one wheel step
``menu:right:Label/Sub label``     choose an entry of the menu attached to that button
``reshape:WxH``                    the window is resized by the user
``close``                          the window manager's close button
=================================  ======================================================
"""
from __future__ import annotations

from glemu.GLUT import _constants as K
from glemu.GLUT._input import BUTTON_NAMES, SPECIAL_NAMES
from glemu.runner.session import ScheduledEvent

_NAMED_KEYS = {"esc": 27, "escape": 27, "enter": 13, "return": 13, "tab": 9, "backspace": 8,
               "delete": 127, "space": 32}
_MODIFIERS = {"shift": K.GLUT_ACTIVE_SHIFT, "ctrl": K.GLUT_ACTIVE_CTRL,
              "alt": K.GLUT_ACTIVE_ALT, "super": K.GLUT_ACTIVE_SUPER}


class EventSpecError(ValueError):
    """A ``--event`` value that cannot be parsed."""


def _modifiers(text: str) -> tuple[int, str]:
    mods = 0
    parts = text.split("+")
    while len(parts) > 1 and parts[0].lower() in _MODIFIERS:
        mods |= int(_MODIFIERS[parts.pop(0).lower()])
    return mods, "+".join(parts)


def _key_byte(text: str, mods: int) -> bytes:
    if text.lower() in _NAMED_KEYS:
        code = _NAMED_KEYS[text.lower()]
    elif len(text) == 1 and ord(text) < 256:
        code = ord(text)
    else:
        raise EventSpecError(f"not a key: {text!r} (one Latin-1 character or one of "
                             f"{', '.join(sorted(_NAMED_KEYS))})")
    if mods & int(K.GLUT_ACTIVE_CTRL) and chr(code).isalpha():
        code = ord(chr(code).upper()) - 64  # XLookupString: Ctrl+letter is the control code
    return bytes([code])


def _int(text: str, what: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise EventSpecError(f"{what} must be an integer, got {text!r}") from None


def _button(text: str) -> int:
    if text.lower() in BUTTON_NAMES:
        return BUTTON_NAMES[text.lower()]
    return _int(text, "button")


def parse_event(spec: str) -> ScheduledEvent:
    """Parse one ``--event`` value."""
    frame_text, sep, rest = spec.partition(":")
    if not sep:
        raise EventSpecError(f"--event {spec!r}: expected FRAME:KIND[:ARGS]")
    frame = _int(frame_text, "the frame")
    if frame < 2:
        raise EventSpecError(f"--event {spec!r}: the frame must be 2 or more (frame 1 is the "
                             "script's initial state)")
    kind, _, args = rest.partition(":")
    kind = kind.lower()
    parts = args.split(":") if args else []
    events: list[tuple] = []
    if kind in ("key", "keydown", "keyup"):
        if not args:
            raise EventSpecError(f"--event {spec!r}: which key?")
        mods, name = _modifiers(args)
        key = _key_byte(name, mods)
        if kind in ("key", "keydown"):
            events.append(("key", key, None, None, mods, False))
        if kind in ("key", "keyup"):
            events.append(("key", key, None, None, mods, True))
    elif kind in ("special", "specialdown", "specialup"):
        mods, name = _modifiers(args)
        code = SPECIAL_NAMES.get(name.upper())
        if code is None:
            raise EventSpecError(f"--event {spec!r}: not a special key (one of "
                                 f"{', '.join(sorted(SPECIAL_NAMES))})")
        if kind in ("special", "specialdown"):
            events.append(("special", code, None, None, mods, False))
        if kind in ("special", "specialup"):
            events.append(("special", code, None, None, mods, True))
    elif kind in ("click", "mousedown", "mouseup"):
        if len(parts) != 3:
            raise EventSpecError(f"--event {spec!r}: expected {kind}:BUTTON:X:Y")
        button, x, y = _button(parts[0]), _int(parts[1], "x"), _int(parts[2], "y")
        events.append(("motion", x, y, 0))
        if kind in ("click", "mousedown"):
            events.append(("mouse", button, int(K.GLUT_DOWN), x, y, 0))
        if kind in ("click", "mouseup"):
            events.append(("mouse", button, int(K.GLUT_UP), x, y, 0))
    elif kind == "motion":
        if len(parts) != 2:
            raise EventSpecError(f"--event {spec!r}: expected motion:X:Y")
        events.append(("motion", _int(parts[0], "x"), _int(parts[1], "y"), 0))
    elif kind == "wheel":
        if not parts or parts[0].lower() not in ("up", "down"):
            raise EventSpecError(f"--event {spec!r}: expected wheel:up|down[:X:Y]")
        if len(parts) == 3:
            events.append(("motion", _int(parts[1], "x"), _int(parts[2], "y"), 0))
        events.append(("scroll", 0.0, 1.0 if parts[0].lower() == "up" else -1.0, 0))
    elif kind == "menu":
        if len(parts) < 2:
            raise EventSpecError(f"--event {spec!r}: expected menu:BUTTON:LABEL[/LABEL...]")
        labels = ":".join(parts[1:]).split("/")
        events.append(("menu", _button(parts[0]), labels))
    elif kind == "reshape":
        w, _x, h = args.lower().partition("x")
        events.append(("resize", _int(w, "width"), _int(h, "height")))
    elif kind == "close":
        events.append(("close",))
    else:
        raise EventSpecError(f"--event {spec!r}: unknown kind {kind!r} (key, keydown, keyup, "
                             "special, specialdown, specialup, click, mousedown, mouseup, "
                             "motion, wheel, menu, reshape, close)")
    return ScheduledEvent(frame, events, spec)
