"""Selection and feedback state commands (GL 2.1 specification, sections 5.2 and 5.3).

Validation and error order are Mesa's (main/feedback.c), which the tests compare with.  The
name-stack commands and glPassThrough are ignored outside their render mode, as section 5.2 /
5.3 say.  Drawing in a non-GL_RENDER mode is done by glemu/render/feedback.py.
"""
from __future__ import annotations

import numpy as np

from glemu.commands.errors import (
    GL_STACK_OVERFLOW,
    GL_STACK_UNDERFLOW,
    invalid_enum,
    invalid_operation,
    invalid_value,
)
from glemu.context import GLErrorCode
from glemu.render import feedback as F


def _sf(ctx) -> F.SelectFeedbackState:
    return ctx.select_feedback


def select_buffer(ctx, size: int, buffer: np.ndarray) -> None:
    """glSelectBuffer (section 5.2)."""
    sf = _sf(ctx)
    if size < 0:
        raise invalid_value("glSelectBuffer size < 0")
    if sf.mode == F.GL_SELECT:
        raise invalid_operation("glSelectBuffer in GL_SELECT mode")
    sf.select_buffer, sf.select_size = buffer, int(size)
    sf.select_count = 0
    sf.hit_flag = False
    sf.hit_min, sf.hit_max = 1.0, 0.0


def feedback_buffer(ctx, size: int, kind: int, buffer: np.ndarray) -> None:
    """glFeedbackBuffer (section 5.3)."""
    sf = _sf(ctx)
    if sf.mode == F.GL_FEEDBACK:
        raise invalid_operation("glFeedbackBuffer in GL_FEEDBACK mode")
    if size < 0:
        raise invalid_value("glFeedbackBuffer size < 0")
    if kind not in F.VALUES_PER_VERTEX:
        raise invalid_enum(f"glFeedbackBuffer type 0x{kind:X}")
    sf.feedback_buffer, sf.feedback_size, sf.feedback_type = buffer, int(size), int(kind)
    sf.feedback_count = 0


def render_mode(ctx, mode: int) -> int:
    """glRenderMode: leave the current mode (returning its hit / value count, -1 on overflow),
    then enter ``mode``.  As in Mesa, an invalid ``mode`` still empties the old mode's records
    (the mode itself stays)."""
    sf = _sf(ctx)
    result = 0
    if sf.mode == F.GL_SELECT:
        if sf.hit_flag:
            sf.write_hit_record()
        result = -1 if sf.select_count > sf.select_size else sf.hits
        sf.select_count = 0
        sf.hits = 0
        sf.names = []
    elif sf.mode == F.GL_FEEDBACK:
        result = -1 if sf.feedback_count > sf.feedback_size else sf.feedback_count
        sf.feedback_count = 0
    if mode == F.GL_SELECT:
        missing = sf.select_size == 0
    elif mode == F.GL_FEEDBACK:
        missing = sf.feedback_size == 0
    elif mode == F.GL_RENDER:
        missing = False
    else:
        raise invalid_enum(f"glRenderMode 0x{mode:X}")
    sf.mode = mode
    ctx.renderer.capture = None if mode == F.GL_RENDER else F.Capture(sf, ctx.renderer)
    if missing:  # Mesa enters the mode, then flags the missing buffer
        raise invalid_operation("glRenderMode without a buffer")
    return result


def init_names(ctx) -> None:
    sf = _sf(ctx)
    if sf.mode != F.GL_SELECT:
        return
    if sf.hit_flag:
        sf.write_hit_record()
    sf.names = []
    sf.hit_flag = False
    sf.hit_min, sf.hit_max = 1.0, 0.0


def load_name(ctx, name: int) -> None:
    sf = _sf(ctx)
    if sf.mode != F.GL_SELECT:
        return
    if not sf.names:
        raise invalid_operation("glLoadName with an empty name stack")
    if sf.hit_flag:
        sf.write_hit_record()
    sf.names[-1] = name & 0xFFFFFFFF


def push_name(ctx, name: int) -> None:
    sf = _sf(ctx)
    if sf.mode != F.GL_SELECT:
        return
    if sf.hit_flag:
        sf.write_hit_record()
    if len(sf.names) >= F.MAX_NAME_STACK_DEPTH:
        raise GLErrorCode(GL_STACK_OVERFLOW, "glPushName: name stack full")
    sf.names.append(name & 0xFFFFFFFF)


def pop_name(ctx) -> None:
    sf = _sf(ctx)
    if sf.mode != F.GL_SELECT:
        return
    if sf.hit_flag:
        sf.write_hit_record()
    if not sf.names:
        raise GLErrorCode(GL_STACK_UNDERFLOW, "glPopName: name stack empty")
    sf.names.pop()


def pass_through(ctx, token: float) -> None:
    sf = _sf(ctx)
    if sf.mode == F.GL_FEEDBACK:
        sf.token(F.GL_PASS_THROUGH_TOKEN, float(token))
