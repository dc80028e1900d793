"""The accumulation buffer (GL 2.1 specification, section 4.2.4) on the GPU.

Mesa's GLX and OSMesa visuals have a 16-bit signed fixed-point accumulation buffer
(MESA_FORMAT_RGBA_SNORM16, main/accum.c).  glemu keeps it in an RGBA32F texture holding the
same integers (value * 32767) and runs each glAccum operation as a full-framebuffer pass
(shaders/accum.vert, accum.frag) limited by the scissor box, rounding as Mesa does, so that
glAccum(GL_RETURN) gives Mesa's colours.  A pass that reads and writes the accumulation buffer
reads a copy of it; one that reads the colour buffer reads a copy of the (resolved) colour
buffer.
"""
from __future__ import annotations

import moderngl
import numpy as np

from glemu.render.programs import ShaderCompileError, build_source

GL_READ_FRAMEBUFFER, GL_DRAW_FRAMEBUFFER, GL_FRAMEBUFFER = 0x8CA8, 0x8CA9, 0x8D40
GL_COLOR_BUFFER_BIT, GL_NEAREST = 0x4000, 0x2600
GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_SCISSOR_TEST = 0x0B71, 0x0BE2, 0x0B44, 0x0C11
GL_STENCIL_TEST, GL_COLOR_LOGIC_OP = 0x0B90, 0x0BF2
GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD = 0x0100, 0x0101, 0x0102, 0x0103, 0x0104

#: glAccum's op -> the shader's ACCUM_OP_* code.
_OPS = {GL_ACCUM: 0, GL_LOAD: 1, GL_MULT: 2, GL_ADD: 3, GL_RETURN: 4}
#: The accumulation buffer's bits per component, as Mesa's visuals report them.
ACCUM_BITS = 16
_ONE = np.float32(32767.0)


def _short(x) -> float:
    """C's (GLshort) cast of a float: truncation towards zero, then the 16-bit wrap."""
    v = int(np.trunc(np.float32(x)))
    return float(((v + 32768) & 0xFFFF) - 32768)


def clear_value_fixed(v: float) -> float:
    """Mesa's FLOAT_TO_SHORT of a clear value in [-1, 1]: (int(65535 * v) - 1) / 2, C division."""
    n = int(np.float32(65535.0) * np.float32(v)) - 1
    return float(int(n / 2))


class AccumBuffer:
    """The accumulation buffer of a ``width`` x ``height`` framebuffer."""

    def __init__(self, mgl: moderngl.Context, raw, width: int, height: int) -> None:
        self.mgl, self.raw = mgl, raw
        self.size = (int(width), int(height))
        self.accum = mgl.texture(self.size, 4, dtype="f4")
        self.copy = mgl.texture(self.size, 4, dtype="f4")
        self.color = mgl.texture(self.size, 4, dtype="f1")
        for tex in (self.accum, self.copy, self.color):
            tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.accum_fbo = mgl.framebuffer(color_attachments=[self.accum])
        self.copy_fbo = mgl.framebuffer(color_attachments=[self.copy])
        self.color_fbo = mgl.framebuffer(color_attachments=[self.color])
        vs, _ = build_source("accum.vert", {})
        fs, _ = build_source("accum.frag", {})
        try:
            self.program = mgl.program(vertex_shader=vs, fragment_shader=fs)
        except Exception as exc:  # moderngl.Error
            raise ShaderCompileError(f"{exc}\n--- accum.vert\n{vs}\n--- accum.frag\n{fs}") from exc
        self.program["u_accum"].value = 6
        if "u_color" in self.program:
            self.program["u_color"].value = 7
        self.vao = mgl.vertex_array(self.program, [])
        self.passes = 0

    # -- passes ----------------------------------------------------------------------------
    def _blit(self, src: int, dst: int, box) -> None:
        x, y, w, h = box
        raw = self.raw
        raw.glDisable(GL_SCISSOR_TEST)  # blits are scissored too
        raw.glBindFramebuffer(GL_READ_FRAMEBUFFER, src)
        raw.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, dst)
        raw.glBlitFramebuffer(x, y, x + w, y + h, x, y, x + w, y + h, GL_COLOR_BUFFER_BIT,
                              GL_NEAREST)

    def _pass(self, target: int, op: int, value: float, box, color_mask) -> None:
        raw = self.raw
        raw.glBindFramebuffer(GL_FRAMEBUFFER, target)
        for cap in (GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_STENCIL_TEST, GL_COLOR_LOGIC_OP):
            raw.glDisable(cap)
        raw.glEnable(GL_SCISSOR_TEST)
        raw.glScissor(*box)
        raw.glViewport(0, 0, *self.size)
        raw.glColorMask(*(1 if m else 0 for m in color_mask))
        self.program["u_op"].value = op
        self.program["u_value"].value = float(value)
        self.vao.render(moderngl.TRIANGLE_FAN, vertices=4)
        self.passes += 1

    def clear(self, value, box) -> None:
        """glClear(GL_ACCUM_BUFFER_BIT) of ``box`` to the clear value (each in [-1, 1])."""
        raw = self.raw
        raw.glBindFramebuffer(GL_FRAMEBUFFER, self.accum_fbo.glo)
        raw.glEnable(GL_SCISSOR_TEST)
        raw.glScissor(*box)
        raw.glColorMask(1, 1, 1, 1)
        raw.glClearColor(*(clear_value_fixed(v) for v in value))
        raw.glClear(GL_COLOR_BUFFER_BIT)

    def operate(self, op: int, value: float, box, *, read_fbo: int, draw_fbo: int,
                color_mask, draw: bool) -> None:
        """glAccum(op, value) over the window rectangle ``box`` (x, y, w, h): ``read_fbo``
        holds the colour buffer read by GL_ACCUM and GL_LOAD, ``draw_fbo`` the one GL_RETURN
        writes (through ``color_mask``; not at all when ``draw`` is false: GL_NONE)."""
        value = np.float32(value)
        code = _OPS[op]
        # Mesa skips the no-op cases: also the wrap-around of what they would compute.
        if (op == GL_ADD and value == 0) or (op == GL_MULT and value == 1) or \
                (op == GL_ACCUM and value == 0) or box[2] <= 0 or box[3] <= 0:
            return
        if op == GL_RETURN:
            if not draw:
                return
            self.accum.use(6)
            self._pass(draw_fbo, code, value / _ONE, box, color_mask)
            return
        if op in (GL_ACCUM, GL_LOAD):
            self._blit(read_fbo, self.color_fbo.glo, box)
            self.color.use(7)
            shader_value = value * _ONE
        elif op == GL_MULT:
            shader_value = value
        else:
            shader_value = _short(value * _ONE)
        if op != GL_LOAD:
            self._blit(self.accum_fbo.glo, self.copy_fbo.glo, box)
        self.copy.use(6)
        self._pass(self.accum_fbo.glo, code, shader_value, box, (True, True, True, True))

    def read(self) -> np.ndarray:
        """The accumulation buffer's values in [-1, 1] (h, w, 4) float32, bottom row first."""
        data = np.frombuffer(self.accum.read(), np.float32).reshape(self.size[1], self.size[0], 4)
        return data / _ONE

    def release(self) -> None:
        for obj in (self.vao, self.program, self.accum_fbo, self.copy_fbo, self.color_fbo,
                    self.accum, self.copy, self.color):
            obj.release()
