"""Generate glemu/GLUT/_font_data.py: freeglut's bitmap and stroke fonts, as the installed
freeglut draws them.

Nothing is read from freeglut's sources or memory: each glyph is drawn by the real freeglut
(glutBitmapCharacter / glutStrokeCharacter) into a Mesa context, on an Xvfb display that
glutInit needs, and observed:

* bitmap glyphs: the pixels glutBitmapCharacter sets around a known integer raster position
  (read back with glReadPixels), the advance from the raster position it leaves, the font
  height from glutBitmapHeight.  A glyph is stored cropped to its set pixels, with the offset
  of that box from the raster position; the origin must be integral for that to reproduce
  freeglut exactly at every raster position, which is checked at fractional positions.
* stroke glyphs: the line strips, from GL feedback of glutStrokeCharacter under a transform that
  maps font units to window coordinates exactly (a power-of-two scale), the advance from the
  translation it leaves on the modelview matrix, the font height from glutStrokeHeight.

Run:  python tools/gen_glut_fonts.py   (needs Xvfb, libglut, Mesa; writes the module)
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
import mesa_reference as MR
from OpenGL import GL, GLU  # noqa: F401  (GLU: loads libGL, which freeglut's GLX needs)

BITMAP_FONTS = {
    "GLUT_BITMAP_8_BY_13": "glutBitmap8By13",
    "GLUT_BITMAP_9_BY_15": "glutBitmap9By15",
    "GLUT_BITMAP_TIMES_ROMAN_10": "glutBitmapTimesRoman10",
    "GLUT_BITMAP_TIMES_ROMAN_24": "glutBitmapTimesRoman24",
    "GLUT_BITMAP_HELVETICA_10": "glutBitmapHelvetica10",
    "GLUT_BITMAP_HELVETICA_12": "glutBitmapHelvetica12",
    "GLUT_BITMAP_HELVETICA_18": "glutBitmapHelvetica18",
}
STROKE_FONTS = {
    "GLUT_STROKE_ROMAN": "glutStrokeRoman",
    "GLUT_STROKE_MONO_ROMAN": "glutStrokeMonoRoman",
}
SIZE = 128          # the reference framebuffer
ORIGIN = (40, 40)   # where bitmap glyphs are drawn
STROKE_SCALE = 2.0 ** -8
STROKE_CHARS = 256  # probed; freeglut draws nothing past its fonts' quantity


class Freeglut:
    """The installed freeglut, initialised on a private Xvfb display, drawing into ``mesa``'s
    context.  If freeglut is already initialised in this process (another user), it is reused
    and left initialised by ``close``."""

    GLUT_INIT_STATE = 0x007C

    def __init__(self, mesa: MR.MesaReference) -> None:
        name = ctypes.util.find_library("glut") or "libglut.so.3"
        self.lib = lib = ctypes.CDLL(name)
        self.server = None
        lib.glutGet.restype = ctypes.c_int
        lib.glutGet.argtypes = [ctypes.c_uint]
        if not lib.glutGet(self.GLUT_INIT_STATE):
            self._init(mesa)
        for fn, res in (("glutBitmapWidth", ctypes.c_int), ("glutBitmapHeight", ctypes.c_int),
                        ("glutBitmapLength", ctypes.c_int), ("glutStrokeWidth", ctypes.c_int),
                        ("glutStrokeLength", ctypes.c_int), ("glutStrokeHeight", ctypes.c_float),
                        ("glutStrokeWidthf", ctypes.c_float),
                        ("glutStrokeLengthf", ctypes.c_float),
                        ("glutBitmapCharacter", None), ("glutStrokeCharacter", None),
                        ("glutBitmapString", None), ("glutStrokeString", None)):
            getattr(lib, fn).restype = res
        for fn in ("glutBitmapWidth", "glutStrokeWidth", "glutStrokeWidthf",
                   "glutBitmapCharacter", "glutStrokeCharacter"):
            getattr(lib, fn).argtypes = [ctypes.c_void_p, ctypes.c_int]
        for fn in ("glutBitmapLength", "glutStrokeLength", "glutStrokeLengthf",
                   "glutBitmapString", "glutStrokeString"):
            getattr(lib, fn).argtypes = [ctypes.c_void_p, ctypes.c_char_p]
        for fn in ("glutBitmapHeight", "glutStrokeHeight"):
            getattr(lib, fn).argtypes = [ctypes.c_void_p]

    def _init(self, mesa: MR.MesaReference) -> None:
        xvfb = shutil.which("Xvfb")
        if xvfb is None:
            raise RuntimeError("Xvfb is needed (freeglut's glutInit opens an X display)")
        lib = self.lib
        glx = ctypes.CDLL(ctypes.util.find_library("GLX") or "libGLX.so.0")
        self.server = subprocess.Popen([xvfb, "-displayfd", "1", "-screen", "0", "64x64x24",
                                        "-nolisten", "tcp"], stdout=subprocess.PIPE,
                                       stderr=subprocess.DEVNULL)
        display = self.server.stdout.readline().decode().strip()
        if not display.isdigit():
            self.close()
            raise RuntimeError("Xvfb did not start")
        argv_list = [b"glemu-fonts", b"-display", f":{display}".encode()]
        argc = ctypes.c_int(len(argv_list))
        argv = (ctypes.c_char_p * (len(argv_list) + 1))(*argv_list, None)
        # Releasing freeglut's GLX context below draws an asynchronous BadAccess from the X
        # server, which Xlib's default handler would turn into an exit: ignore X errors.
        self._x11 = ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")
        handler_type = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p)
        self._handler = handler_type(lambda display, event: 0)
        self._x11.XSetErrorHandler(self._handler)
        mesa.release()  # glvnd: no GLX context current while the EGL one is
        lib.glutInit(ctypes.byref(argc), argv)
        lib.glutInitDisplayMode(0x0010)  # GLUT_RGBA | GLUT_DEPTH
        lib.glutInitWindowSize(16, 16)
        self.window = lib.glutCreateWindow(b"fonts")
        glx.glXGetCurrentDisplay.restype = ctypes.c_void_p
        glx.glXMakeCurrent.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_void_p]
        glx.glXMakeCurrent(glx.glXGetCurrentDisplay(), 0, None)
        mesa.make_current()

    def font(self, symbol: str) -> int:
        return ctypes.addressof(ctypes.c_void_p.in_dll(self.lib, symbol))

    def close(self, mesa: MR.MesaReference | None = None) -> None:
        """Shut freeglut down (if this object initialised it) and stop the X server; ``mesa``'s
        context is released meanwhile and made current again."""
        if self.server is None:
            return
        if self.lib.glutGet(self.GLUT_INIT_STATE):
            if mesa is not None:
                mesa.release()
            self.lib.glutDestroyWindow(self.window)
            self.lib.glutExit()
            if mesa is not None:
                mesa.make_current()
        self.server.terminate()
        self.server.wait(timeout=10)
        self.server = None


def _window_setup() -> None:
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, SIZE, 0, SIZE, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def _glyph_pixels(mesa, glut, font: int, ch: int, x: float, y: float):
    """The set pixels (bottom-up (H, W) bool) and the raster position after the glyph."""
    after = {}

    def draw():
        _window_setup()
        GL.glColor3f(1, 1, 1)
        GL.glRasterPos2f(x, y)
        glut.lib.glutBitmapCharacter(font, ch)
        after["pos"] = GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)
        GL.glFinish()

    img = mesa.render(draw)[::-1]
    return img[..., 0] > 127, after["pos"]


def bitmap_font(mesa, glut, symbol: str):
    font = glut.font(symbol)
    height = glut.lib.glutBitmapHeight(font)
    glyphs = []
    for ch in range(256):
        advance = glut.lib.glutBitmapWidth(font, ch)
        mask, pos = _glyph_pixels(mesa, glut, font, ch, *ORIGIN)
        if ch == 0:
            assert not mask.any(), "freeglut draws character 0"
        moved = float(pos[0]) - ORIGIN[0]
        if ch and not (moved == advance and float(pos[1]) == ORIGIN[1]):
            raise RuntimeError(f"{symbol} {ch}: advance {moved} != glutBitmapWidth {advance}")
        ys, xs = np.nonzero(mask)
        if len(xs) == 0:
            glyphs.append((advance, 0, 0, 0, 0, ""))
            continue
        x0, y0 = int(xs.min()), int(ys.min())
        w, h = int(xs.max()) - x0 + 1, int(ys.max()) - y0 + 1
        box = mask[y0:y0 + h, x0:x0 + w]
        rows = np.packbits(box, axis=1, bitorder="big")  # rows bottom-up, MSB first
        glyphs.append((advance, x0 - ORIGIN[0], y0 - ORIGIN[1], w, h, rows.tobytes().hex()))
        if ch in (ord("W"), ord("g")):
            # An integral origin: the glyph moves by whole pixels exactly where Mesa's
            # floor(raster + 1e-4 - origin) crosses an integer.
            for dx, shift in ((0.5, 0), (0.9998, 0), (0.99995, 1), (-0.00005, 0),
                              (-0.0002, -1)):
                m2, _ = _glyph_pixels(mesa, glut, font, ch, ORIGIN[0] + dx, ORIGIN[1])
                if not np.array_equal(np.roll(mask, shift, axis=1), m2):
                    raise RuntimeError(f"{symbol}: glyph origin is not integral")
    return height, glyphs


def _parse_strips(buf: np.ndarray) -> list[list[tuple[float, float]]]:
    """Line segments from a GL_2D feedback buffer, joined into strips.  Mesa's feedback has no
    GL_LINE_RESET_TOKEN, so a strip starting exactly where the previous one ended is joined to
    it: the same segments, the same pixels."""
    strips: list[list[tuple[float, float]]] = []
    k = 0
    while k < len(buf):
        token = int(buf[k])
        if token not in (GL.GL_LINE_TOKEN, GL.GL_LINE_RESET_TOKEN):
            raise RuntimeError(f"unexpected feedback token {token}")
        a, b = (float(buf[k + 1]), float(buf[k + 2])), (float(buf[k + 3]), float(buf[k + 4]))
        k += 5
        if token == GL.GL_LINE_TOKEN and strips and strips[-1][-1] == a:
            strips[-1].append(b)
        else:
            strips.append([a, b])
    return strips


def stroke_font(mesa, glut, symbol: str):
    font = glut.font(symbol)
    height = float(glut.lib.glutStrokeHeight(font))
    glyphs = []
    for ch in range(STROKE_CHARS):
        out = {}

        def draw(ch=ch, out=out):
            GL.glViewport(-256, -256, 512, 512)
            GL.glMatrixMode(GL.GL_MODELVIEW)
            GL.glScalef(STROKE_SCALE, STROKE_SCALE, STROKE_SCALE)
            glut.lib.glutStrokeCharacter(font, ch)
            out["m"] = GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX)

        buf = mesa.feedback(draw, kind=GL.GL_2D)
        GL.glViewport(0, 0, mesa.width, mesa.height)
        m = np.asarray(out["m"], np.float64).reshape(4, 4)
        right = float(m[3, 0]) / STROKE_SCALE
        strips = _parse_strips(buf)
        if not strips and right == 0.0:
            glyphs.append(None)  # no glyph: freeglut draws nothing and does not move
            continue
        glyphs.append((right, tuple(tuple(s) for s in strips)))
    while glyphs and glyphs[-1] is None:
        glyphs.pop()
    return height, glyphs


HEADER = '''"""freeglut's bitmap and stroke fonts as the installed freeglut draws them.

GENERATED by tools/gen_glut_fonts.py from the installed freeglut ({version}) - do not edit.

BITMAP_FONTS[name] = (height, glyphs): glyphs[c] = (advance, x, y, w, h, rows) for character c:
the glyph's set pixels form a w x h box whose lower left corner is (x, y) pixels from the raster
position; rows: the box's rows, bottom row first, each packed most significant bit first in
ceil(w / 8) bytes, as hex.

STROKE_FONTS[name] = (height, glyphs): glyphs[c] = (advance, strips) or None (no glyph);
strips: the glyph's line strips, each a tuple of (x, y) in font units (read back through GL
feedback, which does not mark where a strip restarts: a strip beginning exactly where the
previous ended is joined to it - the same segments).
"""
'''


def main() -> None:
    mesa = MR.MesaReference(SIZE, SIZE)
    glut = Freeglut(mesa)
    try:
        version = "freeglut " + subprocess.run(
            ["sh", "-c", "dpkg-query -W -f '${Version}' libglut3.12 2>/dev/null || true"],
            capture_output=True, text=True, check=False).stdout.strip()
        bitmaps = {name: bitmap_font(mesa, glut, sym) for name, sym in BITMAP_FONTS.items()}
        strokes = {name: stroke_font(mesa, glut, sym) for name, sym in STROKE_FONTS.items()}
    finally:
        glut.close(mesa)
    lines = [HEADER.format(version=version), "BITMAP_FONTS = {"]
    for name, (height, glyphs) in bitmaps.items():
        lines.append(f"    {name!r}: ({height}, (")
        lines += [f"        {g!r}," for g in glyphs]
        lines.append("    )),")
    lines.append("}")
    lines.append("")
    lines.append("STROKE_FONTS = {")
    for name, (height, glyphs) in strokes.items():
        lines.append(f"    {name!r}: ({height!r}, (")
        lines += [f"        {g!r}," for g in glyphs]
        lines.append("    )),")
    lines.append("}")
    out = ROOT / "glemu" / "GLUT" / "_font_data.py"
    out.write_text("\n".join(lines) + "\n")
    print(f"wrote {out} ({out.stat().st_size} bytes)")


if __name__ == "__main__":
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    main()
