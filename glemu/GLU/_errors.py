"""gluErrorString, gluGetString, gluCheckExtension (GLU 1.3 specification, sections 2 and 3),
and the GLU functions glemu does not emulate.

The strings are libGLU's (Mesa's libGLU 9.0: libutil/error.c and the NURBS and tessellator
error tables), returned as ``bytes`` as PyOpenGL returns them; an unknown code or name gives
None (libGLU's NULL).
"""
from __future__ import annotations

from glemu import _enums as E
from glemu.error import GLError, GLUError, NullFunctionError

__all__ = ["GLError", "GLUError", "NullFunctionError", "gluCheckExtension", "gluErrorString",
           "gluGetString"]

_GL_ERRORS = {
    int(E.GL_NO_ERROR): b"no error",
    int(E.GL_INVALID_ENUM): b"invalid enumerant",
    int(E.GL_INVALID_VALUE): b"invalid value",
    int(E.GL_INVALID_OPERATION): b"invalid operation",
    int(E.GL_STACK_OVERFLOW): b"stack overflow",
    int(E.GL_STACK_UNDERFLOW): b"stack underflow",
    int(E.GL_OUT_OF_MEMORY): b"out of memory",
    0x8031: b"table too large",  # GL_TABLE_TOO_LARGE (ARB_imaging)
    int(E.GL_INVALID_FRAMEBUFFER_OPERATION): b"invalid framebuffer operation",
}
_GLU_ERRORS = {
    100900: b"invalid enumerant",        # GLU_INVALID_ENUM
    100901: b"invalid value",            # GLU_INVALID_VALUE
    100902: b"out of memory",            # GLU_OUT_OF_MEMORY
    100903: b"incompatible gl version",  # GLU_INCOMPATIBLE_GL_VERSION
    100904: b"invalid operation",        # GLU_INVALID_OPERATION
}
# GLU_NURBS_ERROR1 .. GLU_NURBS_ERROR37 (100251 ..), spelling as in libGLU.
_NURBS_ERRORS = (
    b"spline order un-supported",
    b"too few knots",
    b"valid knot range is empty",
    b"decreasing knot sequence knot",
    b"knot multiplicity greater than order of spline",
    b"gluEndCurve() must follow gluBeginCurve()",
    b"gluBeginCurve() must precede gluEndCurve()",
    b"missing or extra geometric data",
    b"can't draw piecewise linear trimming curves",
    b"missing or extra domain data",
    b"missing or extra domain data",
    b"gluEndTrim() must precede gluEndSurface()",
    b"gluBeginSurface() must precede gluEndSurface()",
    b"curve of improper type passed as trim curve",
    b"gluBeginSurface() must precede gluBeginTrim()",
    b"gluEndTrim() must follow gluBeginTrim()",
    b"gluBeginTrim() must precede gluEndTrim()",
    b"invalid or missing trim curve",
    b"gluBeginTrim() must precede gluPwlCurve()",
    b"piecewise linear trimming curve referenced twice",
    b"piecewise linear trimming curve and nurbs curve mixed",
    b"improper usage of trim data type",
    b"nurbs curve referenced twice",
    b"nurbs curve and piecewise linear trimming curve mixed",
    b"nurbs surface referenced twice",
    b"invalid property",
    b"gluEndSurface() must follow gluBeginSurface()",
    b"intersecting or misoriented trim curves",
    b"intersecting trim curves",
    b"UNUSED",
    b"unconnected trim curves",
    b"unknown knot error",
    b"negative vertex count encountered",
    b"negative byte-stride encounteed",
    b"unknown type descriptor",
    b"null control point reference",
    b"duplicate point on piecewise linear trimming curve",
)
# GLU_TESS_ERROR1 .. GLU_TESS_ERROR6 (100151 ..).
_TESS_ERRORS = (
    b"gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    b"gluTessBeginContour() must precede a gluTessEndContour()",
    b"gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    b"gluTessEndContour() must follow a gluTessBeginContour()",
    b"a coordinate is too large",
    b"need combine callback",
)
_ERRORS = {**_GL_ERRORS, **_GLU_ERRORS,
           **{100251 + k: s for k, s in enumerate(_NURBS_ERRORS)},
           **{100151 + k: s for k, s in enumerate(_TESS_ERRORS)}}


def gluErrorString(error):
    """GLU 1.3, section 2.2: the text of a GL or GLU error code (bytes), None when unknown."""
    return _ERRORS.get(int(error))


#: GLU_VERSION and GLU_EXTENSIONS: libGLU's string, both extensions being emulated
#: (GLU_NURBS_TESSELLATOR mode and the object-space sampling methods, glemu/GLU/_nurbs.py).
_STRINGS = {100800: b"1.3", 100801: b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess "}


def gluGetString(name):
    """GLU 1.3, section 3.1: GLU_VERSION or GLU_EXTENSIONS (bytes); None for another name."""
    return _STRINGS.get(int(name))


def _as_bytes(s) -> bytes:
    if isinstance(s, str):
        return s.encode("latin-1")
    return bytes(s)


def gluCheckExtension(extName, extString):
    """GLU 1.3, section 3.2: whether ``extName`` is one of the space-separated names of
    ``extString`` (GL_TRUE / GL_FALSE)."""
    name = _as_bytes(extName).split(b"\0", 1)[0]
    names = _as_bytes(extString).split(b"\0", 1)[0].split(b" ")
    return 1 if name and name in names else 0
