"""gluErrorString, gluGetString, gluCheckExtension and the GLU tokens against libGLU / PyOpenGL,
and the GLU functions glemu does not emulate."""
from __future__ import annotations

import pytest

import glemu.GLU as EGLU
from glemu.error import NotEmulatedError

pytestmark = pytest.mark.oracle

CODES = (list(range(0x0500, 0x0508)) + [0, 1, 0x8031, 0x0505]
         + list(range(100898, 100906))            # GLU errors and their neighbours
         + list(range(100249, 100290))            # the NURBS errors
         + list(range(100149, 100160))            # the tessellator errors
         + [100000, 100800, 100103, 2 ** 31])


def test_error_strings(diff):
    """The text of every GL and GLU error code (bytes), None for the others, as libGLU."""
    from OpenGL import GLU as PGLU

    diff.mesa.make_current()
    real = {c: PGLU.gluErrorString(c) for c in CODES}
    ours = {c: EGLU.gluErrorString(c) for c in CODES}
    assert ours == real
    assert sum(v is not None for v in real.values()) == 9 + 5 + 37 + 6


def test_get_string(diff):
    from OpenGL import GLU as PGLU

    diff.mesa.make_current()
    assert EGLU.gluGetString(EGLU.GLU_VERSION) == PGLU.gluGetString(PGLU.GLU_VERSION) == b"1.3"
    for name in (0, 100802, EGLU.GLU_INVALID_ENUM):
        assert EGLU.gluGetString(name) is None is PGLU.gluGetString(name)
    # libGLU advertises its NURBS tessellator and object-space tessellation; glemu emulates
    # both (tests/test_glu_nurbs.py), trailing space included.
    assert EGLU.gluGetString(EGLU.GLU_EXTENSIONS) == PGLU.gluGetString(PGLU.GLU_EXTENSIONS)
    assert EGLU.gluCheckExtension(b"GLU_EXT_nurbs_tessellator",
                                  EGLU.gluGetString(EGLU.GLU_EXTENSIONS)) == 1


def test_check_extension(diff):
    from OpenGL import GLU as PGLU

    diff.mesa.make_current()
    ext = b"GL_ARB_one GL_EXT_two_more GL_X"
    for name in (b"GL_ARB_one", b"GL_EXT_two", b"GL_EXT_two_more", b"GL_X", b"GL_", b"",
                 b"GL_ARB_one GL_EXT_two_more"):
        assert bool(EGLU.gluCheckExtension(name, ext)) == bool(PGLU.gluCheckExtension(name, ext))
    assert EGLU.gluCheckExtension("GL_X", ext.decode()) == 1


def test_tokens_match_pyopengl():
    """Every GLU token PyOpenGL defines exists in glemu.GLU with the same value."""
    from OpenGL import GLU as PGLU

    names = [n for n in dir(PGLU) if n.startswith("GLU_")]
    assert len(names) > 150
    missing = [n for n in names if not hasattr(EGLU, n)]
    assert missing == []
    wrong = {n: (getattr(EGLU, n), getattr(PGLU, n)) for n in names
             if getattr(EGLU, n) != getattr(PGLU, n)}
    assert wrong == {}
    assert repr(EGLU.GLU_TESS_WINDING_ODD) == "GLU_TESS_WINDING_ODD"
    assert EGLU.GLU_SMOOTH is __import__("glemu.shapes.quadrics").shapes.quadrics.GLU_SMOOTH


@pytest.mark.parametrize("name", ["gluBeginTrim", "gluPwlCurve"])
def test_not_emulated(name):
    with pytest.raises(NotEmulatedError) as e:
        getattr(EGLU, name)()
    assert name in str(e.value)


def test_every_pyopengl_glu_function_exists():
    """Emulated or NotEmulatedError-raising: no GLU name of PyOpenGL's is missing (except the
    mipmap / image functions, which glemu/GLU/_mipmap.py provides)."""
    from OpenGL import GLU as PGLU

    names = {n for n in dir(PGLU) if n.startswith("glu") and callable(getattr(PGLU, n))}
    mipmap = {n for n in names if "Mipmap" in n or n == "gluScaleImage"}
    assert sorted(n for n in names - mipmap if not hasattr(EGLU, n)) == []
