"""GLUT text: freeglut's bitmap and stroke fonts (glutBitmapCharacter ... glutStrokeHeight).

Bitmap characters are drawn as freeglut draws them: one glBitmap per character at the current
raster position, in the raster colour, with unpack modes reset to their defaults (alignment 1)
around it, the raster position then advanced by the character's width; a newline in
glutBitmapString moves the raster position back to the line's start and down one font height.
Stroke characters are line strips in font units under the modelview matrix, followed by a
translation by the character's advance; a newline in glutStrokeString translates back and down
one font height.

The glyphs are freeglut's, observed through the installed freeglut by tools/gen_glut_fonts.py
(glemu/GLUT/_font_data.py).  Font handles: PyOpenGL's OpenGL.GLUT names them GLUT_BITMAP_9_BY_15
... (pointers into libglut); glemu's are GlutFont objects with those names.  The small integers
freeglut uses for them on Windows (GLUT_STROKE_ROMAN 0 ... GLUT_BITMAP_HELVETICA_18 8) are
accepted too.
"""
from __future__ import annotations

import warnings

import numpy as np

from glemu.GLUT import _font_data as FD

__all__ = [
    "GLUT_BITMAP_8_BY_13",
    "GLUT_BITMAP_9_BY_15",
    "GLUT_BITMAP_HELVETICA_10",
    "GLUT_BITMAP_HELVETICA_12",
    "GLUT_BITMAP_HELVETICA_18",
    "GLUT_BITMAP_TIMES_ROMAN_10",
    "GLUT_BITMAP_TIMES_ROMAN_24",
    "GLUT_STROKE_MONO_ROMAN",
    "GLUT_STROKE_ROMAN",
    "glutBitmapCharacter",
    "glutBitmapHeight",
    "glutBitmapLength",
    "glutBitmapString",
    "glutBitmapWidth",
    "glutStrokeCharacter",
    "glutStrokeHeight",
    "glutStrokeLength",
    "glutStrokeLengthf",
    "glutStrokeString",
    "glutStrokeWidth",
    "glutStrokeWidthf",
]

F32 = np.float32


class GlutFont:
    """A freeglut font handle.  ``value``: freeglut's number for it on Windows."""

    def __init__(self, name: str, value: int) -> None:
        self.name = name
        self.value = value
        self.stroke = name.startswith("GLUT_STROKE")
        self._glyphs: list | None = None
        table = FD.STROKE_FONTS if self.stroke else FD.BITMAP_FONTS
        self.height, self._data = table[name]

    def __repr__(self) -> str:
        return self.name

    def bitmap_glyph(self, c: int):
        """(advance, x, y, w, h, bits) of character ``c`` (bits: glBitmap data, alignment 1)."""
        if self._glyphs is None:
            self._glyphs = [(a, x, y, w, h, bytes.fromhex(rows))
                            for a, x, y, w, h, rows in self._data]
        return self._glyphs[c]

    def stroke_glyph(self, c: int):
        """(advance, strips) of character ``c``, or None where the font has no glyph."""
        return self._data[c] if c < len(self._data) else None


_FONTS = [GlutFont(n, i) for i, n in enumerate((
    "GLUT_STROKE_ROMAN", "GLUT_STROKE_MONO_ROMAN", "GLUT_BITMAP_9_BY_15", "GLUT_BITMAP_8_BY_13",
    "GLUT_BITMAP_TIMES_ROMAN_10", "GLUT_BITMAP_TIMES_ROMAN_24", "GLUT_BITMAP_HELVETICA_10",
    "GLUT_BITMAP_HELVETICA_12", "GLUT_BITMAP_HELVETICA_18"))]
(GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_8_BY_13,
 GLUT_BITMAP_TIMES_ROMAN_10, GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10,
 GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18) = _FONTS


def _font(font, stroke: bool, func: str) -> GlutFont | None:
    """The font of a handle, or None with freeglut's warning (freeglut then does nothing)."""
    f = font
    if not isinstance(f, GlutFont):
        v = getattr(f, "value", f)
        f = _FONTS[v] if isinstance(v, int) and 0 <= v < len(_FONTS) else None
    if f is None or f.stroke != stroke:
        kind = "stroke" if stroke else "bitmap"
        warnings.warn(f"{func}: {kind} font {font!r} not found", RuntimeWarning, stacklevel=3)
        return None
    return f


def _chars(string) -> bytes:
    """The characters as freeglut reads its C string: up to the first NUL."""
    if string is None:
        return b""
    data = string.encode("latin-1") if isinstance(string, str) else bytes(string)
    return data.split(b"\0", 1)[0]


def _char(character) -> int:
    if isinstance(character, (str, bytes)):
        return ord(character)
    return int(character)


# -- bitmap fonts --------------------------------------------------------------------------------
def _bitmap(gl, f: GlutFont, c: int) -> float:
    advance, x, y, w, h, bits = f.bitmap_glyph(c)
    gl.glBitmap(w, h, -x, -y, advance, 0.0, bits if w else None)
    return advance


class _DefaultUnpack:
    """freeglut's glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT) and default unpack modes with
    alignment 1 around its glBitmap calls."""

    def __enter__(self):
        from glemu.context import current
        from glemu.state.pixels import PixelStoreState

        self.ctx = current()
        self.saved = self.ctx.pixel_store
        self.ctx.pixel_store = PixelStoreState(unpack_alignment=1)
        return self

    def __exit__(self, *exc) -> None:
        self.ctx.pixel_store = self.saved


def glutBitmapCharacter(font, character):
    """Draw ``character`` (1 .. 255) at the raster position and advance it (freeglut)."""
    import glemu.GL as gl

    f = _font(font, False, "glutBitmapCharacter")
    c = _char(character)
    if f is None or not 1 <= c < 256:
        return
    with _DefaultUnpack():
        _bitmap(gl, f, c)


def glutBitmapString(font, string):
    """Draw a string; a newline moves the raster position to the line's start, one font height
    down (freeglut's glutBitmapString)."""
    import glemu.GL as gl

    f = _font(font, False, "glutBitmapString")
    if f is None:
        return
    with _DefaultUnpack():
        x = F32(0.0)
        for c in _chars(string):
            if c == 10:
                gl.glBitmap(0, 0, 0.0, 0.0, float(-x), float(-F32(f.height)), None)
                x = F32(0.0)
            else:
                x = F32(x + F32(_bitmap(gl, f, c)))


def glutBitmapWidth(font, character) -> int:
    f = _font(font, False, "glutBitmapWidth")
    c = _char(character)
    if f is None or not 0 <= c < 256:
        return 0
    return int(f.bitmap_glyph(c)[0])


def glutBitmapLength(font, string) -> int:
    """The width of the string's longest line, in pixels."""
    f = _font(font, False, "glutBitmapLength")
    if f is None:
        return 0
    length = line = 0
    for c in _chars(string):
        if c == 10:
            length, line = max(length, line), 0
        else:
            line += int(f.bitmap_glyph(c)[0])
    return max(length, line)


def glutBitmapHeight(font) -> int:
    f = _font(font, False, "glutBitmapHeight")
    return 0 if f is None else int(f.height)


# -- stroke fonts --------------------------------------------------------------------------------
def _stroke(gl, glyph) -> None:
    advance, strips = glyph
    for strip in strips:
        gl.glBegin(gl.GL_LINE_STRIP)
        for x, y in strip:
            gl.glVertex2f(x, y)
        gl.glEnd()
    gl.glTranslatef(advance, 0.0, 0.0)


def glutStrokeCharacter(font, character):
    """Draw ``character`` as line strips under the modelview matrix, then translate by its
    advance (freeglut)."""
    import glemu.GL as gl

    f = _font(font, True, "glutStrokeCharacter")
    c = _char(character)
    if f is None or c < 0:
        return
    stroke_character(gl, f, c)


def stroke_character(gl, f: GlutFont, c: int) -> None:
    """glutStrokeCharacter's drawing, through the GL module ``gl``."""
    glyph = f.stroke_glyph(c)
    if glyph is not None:
        _stroke(gl, glyph)


def glutStrokeString(font, string):
    """Draw a string of stroke characters; a newline translates back to the line's start and
    down one font height (freeglut's glutStrokeString)."""
    import glemu.GL as gl

    f = _font(font, True, "glutStrokeString")
    if f is not None:
        stroke_string(gl, f, string)


def stroke_string(gl, f: GlutFont, string) -> None:
    """glutStrokeString's drawing, through the GL module ``gl``."""
    length = F32(0.0)
    for c in _chars(string):
        if c >= len(f._data):
            continue
        if c == 10:
            gl.glTranslatef(float(-length), float(-F32(f.height)), 0.0)
            length = F32(0.0)
            continue
        glyph = f.stroke_glyph(c)
        if glyph is not None:
            _stroke(gl, glyph)
            length = F32(length + F32(glyph[0]))


def glutStrokeWidthf(font, character) -> float:
    f = _font(font, True, "glutStrokeWidthf")
    c = _char(character)
    if f is None or c < 0:
        return 0.0
    glyph = f.stroke_glyph(c)
    return 0.0 if glyph is None else float(F32(glyph[0]))


def glutStrokeWidth(font, character) -> int:
    """The advance of ``character``, rounded to an integer (freeglut: int(advance + 0.5))."""
    return int(F32(glutStrokeWidthf(font, character)) + F32(0.5))


def glutStrokeLengthf(font, string) -> float:
    """The advance of the string's longest line, in font units."""
    f = _font(font, True, "glutStrokeLengthf")
    if f is None:
        return 0.0
    length = line = F32(0.0)
    for c in _chars(string):
        if c >= len(f._data):
            continue
        if c == 10:
            length, line = max(length, line), F32(0.0)
        else:
            glyph = f.stroke_glyph(c)
            if glyph is not None:
                line = F32(line + F32(glyph[0]))
    return float(max(length, line))


def glutStrokeLength(font, string) -> int:
    return int(F32(glutStrokeLengthf(font, string)) + F32(0.5))


def glutStrokeHeight(font) -> float:
    f = _font(font, True, "glutStrokeHeight")
    return 0.0 if f is None else float(F32(f.height))
