"""The framebuffer glemu draws into: what a GLUT window or an EGL pbuffer would have.

Colour RGBA8 (RGB8 without alpha bits: alpha then reads back as 1), depth 24 and stencil 8 when
asked for (depth 32 without stencil when ``depth_bits=32``: what Mesa's GLX visuals give a GLUT
window with GLUT_DEPTH and no GLUT_STENCIL), optionally multisampled (resolved by a blit before
reading), and an accumulation buffer when asked (glemu.render.accum).  Built from raw GL
renderbuffers, because moderngl has no packed depth-stencil renderbuffer, then wrapped by
moderngl's ``detect_framebuffer``.
"""
from __future__ import annotations

import ctypes

import moderngl
import numpy as np

from glemu.backends.rawgl import RawGL
from glemu.render.accum import AccumBuffer

GL_FRAMEBUFFER, GL_RENDERBUFFER = 0x8D40, 0x8D41
GL_READ_FRAMEBUFFER, GL_DRAW_FRAMEBUFFER = 0x8CA8, 0x8CA9
GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT = 0x8CE0, 0x8D00
GL_STENCIL_ATTACHMENT, GL_DEPTH_STENCIL_ATTACHMENT = 0x8D20, 0x821A
GL_RGBA8, GL_RGB8, GL_DEPTH24_STENCIL8, GL_DEPTH_COMPONENT24 = 0x8058, 0x8051, 0x88F0, 0x81A6
GL_STENCIL_INDEX8, GL_DEPTH_COMPONENT32 = 0x8D48, 0x81A7
GL_FRAMEBUFFER_COMPLETE = 0x8CD5
GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT = 0x4000, 0x100, 0x400
GL_NEAREST, GL_SCISSOR_TEST = 0x2600, 0x0C11
GL_PACK_ALIGNMENT = 0x0D05


class Framebuffer:
    """An offscreen framebuffer of ``size`` with the buffers a legacy program asked for."""

    def __init__(self, mgl: moderngl.Context, raw: RawGL, width: int, height: int, *,
                 alpha: bool = True, depth: bool = True, stencil: bool = True,
                 samples: int = 0, depth_bits: int = 24, accum: bool = False) -> None:
        self.mgl, self.raw = mgl, raw
        if depth_bits not in (24, 32):
            raise ValueError(f"depth_bits must be 24 or 32, got {depth_bits}")
        #: Bits of the depth buffer (0 without one); 24 whenever there is a stencil buffer.
        self.depth_bits = (24 if stencil else int(depth_bits)) if depth else 0
        self.width, self.height = int(width), int(height)
        self.alpha, self.depth, self.stencil = alpha, depth, stencil
        self.samples = int(samples)
        self._names: list[int] = []
        self._fbos: list[int] = []
        self.draw_fbo = self._make(self.samples)
        self.resolve_fbo = self._make(0, depth_stencil=False) if self.samples else self.draw_fbo
        #: The accumulation buffer (section 4.2.4), or None.
        self.accum = AccumBuffer(mgl, raw, self.width, self.height) if accum else None
        self.bind()

    @property
    def size(self) -> tuple[int, int]:
        return (self.width, self.height)

    def _renderbuffer(self, fmt: int, samples: int) -> int:
        raw = self.raw
        name = ctypes.c_uint(0)
        raw.glGenRenderbuffers(1, ctypes.byref(name))
        raw.glBindRenderbuffer(GL_RENDERBUFFER, name.value)
        if samples:
            raw.glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, fmt, self.width,
                                                 self.height)
        else:
            raw.glRenderbufferStorage(GL_RENDERBUFFER, fmt, self.width, self.height)
        self._names.append(name.value)
        return name.value

    def _make(self, samples: int, depth_stencil: bool = True) -> int:
        raw = self.raw
        fbo = ctypes.c_uint(0)
        raw.glGenFramebuffers(1, ctypes.byref(fbo))
        raw.glBindFramebuffer(GL_FRAMEBUFFER, fbo.value)
        color = self._renderbuffer(GL_RGBA8 if self.alpha else GL_RGB8, samples)
        raw.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color)
        if depth_stencil and (self.depth or self.stencil):
            if self.depth and self.stencil:
                rb = self._renderbuffer(GL_DEPTH24_STENCIL8, samples)
                raw.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT,
                                              GL_RENDERBUFFER, rb)
            elif self.depth:
                fmt = GL_DEPTH_COMPONENT32 if self.depth_bits == 32 else GL_DEPTH_COMPONENT24
                rb = self._renderbuffer(fmt, samples)
                raw.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                              GL_RENDERBUFFER, rb)
            else:
                rb = self._renderbuffer(GL_STENCIL_INDEX8, samples)
                raw.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT,
                                              GL_RENDERBUFFER, rb)
        status = raw.glCheckFramebufferStatus(GL_FRAMEBUFFER)
        if status != GL_FRAMEBUFFER_COMPLETE:
            raise RuntimeError(f"glemu's framebuffer is incomplete (status 0x{status:X})")
        self._fbos.append(fbo.value)
        return fbo.value

    def bind(self) -> None:
        self.raw.glBindFramebuffer(GL_FRAMEBUFFER, self.draw_fbo)

    def resolve(self) -> int:
        """Make the single-sample copy current (multisampled framebuffers) and return it."""
        if self.samples:
            raw = self.raw
            # Blits are scissored: resolve the whole buffer, leaving the scissor test as the
            # pipeline state set it.
            scissor = ctypes.c_int(0)
            raw.glGetIntegerv(GL_SCISSOR_TEST, ctypes.byref(scissor))
            raw.glDisable(GL_SCISSOR_TEST)
            raw.glBindFramebuffer(GL_READ_FRAMEBUFFER, self.draw_fbo)
            raw.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, self.resolve_fbo)
            raw.glBlitFramebuffer(0, 0, self.width, self.height, 0, 0, self.width, self.height,
                                  GL_COLOR_BUFFER_BIT, GL_NEAREST)
            raw.glBindFramebuffer(GL_FRAMEBUFFER, self.draw_fbo)
            if scissor.value:
                raw.glEnable(GL_SCISSOR_TEST)
        return self.resolve_fbo

    def read(self, x: int, y: int, w: int, h: int, fmt: int, gltype: int,
             dtype, components: int) -> np.ndarray:
        """glReadPixels of the colour (resolved) or depth/stencil buffer: rows bottom-up."""
        raw = self.raw
        is_color = fmt not in (0x1902, 0x1901, 0x84F9)  # DEPTH_COMPONENT, STENCIL_INDEX, DEPTH_STENCIL
        src = self.resolve() if is_color else self.draw_fbo
        out = np.empty((h, w, components), dtype=dtype)
        raw.glBindFramebuffer(GL_READ_FRAMEBUFFER, src)
        raw.glPixelStorei(GL_PACK_ALIGNMENT, 1)
        raw.glReadPixels(x, y, w, h, fmt, gltype, out.ctypes.data)
        raw.glBindFramebuffer(GL_READ_FRAMEBUFFER, self.draw_fbo)
        return out

    def release(self) -> None:
        raw = self.raw
        if self.accum is not None:
            self.accum.release()
            self.accum = None
        if self._fbos:
            arr = (ctypes.c_uint * len(self._fbos))(*self._fbos)
            raw.glDeleteFramebuffers(len(self._fbos), arr)
        if self._names:
            arr = (ctypes.c_uint * len(self._names))(*self._names)
            raw.glDeleteRenderbuffers(len(self._names), arr)
        self._fbos, self._names = [], []
