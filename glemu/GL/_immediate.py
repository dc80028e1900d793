"""glBegin / glEnd and the per-vertex calls (GL 2.1 specification, sections 2.6 and 2.7).

These are the hot path: glVertex is one list extend on the shared recorder (its position and the
current normal); glNormal within a pending batch sets the recorder's normal cell, another
attribute call between glBegin and glEnd (or between blocks of one pending batch) records an
event; elsewhere they set the current value.  Integer forms are converted as Table 2.9
specifies.
"""
from __future__ import annotations

from glemu import _current
from glemu.commands import lighting as L
from glemu.commands.errors import GL_INVALID_ENUM, GL_INVALID_OPERATION
from glemu.context import RECORDER, current
from glemu.geometry.immediate import REC_STRIDE
from glemu.geometry.primitives import PRIMITIVE_MODES

_rec = RECORDER
_verts = _rec.verts
_vext = _verts.extend
_normal = _rec.normal  # the one-element cell of the current normal while a batch is open
_c_ev = _rec.color_ev.extend
_t_ev = _rec.tex_ev.extend
_e_idx = _rec.edge_idx.append
_e_val = _rec.edge_val.append

_B = 1.0 / 255.0
_S = 1.0 / 65535.0
_I = 1.0 / 4294967295.0


def _ctx():
    c = _current.ctx
    return c if c is not None else current()


# -- glBegin / glEnd -------------------------------------------------------------------------
def glBegin(mode):
    ctx = _ctx()
    ctx.in_begin = True  # as PyOpenGL: errors from here to glEnd are raised by glEnd
    if _rec.active:
        return ctx.set_error(GL_INVALID_OPERATION, "glBegin", (mode,), "glBegin inside glBegin")
    m = int(mode)
    if m not in PRIMITIVE_MODES:
        return ctx.set_error(GL_INVALID_ENUM, "glBegin", (mode,), f"primitive mode 0x{m:X}")
    n, c, t = ctx.begin_values()
    _rec.begin(m, n, c, t, ctx.state.current.edge_flag)


def glEnd():
    ctx = _ctx()
    ctx.in_begin = False
    if not _rec.active:
        return ctx.set_error(GL_INVALID_OPERATION, "glEnd", (), "glEnd without glBegin")
    _rec.end()
    ctx.raise_pending("glEnd")


# -- vertices ----------------------------------------------------------------------------------
def glVertex2f(x, y):
    _vext((x, y, 0.0, 1.0) + _normal[0])


def glVertex3f(x, y, z):
    _vext((x, y, z, 1.0) + _normal[0])


def glVertex4f(x, y, z, w):
    _vext((x, y, z, w) + _normal[0])


def glVertex2fv(v):
    _vext((v[0], v[1], 0.0, 1.0) + _normal[0])


def glVertex3fv(v):
    _vext((v[0], v[1], v[2], 1.0) + _normal[0])


def glVertex4fv(v):
    _vext((v[0], v[1], v[2], v[3]) + _normal[0])


def glVertex(*args):
    """PyOpenGL's polymorphic glVertex: glVertex(x, y[, z[, w]]) or glVertex(seq)."""
    if len(args) == 1:
        args = tuple(args[0])
    n = len(args)
    if n == 2:
        _vext((args[0], args[1], 0.0, 1.0) + _normal[0])
    elif n == 3:
        _vext((args[0], args[1], args[2], 1.0) + _normal[0])
    elif n == 4:
        _vext((args[0], args[1], args[2], args[3]) + _normal[0])
    else:
        raise TypeError(f"glVertex takes 2, 3 or 4 coordinates, got {n}")


glVertex2d = glVertex2i = glVertex2s = glVertex2f
glVertex3d = glVertex3i = glVertex3s = glVertex3f
glVertex4d = glVertex4i = glVertex4s = glVertex4f
glVertex2dv = glVertex2iv = glVertex2sv = glVertex2fv
glVertex3dv = glVertex3iv = glVertex3sv = glVertex3fv
glVertex4dv = glVertex4iv = glVertex4sv = glVertex4fv


# -- normals -------------------------------------------------------------------------------------
def glNormal3f(x, y, z):
    if _rec.open:
        _normal[0] = (x, y, z)
    else:
        _ctx().state.current.normal = (float(x), float(y), float(z))


def glNormal3fv(v):
    glNormal3f(v[0], v[1], v[2])


def glNormal(*args):
    if len(args) == 1:
        args = tuple(args[0])
    glNormal3f(*args)


# The integer forms take C integers: ctypes converts a Python int out of the type's range by
# wrapping it (glColor3ub(300, ...) is 44, glColor3ub(-1, ...) 255), and so do these, before
# Table 2.9's mapping to [-1, 1] / [0, 1].
def _snorm8(v):
    return (2.0 * (((int(v) + 0x80) & 0xFF) - 0x80) + 1.0) * _B


def _snorm16(v):
    return (2.0 * (((int(v) + 0x8000) & 0xFFFF) - 0x8000) + 1.0) * _S


def _snorm32(v):
    return (2.0 * (((int(v) + 0x80000000) & 0xFFFFFFFF) - 0x80000000) + 1.0) * _I


def glNormal3b(x, y, z):
    glNormal3f(_snorm8(x), _snorm8(y), _snorm8(z))


def glNormal3s(x, y, z):
    glNormal3f(_snorm16(x), _snorm16(y), _snorm16(z))


def glNormal3i(x, y, z):
    glNormal3f(_snorm32(x), _snorm32(y), _snorm32(z))


glNormal3d = glNormal3f
glNormal3dv = glNormal3fv


def glNormal3bv(v):
    glNormal3b(v[0], v[1], v[2])


def glNormal3sv(v):
    glNormal3s(v[0], v[1], v[2])


def glNormal3iv(v):
    glNormal3i(v[0], v[1], v[2])


# -- colours -------------------------------------------------------------------------------------
def glColor4f(r, g, b, a):
    if _rec.open:
        _c_ev((len(_verts), r, g, b, a))
    else:
        ctx = _ctx()
        ctx.state.current.color = (float(r), float(g), float(b), float(a))
        if ctx.state.lighting.color_material:
            ctx.color_changed()


def glColor3f(r, g, b):
    if _rec.open:
        _c_ev((len(_verts), r, g, b, 1.0))
    else:
        glColor4f(r, g, b, 1.0)


def glColor3fv(v):
    glColor3f(v[0], v[1], v[2])


def glColor4fv(v):
    glColor4f(v[0], v[1], v[2], v[3])


def glColor(*args):
    """PyOpenGL's polymorphic glColor: 3 or 4 floats, or one sequence of them."""
    if len(args) == 1:
        args = tuple(args[0])
    if len(args) == 3:
        glColor3f(*args)
    elif len(args) == 4:
        glColor4f(*args)
    else:
        raise TypeError(f"glColor takes 3 or 4 components, got {len(args)}")


glColor3d = glColor3f
glColor4d = glColor4f
glColor3dv = glColor3fv
glColor4dv = glColor4fv


def _color_conv(conv, n):
    if n == 3:
        def f3(r, g, b):
            glColor4f(conv(r), conv(g), conv(b), 1.0)
        return f3

    def f4(r, g, b, a):
        glColor4f(conv(r), conv(g), conv(b), conv(a))
    return f4


def _ub(v):
    return (int(v) & 0xFF) * _B


def _us(v):
    return (int(v) & 0xFFFF) * _S


def _ui(v):
    return (int(v) & 0xFFFFFFFF) * _I


glColor3b, glColor4b = _color_conv(_snorm8, 3), _color_conv(_snorm8, 4)
glColor3s, glColor4s = _color_conv(_snorm16, 3), _color_conv(_snorm16, 4)
glColor3i, glColor4i = _color_conv(_snorm32, 3), _color_conv(_snorm32, 4)
glColor3ub, glColor4ub = _color_conv(_ub, 3), _color_conv(_ub, 4)
glColor3us, glColor4us = _color_conv(_us, 3), _color_conv(_us, 4)
glColor3ui, glColor4ui = _color_conv(_ui, 3), _color_conv(_ui, 4)


def _vec_form(f, n):
    def fv(v):
        return f(*[v[i] for i in range(n)])
    fv.__name__ = f.__name__ + "v"
    return fv


glColor3bv, glColor4bv = _vec_form(glColor3b, 3), _vec_form(glColor4b, 4)
glColor3sv, glColor4sv = _vec_form(glColor3s, 3), _vec_form(glColor4s, 4)
glColor3iv, glColor4iv = _vec_form(glColor3i, 3), _vec_form(glColor4i, 4)
glColor3ubv, glColor4ubv = _vec_form(glColor3ub, 3), _vec_form(glColor4ub, 4)
glColor3usv, glColor4usv = _vec_form(glColor3us, 3), _vec_form(glColor4us, 4)
glColor3uiv, glColor4uiv = _vec_form(glColor3ui, 3), _vec_form(glColor4ui, 4)


# -- texture coordinates ---------------------------------------------------------------------------
def glTexCoord4f(s, t, r, q):
    if _rec.open:
        _t_ev((len(_verts), s, t, r, q))
    else:
        _ctx().state.current.texcoord = (float(s), float(t), float(r), float(q))


def glTexCoord1f(s):
    glTexCoord4f(s, 0.0, 0.0, 1.0)


def glTexCoord2f(s, t):
    if _rec.open:
        _t_ev((len(_verts), s, t, 0.0, 1.0))
    else:
        _ctx().state.current.texcoord = (float(s), float(t), 0.0, 1.0)


def glTexCoord3f(s, t, r):
    glTexCoord4f(s, t, r, 1.0)


glTexCoord1d = glTexCoord1i = glTexCoord1s = glTexCoord1f
glTexCoord2d = glTexCoord2i = glTexCoord2s = glTexCoord2f
glTexCoord3d = glTexCoord3i = glTexCoord3s = glTexCoord3f
glTexCoord4d = glTexCoord4i = glTexCoord4s = glTexCoord4f
glTexCoord1fv = glTexCoord1dv = glTexCoord1iv = glTexCoord1sv = _vec_form(glTexCoord1f, 1)
glTexCoord2fv = glTexCoord2dv = glTexCoord2iv = glTexCoord2sv = _vec_form(glTexCoord2f, 2)
glTexCoord3fv = glTexCoord3dv = glTexCoord3iv = glTexCoord3sv = _vec_form(glTexCoord3f, 3)
glTexCoord4fv = glTexCoord4dv = glTexCoord4iv = glTexCoord4sv = _vec_form(glTexCoord4f, 4)


def glTexCoord(*args):
    if len(args) == 1 and not isinstance(args[0], (int, float)):
        args = tuple(args[0])
    {1: glTexCoord1f, 2: glTexCoord2f, 3: glTexCoord3f, 4: glTexCoord4f}[len(args)](*args)


# -- edge flags ------------------------------------------------------------------------------------
def glEdgeFlag(flag):
    if _rec.open:
        _e_idx(len(_verts))
        _e_val(1.0 if flag else 0.0)
    else:
        _ctx().state.current.edge_flag = bool(flag)


def glEdgeFlagv(flag):
    glEdgeFlag(flag[0])


# -- glMaterial (legal between glBegin and glEnd) ----------------------------------------------------
#: A glMaterial between the glBegin/glEnd blocks of a pending batch of at most this many
#: vertices joins the batch as a per-vertex material event (as inside glBegin/glEnd) instead of
#: drawing the batch: small objects of different materials become one draw.  Larger batches are
#: drawn first (per-vertex materials cost 34 floats a vertex).
_MATERIAL_BATCH_MAX_VERTICES = 4096
_GL_PHONG_WIN = 0x80EA


def _joins_batch(ctx) -> bool:
    """Whether a glMaterial now is recorded into the pending batch (see above).  Not under
    GL_PHONG_WIN, whose per-fragment path would interpolate the per-vertex material."""
    if ctx.compiling is not None:
        return True
    return (len(_verts) <= REC_STRIDE * _MATERIAL_BATCH_MAX_VERTICES
            and ctx.state.lighting.shade_model != _GL_PHONG_WIN)


def _material(name, face, pname, params, scalar):
    ctx = _ctx()
    if _rec.active or (_rec.open and _joins_batch(ctx)):
        try:
            return L.material_in_begin(ctx, face, pname, params, scalar)
        except Exception as e:  # GLErrorCode
            if hasattr(e, "code"):
                return ctx.set_error(e.code, name, (face, pname, params), e.detail)
            raise
    return ctx.call(name, L.material, face, pname, params, scalar)


def _params(p):
    if isinstance(p, (int, float)):
        return (p,)
    return tuple(p)


def glMaterialf(face, pname, param):
    return _material("glMaterialf", face, pname, (param,), True)


def glMaterialfv(face, pname, params):
    return _material("glMaterialfv", face, pname, _params(params), False)


def glMateriali(face, pname, param):
    return _material("glMateriali", face, pname, (param,), True)


def glMaterialiv(face, pname, params):
    p = _params(params)
    if int(pname) != 0x1601:  # colours: integers map linearly to [-1, 1] (Table 2.9)
        p = tuple(_snorm32(v) for v in p)
    return _material("glMaterialiv", face, pname, p, False)


def glMaterial(face, pname, params):
    """PyOpenGL's polymorphic glMaterial: a scalar or a sequence."""
    if isinstance(params, (int, float)):
        return glMaterialf(face, pname, params)
    return glMaterialfv(face, pname, params)


# -- rectangles (section 2.10) ----------------------------------------------------------------------
def glRectf(x1, y1, x2, y2):
    ctx = _ctx()
    if _rec.active:
        return ctx.set_error(GL_INVALID_OPERATION, "glRect", (x1, y1, x2, y2))
    glBegin(9)  # GL_POLYGON
    n = _normal[0]
    _vext((x1, y1, 0.0, 1.0) + n + (x2, y1, 0.0, 1.0) + n + (x2, y2, 0.0, 1.0) + n
          + (x1, y2, 0.0, 1.0) + n)
    glEnd()


glRectd = glRecti = glRects = glRectf


def glRectfv(v1, v2):
    glRectf(v1[0], v1[1], v2[0], v2[1])


glRectdv = glRectiv = glRectsv = glRectfv
