"""glTexGen / glGetTexGen (GL 2.1 specification, section 2.11.4), PyOpenGL's signatures."""
from __future__ import annotations

import numpy as np

from glemu.commands import texgen as TG
from glemu.GL._immediate import _ctx
from glemu.GL._texture import _shape, _vals


def _scalar(name, conv):
    def glTexGen(coord, pname, param):
        return _ctx().call(name, TG.tex_gen, int(coord), int(pname), (conv(param),), False)
    glTexGen.__name__ = name
    return glTexGen


def _vector(name):
    def glTexGenv(coord, pname, params):
        return _ctx().call(name, TG.tex_gen, int(coord), int(pname), _vals(params), True)
    glTexGenv.__name__ = name
    return glTexGenv


glTexGeni = _scalar("glTexGeni", int)
glTexGenf = _scalar("glTexGenf", float)
glTexGend = _scalar("glTexGend", float)
glTexGeniv = _vector("glTexGeniv")
glTexGenfv = _vector("glTexGenfv")
glTexGendv = _vector("glTexGendv")


def _get(name, dtype, conv):
    def glGetTexGen(coord, pname):
        v = _ctx().call(name, TG.get_tex_gen, coord, pname, compiled=False)
        return None if v is None else _shape([conv(x) for x in v], dtype)
    glGetTexGen.__name__ = name
    return glGetTexGen


glGetTexGenfv = _get("glGetTexGenfv", np.float32, float)
glGetTexGendv = _get("glGetTexGendv", np.float64, float)
glGetTexGeniv = _get("glGetTexGeniv", np.int32, lambda x: int(float(x)))  # truncated, as Mesa

__all__ = [n for n in dir() if n.startswith("gl")]
